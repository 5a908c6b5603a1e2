"""Front ends: radar data in, a 2D point cloud in the base frame out, one frame at a time."""

from ragnnarok.frontends.base import FrontEnd, FrontEndConfig, FrontEndOutput
from ragnnarok.frontends.registry import (
    ENTRY_POINT_GROUP,
    available_frontends,
    create_frontend,
    load_frontend_yaml,
    register_frontend,
)
from ragnnarok.frontends.run import FrontEndRun, run_frontend

__all__ = ["ENTRY_POINT_GROUP", "FrontEnd", "FrontEndConfig", "FrontEndOutput", "FrontEndRun",
           "available_frontends", "create_frontend", "load_frontend_yaml", "register_frontend", "run_frontend"]

"""ROS map_server maps: YAML + PGM (trinary: 0 occupied, 254 free, 205 unknown)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from ragnnarok.data.atomic import atomic_write_bytes, atomic_write_text
from ragnnarok.data.errors import DataError
from localizers.mapping.occupancy import OccupancyMap


def save_map(m: OccupancyMap, yaml_path: str | Path, occupied_thresh: float = 0.65,
             free_thresh: float = 0.196) -> Path:
    """Write ``<name>.yaml`` and ``<name>.pgm`` (row 0 of the image is the highest y, as ROS expects)."""
    import io

    from PIL import Image

    yaml_path = Path(yaml_path)
    p = m.probability()
    img = np.full(m.shape, 205, np.uint8)
    known = m.known()
    img[known & (p > occupied_thresh)] = 0
    img[known & (p < free_thresh)] = 254
    buf = io.BytesIO()
    Image.fromarray(img[::-1]).save(buf, format="PPM")  # 8-bit grey -> binary PGM (P5)
    pgm = yaml_path.with_suffix(".pgm")
    atomic_write_bytes(pgm, buf.getvalue())
    meta = {"image": pgm.name, "resolution": float(m.resolution),
            "origin": [float(m.origin[0]), float(m.origin[1]), 0.0], "negate": 0,
            "occupied_thresh": occupied_thresh, "free_thresh": free_thresh, "mode": "trinary"}
    atomic_write_text(yaml_path, yaml.safe_dump(meta, sort_keys=False))
    return yaml_path


def load_map(yaml_path: str | Path) -> OccupancyMap:
    """Read a map_server map into log-odds (occupied +2, free -2, unknown 0)."""
    from PIL import Image

    yaml_path = Path(yaml_path)
    try:
        info = yaml.safe_load(yaml_path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise DataError(f"unreadable map YAML ({exc})", source=yaml_path) from exc
    for k in ("image", "resolution", "origin"):
        if k not in info:
            raise DataError(f"missing key '{k}'", source=yaml_path)
    img_path = yaml_path.parent / info["image"]
    try:
        img = np.asarray(Image.open(img_path).convert("L"), float)[::-1]
    except OSError as exc:
        raise DataError(f"cannot read map image ({exc})", source=img_path) from exc
    occ_p = img / 255.0 if info.get("negate", 0) else (255.0 - img) / 255.0
    lo = np.zeros(img.shape, np.float32)
    lo[occ_p > float(info.get("occupied_thresh", 0.65))] = 2.0
    lo[occ_p < float(info.get("free_thresh", 0.196))] = -2.0
    return OccupancyMap(lo, float(info["resolution"]), np.asarray(info["origin"][:2], float))

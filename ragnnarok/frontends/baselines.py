"""Deep-learning baseline front ends. ``radcloud``: the front radar's propagation paths are
rendered into a RadCloud raw cube, encoded, segmented by the U-Net and decoded into points
(front radar only, as the original work). Needs simulated data with stored paths."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import torch

from ragnnarok.adc.render import RADCLOUD, render_cube
from ragnnarok.data.sequence import Frame, SequenceMeta
from ragnnarok.frontends.base import FrontEndConfig, FrontEndOutput
from ragnnarok.frontends.registry import register_frontend
from ragnnarok.geometry import transform_points
from ragnnarok.models.radcloud import RadCloudUNet, decode, encode_cube


def load_checked(model: torch.nn.Module, path: str | Path) -> torch.nn.Module:
    """Load a weights-only state dict into ``model``; a checkpoint of another architecture is a
    ``ValueError`` naming the missing, unexpected and mis-shaped keys."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"checkpoint not found: {path}")
    try:
        sd = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:
        raise ValueError(f"{path}: cannot load as a weights-only checkpoint ({type(exc).__name__}: {exc})") from exc
    want = model.state_dict()
    missing = sorted(set(want) - set(sd))
    extra = sorted(set(sd) - set(want))
    wrong = [f"{k}: expected {tuple(want[k].shape)}, found {tuple(sd[k].shape)}" for k in want
             if k in sd and tuple(sd[k].shape) != tuple(want[k].shape)]
    if missing or extra or wrong:
        raise ValueError(f"{path}: checkpoint is for another architecture than {type(model).__name__} "
                         f"(missing {missing[:5]}{'...' if len(missing) > 5 else ''}, unexpected {extra[:5]}"
                         f"{'...' if len(extra) > 5 else ''}, wrong shapes {wrong[:3]})")
    model.load_state_dict(sd)
    return model.eval()


def default_radcloud_checkpoint() -> Path:
    return Path(str(resources.files("ragnnarok.models") / "checkpoints" / "radcloud_sim_paper" / "model.pth"))


class RadCloudConfig(FrontEndConfig):
    checkpoint: str | None = None
    threshold: float = 0.5
    radar: str = "front"
    seed: int = 0


@register_frontend("radcloud", RadCloudConfig)
class RadCloudFrontEnd:
    name = "radcloud"

    def __init__(self, cfg: RadCloudConfig) -> None:
        self.cfg = cfg
        self.model = load_checked(RadCloudUNet(), cfg.checkpoint or default_radcloud_checkpoint())
        self.rng = np.random.default_rng(cfg.seed)

    def reset(self, meta: SequenceMeta) -> None:
        self.rng = np.random.default_rng([self.cfg.seed, meta.trial, meta.seed or 0])

    def process(self, frame: Frame) -> FrontEndOutput:
        r = frame.radars.get(self.cfg.radar)
        if r is None or r.paths is None:
            raise ValueError(f"frame {frame.index}: radcloud needs the '{self.cfg.radar}' radar's propagation "
                             "paths (simulated data) to render raw ADC cubes")
        x = encode_cube(render_cube(r.paths, RADCLOUD, self.rng)).transpose(2, 0, 1)[None]
        with torch.no_grad():
            logits = self.model(torch.from_numpy(np.ascontiguousarray(x)))[0, 0].numpy()
        pts = decode(logits, self.cfg.threshold)
        return FrontEndOutput(transform_points(r.T_base_radar, pts).astype(np.float32))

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
from ragnnarok.models.checkpoint import load_into
from ragnnarok.models.radcloud import RadCloudUNet, decode, encode_cube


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
        self.checkpoint_path = Path(cfg.checkpoint) if cfg.checkpoint else default_radcloud_checkpoint()
        self.model = load_into(RadCloudUNet(), self.checkpoint_path)
        self.rng = np.random.default_rng(cfg.seed)

    def artifact_paths(self) -> list[Path]:
        return [self.checkpoint_path]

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

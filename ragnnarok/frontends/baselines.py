"""Deep-learning baseline front ends (front radar only, as the original works; they need
simulated data with stored propagation paths, from which raw ADC cubes are rendered).

``radcloud``: a RadCloud raw cube, encoded, segmented by the U-Net, decoded into points.
``radarhd``: a RadarHD raw cube per frame, encoded to an 8-bit polar image; the current image
and the 40 before it (the first repeated at a sequence start) go through UNet1; its output
image is thresholded (RadarHD's own evaluation: value >= 2) and decoded into points."""

from __future__ import annotations

import functools
from collections import deque
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field

from ragnnarok.adc.render import RADARHD, RADCLOUD, render_cube
from ragnnarok.config import PathStr
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Frame, SequenceMeta
from ragnnarok.frontends.base import FrontEndConfig, FrontEndOutput
from ragnnarok.frontends.registry import register_frontend
from ragnnarok.geometry import transform_points
from ragnnarok.models.checkpoint import load_into
from ragnnarok.models.engine import LazyEngine, engine_identity
from ragnnarok.models.radcloud import N_ANGLE, N_CHIRPS, N_RANGE, RadCloudUNet, decode, encode_cube

#: How the network runs (ragnnarok.models.engine): torch fp32 is the reference; onnx gave its metrics exactly
#: on the validation trial (docs/decisions/0018); onnx_int8, the default, every metric within the trial
#: spread at 1.7-1.8x onnx's speed (docs/decisions/0027).
EngineChoice = Literal["torch", "onnx", "torch_bf16", "onnx_int8", "auto"]


def _shipped(folder: str) -> Path:
    return Path(str(resources.files("ragnnarok.models") / "checkpoints" / folder / "model.pth"))


def default_radcloud_checkpoint() -> Path:
    return _shipped("radcloud_sim_paper")


def default_radarhd_checkpoint() -> Path:
    return _shipped("radarhd_sim_paper")


def _now(frame: Frame, r, points_base: np.ndarray, on: bool = True) -> np.ndarray:
    """A radar's output points (base frame when it measured) at the frame's time (see undo_motion)."""
    from ragnnarok.odometry import frame_yaw_rate, undo_motion

    if not on or r.t_capture is None or frame.odom is None or len(points_base) == 0 or frame.t <= r.t_capture:
        return points_base
    return undo_motion(points_base, float(frame.odom[0]), frame_yaw_rate(frame), frame.t - r.t_capture)


TRAIN_COMMANDS = {
    "radcloud": "ragnnarok train --model radcloud --dataset data/paper --out ragnnarok/models/checkpoints/"
                "radcloud_sim_paper --epochs 60 --budget-s 3600 --stride 4 --resume",
    "radarhd": "ragnnarok train --model radarhd --dataset data/paper --out ragnnarok/models/checkpoints/"
               "radarhd_sim_paper --epochs 120 --budget-s 9000 --stride 20 --resume",
}


def _load(model, path: Path, who: str):
    """The checked loader; a missing file names the command that trains it."""
    if not path.exists():
        raise FileNotFoundError(f"{who} checkpoint not found: {path}; train it with `{TRAIN_COMMANDS[who]}` "
                                "(after `ragnnarok simulate --preset paper`)")
    return load_into(model, path)


#: onnx_int8's calibration: frames of a trial in the training environment only (the paper preset's
#: training trial's environment and seed, CALIBRATION_FRAMES long), every CALIBRATION_STRIDE-th.
CALIBRATION_FRAMES = 200
CALIBRATION_STRIDE = {"radcloud": 4, "radarhd": 5}


def calibration_trial():
    """The calibration trial of ``onnx_int8`` (docs/decisions/0027): simulated, deterministic."""
    from ragnnarok.sim.builtin import load_environment, make_preset
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    train = next(s for s in make_preset("paper").trials if s.split == "train")
    spec = TrialSpec(train.environment, train.trial, CALIBRATION_FRAMES, train.seed, train.n_people, "train")
    return simulate_trial(load_environment(train.environment), spec)


def calibration_recipe(who: str, radar: str, seed: int) -> str:
    """The name of a baseline's calibration inputs (part of its int8 model's key)."""
    from ragnnarok.codehash import code_digest
    from ragnnarok.sim.simulator import generator_version

    return (f"{who} {radar} seed {seed}: frames 0-{CALIBRATION_FRAMES - 1} step {CALIBRATION_STRIDE[who]} of the paper "
            f"preset's training trial; {generator_version()}; code {code_digest(calibration_trial, _render)[:16]}")


def _render(who: str, radar: str, seed: int) -> list[np.ndarray]:
    """The network inputs of every CALIBRATION_STRIDE-th frame of the calibration trial, rendered as
    the front end renders them (its noise stream seeded as its ``reset`` seeds it)."""
    from ragnnarok.models.radarhd import HISTORY

    seq = calibration_trial()
    rng = np.random.default_rng([seed, seq.meta.trial, seq.meta.seed or 0])
    step, out, history = CALIBRATION_STRIDE[who], [], deque(maxlen=HISTORY + 1)
    for i in range(seq.n_frames):
        r = _paths(seq.frame(i), radar, who)
        if who == "radcloud":
            x = radcloud_input(r.paths, rng)
        else:
            history.append(radarhd_image(r.paths, rng))
            x = radarhd_input(history)
        if i % step == 0:
            out.append(np.asarray(x, np.float32))
    return out


def radcloud_input(paths, rng: np.random.Generator) -> np.ndarray:
    """RadCloud's network input of one frame's propagation paths: the rendered, encoded cube,
    ``(1, chirps, range, angle)``."""
    return encode_cube(render_cube(paths, RADCLOUD, rng)).transpose(2, 0, 1)[None]


def radarhd_image(paths, rng: np.random.Generator) -> np.ndarray:
    """One frame's RadarHD image (uint8) of its rendered cube, for the history."""
    from ragnnarok.models.radarhd import encode_frame

    return encode_frame(render_cube(paths, RADARHD, rng), RADARHD.range_res_m)


def radarhd_input(history: deque) -> np.ndarray:
    """RadarHD's network input from its image history (the oldest repeated until it is full), in 0-1."""
    frames = [history[0]] * (history.maxlen - len(history)) + list(history)
    return np.stack(frames).astype(np.float32)[None] / 255.0


def _paths(frame: Frame, radar: str, who: str):
    r = frame.radars.get(radar)
    if r is None or r.paths is None:
        raise MissingInput(f"frame {frame.index}: {who} needs the '{radar}' radar's propagation paths "
                         "(simulated data) to render raw ADC cubes")
    return r


class RadCloudConfig(FrontEndConfig):
    checkpoint: PathStr | None = None
    engine: EngineChoice = "onnx_int8"
    threshold: float = 0.5
    radar: str = "front"
    seed: int = 0
    compensate_latency: bool = True  # move the output to the frame's time (the radar's capture timestamp)


@register_frontend("radcloud", RadCloudConfig)
class RadCloudFrontEnd:
    name = "radcloud"

    def __init__(self, cfg: RadCloudConfig) -> None:
        self.cfg = cfg
        self.checkpoint_path = Path(cfg.checkpoint) if cfg.checkpoint else default_radcloud_checkpoint()
        self.model = _load(RadCloudUNet(), self.checkpoint_path, "radcloud")
        self.net = LazyEngine(self.model, cfg.engine, (N_CHIRPS, N_RANGE, N_ANGLE),
                              functools.partial(_render, "radcloud", cfg.radar, cfg.seed),
                              calibration_recipe("radcloud", cfg.radar, cfg.seed) if cfg.engine == "onnx_int8" else "")
        self.rng = np.random.default_rng(cfg.seed)

    def artifact_paths(self) -> list[Path]:
        return [self.checkpoint_path]

    def runtime_identity(self) -> dict[str, str]:
        return engine_identity(self.net.engine)

    def reset(self, meta: SequenceMeta) -> None:
        self.rng = np.random.default_rng([self.cfg.seed, meta.trial, meta.seed or 0])

    def process(self, frame: Frame) -> FrontEndOutput:
        r = _paths(frame, self.cfg.radar, "radcloud")
        logits = self.net(radcloud_input(r.paths, self.rng))[0, 0]
        pts = decode(logits, self.cfg.threshold)
        return FrontEndOutput(_now(frame, r, transform_points(r.T_base_radar, pts), self.cfg.compensate_latency).astype(np.float32))


class RadarHDConfig(FrontEndConfig):
    """``infer_every``: run UNet1 on every n-th frame only (its 0.6 s per frame on this CPU); every
    frame is still rendered into the 40-frame history, the others output nothing and are not
    scored (``evaluated=False``); back ends see no cloud there."""

    checkpoint: PathStr | None = None
    engine: EngineChoice = "onnx_int8"
    infer_every: int = Field(1, ge=1)
    threshold: int = 2  # on the uint8 output image (RadarHD's evaluation uses 2)
    radar: str = "front"
    seed: int = 0
    compensate_latency: bool = True  # move the output to the frame's time (the radar's capture timestamp)


@register_frontend("radarhd", RadarHDConfig)
class RadarHDFrontEnd:
    name = "radarhd"

    def __init__(self, cfg: RadarHDConfig) -> None:
        from ragnnarok.models.radarhd import HISTORY, N_AZ, N_R, RadarHDUNet

        self.cfg = cfg
        self.checkpoint_path = Path(cfg.checkpoint) if cfg.checkpoint else default_radarhd_checkpoint()
        self.model = _load(RadarHDUNet(), self.checkpoint_path, "radarhd")
        self.net = LazyEngine(self.model, cfg.engine, (HISTORY + 1, N_R, N_AZ),
                              functools.partial(_render, "radarhd", cfg.radar, cfg.seed),
                              calibration_recipe("radarhd", cfg.radar, cfg.seed) if cfg.engine == "onnx_int8" else "")
        self.history: deque = deque(maxlen=HISTORY + 1)
        self.rng = np.random.default_rng(cfg.seed)

    def artifact_paths(self) -> list[Path]:
        return [self.checkpoint_path]

    def runtime_identity(self) -> dict[str, str]:
        return engine_identity(self.net.engine)

    def reset(self, meta: SequenceMeta) -> None:
        self.history.clear()
        self.rng = np.random.default_rng([self.cfg.seed, meta.trial, meta.seed or 0])

    def process(self, frame: Frame) -> FrontEndOutput:
        from ragnnarok.models.radarhd import decode as decode_hd
        from ragnnarok.models.radarhd import to_image

        r = _paths(frame, self.cfg.radar, "radarhd")
        self.history.append(radarhd_image(r.paths, self.rng))
        if frame.index % self.cfg.infer_every:
            return FrontEndOutput(np.zeros((0, 2), np.float32), evaluated=False)
        img = to_image(self.net(radarhd_input(self.history))[0, 0])
        pts = decode_hd(img, self.cfg.threshold)
        return FrontEndOutput(_now(frame, r, transform_points(r.T_base_radar, pts), self.cfg.compensate_latency).astype(np.float32))

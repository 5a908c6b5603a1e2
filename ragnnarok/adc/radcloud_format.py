"""RadCloud's on-disk format: ``radar/frame_<i>.npy`` complex cubes ``[rx, sample, chirp]`` and
``lidar/frame_<i>.npy`` lidar points ``(N, 2)`` in the front radar's frame, written from a
simulated sequence (front radar paths rendered with the RadCloud capture), and read back."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ragnnarok.adc.render import RADCLOUD, CaptureConfig, render_cube
from ragnnarok.data.atomic import atomic_dir
from ragnnarok.data.errors import DataError
from ragnnarok.data.sequence import Sequence
from ragnnarok.geometry import invert, transform_points


def write(seq: Sequence, root: str | Path, radar: str = "front", cfg: CaptureConfig = RADCLOUD,
          seed: int = 0, stride: int = 1) -> Path:
    r = seq.radars.get(radar)
    if r is None or r.paths is None:
        raise DataError(f"no stored propagation paths for radar '{radar}' (simulate with keep_paths)",
                        source=seq.meta.name, field=f"radar/{radar}/paths")
    rng = np.random.default_rng(seed)
    T_radar_base = invert(r.T_base_radar)
    with atomic_dir(root) as tmp:
        (tmp / "radar").mkdir()
        (tmp / "lidar").mkdir()
        for k, i in enumerate(range(0, seq.n_frames, stride)):
            np.save(tmp / "radar" / f"frame_{k}.npy", render_cube(r.paths[i], cfg, rng))
            np.save(tmp / "lidar" / f"frame_{k}.npy", transform_points(T_radar_base, seq.lidar[i]).astype(np.float32))
    return Path(root)


def read(root: str | Path) -> tuple[list[np.ndarray], list[np.ndarray]]:
    root = Path(root)
    out = []
    for sub in ("radar", "lidar"):
        d = root / sub
        if not d.is_dir():
            raise DataError(f"missing folder '{sub}/'", source=root)
        files = sorted(d.glob("frame_*.npy"), key=lambda p: int(p.stem.split("_")[1]))
        arrs = []
        for f in files:
            try:
                arrs.append(np.load(f, allow_pickle=False))
            except (ValueError, OSError, EOFError) as exc:
                raise DataError(f"unreadable .npy ({exc})", source=f) from exc
        out.append(arrs)
    if len(out[0]) != len(out[1]):
        raise DataError(f"{len(out[0])} radar frames but {len(out[1])} lidar frames", source=root)
    for k, c in enumerate(out[0]):
        if c.ndim != 3 or c.shape[0] != 4 or not np.iscomplexobj(c):
            raise DataError(f"cube of shape {c.shape} {c.dtype}, expected complex [rx=4, sample, chirp]",
                            source=root / "radar" / f"frame_{k}.npy", frame=k)
    return out[0], out[1]

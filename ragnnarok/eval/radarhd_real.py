"""Table II on real radar: the RadarHD authors' radar/lidar image pairs (``fixtures/real_radarhd``).

The only real radar recordings here with a per-frame reference (the lidar image of the same
instant, :mod:`ragnnarok.data.radarhd_archive`). Rows, all scored on the same frames against the
decoded lidar image with the simulator's Table II definitions (:mod:`ragnnarok.eval.pointcloud`:
one-way Chamfer = mean nearest-neighbour distance from the output to the lidar points, one-way
Hausdorff = their maximum; mean and 90th percentile over frames; radar frame, m):

- ``lidar``: the lidar image itself (the reference; 0 by definition, its points per frame);
- ``naive``: every return of the thresholded radar image (pixel > 0);
- ``radarhd_ours``: this suite's RadarHD (UNet1 trained on the simulator, the shipped
  ``radarhd_sim_paper`` checkpoint) on the real images: the frame and the 40 before it, output
  pixels >= 2 (RadarHD's evaluation threshold);
- ``radarhd_authors``: the RadarHD authors' own trained model (epoch 120), read from its outputs
  in the test archives, output pixels >= 2: a real, fully trained baseline;
- ``radarhd_ours_real`` (where a checkpoint is given): our RadarHD fine-tuned on the authors' real
  training trajectories (``ragnnarok train --model radarhd_real``), output pixels at or above the
  threshold chosen on its validation trajectory (:func:`validation_threshold`): a few CPU epochs
  leave its background above RadarHD's 2.

Frames: those with an authors' output (from frame 40 on), every ``stride``-th. Groups: ``seen``
(trajectories of the buildings the authors trained on: 117, 124) and ``unseen`` (227, 242).

:func:`realism` compares the simulator's RadarHD-format radar images with the real ones: the
occupied share per image (pixels > 0), the range profile (mean pixel value per range row) and the
histogram of the non-zero pixel values (the simulated images come from
:func:`bench.real_radarhd.simulated_images`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ragnnarok.data.radarhd_archive import GEOMETRY, RadarHDTrajectory, read_archive
from ragnnarok.eval.pointcloud import one_way_distances

#: Trajectories of the buildings the authors' model was trained in, and of others (PROVENANCE.md).
SEEN, UNSEEN = ("117", "124"), ("227", "242")
ROWS = ("lidar", "naive", "radarhd_ours", "radarhd_ours_real", "radarhd_authors")
ROW_LABELS = {"lidar": "Lidar (reference)", "naive": "Naive (radar image > 0)",
              "radarhd_ours": "RadarHD, ours (trained on the simulator)",
              "radarhd_ours_real": "RadarHD, ours (fine-tuned on the real training trajectories)",
              "radarhd_authors": "RadarHD, the authors' model (epoch 120)"}
#: RadarHD's own evaluation threshold on its uint8 output image.
OUTPUT_THRESHOLD = 2
HISTORY = 40


def group_of(trajectory: str) -> str:
    return "seen" if trajectory in SEEN else "unseen" if trajectory in UNSEEN else "other"


class OurRadarHD:
    """This suite's RadarHD on real images: ``(41, 256, 64)`` history / 255 -> output image.
    ``threshold``: the output pixels that are points (RadarHD's evaluation: 2; an under-trained
    model's background sits higher, so a validation-chosen threshold may be given instead)."""

    def __init__(self, checkpoint: str | Path | None = None, engine: str = "onnx",
                 threshold: int = OUTPUT_THRESHOLD) -> None:
        self.threshold = int(threshold)
        from ragnnarok.frontends.baselines import _load, default_radarhd_checkpoint
        from ragnnarok.models.engine import LazyEngine
        from ragnnarok.models.radarhd import HISTORY as H
        from ragnnarok.models.radarhd import N_AZ, N_R, RadarHDUNet

        self.checkpoint = Path(checkpoint) if checkpoint else default_radarhd_checkpoint()
        self.net = LazyEngine(_load(RadarHDUNet(), self.checkpoint, "radarhd"), engine, (H + 1, N_R, N_AZ))

    def __call__(self, history: NDArray[np.uint8]) -> NDArray[np.uint8]:
        from ragnnarok.models.radarhd import to_image

        x = history.astype(np.float32)[None] / 255.0
        return to_image(self.net(x)[0, 0])


def _frame_row(points: NDArray[np.floating], reference: NDArray[np.floating]) -> tuple[int, float, float]:
    d = one_way_distances(points, reference)
    return len(points), (float(d.mean()) if len(d) else float("nan")), (float(d.max()) if len(d) else float("nan"))


def score_trajectory(traj: RadarHDTrajectory, stride: int = 1, ours: OurRadarHD | None = None,
                     rows: tuple[str, ...] = ROWS, ours_real: OurRadarHD | None = None) -> pd.DataFrame:
    """Per evaluated frame and row: ``points``, ``chamfer``, ``hausdorff`` (NaN where the output or
    the lidar is empty). ``ours``/``ours_real``: the models of ``radarhd_ours``/``radarhd_ours_real``
    (a row is left out without its model)."""
    g = GEOMETRY
    pos = {int(i): k for k, i in enumerate(traj.index)}
    frames = [i for i in sorted(traj.pred) if i >= HISTORY and all(j in pos for j in range(i - HISTORY, i + 1))]
    if not traj.pred:  # a training archive: every frame with its history
        frames = [int(i) for i in traj.index if all(j in pos for j in range(int(i) - HISTORY, int(i) + 1))]
    frames = frames[::stride]
    out = []
    for i in frames:
        ref = g.points(traj.lidar[pos[i]], 1)
        for row in rows:
            if row == "lidar":
                pts = ref
            elif row == "naive":
                pts = g.points(traj.radar[pos[i]], 1)
            elif row in ("radarhd_ours", "radarhd_ours_real"):
                model = ours if row == "radarhd_ours" else ours_real
                if model is None:
                    continue
                hist = traj.radar[[pos[j] for j in range(i - HISTORY, i + 1)]]
                pts = g.points(model(hist), model.threshold)
            elif row == "radarhd_authors":
                if i not in traj.pred:
                    continue
                pts = g.points(traj.pred[i], OUTPUT_THRESHOLD)
            else:
                raise ValueError(f"unknown row {row!r}; rows are {ROWS}")
            n, ch, ha = _frame_row(pts, ref)
            out.append({"trajectory": traj.trajectory, "group": group_of(traj.trajectory), "frame": i,
                        "row": row, "points": n, "chamfer": ch, "hausdorff": ha})
    return pd.DataFrame(out)


def summarise(per_frame: pd.DataFrame, by: tuple[str, ...] = ("group", "row")) -> pd.DataFrame:
    """Table II columns per group: frames, empty frames, average points, Chamfer and Hausdorff mean
    and 90th percentile (over the frames with a value)."""
    def agg(d: pd.DataFrame) -> pd.Series:
        ok = d["chamfer"].notna()
        return pd.Series({"frames": len(d), "empty_frames": int((~ok).sum()), "avg_points": d["points"].mean(),
                          "chamfer_mean": d.loc[ok, "chamfer"].mean(), "chamfer_p90": d.loc[ok, "chamfer"].quantile(0.9),
                          "hausdorff_mean": d.loc[ok, "hausdorff"].mean(),
                          "hausdorff_p90": d.loc[ok, "hausdorff"].quantile(0.9)})
    t = per_frame.groupby(list(by), sort=False).apply(agg, include_groups=False).reset_index()
    order = {r: k for k, r in enumerate(ROWS)}
    return t.sort_values([c for c in by if c != "row"] + ["row"], key=lambda s: s.map(order) if s.name == "row" else s,
                         kind="stable").reset_index(drop=True)


@dataclass(frozen=True)
class Realism:
    """Per source (``sim`` or ``real``): the occupied share per image, the range profile (mean
    pixel value per range row, ``(256,)``) and the histogram of non-zero pixel values (16 bins
    over 1..255, shares)."""

    occupied: dict[str, NDArray[np.float64]]
    range_profile: dict[str, NDArray[np.float64]]
    histogram: dict[str, NDArray[np.float64]]

    def table(self) -> pd.DataFrame:
        rows = []
        for k in self.occupied:
            occ = self.occupied[k]
            prof = self.range_profile[k]
            h = self.histogram[k]
            centres = np.linspace(1, 255, 17)[:-1] + (254 / 16) / 2
            rows.append({"source": k, "images": len(occ), "occupied_share_mean": float(occ.mean()),
                         "occupied_share_p10": float(np.percentile(occ, 10)),
                         "occupied_share_p90": float(np.percentile(occ, 90)),
                         "range_profile_peak_m": float(GEOMETRY.ranges()[int(np.argmax(prof))]),
                         "nonzero_value_mean": float((h * centres).sum())})
        t = pd.DataFrame(rows)
        if {"sim", "real"} <= set(self.occupied):
            ps, pr = self.range_profile["sim"], self.range_profile["real"]
            hs, hr = self.histogram["sim"], self.histogram["real"]
            t.attrs["range_profile_correlation"] = float(np.corrcoef(ps, pr)[0, 1])
            t.attrs["histogram_total_variation"] = float(0.5 * np.abs(hs - hr).sum())
        return t


def realism(images: dict[str, NDArray[np.uint8]]) -> Realism:
    """:class:`Realism` of stacks of radar images ``(N, 256, 64)`` per source."""
    occ, prof, hist = {}, {}, {}
    edges = np.linspace(1, 256, 17)
    for k, imgs in images.items():
        a = np.asarray(imgs)
        occ[k] = (a > 0).reshape(len(a), -1).mean(1)
        prof[k] = a.astype(float).mean(axis=(0, 2))
        nz = a[a > 0].astype(float)
        h, _ = np.histogram(nz, edges)
        hist[k] = h / max(h.sum(), 1)
    return Realism(occ, prof, hist)


def validation_threshold(checkpoint: str | Path) -> int:
    """The output threshold chosen on a trained checkpoint's validation trajectory (its
    ``summary.json``: ``validation_threshold.threshold``; never test frames), else RadarHD's 2."""
    import json

    sj = Path(checkpoint).with_name("summary.json")
    if sj.exists():
        t = (json.loads(sj.read_text()).get("validation_threshold") or {}).get("threshold")
        if t:
            return int(t)
    return OUTPUT_THRESHOLD


def archives(root: str | Path, split: str = "test") -> list[Path]:
    """The archives of one split under ``root`` (sorted by trajectory)."""
    return sorted(Path(root).glob(f"{split}_*.tar.gz"))


def run(root: str | Path, simulated: NDArray[np.uint8], stride: int = 5, engine: str = "onnx",
        checkpoint: str | Path | None = None, progress=None, real_checkpoint: str | Path | None = None
        ) -> tuple[pd.DataFrame, pd.DataFrame, Realism]:
    """Table II on every test archive under ``root`` (per-frame rows, the summary) and the realism
    comparison of the real test images against the ``simulated`` ones ``(N, 256, 64)``.
    ``real_checkpoint``: adds the ``radarhd_ours_real`` row."""
    ours = OurRadarHD(checkpoint, engine)
    ours_real = OurRadarHD(real_checkpoint, engine, validation_threshold(real_checkpoint)) if real_checkpoint else None
    parts, real_imgs = [], []
    for p in archives(root, "test"):
        traj = read_archive(p)
        parts.append(score_trajectory(traj, stride, ours, ours_real=ours_real))
        real_imgs.append(traj.radar[::stride])
        if progress:
            progress(f"{p.name}: {len(parts[-1]) // max(len(ROWS), 1)} frames scored")
    per_frame = pd.concat(parts, ignore_index=True)
    rl = realism({"sim": np.asarray(simulated), "real": np.concatenate(real_imgs)})
    return per_frame, summarise(per_frame), rl

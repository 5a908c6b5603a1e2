"""The RadarHD authors' real radar/lidar image pairs, read from their archives without unpacking.

An archive (``test_<traj>.tar.gz`` or ``train_<traj>.tar.gz``, see ``fixtures/PROVENANCE.md``)
holds, per frame ``i`` of one trajectory: the radar image ``dataset_5/<split>/radar/R_<traj>_<i>.png``
and the lidar image of the same instant ``dataset_5/<split>/lidar/L_<traj>_<i>.png``; a test
archive also holds the authors' trained model's output for frame ``i`` (40 frames of history
before it, so from frame 40 on) as ``logs/<run>/test_imgs/<epoch>_<traj>_<i>_pred.png`` with the
matching ``_label.png`` (the lidar image of frame ``i``).

The images' geometry, in one place (:data:`GEOMETRY`; the same as :mod:`ragnnarok.models.radarhd`):

- radar: ``(256, 64)`` uint8 polar: row ``i`` at range ``linspace(0, 10.8, 256)[i]`` m, column
  ``j`` at azimuth ``linspace(-90, 90, 64)[j]`` deg, kept within +-70 deg; magnitude-thresholded
  by the authors' processing (a pixel > 0 is a return);
- lidar and model outputs: ``(256, 512)`` uint8 polar, the same ranges, azimuth
  ``linspace(-90, 90, 512)``; a lidar pixel > 0 is a lidar point (0 < x <= 10 m, |y| <= 10 m,
  |z| <= 0.3 m);
- a pixel becomes the point ``(r cos a, r sin a)`` in the radar's frame (m).

:func:`read_archive` returns a :class:`RadarHDTrajectory`; :func:`to_sequence` turns it into a
:class:`~ragnnarok.data.Sequence` (registered as the dataset reader ``radarhd_archive``): the radar
image's returns as detections (no Doppler: ``v_radial`` 0, marked ``doppler: false`` in
``meta.sensor_config``; the pixel value as ``snr``), the
lidar image as the scan, frames 0.05 s apart (the lidar's 20 Hz), no poses.
"""

from __future__ import annotations

import io
import re
import tarfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.errors import DataError


@dataclass(frozen=True)
class ImageGeometry:
    """The polar grids of RadarHD's images (ranges in m, azimuths in deg)."""

    max_range_m: float = 10.8
    n_range: int = 256
    n_az_radar: int = 64
    n_az_lidar: int = 512
    az_min_deg: float = -90.0
    az_max_deg: float = 90.0
    radar_fov_deg: float = 70.0
    frame_period_s: float = 0.05

    def ranges(self) -> NDArray[np.float64]:
        return np.linspace(0.0, self.max_range_m, self.n_range)

    def azimuths_deg(self, n_az: int) -> NDArray[np.float64]:
        return np.linspace(self.az_min_deg, self.az_max_deg, n_az)

    def points(self, image: NDArray[np.integer], threshold: int = 1) -> NDArray[np.float32]:
        """The pixels ``>= threshold`` of a polar image as points ``(N, 2)`` in the radar frame (m)."""
        img = np.asarray(image)
        if img.ndim != 2 or img.shape[0] != self.n_range:
            raise ValueError(f"a RadarHD image has {self.n_range} range rows, got shape {img.shape}")
        i, j = np.nonzero(img >= threshold)
        r = self.ranges()[i]
        a = np.deg2rad(self.azimuths_deg(img.shape[1])[j])
        return np.column_stack([r * np.cos(a), r * np.sin(a)]).astype(np.float32)


#: The one description of the images' geometry.
GEOMETRY = ImageGeometry()

_RADAR = re.compile(r"(?:^|/)radar/R_(\d+)_(\d+)\.png$")
_LIDAR = re.compile(r"(?:^|/)lidar/L_(\d+)_(\d+)\.png$")
_PRED = re.compile(r"(?:^|/)test_imgs/(\d+)_(\d+)_(\d+)_pred\.png$")


@dataclass
class RadarHDTrajectory:
    """One archive's frames: ``radar[i] (256, 64)``, ``lidar[i] (256, 512)`` uint8 for the frame
    indices ``index`` (sorted, as numbered in the archive), and ``pred`` (frame index -> the authors'
    model output ``(256, 512)``; empty for a training archive); ``split`` is ``train`` or ``test``."""

    trajectory: str
    split: str
    index: NDArray[np.int64]
    radar: NDArray[np.uint8]
    lidar: NDArray[np.uint8]
    pred: dict[int, NDArray[np.uint8]] = field(default_factory=dict)
    pred_epoch: int | None = None
    source: str = ""

    def __len__(self) -> int:
        return len(self.index)


def _png(tf: tarfile.TarFile, member: tarfile.TarInfo, shape: tuple[int, int], where: Path) -> NDArray[np.uint8]:
    from PIL import Image

    f = tf.extractfile(member)
    if f is None:
        raise DataError(f"{member.name} is not a file", source=where)
    try:
        img = np.asarray(Image.open(io.BytesIO(f.read())).convert("L"))
    except (OSError, ValueError) as exc:
        raise DataError(f"{member.name}: unreadable PNG ({exc})", source=where) from exc
    if img.shape != shape:
        raise DataError(f"{member.name}: image of size {img.shape}, expected {shape}", source=where)
    return img


def read_archive(path: str | Path, predictions: bool = True) -> RadarHDTrajectory:
    """Read one RadarHD archive (module docstring) with ``tarfile``, nothing unpacked. Frames need
    both a radar and a lidar image; ``predictions``: also read the authors' model outputs."""
    path = Path(path)
    try:
        tf = tarfile.open(path, "r:*")
    except (OSError, tarfile.TarError) as exc:
        raise DataError(f"unreadable archive ({exc})", source=path) from exc
    radar, lidar, pred = {}, {}, {}
    trajs: set[str] = set()
    splits: set[str] = set()
    epoch = None
    g = GEOMETRY
    try:
        with tf:
            for m in tf.getmembers():
                if not m.isfile():
                    continue
                if (k := _RADAR.search(m.name)):
                    trajs.add(k.group(1))
                    splits.add("test" if "/test/" in f"/{m.name}" else "train")
                    radar[int(k.group(2))] = _png(tf, m, (g.n_range, g.n_az_radar), path)
                elif (k := _LIDAR.search(m.name)):
                    trajs.add(k.group(1))
                    lidar[int(k.group(2))] = _png(tf, m, (g.n_range, g.n_az_lidar), path)
                elif predictions and (k := _PRED.search(m.name)):
                    epoch = int(k.group(1))
                    pred[int(k.group(3))] = _png(tf, m, (g.n_range, g.n_az_lidar), path)
    except (OSError, tarfile.TarError, EOFError) as exc:
        raise DataError(f"corrupt archive ({type(exc).__name__}: {exc})", source=path) from exc
    if len(trajs) != 1:
        raise DataError(f"expected the images of one trajectory, found {sorted(trajs) or 'none'}", source=path)
    both = sorted(set(radar) & set(lidar))
    if not both:
        raise DataError("no frame with both a radar and a lidar image", source=path)
    return RadarHDTrajectory(trajectory=trajs.pop(), split="test" if "test" in splits else "train", index=np.array(both, np.int64),
                             radar=np.stack([radar[i] for i in both]), lidar=np.stack([lidar[i] for i in both]),
                             pred={i: pred[i] for i in sorted(pred) if i in radar}, pred_epoch=epoch, source=str(path))


def to_sequence(traj: RadarHDTrajectory):
    """The trajectory as a :class:`~ragnnarok.data.Sequence` (module docstring)."""
    from ragnnarok.data.sequence import Ragged, RadarStream, Sequence, SequenceMeta

    g = GEOMETRY
    dets = []
    for img in traj.radar:
        p = g.points(img, 1)
        vals = img[img >= 1].astype(np.float32)
        dets.append(np.column_stack([p, np.zeros(len(p)), np.zeros(len(p)), vals]).astype(np.float32))
    lidar = [g.points(img, 1) for img in traj.lidar]
    t = traj.index.astype(float) * g.frame_period_s
    meta = SequenceMeta(name=f"radarhd_{traj.trajectory}", environment=f"building_{traj.trajectory}",
                        source=f"radarhd_archive:{traj.source}",
                        sensor_config={"radarhd_geometry": g.__dict__, "split": traj.split, "doppler": False},
                        extra={"frame_index": traj.index.tolist()[:1] + traj.index.tolist()[-1:],
                               "author_predictions": len(traj.pred)})
    radar = RadarStream("front", np.zeros(3), Ragged.from_list(dets, 5, np.float32))
    return Sequence(meta=meta, t=t, odom=None, imu=Ragged.from_list([np.zeros((0, 7))] * len(t), 7, np.float64),
                    lidar=Ragged.from_list(lidar, 2, np.float32), radars={"front": radar})

"""RadCloud (Hunt et al. 2024) input/label encodings, U-Net and decoder (reference.md s.5).

Input: per chirp, the 4 RX channels zero-padded to 64, a 64-point range FFT and a 64-point
angle FFT, ``20 log10 |.|``, the 48 angle bins with ``|theta| < 0.87 rad`` kept (uniform in
sin(theta), +/-48.2 deg), clipped to [60, 105] dB and scaled to [0, 1]; the first 40 chirps
stacked: ``(64 range, 48 angle, 40 chirps)``. Label: a binary 64 x 48 polar lidar grid
(rows: range, descending from 8.43 m; columns: the same angle bins). Model: a 3-level U-Net
with BatchNorm (encoder 64, 128, 256; bottleneck 512; ConvTranspose upsampling; logits),
7,724,289 parameters. Output: cells with sigmoid > 0.5 -> (range, angle) -> x, y.

The dB clip assumes the original capture's ADC scale; for our rendered cubes (unit noise)
``db_offset`` (38 dB) shifts the scale so that thermal noise (about 24 dB after the range and
angle FFTs of unit-variance samples) sits near the bottom of the range, at about 62 dB.
"""

from __future__ import annotations

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

N_RANGE, N_ANGLE, N_CHIRPS = 64, 48, 40
RANGE_RES_M = 0.1338
DB_MIN, DB_MAX = 60.0, 105.0


def angle_bins(n_fft: int = 64) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """Indices (fftshifted angle-FFT order) and angles (rad) of the 48 kept bins, ascending.

    RadCloud's angle axis is uniform in sin(theta), ``linspace(-1, 1, 64)``; keeping
    ``|theta| < 0.87 rad`` leaves indices 8..55, +/-48.2 deg. (The physical angle of fftshifted
    bin ``j`` is ``asin((j - 32) / 32)``; the convention differs by up to half a bin.)
    """
    th = np.arcsin(np.linspace(-1.0, 1.0, n_fft))
    keep = np.abs(th) < 0.87
    return np.flatnonzero(keep), th[keep]


def encode_cube(cube: NDArray[np.complexfloating], db_offset: float = 38.0) -> NDArray[np.float32]:
    """``[rx=4, sample=64, chirp>=40]`` -> ``(64, 48, 40)`` heatmaps in [0, 1]."""
    a = np.asarray(cube)
    if a.ndim != 3 or a.shape[0] != 4 or a.shape[1] != 64 or a.shape[2] < N_CHIRPS or not np.iscomplexobj(a):
        raise ValueError(f"RadCloud cube must be complex [rx=4, sample=64, chirp>={N_CHIRPS}], got "
                         f"{a.shape} {a.dtype}")
    # the four channels zero-padded to 64, a range FFT and an angle FFT; the padded rows' range
    # transform is zero, so only the four are transformed, and only the 48 kept angle bins are scaled
    # (the same values as transforming and scaling all of them: tests/test_radcloud.py)
    pad = np.zeros((64, 64, N_CHIRPS), complex)
    pad[:4] = np.fft.fft(a[:, :, :N_CHIRPS].astype(complex), axis=1)  # range
    idx, _ = angle_bins()
    ang = np.fft.fft(pad, axis=0)[(idx + 32) % 64]  # the kept bins of the fftshifted angle FFT (48, 64, 40)
    db = 20 * np.log10(np.abs(ang) + 1e-12) + db_offset
    hm = (np.clip(db, DB_MIN, DB_MAX) - DB_MIN) / (DB_MAX - DB_MIN)
    return np.ascontiguousarray(hm.transpose(1, 0, 2)).astype(np.float32)  # (64, 48, 40)


def encode_lidar(points_radar: NDArray[np.floating], min_blob_px: int = 4) -> NDArray[np.uint8]:
    """Lidar points in the radar frame ``(N, 2)`` -> binary ``(64, 48)`` polar grid.

    Rows: range bins descending from 8.43 m (row 0 = farthest); columns: the kept angle bins.
    Connected blobs smaller than ``min_blob_px`` pixels are removed, as in RadCloud.
    """
    from scipy import ndimage

    p = np.asarray(points_radar, float).reshape(-1, 2)
    r = np.hypot(p[:, 0], p[:, 1])
    th = np.arctan2(p[:, 1], p[:, 0])
    _, ths = angle_bins()
    grid = np.zeros((N_RANGE, N_ANGLE), np.uint8)
    ok = (r < N_RANGE * RANGE_RES_M) & (np.abs(th) < 0.87)
    ri = (N_RANGE - 1) - np.floor(r[ok] / RANGE_RES_M).astype(int)
    ai = np.abs(np.sin(th[ok])[:, None] - np.sin(ths)[None, :]).argmin(1)
    grid[ri, ai] = 1
    lab, n = ndimage.label(grid)
    if n:
        sizes = ndimage.sum(grid, lab, np.arange(1, n + 1))
        grid[np.isin(lab, 1 + np.flatnonzero(sizes < min_blob_px))] = 0
    return grid


def decode(logits: NDArray[np.floating], threshold: float = 0.5) -> NDArray[np.float32]:
    """``(64, 48)`` logits -> ``(N, 2)`` points in the radar frame (cells with sigmoid > threshold)."""
    p = 1.0 / (1.0 + np.exp(-np.asarray(logits, float)))
    ri, ai = np.nonzero(p > threshold)
    _, ths = angle_bins()
    r = ((N_RANGE - 1) - ri + 0.5) * RANGE_RES_M
    return np.column_stack([r * np.cos(ths[ai]), r * np.sin(ths[ai])]).astype(np.float32)


class DoubleConv(nn.Sequential):
    def __init__(self, cin: int, cout: int) -> None:
        super().__init__(nn.Conv2d(cin, cout, 3, padding=1), nn.BatchNorm2d(cout), nn.ReLU(inplace=True),
                         nn.Conv2d(cout, cout, 3, padding=1), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class RadCloudUNet(nn.Module):
    """``(B, 40, 64, 48)`` -> logits ``(B, 1, 64, 48)``; 7,724,289 parameters."""

    def __init__(self, in_ch: int = N_CHIRPS) -> None:
        super().__init__()
        self.e1, self.e2, self.e3 = DoubleConv(in_ch, 64), DoubleConv(64, 128), DoubleConv(128, 256)
        self.bott = DoubleConv(256, 512)
        self.u3, self.d3 = nn.ConvTranspose2d(512, 256, 2, stride=2), DoubleConv(512, 256)
        self.u2, self.d2 = nn.ConvTranspose2d(256, 128, 2, stride=2), DoubleConv(256, 128)
        self.u1, self.d1 = nn.ConvTranspose2d(128, 64, 2, stride=2), DoubleConv(128, 64)
        self.out = nn.Conv2d(64, 1, 1)
        self.pool = nn.MaxPool2d(2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if x.ndim != 4 or x.shape[1] != self.e1[0].in_channels or x.shape[2] % 8 or x.shape[3] % 8:
            raise ValueError(f"expected (B, {self.e1[0].in_channels}, H, W) with H, W divisible by 8, "
                             f"got {tuple(x.shape)}")
        a = self.e1(x)
        b = self.e2(self.pool(a))
        c = self.e3(self.pool(b))
        z = self.bott(self.pool(c))
        y = self.d3(torch.cat([self.u3(z), c], 1))
        y = self.d2(torch.cat([self.u2(y), b], 1))
        y = self.d1(torch.cat([self.u1(y), a], 1))
        return self.out(y)

"""Radar DSP on raw cubes ``[virtual channel, sample, chirp]``: range FFT, Doppler FFT,
CA-CFAR (log domain, along range then Doppler, as the TI SDK), 64-point angle FFT."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.ndimage import uniform_filter1d


@dataclass(frozen=True)
class DSPConfig:
    range_window: bool = True
    doppler_window: bool = True
    cfar_guard: int = 2
    cfar_train: int = 8
    cfar_range_db: float = 15.0
    cfar_doppler_db: float = 10.0
    angle_fft: int = 64
    skip_range_bins: int = 2  # DC / leakage near range 0
    max_detections: int = 256
    # TDM-MIMO: channels of TX k are sampled k chirp periods later; their Doppler phase
    # 2 pi d k / (L n_tx) is removed before the angle FFT (as the TI SDK does). 1 = no TDM.
    n_tx: int = 1
    n_rx: int | None = None


@dataclass
class Detections:
    """One row per detection: range bin, Doppler bin (centred), angle bin, SNR (dB)."""

    range_bin: NDArray[np.int64]
    doppler_bin: NDArray[np.int64]
    angle_bin: NDArray[np.int64]
    snr_db: NDArray[np.float64]

    def __len__(self) -> int:
        return len(self.range_bin)


def check_cube(cube: NDArray, n_virtual: int | None = None) -> None:
    a = np.asarray(cube)
    if a.ndim != 3:
        raise ValueError(f"cube must be 3-D [virtual channel, sample, chirp], got shape {a.shape}")
    if not np.iscomplexobj(a):
        raise ValueError(f"cube must be complex (IQ samples), got dtype {a.dtype}")
    if n_virtual is not None and a.shape[0] != n_virtual:
        raise ValueError(f"cube has {a.shape[0]} virtual channels, expected {n_virtual}")


def range_doppler(cube: NDArray[np.complexfloating], cfg: DSPConfig = DSPConfig()) -> NDArray[np.complex128]:
    """``(M, N, L)`` -> range-Doppler spectra per channel ``(M, N, L)`` (Doppler centred by fftshift)."""
    check_cube(cube)
    x = np.asarray(cube, np.complex128)
    M, N, L = x.shape
    if cfg.range_window:
        x = x * np.hanning(N)[None, :, None]
    X = np.fft.fft(x, axis=1)
    if cfg.doppler_window:
        X = X * np.hanning(L)[None, None, :]
    return np.fft.fftshift(np.fft.fft(X, axis=2), axes=2)


def _ca_threshold_db(p_db: NDArray[np.float64], axis: int, guard: int, train: int) -> NDArray[np.float64]:
    """Mean log power of the training cells on both sides (cyclic along Doppler, edge along range)."""
    mode = "wrap" if axis == 1 else "nearest"
    w_all = 2 * (guard + train) + 1
    w_g = 2 * guard + 1
    s_all = uniform_filter1d(p_db, w_all, axis=axis, mode=mode) * w_all
    s_g = uniform_filter1d(p_db, w_g, axis=axis, mode=mode) * w_g
    return (s_all - s_g) / (2 * train)


def detect(cube: NDArray[np.complexfloating], cfg: DSPConfig = DSPConfig()) -> Detections:
    """CA-CFAR on the non-coherent range-Doppler map, then the angle FFT peak of each detection."""
    RD = range_doppler(cube, cfg)
    M, N, L = RD.shape
    p_db = 10 * np.log10(np.mean(np.abs(RD) ** 2, axis=0) + 1e-12)  # (N, L)
    thr_r = _ca_threshold_db(p_db, 0, cfg.cfar_guard, cfg.cfar_train)
    thr_d = _ca_threshold_db(p_db, 1, cfg.cfar_guard, cfg.cfar_train)
    hit = (p_db - thr_r > cfg.cfar_range_db) & (p_db - thr_d > cfg.cfar_doppler_db)
    hit[: cfg.skip_range_bins] = False
    # local maxima along range only (one detection per target)
    peak = np.ones_like(hit)
    peak[1:] &= p_db[1:] >= p_db[:-1]
    peak[:-1] &= p_db[:-1] >= p_db[1:]
    r, d = np.nonzero(hit & peak)
    snr = p_db[r, d] - thr_r[r, d]
    order = np.argsort(-snr)[: cfg.max_detections]
    r, d, snr = r[order], d[order], snr[order]
    snap = RD[:, r, d]  # (M, D)
    if cfg.n_tx > 1:
        n_rx = cfg.n_rx or M // cfg.n_tx
        k = (np.arange(M) // n_rx)[:, None]
        snap = snap * np.exp(-2j * np.pi * k * (d - L // 2)[None, :] / (L * cfg.n_tx))
    Y = np.fft.fft(snap, n=cfg.angle_fft, axis=0)  # (A, D)
    k = np.abs(Y).argmax(0)
    return Detections(r.astype(np.int64), (d - L // 2).astype(np.int64), k.astype(np.int64), snr)


def to_physical(det: Detections, range_res_m: float, doppler_res_mps: float, angle_fft: int = 64):
    """``(range m, radial velocity m/s, azimuth rad)`` of detections (sin(theta) = k / (A/2))."""
    k = np.where(det.angle_bin >= angle_fft // 2, det.angle_bin - angle_fft, det.angle_bin)
    return det.range_bin * range_res_m, det.doppler_bin * doppler_res_mps, np.arcsin(np.clip(k / (angle_fft / 2), -1, 1))

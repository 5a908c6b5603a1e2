"""Render a radar's raw IF samples (FMCW, TDM-MIMO) from one frame's propagation paths.

For a path of range ``r``, radial velocity ``v``, departure/arrival angles and complex
amplitude ``A`` (per-element SNR amplitude after range-Doppler processing, as stored by
the simulator), sample ``n`` of chirp loop ``l`` on virtual channel ``(tx, rx)`` is

    A / sqrt(N L) * exp(j 2 pi f_b n / fs) * exp(j 4 pi v t_{l,tx} / lambda)
                  * exp(j pi (d_tx sin(aod) + d_rx sin(aoa)))

with beat frequency ``f_b = 2 S r / c`` (slope ``S``), chirp start time
``t_{l,tx} = (l n_tx + tx) T_c`` in TDM, and antenna offsets in half wavelengths
(TX spaced by ``n_rx``, RX by 1). Thermal noise is circular Gaussian of unit variance per
sample, so after the range and Doppler FFTs a path keeps its per-element SNR. The sum over
paths is one matrix product.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

C = 299_792_458.0


@dataclass(frozen=True)
class CaptureConfig:
    """An FMCW capture. Cube layout ``[virtual channel, sample, chirp loop]``."""

    name: str
    n_tx: int
    n_rx: int
    n_samples: int
    fs_hz: float
    slope_hz_per_s: float
    n_chirps: int
    chirp_period_s: float
    f0_hz: float = 77e9

    @property
    def wavelength(self) -> float:
        return C / self.f0_hz

    @property
    def range_res_m(self) -> float:
        return C / (2.0 * self.slope_hz_per_s * self.n_samples / self.fs_hz)

    @property
    def max_range_m(self) -> float:
        return self.fs_hz * C / (2.0 * self.slope_hz_per_s)

    @property
    def v_max_mps(self) -> float:
        return self.wavelength / (4.0 * self.chirp_period_s * self.n_tx)

    @property
    def n_virtual(self) -> int:
        return self.n_tx * self.n_rx


#: RadCloud (reference.md s.5): IWR1443 + DCA1000, 1 TX x 4 RX, 64 samples at 2 MSps, 35 MHz/us,
#: 64 chirps; range bin 0.134 m, max range 8.57 m. Chirp period 60 us (not given; a common value).
RADCLOUD = CaptureConfig("radcloud", 1, 4, 64, 2.0e6, 35e12, 64, 60e-6)
#: RadarHD: 2 azimuth TX (TDM) x 4 RX, 512 samples at 9121 ksps, 63.343 MHz/us (range bin ~4.2 cm).
#: RadarHD uses no Doppler FFT; 64 loops with a 65 us period are our choice (not given).
RADARHD = CaptureConfig("radarhd", 2, 4, 512, 9.121e6, 63.343e12, 64, 65e-6)


def render_cube(paths: NDArray[np.floating], cfg: CaptureConfig, rng: np.random.Generator | None = None,
                noise: bool = True) -> NDArray[np.complex64]:
    """``paths``: ``(P, 8)`` rows ``[range, v, aod, aoa, amp_re, amp_im, source, bounces]``
    (see :data:`ragnnarok.data.sequence.PATH_COLUMNS`). Returns ``(n_virtual, n_samples, n_chirps)``:
    :func:`clean_cube` plus complex white noise of unit power (with ``noise``), as complex64."""
    cube = clean_cube(paths, cfg)
    if not noise:
        return cube.astype(np.complex64)
    # the real parts' draws, then the imaginary parts', each scaled by 1 / sqrt(2); written part by
    # part into the output: the values of (cube + (re + 1j im) / sqrt(2)).astype(complex64) without
    # its complex temporaries (tests/test_adc.py holds them equal)
    rng = rng or np.random.default_rng()
    g = rng.normal(size=(2, *cube.shape))
    g *= 1.0 / np.sqrt(2)  # numpy divides a complex by a real as a product with the reciprocal
    g[0] += cube.real
    g[1] += cube.imag
    out = np.empty(cube.shape, np.complex64)
    out.real, out.imag = g[0], g[1]
    return out


def clean_cube(paths: NDArray[np.floating], cfg: CaptureConfig) -> NDArray[np.complex128]:
    """The noiseless ``(n_virtual, n_samples, n_chirps)`` cube of ``paths`` (see :func:`render_cube`)."""
    p = np.asarray(paths, float).reshape(-1, 8)
    N, L, M = cfg.n_samples, cfg.n_chirps, cfg.n_virtual
    p = p[p[:, 0] < cfg.max_range_m]
    A = (p[:, 4] + 1j * p[:, 5]) / np.sqrt(N * L)
    fb = 2.0 * cfg.slope_hz_per_s * p[:, 0] / C
    n = np.arange(N)
    R = np.exp(2j * np.pi * np.outer(n / cfg.fs_hz, fb)) * A[None, :]  # (N, P)
    m = np.arange(M)
    tx, rx = m // cfg.n_rx, m % cfg.n_rx
    V = np.exp(1j * np.pi * (np.outer(tx * cfg.n_rx, np.sin(p[:, 2])) + np.outer(rx, np.sin(p[:, 3]))))  # (M, P)
    t = (np.arange(L)[None, :] * cfg.n_tx + tx[:, None]) * cfg.chirp_period_s  # (M, L) chirp start times
    D = np.exp(4j * np.pi / cfg.wavelength * t[:, :, None] * p[:, 1][None, None, :])  # (M, L, P)
    Y = (V[:, None, :] * D).reshape(M * L, -1)  # (M L, P)
    return (R @ Y.T).reshape(N, M, L).transpose(1, 0, 2)


#: The detection-level simulator's radar (reference.md s.3): 42.8 MHz/us, 2540 ksps, 128 samples
#: (range bin 6.9 cm), 2 TX TDM x 4 RX, 32 loops; the chirp period gives the +/-1.26 m/s
#: unambiguous velocity of the detection model.
IWR1843 = CaptureConfig("iwr1843", 2, 4, 128, 2.54e6, 42.8e12, 32, (C / 77e9) / (4 * 2 * 1.26))

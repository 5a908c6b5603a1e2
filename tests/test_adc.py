"""Raw ADC rendering and the radar DSP chain: a single reflector, the real ADC frame, agreement
with the detection-level simulator, bad input."""

import numpy as np
import pytest

from conftest import fixture_path
from ragnnarok.adc.dsp import DSPConfig, check_cube, detect, range_doppler, to_physical
from ragnnarok.adc.render import IWR1843, RADARHD, RADCLOUD, clean_cube, render_cube


@pytest.mark.parametrize("cfg", [RADCLOUD, RADARHD, IWR1843], ids=lambda c: c.name)
@pytest.mark.parametrize("r,v,deg", [(4.0, -0.3, 20.0), (2.3, 0.5, -35.0)])
def test_single_reflector_within_one_bin(cfg, r, v, deg):
    th = np.deg2rad(deg)
    cube = render_cube(np.array([[r, v, th, th, 10 ** (35 / 20), 0, 0, 0]]), cfg, np.random.default_rng(1))
    assert cube.shape == (cfg.n_virtual, cfg.n_samples, cfg.n_chirps) and cube.dtype == np.complex64
    det = detect(cube, DSPConfig(n_tx=cfg.n_tx, n_rx=cfg.n_rx))
    dv = cfg.wavelength / (2 * cfg.n_chirps * cfg.n_tx * cfg.chirp_period_s)
    R, V, T = to_physical(det, cfg.range_res_m, dv)
    assert abs(R[0] - r) <= cfg.range_res_m
    assert abs(V[0] - v) <= dv
    assert abs(np.sin(T[0]) - np.sin(th)) <= 1 / 32 + 1e-9  # one 64-point angle bin
    assert det.snr_db[0] > 20


def test_real_adc_frame_strong_returns():
    raw = np.load(fixture_path("real_adc", "doppler_example_1.npy"))
    assert raw.shape == (128, 8, 128) and np.iscomplexobj(raw)
    cube = raw.transpose(1, 2, 0)  # (chirp, rx, sample) -> [virtual channel, sample, chirp]
    det = detect(cube)
    assert len(det) >= 3 and det.snr_db.max() > 15
    # the frame's own strongest non-DC range peaks (from its range profile) are detected
    profile = np.mean(np.abs(np.fft.fft(cube * np.hanning(128)[None, :, None], axis=1)) ** 2, axis=(0, 2))
    inner = np.arange(3, 120)
    peaks = inner[np.argsort(-profile[inner])][:2]
    for pk in peaks:
        assert np.min(np.abs(det.range_bin - pk)) <= 1, (pk, det.range_bin)
    # moving and static returns both appear
    assert (det.doppler_bin == 0).any() or (np.abs(det.doppler_bin) <= 1).any()
    assert (np.abs(det.doppler_bin) >= 3).any()


def test_rendered_cubes_agree_with_detection_level(small_sequence):
    rs = small_sequence.radars["front"]
    rng = np.random.default_rng(0)
    n_dsp, n_det = [], []
    for i in range(0, small_sequence.n_frames, 3):
        d = detect(render_cube(rs.paths[i], IWR1843, rng), DSPConfig(n_tx=2, n_rx=4))
        k = np.where(d.angle_bin >= 32, d.angle_bin - 64, d.angle_bin)
        n_dsp.append(int((np.abs(np.arcsin(np.clip(k / 32, -1, 1))) <= np.deg2rad(60)).sum()))
        n_det.append(int(rs.detections.counts()[i]))
    ratio = np.mean(n_dsp) / np.mean(n_det)
    assert 0.4 <= ratio <= 1.6, (np.mean(n_dsp), np.mean(n_det))


def test_rendered_noise_equals_the_complex_formula(small_sequence):
    """``render_cube`` adds its noise part by part into the complex64 output; the cube equals, to
    the bit, ``(clean + (re + 1j im) / sqrt(2)).astype(complex64)`` with the same two draws (real
    parts first), frame after frame from one generator, for the three radars' capture settings."""
    rs = small_sequence.radars["front"]
    for cfg in (IWR1843, RADCLOUD, RADARHD):
        r_fast, r_ref = np.random.default_rng(3), np.random.default_rng(3)
        for i in range(0, small_sequence.n_frames, 6):
            got = render_cube(rs.paths[i], cfg, r_fast)
            ref_clean = clean_cube(rs.paths[i], cfg)
            ref = (ref_clean + (r_ref.normal(size=ref_clean.shape) + 1j * r_ref.normal(size=ref_clean.shape))
                   / np.sqrt(2)).astype(np.complex64)
            assert got.dtype == np.complex64 and np.array_equal(got.view(np.float32), ref.view(np.float32)), (cfg, i)
            assert np.abs(got - ref_clean).std() > 0.3  # the noise is there (unit power)


def test_tdm_doppler_compensation_matters():
    """Without compensation a moving target's angle is biased in TDM-MIMO; with it, it is not."""
    th = np.deg2rad(-35.0)
    cube = render_cube(np.array([[2.3, 0.9, th, th, 10 ** (35 / 20), 0, 0, 0]]), IWR1843, np.random.default_rng(1))
    err = {}
    for n_tx in (1, 2):
        d = detect(cube, DSPConfig(n_tx=n_tx, n_rx=4))
        _, _, T = to_physical(d, IWR1843.range_res_m, 0.1)
        err[n_tx] = abs(np.sin(T[0]) - np.sin(th))
    assert err[2] <= 1 / 32 + 1e-9 < err[1]


def test_bad_cubes_are_named():
    with pytest.raises(ValueError, match=r"3-D .* got shape \(4, 64\)"):
        check_cube(np.zeros((4, 64), complex))
    with pytest.raises(ValueError, match="complex.*float64"):
        range_doppler(np.zeros((4, 64, 64)))
    with pytest.raises(ValueError, match="4 virtual channels, expected 8"):
        check_cube(np.zeros((4, 64, 64), complex), n_virtual=8)

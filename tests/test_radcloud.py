"""RadCloud: parameter count, encoders and decoder, on-disk format."""

import numpy as np
import pytest
import torch

from ragnnarok.adc import radcloud_format
from ragnnarok.adc.render import RADCLOUD, render_cube
from ragnnarok.data.errors import DataError
from ragnnarok.models.gnn import n_parameters
from ragnnarok.models.radcloud import N_ANGLE, N_RANGE, RANGE_RES_M, RadCloudUNet, angle_bins, decode, \
    encode_cube, encode_lidar


def test_parameter_count_and_shape():
    m = RadCloudUNet()
    assert n_parameters(m) == 7_724_289
    with torch.no_grad():
        assert m(torch.zeros(1, 40, 64, 48)).shape == (1, 1, 64, 48)
    with pytest.raises(ValueError, match=r"expected \(B, 40"):
        m(torch.zeros(1, 3, 64, 48))


def test_encoder_puts_a_reflector_in_its_cell():
    r, th = 5.0, np.deg2rad(-20)
    cube = render_cube(np.array([[r, 0.0, th, th, 10 ** (40 / 20), 0, 0, 0]]), RADCLOUD, np.random.default_rng(0))
    x = encode_cube(cube)
    assert x.shape == (64, 48, 40) and 0 <= x.min() and x.max() <= 1
    ri, ai = np.unravel_index(x.mean(2).argmax(), x.shape[:2])
    assert abs(ri * RADCLOUD.range_res_m - r) <= RADCLOUD.range_res_m  # rows ascending range here
    _, ths = angle_bins()
    assert abs(np.sin(ths[ai]) - np.sin(th)) <= 1.5 / 32  # one bin plus the label-axis convention
    with pytest.raises(ValueError, match="rx=4, sample=64"):
        encode_cube(np.zeros((8, 64, 64), complex))


def test_encoder_equals_the_padded_fft_on_simulated_frames(small_sequence):
    """The encoder transforms only the four channels and scales only the kept angle bins; its
    heatmaps equal, to the bit, those of the straightforward form (pad to 64 channels, range and
    angle FFT of everything, fftshift, dB of every bin, then the kept bins), on cubes rendered from
    simulated frames' propagation paths."""

    def reference(cube, db_offset=38.0):
        pad = np.zeros((64, 64, 40), complex)
        pad[:4] = cube[:, :, :40]
        ang = np.fft.fftshift(np.fft.fft(np.fft.fft(pad, axis=1), axis=0), axes=0)
        db = (20 * np.log10(np.abs(ang) + 1e-12) + db_offset)[angle_bins()[0]]
        return np.ascontiguousarray(((np.clip(db, 60.0, 105.0) - 60.0) / 45.0).transpose(1, 0, 2)).astype(np.float32)

    rng = np.random.default_rng(0)
    paths = small_sequence.radars["front"].paths
    cubes = [render_cube(paths[i], RADCLOUD, rng) for i in range(0, small_sequence.n_frames, 2)]
    assert len(cubes) >= 20
    for cube in cubes:
        got = encode_cube(cube)
        assert np.array_equal(got, reference(cube))
        assert np.ptp(got) > 0.5 and got.std() > 0.02  # real heatmaps, not a constant both forms would give


def test_lidar_label_and_decode_roundtrip():
    _, ths = angle_bins()
    assert len(ths) == N_ANGLE and np.isclose(np.rad2deg(ths.max()), 48.2, atol=0.1)
    # a short wall segment at 4 m, 10 deg wide: a blob; a single stray point: removed
    ang = np.deg2rad(np.linspace(-5, 5, 60))
    wall = np.column_stack([4.0 * np.cos(ang), 4.0 * np.sin(ang)])
    stray = np.array([[2.0 * np.cos(0.5), 2.0 * np.sin(0.5)]])
    g = encode_lidar(np.vstack([wall, stray]))
    assert g.shape == (N_RANGE, N_ANGLE) and g.sum() >= 4
    rows = np.unique(np.nonzero(g)[0])
    assert np.all(np.abs(((N_RANGE - 1) - rows + 0.5) * RANGE_RES_M - 4.0) <= RANGE_RES_M)
    pts = decode(np.where(g > 0, 10.0, -10.0))
    assert len(pts) == g.sum() and np.allclose(np.hypot(pts[:, 0], pts[:, 1]), 4.0, atol=RANGE_RES_M)


def test_radcloud_format_roundtrip(small_sequence, tmp_path):
    root = radcloud_format.write(small_sequence, tmp_path / "rc", stride=10)
    cubes, lidar = radcloud_format.read(root)
    assert len(cubes) == len(lidar) == 6
    assert cubes[0].shape == (4, 64, 64) and cubes[0].dtype == np.complex64
    assert np.allclose(np.hypot(*lidar[0].T).min(), np.hypot(*(small_sequence.lidar[0] - [0.147, 0]).T).min(), atol=1e-4)
    np.save(root / "radar" / "frame_2.npy", np.zeros((4, 64)))
    with pytest.raises(DataError, match="frame_2.npy.*expected complex"):
        radcloud_format.read(root)


def test_radcloud_frontend_runs_and_rejects_bad_input(small_sequence, tmp_path):
    from ragnnarok.frontends import create_frontend, run_frontend
    from ragnnarok.models.gnn import RaGNNarokGNN

    torch.manual_seed(0)
    torch.save(RadCloudUNet().state_dict(), tmp_path / "rc.pth")
    fe = create_frontend("radcloud", {"checkpoint": str(tmp_path / "rc.pth"), "engine": "onnx", "threshold": 0.3,
                                      "compensate_latency": False})
    run = run_frontend(fe, small_sequence)
    assert run.clouds.n_frames == small_sequence.n_frames
    pts = run.clouds.values
    assert len(pts) > 0  # an untrained U-Net at threshold 0.3 fires somewhere
    # in the frame where it measured, the front radar only sees ahead (within +/-48 deg of its boresight)
    ang = np.arctan2(pts[:, 1], pts[:, 0] - 0.147)
    assert np.abs(ang).max() <= np.deg2rad(48.3)
    torch.save(RaGNNarokGNN().state_dict(), tmp_path / "gnn.pth")
    with pytest.raises(ValueError, match="another architecture than RadCloudUNet"):
        create_frontend("radcloud", {"checkpoint": str(tmp_path / "gnn.pth")})
    seq_no_paths = small_sequence.radars["rear"]  # the rear radar keeps no paths
    fe2 = create_frontend("radcloud", {"checkpoint": str(tmp_path / "rc.pth"), "radar": "rear"})
    with pytest.raises(ValueError, match="frame 0.*propagation paths"):
        fe2.process(small_sequence.frame(0))
    assert seq_no_paths.paths is None


def test_latency_report_states_the_measured_rows():
    import os

    import torch
    from threadpoolctl import threadpool_limits

    from bench.run.latency import measure
    from bench.report.table1 import report

    cores = len(os.sched_getaffinity(0))
    before = torch.get_num_threads()
    torch.set_num_threads(1)  # as in a process started with OMP_NUM_THREADS=1: "all threads" is still every core
    try:
        with threadpool_limits(1):
            rows = measure(frames=5, radcloud_runs=2, radarhd_runs=1)
        assert torch.get_num_threads() == 1  # the caller's setting is restored
    finally:
        torch.set_num_threads(before)
    assert sorted({r["threads"] for r in rows}) == sorted({1, cores})
    assert len(rows) == 10 * len({1, cores})  # two RaGNNarok rows, four per baseline engine (torch, onnx)
    assert {r['model'] for r in rows} >= {'RadCloud U-Net forward (onnx)', 'RadarHD UNet1 forward (torch)'}
    assert all(r["median_ms"] > 0 and r["p90_ms"] >= r["median_ms"] for r in rows)
    text = report(rows)
    for r in rows:  # every measured row is in the table with its numbers and its ratio to RaGNNarok
        base = next(x for x in rows if x["threads"] == r["threads"] and x["model"].endswith("(numpy fast path)"))
        line = f"| {r['model']} | {r['threads']} | {r['median_ms']:.3f} | {r['p90_ms']:.3f} | " \
               f"{r['median_ms'] / base['median_ms']:.1f}x |"
        assert line in text
    big = [r for r in rows if "UNet1 forward" in r["model"]]
    small = [r for r in rows if r["model"].endswith("(numpy fast path)")]
    assert big and small and min(b["median_ms"] for b in big) > 10 * max(s["median_ms"] for s in small)


def test_shipped_radcloud_weights_load_and_reproduce_their_reference_output():
    import json

    from ragnnarok.frontends.baselines import default_radcloud_checkpoint
    from ragnnarok.models.checkpoint import load_into

    path = default_radcloud_checkpoint()
    assert path.exists(), f"the shipped RadCloud weights are missing: {path}"
    sd = torch.load(path, map_location="cpu", weights_only=True)
    assert {v.dtype for v in sd.values() if v.is_floating_point()} == {torch.float16}  # shipped as fp16
    model = load_into(RadCloudUNet(), path)
    assert sum(p.numel() for p in model.parameters()) == 7_724_289
    assert all(p.dtype == torch.float32 for p in model.parameters())  # converted to fp32 at load
    ref = np.load(path.parent / "reference_output.npz")
    x = torch.from_numpy(np.random.default_rng(int(ref["seed"])).random((1, *ref["shape"]), dtype=np.float32))
    with torch.no_grad():
        y = model(x).numpy()
    assert np.allclose(y, ref["output"], atol=1e-4)
    summary = json.loads((path.parent / "summary.json").read_text())
    assert summary["train_trials"] and all("env2" in t for t in summary["train_trials"])
    assert summary["config"]["stride"] == 1  # every frame of the training split
    # how training stopped is stated: a plateau, or a budget with the under-trained note the report shows
    assert summary["plateaued"] or (summary["stopped_by"] == "budget" and "NOT plateaued" in summary["budget_note"])

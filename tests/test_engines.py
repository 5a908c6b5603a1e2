"""The baseline networks' inference engines: ONNX Runtime agrees with the torch fp32 reference on
the shipped weights and real inputs, ``auto`` follows the CPU, bf16 is refused where it would be
emulated, and the engine a cell ran on is part of its cache key."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from ragnnarok import hardware
from ragnnarok.models.engine import Engine, LazyEngine, resolve_engine

ROOT = Path(__file__).resolve().parents[1]
AVX2 = frozenset({"avx2", "fma"})
AMX = frozenset({"avx2", "amx_bf16", "amx_tile"})


@pytest.fixture
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def _inputs(seq, which: str, n: int) -> np.ndarray:
    """``n`` network inputs encoded from the simulated frames' rendered cubes (batch axis first)."""
    from ragnnarok.adc.render import RADARHD, RADCLOUD, render_cube

    rng = np.random.default_rng(0)
    frames = [seq.radars["front"].paths[i] for i in range(n)]
    if which == "radcloud":
        from ragnnarok.models.radcloud import encode_cube

        return np.stack([encode_cube(render_cube(p, RADCLOUD, rng)).transpose(2, 0, 1) for p in frames])
    from ragnnarok.models.radarhd import HISTORY, encode_frame

    imgs = [encode_frame(render_cube(p, RADARHD, rng), RADARHD.range_res_m) for p in frames]
    hist = [imgs[0]] * (HISTORY + 1 - n) + imgs  # a history as the front end builds it at a start
    return (np.stack(hist).astype(np.float32) / 255.0)[None]


@pytest.mark.parametrize("which", ["radcloud", "radarhd"])
def test_onnx_runtime_gives_the_reference_logits_on_the_shipped_weights(which, small_sequence, one_thread):
    from ragnnarok.frontends import baselines as b

    if which == "radcloud":
        from ragnnarok.models.radcloud import RadCloudUNet as Net
        ckpt, shape, n = b.default_radcloud_checkpoint(), (40, 64, 48), 3
    else:
        from ragnnarok.models.radarhd import RadarHDUNet as Net
        ckpt, shape, n = b.default_radarhd_checkpoint(), (41, 256, 64), 12
    model = b._load(Net(), ckpt, which)
    x = _inputs(small_sequence, which, n)
    ref = LazyEngine(model, "torch", shape)(x)
    got = LazyEngine(model, "onnx", shape)(x)
    assert got.shape == ref.shape and got.dtype == np.float32
    assert np.abs(got - ref).max() < 1e-4
    # the front ends' decisions (RadCloud: sigmoid > 0.5, i.e. logit > 0) change only at logits
    # within that distance of the threshold
    flips = (got > 0) != (ref > 0)
    assert np.all(np.abs(ref[flips]) < 1e-4)
    # batching several inputs gives each one's own result (the graph's batch axis is dynamic)
    if len(x) > 1:
        one = LazyEngine(model, "onnx", shape)(x[1:2])
        assert np.abs(one - got[1:2]).max() < 1e-5


def test_the_front_ends_give_the_same_clouds_on_either_engine(one_thread):
    from ragnnarok.frontends.baselines import RadarHDConfig, RadarHDFrontEnd, RadCloudConfig, RadCloudFrontEnd
    from ragnnarok.frontends.run import run_frontend
    from ragnnarok.sim.builtin import load_environment
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    seq = simulate_trial(load_environment("env2_basement"), TrialSpec("env2_basement", 0, 24, 1234, 2))
    for make in (lambda e: RadCloudFrontEnd(RadCloudConfig(engine=e)),
                 lambda e: RadarHDFrontEnd(RadarHDConfig(engine=e, infer_every=8))):
        ref, got = run_frontend(make("torch"), seq), run_frontend(make("onnx"), seq)
        n = ref.clouds.n_frames
        assert sum(len(ref.clouds[i]) for i in range(n)) > 0
        for i in range(n):
            np.testing.assert_array_equal(got.clouds[i], ref.clouds[i], err_msg=f"frame {i}")


def test_auto_follows_the_cpu_and_bf16_is_refused_where_emulated(monkeypatch):
    monkeypatch.setattr(hardware, "cpu_flags", lambda: AMX)
    assert resolve_engine("auto") is Engine.TORCH_BF16
    assert resolve_engine("torch_bf16") is Engine.TORCH_BF16
    monkeypatch.setattr(hardware, "cpu_flags", lambda: AVX2)
    assert resolve_engine("auto") is Engine.ONNX
    assert resolve_engine("torch") is Engine.TORCH
    with pytest.raises(ValueError, match="no native bfloat16"):
        resolve_engine("torch_bf16")
    with pytest.raises(ValueError):
        resolve_engine("tensorrt")


def test_bf16_runs_where_asked_and_stays_close_to_fp32(one_thread):
    """The bf16 path itself (emulated here, so on a tiny model): it computes in bfloat16."""
    from ragnnarok.models.engine import _bf16_runner

    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Conv2d(3, 8, 3, padding=1), torch.nn.ReLU(), torch.nn.Conv2d(8, 1, 1))
    x = np.random.default_rng(0).random((2, 3, 16, 16), dtype=np.float32)
    ref = LazyEngine(net, "torch", (3, 16, 16))(x)
    got = _bf16_runner(net)(x)
    assert got.dtype == np.float32 and got.shape == ref.shape
    err = np.abs(got - ref).max()
    assert 0 < err < 0.05 * np.abs(ref).max()  # bf16 rounding: not exact, but close


def test_the_engine_a_cell_runs_on_is_part_of_its_key(monkeypatch, tmp_path):
    from bench.run.config import parse_matrix, resolve
    from bench.run.runner import Runner
    from bench.report.write import write_report

    doc = {"name": "k", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "datasets": [{"name": "p", "kind": "preset", "preset": "quick"}],
           "frontends": [{"name": "radcloud", "params": {"engine": "auto"}}], "backends": []}
    runner = Runner(parse_matrix(doc), progress=False, report=write_report)
    (fe,) = resolve(runner.cfg)[0]
    monkeypatch.setattr(hardware, "cpu_flags", lambda: AVX2)
    on_avx2 = runner._frontend_artifacts(fe)
    assert runner._frontend_artifacts(fe) == on_avx2  # the same machine: the same key
    monkeypatch.setattr(hardware, "cpu_flags", lambda: AMX)
    on_amx = runner._frontend_artifacts(fe)
    assert on_amx != on_avx2 and on_amx[0] == on_avx2[0]  # same weights, another engine


def test_an_int8_cell_is_keyed_on_the_cpus_int8_kernels(monkeypatch, tmp_path):
    """int8 kernels of another instruction family round the quantised products differently: a
    VNNI machine does not get an AVX2 machine's int8 cells from a shared cache, while an fp32 cell
    keeps one key on both."""
    from bench.run.config import parse_matrix, resolve
    from bench.run.runner import Runner

    keys = {}
    for engine in ("onnx_int8", "onnx"):
        doc = {"name": "k", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
               "datasets": [{"name": "p", "kind": "preset", "preset": "quick"}],
               "frontends": [{"name": "radcloud", "params": {"engine": engine}}], "backends": []}
        runner = Runner(parse_matrix(doc), progress=False)
        (fe,) = resolve(runner.cfg)[0]
        for name, flags in (("avx2", AVX2), ("vnni", AVX2 | {"avx512bw", "avx512_vnni"})):
            monkeypatch.setattr(hardware, "cpu_flags", lambda flags=flags: flags)
            keys[engine, name] = runner._frontend_artifacts(fe)
    assert keys["onnx_int8", "avx2"] != keys["onnx_int8", "vnni"]
    assert keys["onnx", "avx2"] == keys["onnx", "vnni"]


def test_int8_is_calibrated_once_on_training_frames_and_keeps_radclouds_decisions(one_thread, tmp_path, monkeypatch):
    """onnx_int8 on the shipped RadCloud weights: built from calibration inputs of the training
    environment only, kept on disk and not recalibrated, its decisions close to fp32's on frames of
    the validation trial; another calibration recipe is another model."""
    from ragnnarok.frontends import baselines as b
    from ragnnarok.models.engine import int8_model
    from ragnnarok.models.radcloud import RadCloudUNet
    from ragnnarok.sim.builtin import load_environment, make_preset
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert b.calibration_trial().meta.environment == next(s for s in make_preset("paper").trials
                                                          if s.split == "train").environment
    model = b._load(RadCloudUNet(), b.default_radcloud_checkpoint(), "radcloud")
    calls = []
    cal = b._render("radcloud", "front", 0)

    def calibration():
        calls.append(1)
        return cal

    shape = (40, 64, 48)
    eng = LazyEngine(model, "onnx_int8", shape, calibration, "test recipe")
    val = next(s for s in make_preset("paper").trials if s.split == "val")
    seq = simulate_trial(load_environment(val.environment), TrialSpec(val.environment, val.trial, 40, val.seed, 1))
    x = _inputs(seq, "radcloud", 40)
    got, ref = eng(x), LazyEngine(model, "onnx", shape)(x)
    assert calls == [1] and len(list((tmp_path / "ragnnarok" / "int8").glob("*.onnx"))) == 1
    assert got.shape == ref.shape and not np.array_equal(got, ref)  # quantised, not the fp32 graph
    flips = (got > 0) != (ref > 0)
    n_got, n_ref = int((got > 0).sum()), int((ref > 0).sum())
    assert flips.mean() < 0.01 and abs(n_got - n_ref) <= max(0.1 * n_ref, 5), (flips.mean(), n_got, n_ref)
    LazyEngine(model, "onnx_int8", shape, calibration, "test recipe")(x[:1])
    assert calls == [1]  # read from its file, not calibrated again
    int8_model(model, x[:1], calibration, "another recipe")
    assert calls == [1, 1] and len(list((tmp_path / "ragnnarok" / "int8").glob("*.onnx"))) == 2
    with pytest.raises(ValueError, match="no calibration"):
        LazyEngine(model, "onnx_int8", shape)

"""RadarHD encodings, decoder and PNG format."""

import json

import numpy as np
from pathlib import Path
import pytest
from PIL import Image

from ragnnarok.adc.render import RADARHD, render_cube
from ragnnarok.data.errors import DataError
from ragnnarok.models.radarhd import MAX_RANGE_M, decode, encode_frame, encode_lidar, read_pair, stack_history, \
    write_pair


def test_radar_image_puts_a_reflector_in_place():
    r, th = 6.0, np.deg2rad(25)
    cube = render_cube(np.array([[r, 0.0, th, th, 10 ** (40 / 20), 0, 0, 0]]), RADARHD, np.random.default_rng(0))
    img = encode_frame(cube, RADARHD.range_res_m)
    assert img.shape == (256, 64) and img.dtype == np.uint8 and img.max() == 255 and img.min() == 0
    i, j = np.unravel_index(img.argmax(), img.shape)
    assert abs(MAX_RANGE_M * i / 255 - r) <= 2 * MAX_RANGE_M / 255
    assert abs(-90 + 180 * j / 63 - 25) <= 180 / 63 + 3.6  # one column plus one angle-FFT bin
    assert (img[:, np.abs(np.linspace(-90, 90, 64)) > 70] == 0).all()
    hist = stack_history([img] * 3, 2)
    assert hist.shape == (41, 256, 64)
    with pytest.raises(ValueError, match="virtual=8"):
        encode_frame(np.zeros((4, 64, 64), complex), 0.04)


def _encode_by_definition(cube, range_res_m):
    """RadarHD's input image straight from its definition: range FFT, a 64-point angle FFT of the 8
    channels (zero-padded), |.|^2 summed over chirps, then the same resampling as encode_frame."""
    from ragnnarok.models.radarhd import N_AZ, N_R

    r = np.fft.fft(cube * np.hanning(cube.shape[1])[None, :, None], axis=1)
    az = np.fft.fftshift(np.fft.fft(r, n=N_AZ, axis=0), axes=0)
    inten = 10 * np.log10((np.abs(az) ** 2).sum(2) + 1e-12)
    rows = np.linspace(0, MAX_RANGE_M, N_R)
    img = np.stack([np.interp(rows, np.arange(cube.shape[1]) * range_res_m, inten[k], right=inten[k, -1])
                    for k in range(N_AZ)], 1)
    cols = np.linspace(-90, 90, N_AZ)
    fft_deg = np.rad2deg(np.arcsin(np.clip((np.arange(N_AZ) - N_AZ // 2) / (N_AZ / 2), -1, 1)))
    img = np.stack([np.interp(cols, fft_deg, row) for row in img])
    img[:, np.abs(cols) > 70] = img.min()
    return np.round(255 * (img - img.min()) / max(img.max() - img.min(), 1e-9)).astype(np.uint8)


def test_fast_angle_power_gives_the_images_of_the_padded_fft(small_sequence):
    """encode_frame sums |angle FFT|^2 over chirps as diag(W C W^H) instead of a zero-padded FFT
    of every chirp: the uint8 images must be those of the definition, frame for frame."""
    radar = small_sequence.radars["front"]
    rng = np.random.default_rng(0)
    frames = range(0, small_sequence.n_frames, max(1, small_sequence.n_frames // 25))
    for i in frames:
        cube = render_cube(radar.paths[i], RADARHD, rng)
        assert np.array_equal(encode_frame(cube, RADARHD.range_res_m), _encode_by_definition(cube, RADARHD.range_res_m)), i


def test_lidar_label_decode_and_png_roundtrip(tmp_path):
    ang = np.deg2rad(np.linspace(-30, 30, 400))
    wall = np.column_stack([5.0 * np.cos(ang), 5.0 * np.sin(ang)])
    lab = encode_lidar(wall)
    assert lab.shape == (256, 512) and set(np.unique(lab)) == {0, 255}
    pts = decode(lab)
    assert np.allclose(np.hypot(pts[:, 0], pts[:, 1]), 5.0, atol=MAX_RANGE_M / 255)
    radar = np.random.default_rng(0).integers(0, 256, (256, 64)).astype(np.uint8)
    write_pair(tmp_path, "t0", 7, radar, lab)
    r2, l2 = read_pair(tmp_path, "t0", 7)
    assert np.array_equal(r2, radar) and np.array_equal(l2, lab)
    Image.fromarray(np.zeros((10, 10), np.uint8)).save(tmp_path / "R_t0_8.png")
    Image.fromarray(lab).save(tmp_path / "L_t0_8.png")
    with pytest.raises(DataError, match=r"R_t0_8.png.*expected \(256, 64\)"):
        read_pair(tmp_path, "t0", 8)
    with pytest.raises(ValueError, match=r"\(256, 512\)"):
        decode(np.zeros((256, 64), np.uint8))


def test_write_dataset_from_a_sequence(small_sequence, tmp_path):
    from ragnnarok.models.radarhd import write_dataset

    root = write_dataset(small_sequence, tmp_path / "rhd", stride=20)
    names = sorted(p.name for p in root.iterdir())
    traj = small_sequence.meta.name
    assert names == sorted([f"{k}_{traj}_{i}.png" for k in ("L", "R") for i in range(3)])
    radar, lidar = read_pair(root, traj, 1)
    assert radar.max() == 255 and lidar.max() == 255  # a scene, and walls in the lidar label
    with pytest.raises(DataError, match="propagation paths"):
        write_dataset(small_sequence, tmp_path / "x", radar="rear")


def test_unet1_parameter_count_shape_and_bad_input():
    import torch

    from ragnnarok.models.radarhd import RadarHDUNet, to_image

    m = RadarHDUNet().eval()
    assert sum(p.numel() for p in m.parameters()) == 17_511_617  # RadarHD's published count
    torch.manual_seed(0)
    with torch.no_grad():
        y = m(torch.rand(1, 41, 256, 64))
    assert y.shape == (1, 1, 256, 512)
    img = to_image(y[0, 0])
    assert img.shape == (256, 512) and img.dtype == np.uint8
    with pytest.raises(ValueError, match=r"expected \(B, 41, H, W\).*got \(1, 40, 256, 64\)"):
        m(torch.zeros(1, 40, 256, 64))


def test_radarhd_frontend_and_training(small_sequence, tmp_path):
    import torch

    from ragnnarok.frontends import create_frontend, run_frontend
    from ragnnarok.models.radcloud import RadCloudUNet
    from ragnnarok.models.train_radarhd import RadarHDTrainConfig, train

    short = small_sequence.frames(0, 44)
    summary = train([short], [short], tmp_path / "hd", RadarHDTrainConfig(epochs=1, stride=40, budget_s=60),
                    progress=False)
    assert summary["train_samples"] == 1 and summary["epochs_run"] == 1 and not summary["plateaued"]
    assert "NOT plateaued" in summary["budget_note"]
    assert (tmp_path / "hd" / "training_log.csv").read_text().startswith("epoch,samples_seen,train_loss,val_loss")
    fe = create_frontend("radarhd", {"checkpoint": str(tmp_path / "hd" / "model.pth"), "engine": "onnx", "threshold": 0,
                                     "compensate_latency": False})
    run = run_frontend(fe, short.frames(0, 2))
    assert run.clouds.n_frames == 2
    pts = run.clouds.values
    assert len(pts) > 0  # at threshold 0 every pixel of the image is a point
    # in the frame where it measured, the front radar's image spans +/-90 deg about its boresight, 10.8 m
    assert (np.hypot(pts[:, 0] - 0.147, pts[:, 1]) <= 10.8 + 1e-3).all() and (pts[:, 0] >= 0.147 - 1e-3).all()
    strided = run_frontend(create_frontend("radarhd", {"checkpoint": str(tmp_path / "hd" / "model.pth"),
                                                       "engine": "onnx", "threshold": 0, "infer_every": 2}), short.frames(0, 4))
    assert list(strided.evaluated) == [True, False, True, False] and strided.clouds[1].shape == (0, 2)
    torch.save(RadCloudUNet().state_dict(), tmp_path / "rc.pth")
    with pytest.raises(ValueError, match="another architecture than RadarHDUNet"):
        create_frontend("radarhd", {"checkpoint": str(tmp_path / "rc.pth")})


def test_plateau_rule_needs_min_patience_and_respects_the_minimum_training_time(tmp_path):
    """The plateau verdict: 20 % of the epochs but at least three without improvement (a single
    flat epoch is noise), and with ``min_train_s`` no plateau stop before that much training."""
    import torch

    from ragnnarok.models.image_training import fit, plateau_reached

    radarhd_7 = [0.1073, 0.1042, 0.1012, 0.1003, 0.1000, 0.1007, 0.1004]  # our RadarHD run after 7 epochs
    assert not plateau_reached(radarhd_7)  # best at epoch 5: only two flat epochs, not three
    assert plateau_reached(radarhd_7 + [0.1001])  # the third flat epoch
    assert plateau_reached(radarhd_7, min_patience=1)  # the old rule (20 % of 7 = 2) would have stopped here
    # RadCloud's stride-4 run (shipped before decision 0015): best at epoch 12, plateaued at 15
    radcloud_15 = [0.2046, 0.162, 0.1566, 0.1515, 0.1475, 0.1435, 0.1411, 0.1376, 0.1367, 0.1374, 0.1346, 0.1344,
                   0.135, 0.1352, 0.1374]
    assert plateau_reached(radcloud_15) and not plateau_reached(radcloud_15[:14])
    shipped = Path(__file__).resolve().parents[1] / "ragnnarok/models/checkpoints/radcloud_sim_paper"
    log = [float(r.split(",")[3]) for r in (shipped / "training_log.csv").read_text().splitlines()[1:]]
    # the shipped summary's verdict is the rule's verdict on the shipped log
    assert plateau_reached(log) == json.loads((shipped / "summary.json").read_text())["plateaued"]
    assert not plateau_reached([0.3, 0.2, 0.3, 0.3])  # fewer than min_epochs

    torch.manual_seed(0)
    model = torch.nn.Linear(2, 1)
    with torch.no_grad():
        model.weight.zero_()
        model.bias.zero_()
    x = np.zeros((4, 2), np.float32)
    y = np.zeros((4, 1), np.float32)  # the zero model is already perfect: every epoch is flat from the start

    def loss(a, b):
        return ((a - b) ** 2).mean() + 1.0

    quick = fit(model, (x, y), (x, y), loss, tmp_path / "a", epochs=50, batch=4, lr=0.0, progress=False)
    assert quick["stopped_by"] == "plateau" and quick["epochs_run"] == 5 and quick["plateaued"]
    slow = fit(torch.nn.Linear(2, 1), (x, y), (x, y), loss, tmp_path / "b", epochs=8, batch=4, lr=0.0,
               progress=False, min_train_s=3600.0)
    assert slow["stopped_by"] == "epochs" and slow["epochs_run"] == 8 and slow["plateaued"]
    assert "no plateau stop before 3600 s" in slow["plateau_rule"]


def test_shipped_radarhd_weights_load_and_reproduce_their_reference_output():
    """The committed RadarHD weights (trained here on env2_basement only, the paper's split) are
    the fp16 state dict of the 17.5 M-parameter UNet1, load into fp32 and still give the output
    recorded when they were exported."""
    import json

    import torch

    from ragnnarok.frontends.baselines import default_radarhd_checkpoint
    from ragnnarok.models.checkpoint import load_into
    from ragnnarok.models.radarhd import RadarHDUNet

    path = default_radarhd_checkpoint()
    assert path.exists(), f"the shipped RadarHD weights are missing: {path}"
    sd = torch.load(path, map_location="cpu", weights_only=True)
    assert {v.dtype for v in sd.values() if v.is_floating_point()} == {torch.float16}
    model = load_into(RadarHDUNet(), path).eval()
    assert sum(p.numel() for p in model.parameters()) == 17_511_617
    assert all(p.dtype == torch.float32 for p in model.parameters())
    ref = np.load(path.parent / "reference_output.npz")
    x = torch.from_numpy(np.random.default_rng(int(ref["seed"])).random((1, *ref["shape"]), dtype=np.float32))
    with torch.no_grad():
        y = model(x).numpy()
    assert y.shape == ref["output"].shape
    assert np.allclose(y, ref["output"], atol=1e-3)
    summary = json.loads((path.parent / "summary.json").read_text())
    trials = summary["train_trials"] + summary["val_trials"]
    assert trials and all(t.startswith("env2_basement") for t in trials)  # never the test environments

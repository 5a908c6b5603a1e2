"""RadarHD encodings, decoder and PNG format."""

import numpy as np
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

"""The filters read their motion inputs from the sequence's arrays (``yaw_rates``): the same value
per frame as ``frame_yaw_rate`` on the frame, on a real radar + IMU recording and on the simulator."""

from __future__ import annotations

import numpy as np
import pytest

from localizers.backends.motion_inputs import yaw_rates
from ragnnarok.data.errors import MissingInput
from ragnnarok.odometry import frame_yaw_rate


def _check(seq, source):
    got = yaw_rates(seq, source)
    want = np.array([frame_yaw_rate(seq.frame(i), source) for i in range(seq.n_frames)])
    assert got.dtype == np.float64 and np.array_equal(got, want)
    return want


def test_yaw_rates_are_frame_yaw_rate_on_the_real_ti_bag():
    """Real IMU samples (float32 on disk, 8,270 of them over 412 scans) nobody here produced."""
    from conftest import fixture_path

    from bench.run.config import load_matrix
    from ragnnarok.data.loaders import load_any

    fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    ds = next(d for d in load_matrix("real").datasets if d.name == "ti_radar_bag")
    seq = load_any(ds.path, calibration=ds.calibration, topics=ds.topics)
    w = _check(seq, "gyro")
    assert np.ptp(w) > 0.1  # a real spread of yaw rates, not zeros that would match anyway
    with pytest.raises(MissingInput, match="frame 0: no wheel odometry"):
        yaw_rates(seq, "wheel")  # no wheels on that rig


@pytest.mark.parametrize("source", ["gyro", "wheel"])
def test_yaw_rates_are_frame_yaw_rate_on_the_simulator(small_sequence, source):
    w = _check(small_sequence, source)
    assert len(np.unique(w)) > len(w) // 2  # values that vary frame to frame, not a constant

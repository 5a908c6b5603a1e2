"""The odometry bias state of the pose-graph SLAM (localizers/backends/odometry_bias.py): its
correction undoes the suite's drift model, its factor's Jacobians are the error's, and on a real
log the graph estimates the drift that was put into the odometry."""

import numpy as np
import pytest

from conftest import fixture_path
from localizers.backends.odometry_bias import corrected_increment, odometry_factor
from ragnnarok.geometry import compose, invert
from ragnnarok.odometry import drifted_odometry


@pytest.fixture(scope="module")
def intel():
    from ragnnarok.data import carmen

    return carmen.read(fixture_path("real_lidar", "intel-corrected.log.gz"))


def test_the_correction_undoes_the_drift_of_drifted_odometry(intel):
    """Real increments drifted by a 4 % scale error and 0.02 rad/m (no noise), corrected with that bias,
    are the real increments again (to the first order the correction is: about 1e-3 of each)."""
    odo = intel.odom_pose[:400]
    drifted = drifted_odometry(odo, np.random.default_rng(0), 0.04, 0.02, noise=(0.0, 0.0, 0.0))
    true_inc = compose(invert(odo[:-1]), odo[1:])
    drift_inc = compose(invert(drifted[:-1]), drifted[1:])
    assert np.abs(drift_inc - true_inc)[:, 2].max() > 1e-3  # the drift is there to undo
    fixed = corrected_increment(drift_inc, np.array([0.04, 0.02, 0.0]))
    step = np.hypot(true_inc[:, 0], true_inc[:, 1])
    assert np.all(np.hypot(*(fixed[:, :2] - true_inc[:, :2]).T) <= 2e-3 * step + 1e-12)
    assert np.all(np.abs(fixed[:, 2] - true_inc[:, 2]) <= 1e-3 * step + 1e-12)
    # and one increment at a time, as the factor uses it
    assert np.allclose(corrected_increment(drift_inc[7], np.array([0.04, 0.02, 0.0])), fixed[7])


def test_odometry_factor_jacobians_are_the_errors_derivatives():
    import gtsam

    rng = np.random.default_rng(4)
    kb = gtsam.symbol("b", 0)
    for _ in range(20):
        d = np.r_[rng.normal(0, 0.5, 2), rng.normal(0, 0.4)]
        f = odometry_factor(0, 1, kb, d, gtsam.noiseModel.Unit.Create(3))
        v = gtsam.Values()
        v.insert(0, gtsam.Pose2(*rng.normal(0, 2, 2), rng.normal(0, 1)))
        v.insert(1, gtsam.Pose2(*rng.normal(0, 2, 2), rng.normal(0, 1)))
        v.insert(kb, rng.normal(0, 0.05, 3))
        A, _ = f.linearize(v).jacobian()
        e0, J, eps = f.unwhitenedError(v), np.zeros((3, 9)), 1e-6
        for block, key in enumerate((0, 1, kb)):
            for c in range(3):
                w, dv = gtsam.Values(v), np.eye(3)[c] * eps
                w.update(key, v.atPose2(key).retract(dv) if block < 2 else v.atVector(key) + dv)
                J[:, 3 * block + c] = (f.unwhitenedError(w) - e0) / eps
        assert np.allclose(A, J, atol=1e-5), np.abs(A - J).max()
    # at the bias that made it, the corrected increment is the true relative pose: zero error
    xi, xj = gtsam.Pose2(1.0, 2.0, 0.3), gtsam.Pose2(1.4, 2.3, 0.5)
    true = xi.between(xj)
    b = np.array([0.03, 0.01, 0.02])
    # the drifted increment that this bias corrects back to the truth (solve the first-order model)
    th = (true.theta() + b[1] * np.hypot(true.x(), true.y()) / (1 - b[0])) / (1 - b[2])
    d = np.array([true.x() / (1 - b[0]), true.y() / (1 - b[0]), th])
    v = gtsam.Values()
    v.insert(0, xi), v.insert(1, xj), v.insert(kb, b)
    assert np.allclose(odometry_factor(0, 1, kb, d, gtsam.noiseModel.Unit.Create(3)).unwhitenedError(v), 0, atol=1e-12)


def test_slam_estimates_the_odometry_drift_on_a_real_log(intel):
    """SLAM with the bias state on 600 real Intel scans, odometry drifted by 4 % and 0.02 rad/m: the
    estimated bias at the end is that drift (scale within 0.01, heading drift within 0.003 rad/m, turn
    scale near 0), where it starts from zero."""
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig

    seq = intel.frames(0, 600)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(1), 0.04, 0.02)
    res = PoseGraphSLAM(SLAMConfig(odometry={"bias": True})).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    b = np.asarray(res.diagnostics["odometry_bias"])
    assert len(b) == res.metrics["keyframes"]
    assert abs(b[-1, 0] - 0.04) < 0.01 and abs(b[-1, 1] - 0.02) < 0.003 and abs(b[-1, 2]) < 0.02, b[-1]

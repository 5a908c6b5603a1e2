"""The wheel odometry's systematic error as a state of the pose graph.

Wheel odometry drifts systematically (Borenstein and Feng, "Measurement and correction of
systematic odometry errors in mobile robots", IEEE T-RA 1996): a wrong mean wheel radius scales
every distance, unequal wheel radii turn the robot a little per metre driven, and a wrong wheel
base scales every turn. With ``b = (scale error, heading drift per metre, turn scale error)``
(1, rad/m, rad/rad) an odometry increment ``d = (x, y, theta)`` between two keyframes (the first
keyframe's frame; m, rad) corrected for the bias is, to first order in ``b``::

    d(b) = (x (1 - b0), y (1 - b0), theta - b1 hypot(x, y) - b2 theta)

The odometry factor :func:`odometry_factor` ties two keyframe poses and the bias there; the bias
itself is a random walk over the path (``gtsam.BetweenFactorVector``, sigma growing with the square
root of the distance driven). So the scan factors and loop closures estimate the drift, and the
odometry's small per-step noise still averages theirs.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def corrected_increment(d_odo: NDArray[np.floating], bias: NDArray[np.floating]) -> NDArray[np.float64]:
    """The odometry increment ``d_odo`` (x m, y m, theta rad; the first pose's frame) corrected for
    ``bias`` (scale error, heading drift rad/m, turn scale error), to first order in the bias.
    Either may be (..., 3), broadcast against each other."""
    d = np.asarray(d_odo, float)
    b = np.asarray(bias, float)
    return np.stack([d[..., 0] * (1.0 - b[..., 0]), d[..., 1] * (1.0 - b[..., 0]),
                     d[..., 2] - b[..., 1] * np.hypot(d[..., 0], d[..., 1]) - b[..., 2] * d[..., 2]], axis=-1)


def _d_increment_d_bias(d_odo: NDArray[np.float64], T_meas) -> NDArray[np.float64]:
    """Jacobian of the corrected increment (as a Pose2, in its local tangent: body-frame x, y, theta)
    with respect to the bias."""
    x, y, th = d_odo
    A = np.array([[-x, 0.0, 0.0], [-y, 0.0, 0.0], [0.0, -float(np.hypot(x, y)), -th]])
    c, s = np.cos(T_meas.theta()), np.sin(T_meas.theta())
    D = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])  # world-coordinate change -> tangent
    return D @ A


def odometry_factor(key_i: int, key_j: int, key_bias: int, d_odo: NDArray[np.floating], noise):
    """A GTSAM factor on poses ``key_i``, ``key_j`` (``Pose2``) and the bias ``key_bias`` (3-vector):
    the error is ``Logmap(d(b)^-1 (x_i^-1 x_j))``, as ``BetweenFactorPose2`` with the bias-corrected
    increment as its measurement, so ``noise`` is the same model an odometry between factor takes."""
    import gtsam

    d = np.asarray(d_odo, float).copy()

    def error(this, values, H):
        xi = values.atPose2(this.keys()[0])
        xj = values.atPose2(this.keys()[1])
        b = values.atVector(this.keys()[2])
        u = corrected_increment(d, b)
        m = gtsam.Pose2(float(u[0]), float(u[1]), float(u[2]))
        if H is None:
            return gtsam.Pose2.Logmap(m.between(xi.between(xj)))
        H1, H2 = np.zeros((3, 3), order="F"), np.zeros((3, 3), order="F")
        Hm, Ht, He = np.zeros((3, 3), order="F"), np.zeros((3, 3), order="F"), np.zeros((3, 3), order="F")
        T_ij = xi.between(xj, H1, H2)
        c = m.between(T_ij, Hm, Ht)
        e = gtsam.Pose2.Logmap(c, He)
        H[0] = He @ Ht @ H1
        H[1] = He @ Ht @ H2
        H[2] = He @ Hm @ _d_increment_d_bias(d, m)
        return e

    return gtsam.CustomFactor(noise, gtsam.KeyVector([key_i, key_j, key_bias]), error)

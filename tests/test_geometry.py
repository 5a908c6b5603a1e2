import numpy as np
from hypothesis import given, strategies as st

from ragnnarok.geometry import compose, integrate_unicycle, invert, quaternion_to_yaw, relative, transform_points, \
    wrap_angle, yaw_to_quaternion

poses = st.tuples(st.floats(-50, 50), st.floats(-50, 50), st.floats(-10, 10)).map(np.array)


def test_wrap_angle_range_and_pi():
    a = wrap_angle(np.array([np.pi, -np.pi, 3 * np.pi, 0.1, -0.1 - 2 * np.pi]))
    assert np.allclose(a, [np.pi, np.pi, np.pi, 0.1, -0.1])
    assert (a > -np.pi).all() and (a <= np.pi).all()


@given(poses, poses)
def test_compose_matches_transform(A, B):
    p = np.array([[0.3, -1.2], [2.0, 0.5]])
    assert np.allclose(transform_points(compose(A, B), p), transform_points(A, transform_points(B, p)), atol=1e-8)


@given(poses)
def test_invert_is_inverse(A):
    assert np.allclose(compose(A, invert(A))[:2], 0, atol=1e-8)
    assert abs(wrap_angle(compose(A, invert(A))[2])) < 1e-9
    assert np.allclose(relative(A, A)[:2], 0, atol=1e-8)


@given(st.floats(-3.1, 3.1))
def test_quaternion_roundtrip(yaw):
    q = yaw_to_quaternion(yaw)
    assert np.isclose(quaternion_to_yaw(*q), yaw, atol=1e-9)


def test_integrate_unicycle_circle():
    # a full circle of radius 1 m at 1 m/s returns to the start
    n = 1000
    T = integrate_unicycle([0, 0, 0], np.ones(n), np.ones(n), 2 * np.pi / n)
    assert np.allclose(T[-1, :2], 0, atol=1e-9)
    assert np.isclose(T[n // 2, 1], 2.0, atol=1e-6)  # top of the circle at y = 2 r

"""ZYX Euler angles (rigidbody.euler): known values, gimbal lock and errors."""

import math

import numpy as np
import pytest

import rigidbody as rb
from tests.support.floating import eps_bound


def test_zero_angles_are_the_identity_exactly():
    assert np.array_equal(rb.rotation_from_euler_zyx([0.0, 0.0, 0.0]), np.eye(3))  # cos 0 = 1, sin 0 = 0: exact
    assert np.array_equal(rb.euler_zyx_from_rotation(np.eye(3)), [0.0, 0.0, 0.0])


def test_a_quarter_turn_in_yaw():
    R = rb.rotation_from_euler_zyx([math.pi / 2, 0.0, 0.0])
    # analysis: the entries are cos(π/2) = 6e-17 (π/2 rounded) and sin(π/2) = 1 rounded, each times 1: within eps
    np.testing.assert_allclose(R, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], rtol=0, atol=eps_bound(2))
    np.testing.assert_allclose(rb.euler_zyx_from_rotation(R), [math.pi / 2, 0.0, 0.0], rtol=0, atol=eps_bound(4))


def test_at_gimbal_lock_alpha_is_zero_and_the_angles_rebuild_the_rotation():
    c, s = math.cos(0.5), math.sin(0.5)
    locked = np.array([[0.0, -s, c], [0.0, c, s], [-1.0, 0.0, 0.0]])  # Rot(z, 0.5) Rot(y, π/2): only α - γ = 0.5 is set
    alpha, beta, gamma = rb.euler_zyx_from_rotation(locked)
    assert alpha == 0.0  # exact: r11 = r21 = 0, the convention
    # analysis: β = atan2(1, 0) and γ = atan2(-s, c) are correctly rounded to within an eps of π/2 and -0.5; x2
    np.testing.assert_allclose([beta, gamma], [math.pi / 2, -0.5], rtol=0, atol=eps_bound(2))
    np.testing.assert_allclose(rb.rotation_from_euler_zyx([alpha, beta, gamma]), locked, rtol=0, atol=eps_bound(4))


def test_the_rate_map_is_singular_at_gimbal_lock():
    # det E = -cos β (eq-euler-det); at β = π/2, cos β = 6e-17 and the 3x3 determinant rounds within a few eps
    for frame in ("s", "b"):
        assert abs(np.linalg.det(rb.euler_zyx_rate_map([0.3, math.pi / 2, -1.0], frame))) <= eps_bound(4)
    np.testing.assert_array_equal(rb.euler_zyx_rate_map([0.0, 0.0, 0.0]) + 0.0, [[0, 0, 1], [0, 1, 0], [1, 0, 0]])


@pytest.mark.parametrize("call, message", [
    (lambda: rb.euler_zyx_rate_map([0.0, 0.0, 0.0], frame="x"), 'frame must be "s"'),
    (lambda: rb.rotation_from_euler_zyx([0.0, np.nan, 0.0]), "angles must be finite"),
    (lambda: rb.euler_zyx_from_rotation(np.diag([1.0, 1.0, -1.0])), r"R is not a rotation matrix: det R is -1"),
    (lambda: rb.euler_zyx_from_rotation(np.stack([np.eye(3), 2 * np.eye(3)])), r"R\[1\] is not a rotation matrix"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()

"""Distance and slerp (rigidbody.geodesic): known values and errors."""

import math

import numpy as np
import pytest

import rigidbody as rb
from tests.support.floating import eps_bound

E = np.eye(3)


def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_the_distance_of_a_quarter_turn():
    assert rb.rotation_distance(E, E) == 0.0  # exact: log3(I) = 0
    # analysis: θ = atan2(|v|, cos θ) from entries within eps of sin and cos of π/2: within 2 eps of π/2; x2
    assert abs(rb.rotation_distance(E, rot_z(math.pi / 2)) - math.pi / 2) <= eps_bound(4)


def test_slerp_ends_and_midpoint():
    R2 = rot_z(math.pi / 2)
    # analysis: log3, exp3 and a product of entries of size 1, each within a few eps (test_rigidbody_accuracy): 4 eps; x2
    np.testing.assert_allclose(rb.slerp(E, R2, 0.0), E, rtol=0, atol=eps_bound(8))
    np.testing.assert_allclose(rb.slerp(E, R2, 1.0), R2, rtol=0, atol=eps_bound(8))
    np.testing.assert_allclose(rb.slerp(E, R2, 0.5), rot_z(math.pi / 4), rtol=0, atol=eps_bound(8))
    assert rb.slerp(E, R2, np.linspace(0, 1, 5)).shape == (5, 3, 3)


@pytest.mark.parametrize("call, message", [
    (lambda: rb.rotation_distance(E, 2 * E), "R2 is not a rotation matrix"),
    (lambda: rb.slerp(np.diag([1.0, 1.0, -1.0]), E, 0.5), "R1 is not a rotation matrix: det R is -1"),
    (lambda: rb.slerp(E, E, np.nan), "s must be finite; got a NaN or infinite value"),
    (lambda: rb.slerp(np.stack([E, E]), E, [0.1, 0.2, 0.3]), r"s of shape \(3,\) does not broadcast with the batch shape \(2,\) of R1 and R2"),
    (lambda: rb.rotation_distance(np.stack([E, E]), np.stack([E, E, E])), "R1 and R2 must have the same batch shape"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()

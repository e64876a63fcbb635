"""Unit quaternions (rigidbody.quaternion): known values and errors."""

import math

import numpy as np
import pytest

import rigidbody as rb
from tests.support.floating import eps_bound

QUARTER_TURN_Z = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def test_the_identity_quaternion_is_the_identity_rotation_exactly():
    assert np.array_equal(rb.rotation_from_quaternion([1.0, 0.0, 0.0, 0.0]), np.eye(3))  # 0s and 1s: exact
    assert np.array_equal(rb.quaternion_from_rotation(np.eye(3)), [1.0, 0.0, 0.0, 0.0])


def test_a_quarter_turn_about_z():
    c = math.cos(math.pi / 4)
    R = rb.rotation_from_quaternion([c, 0.0, 0.0, c])
    # analysis: each entry is c^2 - c^2, c^2 + c^2 or 2 c c, a few rounded operations on c = √½ (itself within
    # eps/2 of √½, after the division by its length): within 2 eps; x2
    np.testing.assert_allclose(R, QUARTER_TURN_Z, rtol=0, atol=eps_bound(4))
    np.testing.assert_allclose(rb.quaternion_from_rotation(QUARTER_TURN_Z), [c, 0.0, 0.0, c], rtol=0, atol=eps_bound(4))


def test_the_half_turn_about_x_has_q0_zero_and_its_first_nonzero_component_positive():
    assert np.array_equal(rb.quaternion_from_rotation(np.diag([1.0, -1.0, -1.0])), [0.0, 1.0, 0.0, 0.0])  # exact


def test_products_of_the_units():
    i, j, k = np.eye(4)[1:]
    assert np.array_equal(rb.quaternion_product(i, j), k)  # exact: products of 0s and 1s
    assert np.array_equal(rb.quaternion_product(j, i), -k)
    assert np.array_equal(rb.quaternion_conjugate([0.5, 0.5, -0.5, 0.5]), [0.5, -0.5, 0.5, -0.5])


def test_a_batch_keeps_its_shape():
    q = np.tile([1.0, 0.0, 0.0, 0.0], (2, 5, 1))
    assert rb.rotation_from_quaternion(q).shape == (2, 5, 3, 3)
    assert rb.quaternion_product(q, q[0, 0]).shape == (2, 5, 4)


@pytest.mark.parametrize("call, message", [
    (lambda: rb.rotation_from_quaternion([1.0, 1.0, 0.0, 0.0]), "q is not a unit quaternion: its length is 1.41421"),
    (lambda: rb.rotation_from_quaternion([[1.0, 0, 0, 0], [3.0, 0, 0, 0]]), r"q\[1\] is not a unit quaternion: its length is 3"),
    (lambda: rb.rotation_from_quaternion([1.0, 0.0, 0.0]), r"q must have shape \(\.\.\., 4\)"),
    (lambda: rb.quaternion_product([1.0, 0, 0, 0], [np.inf, 0, 0, 0]), "q must be finite"),
    (lambda: rb.quaternion_product(np.ones((2, 4)), np.ones((3, 4))), "p and q must have the same batch shape"),
    (lambda: rb.quaternion_from_rotation(2 * np.eye(3)), "R is not a rotation matrix"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()

"""The Jacobians of the exponential (rigidbody.jacobians): known values and errors."""

import math

import numpy as np
import pytest

import rigidbody as rb
from tests.support.floating import eps_bound

PHI = [0.0, 0.0, math.pi / 2]
# By hand, at φ = (0, 0, π/2): θ = π/2 and u = ẑ, so [u] has -1 at (1, 2) and +1 at (2, 1), and
# [u]^2 = diag(-1, -1, 0). J_l = I + A [u] + B [u]^2 (eq-left-jacobian) with A = (1 - cos θ)/θ = 2/π and
# B = 1 - sin θ/θ = 1 - 2/π, so the diagonal is 1 - B = 2/π, 2/π, 1 and the off-diagonal ∓A:
J_L = np.array([[2 / math.pi, -2 / math.pi, 0.0], [2 / math.pi, 2 / math.pi, 0.0], [0.0, 0.0, 1.0]])
# J_l^{-1} = I - (θ/2) [u] + C [u]^2 (eq-jacobian-inverse) with θ/2 = π/4 and C = 1 - (π/4) cot(π/4) = 1 - π/4:
J_L_INVERSE = np.array([[math.pi / 4, math.pi / 4, 0.0], [-math.pi / 4, math.pi / 4, 0.0], [0.0, 0.0, 1.0]])
# analysis: A and B (its series, within 2 eps: formulas.one_minus_sinc) and C take a few rounded operations each,
# 1 - B one more: within 4 eps of entries of size 1; x2
BOUND = eps_bound(8)


def test_at_zero_all_four_are_the_identity_exactly():
    for jacobian in (rb.left_jacobian, rb.right_jacobian, rb.left_jacobian_inverse, rb.right_jacobian_inverse):
        assert np.array_equal(jacobian([0.0, 0.0, 0.0]), np.eye(3))


def test_a_quarter_turn_about_z_by_hand():
    np.testing.assert_allclose(rb.left_jacobian(PHI), J_L, rtol=0, atol=BOUND)
    np.testing.assert_allclose(rb.right_jacobian(PHI), J_L.T, rtol=0, atol=BOUND)
    np.testing.assert_allclose(rb.left_jacobian_inverse(PHI), J_L_INVERSE, rtol=0, atol=BOUND)
    np.testing.assert_allclose(rb.right_jacobian_inverse(PHI), J_L_INVERSE.T, rtol=0, atol=BOUND)


def test_a_batch_keeps_its_shape():
    assert rb.left_jacobian(np.zeros((2, 3, 3))).shape == (2, 3, 3, 3)


@pytest.mark.parametrize("call, message", [
    (lambda: rb.left_jacobian([1.7e308, 1.7e308, 0.0]), r"phi is too large: its norm \|phi\| overflows float64"),
    (lambda: rb.right_jacobian_inverse([0.0, np.nan, 0.0]), "phi must be finite"),
    (lambda: rb.left_jacobian_inverse([1.0, 2.0]), r"phi must have shape \(\.\.\., 3\)"),
])
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()

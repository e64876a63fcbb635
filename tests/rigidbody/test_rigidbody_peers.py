"""rigidbody against five public implementations, on random and hard inputs: scipy.spatial.transform.Rotation,
modern_robotics (the code of Lynch & Park's book), pytransform3d, transforms3d and spatialmath
(spatialmath.base). Where a peer is right, rigidbody agrees with it; the tests after that pin
down where the peers are wrong, and why. bench/bench_rigidbody.py measures them all.

Bounds are error bounds in units of eps (tests/support/floating.py): the worst difference measured in every
environment of tests/fp_environments.py, times at least 4 (the comment beside each gives it)."""

import math
import warnings

import modern_robotics as mr
import numpy as np
import pytest
import pytransform3d.rotations as pr
import spatialmath.base as smb
import transforms3d.axangles as t3d
from scipy.spatial.transform import Rotation, Slerp

import rigidbody as rb
from rigidbody import exp3, log3, vee
from tests.support.floating import eps_bound
from tests.support.rigidbody_reference import exactly_rounded_rotations, hard_rotation_vectors, random_rotation_vectors, rotation_vector_distance

RANDOM = random_rotation_vectors(10_000, seed=11)
HARD = hard_rotation_vectors()
AXIS = np.array([0.36, -0.48, 0.8])  # a unit axis with no zero component
#: log3's error on exactly rounded rotations within 1e-4 of π: measured at most 4 eps (worst_log_error_near_pi), x4
NEAR_PI_LOG3 = eps_bound(16)


def mr_exp(w):
    return mr.MatrixExp3(mr.VecToso3(w))


def mr_log(R):
    return vee(mr.MatrixLog3(R))


# --- scipy --------------------------------------------------------------------------------

@pytest.mark.parametrize("w", [RANDOM, HARD, 5 * RANDOM[:1000]], ids=["random", "hard", "angles-past-pi"])
def test_exp3_agrees_with_scipy(w):
    assert np.abs(exp3(w) - Rotation.from_rotvec(w).as_matrix()).max() <= eps_bound(14)  # measured 3.5 eps, x4


@pytest.mark.parametrize("w", [RANDOM, HARD], ids=["random", "hard"])
def test_log3_agrees_with_scipy(w):
    R = exp3(w)
    # measured 4 eps in every environment, x4
    assert rotation_vector_distance(log3(R), Rotation.from_matrix(R).as_rotvec()).max() <= eps_bound(16)


def test_log3_agrees_with_scipy_on_noisy_rotations():
    noisy = exp3(HARD) + 1e-10 * np.random.default_rng(12).uniform(-1, 1, size=(len(HARD), 3, 3))
    assert rotation_vector_distance(log3(noisy), Rotation.from_matrix(noisy).as_rotvec()).max() < 1e-9


# --- modern_robotics where it is right ----------------------------------------------------

def test_exp3_agrees_with_modern_robotics_away_from_zero():
    w = RANDOM[np.linalg.norm(RANDOM, axis=1) > 1e-6][:2000]
    assert np.abs(exp3(w) - np.array([mr_exp(v) for v in w])).max() <= eps_bound(14)  # measured 3.5 eps, x4


def test_log3_agrees_with_modern_robotics_in_the_middle_of_the_range():
    theta = np.linalg.norm(RANDOM, axis=1)
    w = RANDOM[(theta > 0.1) & (theta < np.pi - 0.1)][:2000]
    R = exp3(w)
    assert np.abs(log3(R) - np.array([mr_log(r) for r in R])).max() < 1e-12


# --- modern_robotics where it is wrong ----------------------------------------------------

def test_modern_robotics_log_loses_digits_near_pi():
    """MatrixLog3 takes theta = arccos((tr R - 1)/2). Near pi, arccos has infinite slope:
    at theta = pi - 1e-7 the trace is -1 + 1e-14, known only to ~1e-16 (2% of the distance
    to -1), so theta is off by ~1e-9 and sin(theta) = 1e-7 is off by ~1%. MatrixLog3 divides
    by that sin(theta), and its answer is off by ~3e-2; the same R rotated back is off by as
    much. log3 (atan2 of the skew and trace parts) stays within a few eps."""
    w = (np.pi - 1e-7) * AXIS
    R = exactly_rounded_rotations(w[None])[0]
    theirs = mr_log(R)
    assert np.abs(theirs - w).max() > 1e-3
    assert np.abs(mr_exp(theirs) - R).max() > 1e-3
    assert np.abs(log3(R) - w).max() <= NEAR_PI_LOG3


@pytest.mark.parametrize("gap", [1e-8, 1e-10, 1e-12])
def test_modern_robotics_log_flips_the_axis_near_pi(gap):
    """From theta = pi - 1e-8 on, (tr R - 1)/2 rounds to exactly -1 and MatrixLog3 takes its
    theta = pi branch: it returns pi * omega with omega from the third column of R, whose
    formula makes omega_z >= 0 always. For an axis with omega_z < 0 the result points the
    wrong way: |w_mr - w| ~ 2 pi, and its angle is pi, not pi - gap."""
    w = (np.pi - gap) * AXIS * [1, 1, -1]
    R = exactly_rounded_rotations(w[None])[0]
    theirs = mr_log(R)
    assert (np.trace(R) - 1) / 2 <= -1  # R is exactly rounded (mpmath): the same on every machine
    assert np.linalg.norm(theirs) == pytest.approx(np.pi, abs=eps_bound(8))  # measured 2 eps, x4
    assert theirs @ w < 0 and np.abs(theirs - w).max() > 5
    assert np.abs(log3(R) - w).max() <= NEAR_PI_LOG3


def test_modern_robotics_ignores_small_rotations():
    """MatrixExp3 returns I when |w| < 1e-6 (NearZero), and MatrixLog3 returns 0 when
    (tr R - 1)/2 rounds to 1, i.e. for theta below ~1e-8: a rotation of 1e-7 (or 1e-8) is lost
    entirely, a 100% relative error; rigidbody keeps it to full relative precision."""
    w = 1e-7 * AXIS
    assert np.array_equal(mr_exp(w), np.eye(3))  # exact: their NearZero branch returns I
    # measured 0.83 eps relative in every environment, x4.8
    assert np.allclose(vee(exp3(w) - exp3(w).T) / 2, np.sin(1e-7) * AXIS, rtol=eps_bound(4), atol=0)
    R = exactly_rounded_rotations((1e-8 * AXIS)[None])[0]
    assert np.array_equal(mr_log(R), np.zeros(3))  # exact: their branch at (tr R - 1)/2 = 1 returns 0
    assert np.allclose(log3(R), 1e-8 * AXIS, rtol=1e-8, atol=0)


# --- pytransform3d, transforms3d and spatialmath --------------------------------------------

def t3d_exp(w):
    return t3d.axangle2mat(w, math.sqrt(w @ w))


def t3d_log(R):
    axis, angle = t3d.mat2axangle(R)
    return axis * angle


PEER_EXP = {"pytransform3d": pr.matrix_from_compact_axis_angle, "transforms3d": t3d_exp, "spatialmath": smb.trexp}
PEER_LOG = {"pytransform3d": pr.compact_axis_angle_from_matrix, "transforms3d": t3d_log,
            "spatialmath": lambda R: smb.trlog(R, twist=True)}
MIDDLE = RANDOM[(np.linalg.norm(RANDOM, axis=1) > 0.1) & (np.linalg.norm(RANDOM, axis=1) < np.pi - 0.1)][:500]


@pytest.mark.parametrize("peer", PEER_EXP)
def test_exp3_agrees_with_each_peer_on_random_rotations(peer):
    # measured 4 eps (pytransform3d in generic-x86-64; spatialmath 3.5, transforms3d 2.5), x4
    assert np.abs(exp3(RANDOM[:500]) - np.array([PEER_EXP[peer](w) for w in RANDOM[:500]])).max() <= eps_bound(16)


@pytest.mark.parametrize("peer", PEER_LOG)
def test_log3_agrees_with_each_peer_in_the_middle_of_the_range(peer):
    R = exp3(MIDDLE)
    assert np.abs(log3(R) - np.array([PEER_LOG[peer](r) for r in R])).max() < 1e-11


def worst_log_error_near_pi(log):
    w = HARD[np.linalg.norm(HARD, axis=1) >= np.pi - 1e-4]
    R = exactly_rounded_rotations(w)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rotation_vector_distance(np.array([log(r) for r in R]), w).max()


def test_spatialmath_log_loses_digits_near_pi():
    """trlog takes θ = arccos((tr R - 1)/2), as modern_robotics does, and loses the digits that
    arccos loses near π (see test_modern_robotics_log_loses_digits_near_pi); log3 does not."""
    assert worst_log_error_near_pi(PEER_LOG["spatialmath"]) > 1e-5
    assert worst_log_error_near_pi(log3) <= NEAR_PI_LOG3


def test_pytransform3d_log_loses_digits_near_pi():
    """compact_axis_angle_from_matrix also starts from the arccos of the trace; near π it
    recovers the axis from the symmetric part but keeps the angle's error (~1e-6 at π - 1e-6)."""
    assert worst_log_error_near_pi(PEER_LOG["pytransform3d"]) > 1e-9
    assert worst_log_error_near_pi(log3) <= NEAR_PI_LOG3


def test_transforms3d_exp_of_zero_is_nan():
    """axangle2mat normalises the axis it is given, so the rotation vector 0 (axis 0/0) gives NaN."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert np.isnan(t3d_exp(np.zeros(3))).all()
    assert np.array_equal(exp3(np.zeros(3)), np.eye(3))  # exact: theta = 0 returns I itself


def test_transforms3d_log_loses_small_rotations_about_an_axis_near_a_coordinate_axis():
    """mat2axangle takes as the axis an eigenvector of R whose eigenvalue is within 1e-5 of 1.
    Below θ = 1e-5 all three eigenvalues (1 and cos θ ± i sin θ) are, and for an axis within
    1e-8 of x̂ it takes another one: the answer is off by the whole angle (a 100% error)."""
    axis = np.array([1.0, 1e-8, 0.0]) / np.hypot(1.0, 1e-8)
    w = np.array([1e-6, 1e-8, 1e-12])[:, None] * axis
    R = exactly_rounded_rotations(w)
    for r, v in zip(R, w, strict=True):
        theta = np.linalg.norm(v)
        assert np.abs(t3d_log(r) - v).max() > 0.9 * theta
        # measured: 1.7 eps relative to theta, on 300 exactly rounded rotations by 1e-12 to 1e-5 about random
        # axes and these, both paths, in every environment; x4
        assert np.abs(log3(r) - v).max() <= eps_bound(8, theta)


# --- the functions of chapter 6: Jacobians, distance, slerp, quaternions, ZYX Euler angles ----------

ANGLES_BELOW_2PI = np.concatenate([RANDOM[:2000], 1.9 * RANDOM[2000:3000], HARD])  # |phi| up to 1.9 pi


def test_left_jacobian_agrees_with_pytransform3d():
    J = rb.left_jacobian(ANGLES_BELOW_2PI)
    reference = np.array([pr.left_jacobian_SO3(w) for w in ANGLES_BELOW_2PI])
    assert np.abs(J - reference).max() < 1e-13  # pytransform3d's closed form loses digits for small |phi|


def test_left_jacobian_inverse_agrees_with_pytransform3d():
    inverse = rb.left_jacobian_inverse(ANGLES_BELOW_2PI)
    reference = np.array([pr.left_jacobian_SO3_inv(w) for w in ANGLES_BELOW_2PI])
    scale = np.maximum(1.0, np.abs(reference).max(axis=(1, 2)))  # entries grow like 1/sin(θ/2)
    assert (np.abs(inverse - reference).max(axis=(1, 2)) / scale).max() < 1e-12


def test_the_jacobians_are_inverse_and_transposed():
    J, inverse = rb.left_jacobian(ANGLES_BELOW_2PI), rb.left_jacobian_inverse(ANGLES_BELOW_2PI)
    assert np.abs(J @ inverse - np.eye(3)).max() < 1e-12
    # exact: J_r = J_l(-phi) computes the same products with the signs of [u] flipped (b u_i u_j = b u_j u_i):
    # its entries are those of J_l^T bit for bit, on every machine
    assert np.array_equal(rb.right_jacobian(ANGLES_BELOW_2PI), np.swapaxes(J, 1, 2))
    assert np.array_equal(rb.right_jacobian_inverse(ANGLES_BELOW_2PI), np.swapaxes(inverse, 1, 2))


def test_the_left_jacobian_is_the_derivative_of_the_exponential():
    # [omega_s] = Rdot R^T for R(t) = exp3(phi + t phidot), by central differences
    phi, phidot, h = RANDOM[:200], random_rotation_vectors(200, seed=13), 1e-6
    Rdot = (exp3(phi + h * phidot) - exp3(phi - h * phidot)) / (2 * h)
    omega_s = vee(Rdot @ np.swapaxes(exp3(phi), 1, 2), tol=1e-7)
    assert np.abs(omega_s - np.einsum("nij,nj->ni", rb.left_jacobian(phi), phidot)).max() < 1e-8


def test_rotation_distance_and_slerp_agree_with_scipy():
    R1, R2 = Rotation.random(500, rng=14), Rotation.random(500, rng=15)
    assert np.abs(rb.rotation_distance(R1.as_matrix(), R2.as_matrix()) - (R1.inv() * R2).magnitude()).max() < 1e-14
    for s in (0.0, 0.3, 1.0):
        reference = np.array([Slerp([0, 1], Rotation.concatenate([a, b]))(s).as_matrix() for a, b in zip(R1, R2, strict=True)])
        assert np.abs(rb.slerp(R1.as_matrix(), R2.as_matrix(), s) - reference).max() < 1e-13


def test_quaternions_agree_with_scipy():
    R = Rotation.random(2000, rng=16)
    q = rb.quaternion_from_rotation(R.as_matrix())
    reference = R.as_quat(canonical=True, scalar_first=True)
    # measured: 1.5 eps (q), 3 eps (each rotation) in every environment; x4
    bound = eps_bound(12)
    assert np.abs(q - reference).max() <= bound
    assert np.abs(rb.rotation_from_quaternion(reference) - R.as_matrix()).max() <= bound
    p = Rotation.random(2000, rng=17)
    product = rb.quaternion_product(p.as_quat(scalar_first=True), reference)
    assert np.abs(rb.rotation_from_quaternion(product) - (p * R).as_matrix()).max() <= bound
    assert np.abs(rb.rotation_from_quaternion(rb.quaternion_conjugate(reference)) - R.inv().as_matrix()).max() <= bound


def test_the_quaternion_of_a_half_turn_and_its_double_cover():
    half_turns = exp3(np.pi * np.array([[1.0, 0, 0], [0, -1.0, 0], [0.6, 0, -0.8]]))
    q = rb.quaternion_from_rotation(half_turns)
    # measured: 0.5 eps and 2.5e-32 in every environment; x4 (at least)
    assert np.abs(q - Rotation.from_matrix(half_turns).as_quat(canonical=True, scalar_first=True)).max() <= eps_bound(2)
    assert np.abs(rb.rotation_from_quaternion(-q) - half_turns).max() <= eps_bound(2)


def test_zyx_euler_angles_agree_with_scipy():
    R = Rotation.random(2000, rng=18)
    angles = R.as_euler("ZYX")
    assert np.abs(rb.euler_zyx_from_rotation(R.as_matrix()) - angles).max() < 1e-12
    assert np.abs(rb.rotation_from_euler_zyx(angles) - R.as_matrix()).max() <= eps_bound(21)  # measured 5.25 eps, x4


def test_zyx_rate_maps_give_the_angular_velocity():
    # omega_s from Rdot R^T, by central differences along angles + t rates, against E_s rates (and E_b)
    angles, rates, h = np.random.default_rng(19).uniform(-1.5, 1.5, (200, 3)), np.random.default_rng(20).normal(size=(200, 3)), 1e-6
    R = rb.rotation_from_euler_zyx(angles)
    Rdot = (rb.rotation_from_euler_zyx(angles + h * rates) - rb.rotation_from_euler_zyx(angles - h * rates)) / (2 * h)
    omega_s, omega_b = vee(Rdot @ np.swapaxes(R, 1, 2), tol=1e-7), vee(np.swapaxes(R, 1, 2) @ Rdot, tol=1e-7)
    assert np.abs(omega_s - np.einsum("nij,nj->ni", rb.euler_zyx_rate_map(angles), rates)).max() < 1e-8
    assert np.abs(omega_b - np.einsum("nij,nj->ni", rb.euler_zyx_rate_map(angles, frame="b"), rates)).max() < 1e-8

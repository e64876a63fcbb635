"""Unit tests of rigidbody: known values, hard inputs (theta near 0 and pi, coordinate axes,
noise, traces just outside [-1, 3]), batch shapes, angular velocity and the matrix series.

Bounds are error bounds in units of eps (tests/support/floating.py): "measured" ones are the worst over
the environments of tests/fp_environments.py, times at least 4; "analysis" ones count the roundings,
times at least 2. An exact comparison is either between two computations that run the same
floating-point operations in this process (so they agree on every machine), or of a result that
every rounding leaves exact (the comment says why)."""

import itertools

import numpy as np
import pytest
import scipy.linalg

from rigidbody import (
    axis_angle,
    body_angular_velocity,
    exp3,
    expm_series,
    is_rotation,
    log3,
    rot,
    skew,
    spatial_angular_velocity,
    vee,
)
from rigidbody._batch import _half_angle_terms
from rigidbody._validate import unit_axes
from tests.support.floating import EPS, eps_bound
from tests.support.rigidbody_reference import hard_rotation_vectors, random_rotation_vectors, rotation_vector_distance

E = np.eye(3)
SMALL_ANGLES = (1e-300, 1e-12, 1e-8, 1e-4)
NEAR_PI = (np.pi - 1e-4, np.pi - 1e-6, np.pi - 1e-8, np.pi - 1e-10, np.pi - 1e-12)
#: How far past pi the norm of a log3 result may be: measured 2 eps (at |w| = pi, test_rigidbody_properties), x4.
PAST_PI = eps_bound(8)


def rot_z(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# --- skew and vee -------------------------------------------------------------------------

def test_skew_of_basis_vectors_are_the_generators():
    assert np.array_equal(skew([1, 0, 0]), [[0, 0, 0], [0, 0, -1], [0, 1, 0]])
    assert np.array_equal(skew([0, 1, 0]), [[0, 0, 1], [0, 0, 0], [-1, 0, 0]])
    assert np.array_equal(skew([0, 0, 1]), [[0, -1, 0], [1, 0, 0], [0, 0, 0]])


@pytest.mark.parametrize("batch", [(), (0,), (5,), (2, 3), (0, 4)])
def test_skew_and_vee_keep_batch_shapes(batch):
    w = np.random.default_rng(1).normal(size=(*batch, 3))
    W = skew(w)
    assert W.shape == (*batch, 3, 3)
    assert np.array_equal(vee(W), w)  # exact: (w - (-w))/2 = w in any rounding


def test_vee_uses_the_skew_part_within_tolerance():
    W = skew([1.0, 2.0, 3.0]) + 1e-12 * np.ones((3, 3))
    # analysis: entries up to 3 rounded when 1e-12 is added (u 3 each), then their difference (2u 3),
    # halved: (u + u + 2u) 3 / 2 = 3 eps; x2
    assert np.allclose(vee(W), [1.0, 2.0, 3.0], atol=eps_bound(6), rtol=0)


# --- is_rotation --------------------------------------------------------------------------

def test_is_rotation_on_single_matrices():
    assert is_rotation(rot_z(0.3)) is True
    assert is_rotation(np.diag([1.0, -1.0, -1.0])) is True
    assert is_rotation(np.diag([1.0, 1.0, -1.0])) is False  # a reflection
    assert is_rotation(2 * E) is False
    assert is_rotation(rot_z(0.3) + 1e-10) is True
    assert is_rotation(rot_z(0.3) + 1e-10, tol=1e-12) is False


@pytest.mark.parametrize("batch", [(0,), (4,), (2, 3)])
def test_is_rotation_on_batches(batch):
    w = np.random.default_rng(2).normal(size=(*batch, 3))
    R = exp3(w)
    ok = is_rotation(R)
    assert ok.shape == batch and ok.dtype == bool and ok.all()
    if R.size:
        R[(0,) * len(batch)] *= -1.0
        bad = is_rotation(R)
        assert not bad[(0,) * len(batch)] and bad.sum() == bad.size - 1


def test_is_rotation_measures_the_distance_from_orthogonal():
    """For diag(1, 1, 1.5), max |R^T R - I| = 1.25 and det R - 1 = 0.5: a rotation within 1.3, not within 1.2."""
    R = np.diag([1.0, 1.0, 1.5])
    assert is_rotation(R, tol=1.3) is True and is_rotation(R, tol=1.2) is False
    assert is_rotation(R[None], tol=1.3)[0] and not is_rotation(R[None], tol=1.2)[0]


# --- exp3, rot, axis_angle ----------------------------------------------------------------

@pytest.mark.parametrize("theta", [0.0, 0.1, np.pi / 2, 2.0, np.pi, 4.0, -1.0, 100.0])
def test_rotation_about_z_matches_the_closed_form(theta):
    assert np.allclose(exp3([0.0, 0.0, theta]), rot_z(theta), atol=1e-14, rtol=0)
    assert np.allclose(rot([0, 0, 3], theta), rot_z(theta), atol=1e-14, rtol=0)


#: Half turns about the coordinate axes: (pi e_i, the diagonal matrix 2 e_i e_i^T - I).
HALF_TURNS = [(np.pi * E[i], 2 * np.outer(E[i], E[i]) - E) for i in range(3)]


@pytest.mark.parametrize("w, R", HALF_TURNS)
def test_coordinate_axes_at_pi_are_exact_diagonals(w, R):
    """exp3 of fl(pi) e_i is Rodrigues' formula at fl(pi) < pi: +-sin(fl(pi)) = 1.2e-16 off the diagonal."""
    # analysis: off the diagonal 2 cos(θ/2) sin(θ/2) = sin θ to relative rounding (1e-32 absolute); on it
    # +-sin^2(θ/2), with sin(θ/2) = 1 - 1e-33 within an ulp of 1 (eps/2): within eps of +-1; x2
    assert np.abs(exp3(w) - R).max() <= abs(np.sin(np.pi)) + eps_bound(2)


@pytest.mark.parametrize("theta", SMALL_ANGLES)
def test_small_angles_keep_their_first_order_term(theta):
    axis = np.array([0.36, -0.48, 0.8])
    R = exp3(theta * axis)
    W = skew(theta * axis)
    third_order = theta**3 / 6
    # measured: at most 2.5 eps past theta^3/6 (and 1.9 eps relative on sin(theta) axis) over 8000 random
    # axes and angles from 1e-300 to 1e-3, both paths, in every environment; x4
    assert np.abs(R - (E + W + 0.5 * W @ W)).max() <= third_order + eps_bound(10)
    assert np.allclose(vee((R - R.T) / 2), np.sin(theta) * axis, rtol=eps_bound(8), atol=0)


def test_exp3_of_zero_is_the_identity_exactly():
    assert np.array_equal(exp3(np.zeros(3)), E)  # exact: theta = 0 returns I itself


def test_exp3_of_huge_vectors_reduces_the_angle():
    """Past |w| ~ 1e154, |w|^2 overflows; the angle is reduced modulo 4 pi instead of giving NaN."""
    R = exp3([1e200, 0.0, 0.0])
    # analysis: cos^2 - sin^2 and 2 cos sin of 5e199 (reduced exactly by libm, each within an ulp: eps)
    # err by 2 eps + 2u = 3 eps, np.cos(1e200) by eps: 4 eps; x2
    assert np.allclose(R, [[1, 0, 0], [0, np.cos(1e200), -np.sin(1e200)], [0, np.sin(1e200), np.cos(1e200)]],
                       atol=eps_bound(8), rtol=0)
    assert is_rotation(exp3([3e300, -3e300, 1e300]))


def test_exp3_of_a_tiny_vector_below_underflow_is_first_order():
    R = exp3([0.0, 0.0, 1e-170])
    # exact: theta = 1e-170 exactly, sin(theta/2) = theta/2 and cos(theta/2) = 1 (any faithful libm: they
    # are within 1e-341 of those), and the rest is halving and doubling
    assert R[1, 0] == 1e-170 and R[0, 1] == -1e-170 and R[0, 0] == 1.0


def test_the_batch_half_angle_terms_have_the_right_limits_and_values():
    theta = np.array([0.0, 1e-10, 0.5, np.pi, 3 * np.pi])
    sin_half_over_theta, cos_half = _half_angle_terms(theta)
    # exact: tan(tau) = tau for tau <= 2.5e-11 (it is within 1e-21 relative), 1 + tau^2 rounds to 1, tau = theta/4
    assert np.array_equal(sin_half_over_theta[:2], [0.5, 0.5]) and np.array_equal(cos_half[:2], [1.0, 1.0])
    # measured: 0.51 eps relative and 0.5 eps, in every environment; x4 (at least)
    assert np.allclose(sin_half_over_theta[2:], np.sin(theta[2:] / 2) / theta[2:], rtol=eps_bound(4), atol=0)
    assert np.allclose(cos_half[2:], np.cos(theta[2:] / 2), rtol=0, atol=eps_bound(2))
    assert np.array_equal(theta, [0.0, 1e-10, 0.5, np.pi, 3 * np.pi])  # left unchanged


@pytest.mark.parametrize("batch", [(), (0,), (7,), (2, 3), (3, 0, 2)])
def test_exp3_and_log3_keep_batch_shapes(batch):
    w = random_rotation_vectors(int(np.prod(batch)), seed=4).reshape((*batch, 3))
    R = exp3(w)
    assert R.shape == (*batch, 3, 3)
    assert log3(R).shape == (*batch, 3)
    assert np.allclose(log3(R), w, atol=1e-13, rtol=0)


def test_exp3_and_log3_of_a_batch_do_not_depend_on_the_block_an_item_is_in():
    """Bit for bit: each item of a batch of several blocks is what the batch path gives it alone (the
    same elementwise numpy operations in this process, so on every machine)."""
    w = np.concatenate([hard_rotation_vectors(), random_rotation_vectors(20_000, seed=5)])
    R = exp3(w)
    w_back = log3(R)
    for i in (0, 17, 8191, 8192, 16385, len(w) - 1):
        assert np.array_equal(R[i], exp3(w[i : i + 1])[0])
        assert np.array_equal(w_back[i], log3(R[i : i + 1])[0])


def test_exp3_accepts_non_contiguous_input():
    w = random_rotation_vectors(10, seed=6)
    assert np.array_equal(exp3(w.T.copy().T[::2]), exp3(w[::2]))  # the same batch path on the same values


@pytest.mark.parametrize("view", [lambda M: M.T.copy().T, lambda M: np.asfortranarray(M), lambda M: np.repeat(M, 2, axis=1)[:, ::2]])
def test_one_matrix_as_a_strided_view_gives_the_same_results(view):
    """The one-item path reads a C-contiguous matrix straight from its buffer; views go another way, to the
    same Python float operations: bit for bit on every machine."""
    R = exp3([0.3, -0.2, 0.9])
    assert not view(R).flags.c_contiguous
    assert np.array_equal(log3(view(R)), log3(R))
    assert is_rotation(view(R)) and np.array_equal(vee(view(skew([1.0, 2.0, 3.0]))), [1.0, 2.0, 3.0])



def test_rot_normalizes_and_broadcasts():
    axes = np.array([[0.0, 0.0, 2.0], [0.0, 0.0, 1e-200], [0.0, 0.0, 1e300]])
    # measured: 1 eps and 0.5 eps in every environment; x4
    assert np.allclose(rot(axes, np.pi / 2), np.broadcast_to(rot_z(np.pi / 2), (3, 3, 3)), atol=eps_bound(4), rtol=0)
    thetas = np.array([0.0, 1.0, 2.0])
    assert np.allclose(rot([0, 0, 1], thetas), [rot_z(t) for t in thetas], atol=eps_bound(4), rtol=0)


def test_unit_axis_handles_extreme_magnitudes():
    assert np.array_equal(unit_axes([0.0, 3e-320, 0.0]), [0.0, 1.0, 0.0])  # exact: x / |x| = 1 for one nonzero x
    # measured: 0.71 eps relative (one ulp of 2^-0.5) in every environment; x4
    assert np.allclose(unit_axes([1e308, 1e308, 0.0]), [2**-0.5, 2**-0.5, 0.0], rtol=eps_bound(3), atol=0)


def test_axis_angle_splits_and_reproduces_exp3():
    w = np.concatenate([hard_rotation_vectors(), [[0.0, 0.0, 0.0]]])
    omega_hat, theta = axis_angle(w)
    # analysis: theta by two hypots (2u), a division (u), the norm here (3-term sum of squares, sqrt: 1.5u + u):
    # 5.5u < 3 eps; x2
    assert np.allclose(np.linalg.norm(omega_hat, axis=1), 1.0, rtol=eps_bound(6), atol=0)
    assert np.allclose(omega_hat * theta[:, None], w, atol=eps_bound(4), rtol=0)  # measured 1 eps everywhere, x4
    assert np.array_equal(omega_hat[-1], [1.0, 0.0, 0.0]) and theta[-1] == 0.0  # exact: theta = 0 is a branch
    assert np.allclose(rot(omega_hat, theta), exp3(w), atol=eps_bound(10), rtol=0)  # measured 2.5 eps, x4


# --- log3 ---------------------------------------------------------------------------------

@pytest.mark.parametrize("theta", (*SMALL_ANGLES, 0.5, np.pi / 2, 2.0, *NEAR_PI))
@pytest.mark.parametrize("axis", [[1, 0, 0], [0, -1, 0], [0, 0, 1], [0.36, -0.48, 0.8], [1, 1e-8, 0]])
def test_log3_recovers_the_rotation_vector(theta, axis):
    w = theta * unit_axes(axis)
    assert np.abs(log3(exp3(w)) - w).max() <= eps_bound(8)  # measured 2 eps in every environment, x4


@pytest.mark.parametrize("axis", [[1, 0, 0], [0, 1, 0], [0, 0, -1], [0.36, -0.48, -0.8]])
def test_log3_at_pi_returns_either_sign(axis):
    w = np.pi * unit_axes(axis)
    out = log3(exp3(w))
    # measured: 2 eps and 2 eps in every environment; x4
    assert np.linalg.norm(out) == pytest.approx(np.pi, abs=eps_bound(8))
    assert min(np.abs(out - w).max(), np.abs(out + w).max()) <= eps_bound(8)


@pytest.mark.parametrize("w, R", HALF_TURNS)
def test_log3_at_pi_of_the_exact_diagonals(w, R):
    # exact: tr R - 1 = -2, atan2(0, -2) = fl(pi) (C99), the column (2, 0, 0): halving and doubling
    assert np.array_equal(np.abs(log3(R)), w)


def test_log3_with_traces_rounded_outside_the_interval():
    ulp = EPS
    above = np.diag([1.0 + ulp, 1.0 + ulp, 1.0])  # tr R = 3 + 4.4e-16 > 3, exactly
    # exact: the skew part is 0, so theta = atan2(0, t > 0) = 0 (C99)
    assert np.trace(above) > 3 and np.array_equal(log3(above), np.zeros(3))
    below = np.diag([1.0, -1.0 - ulp, -1.0 - ulp])  # tr R < -1
    assert np.trace(below) < -1
    # analysis: tr R - 1, atan2(0, t < 0) = fl(pi) and the column (2, 0, 0) are exact; at most the
    # rounding of theta/|K_j| times K_j (2u pi); x2
    assert np.allclose(np.abs(log3(below)), [np.pi, 0.0, 0.0], atol=eps_bound(2, np.pi), rtol=0)
    # (tr R - 1)/2 rounds to -1 exactly: the diagonal is (c^2 - s^2, c^2 - s^2, c^2 + s^2) with c = 5e-10 and
    # s = sin(theta/2) = 1 - 1e-19, which rounds to 1 (a correctly rounded sin does: it is 1e-3 of an ulp from 1)
    near_pi = exp3([0.0, 0.0, np.pi - 1e-9])
    assert (np.trace(near_pi) - 1) / 2 == -1.0
    # analysis: theta = atan2(|v|, -1) within an ulp of pi (2 eps), the axis' two roundings (u pi each,
    # pi eps): 5.2 eps; x2
    assert np.abs(log3(near_pi) - [0.0, 0.0, np.pi - 1e-9]).max() <= eps_bound(11)


@pytest.mark.parametrize("theta", (0.0, *SMALL_ANGLES, 1.0, 2.5, *NEAR_PI, np.pi))
def test_log3_of_noisy_rotations_is_finite_and_close(theta):
    """With 1e-10 noise on R, log3 is within ~1e-10 of the clean answer (near pi: of one of its
    two representatives, since noise of 1e-10 cannot fix the sign of an angle within 1e-10 of pi)."""
    rng = np.random.default_rng(7)
    axes = rng.normal(size=(50, 3))
    w = theta * axes / np.linalg.norm(axes, axis=1, keepdims=True)
    noisy = exp3(w) + 1e-10 * rng.uniform(-1, 1, size=(50, 3, 3))
    out = log3(noisy)
    assert np.isfinite(out).all()
    assert rotation_vector_distance(out, w).max() < 1e-9


def test_log3_never_returns_nan_on_hard_inputs():
    w = hard_rotation_vectors()
    assert np.isfinite(log3(exp3(w))).all()
    assert np.isfinite(log3(exp3(w), check=False)).all()


def test_log3_angle_never_exceeds_pi():
    w = random_rotation_vectors(2000, seed=8) * 3.0  # angles up to 3 pi
    out = log3(exp3(w))
    assert np.linalg.norm(out, axis=1).max() <= np.pi + PAST_PI
    assert np.allclose(exp3(out), exp3(w), atol=1e-14, rtol=0)  # 45 eps: measured 4 eps in every environment, x11


def test_log3_check_false_gives_the_same_answer_on_rotations():
    R = exp3(np.concatenate([hard_rotation_vectors(), random_rotation_vectors(100, seed=9)]))
    assert np.array_equal(log3(R, check=False), log3(R))  # the same kernel in this process; check only adds the test


def test_log3_tolerance_is_adjustable():
    R = exp3([0.1, 0.2, 0.3]) + 1e-4
    assert np.isfinite(log3(R, tol=1e-3)).all()


# --- log3 of rotations that exp3 did not make ----------------------------------------------
# Every rotation has a logarithm (Euler's theorem, chapter 1), however it was built. These are built
# with numpy alone, without the library: the rounding of another computation, and skew parts that
# are not those of an exponential.

def elementary_rotations(k, angles):
    """Rot(e_k, angle) for each angle, from its matrix (the book's eq-rot-axes), not from rigidbody."""
    c, s = np.cos(angles), np.sin(angles)
    i, j = (k + 1) % 3, (k + 2) % 3
    R = np.zeros((len(angles), 3, 3))
    R[:, k, k] = 1.0
    R[:, i, i], R[:, j, j], R[:, j, i], R[:, i, j] = c, c, s, -s
    return R


def rotations_by_qr(rng, count):
    """The orthogonal factors of QR decompositions of random matrices, signs fixed so that det = 1."""
    Q, upper = np.linalg.qr(rng.normal(size=(count, 3, 3)))
    Q = Q * np.sign(np.diagonal(upper, axis1=1, axis2=2))[:, None, :]
    Q[np.linalg.det(Q) < 0, :, 0] *= -1
    return Q


def euler_products(rng, count):
    """Rot(z, a) Rot(y, b) Rot(x, c) for random angles: every rotation has this form (chapter 1)."""
    a, b, c = rng.uniform(-np.pi, np.pi, size=(3, count))
    return elementary_rotations(2, a) @ elementary_rotations(1, b) @ elementary_rotations(0, c)


def near_half_turns(rng, count, gap=1e-10):
    """Q Rot(x, pi - gap) Q^T: turns by pi - gap about the first column of a random Q, and those
    rotation vectors."""
    Q = rotations_by_qr(rng, count)
    R = Q @ elementary_rotations(0, np.full(count, np.pi - gap)) @ np.swapaxes(Q, 1, 2)
    return R, (np.pi - gap) * Q[:, :, 0]


def scipy_random_rotations(count, seed):
    import scipy.spatial.transform

    return scipy.spatial.transform.Rotation.random(count, random_state=seed).as_matrix()


BUILT = {
    "QR": lambda: rotations_by_qr(np.random.default_rng(21), 300),
    "Euler products": lambda: euler_products(np.random.default_rng(22), 300),
    "near-pi products": lambda: near_half_turns(np.random.default_rng(23), 300)[0],
    "scipy's random": lambda: scipy_random_rotations(300, 24),
}
ONE_AT_A_TIME = {"batch": log3, "one-item": lambda R: np.array([log3(item) for item in R])}


@pytest.mark.parametrize("path", ONE_AT_A_TIME)
@pytest.mark.parametrize("built", BUILT)
def test_exp3_of_log3_gives_back_rotations_built_without_exp3(built, path):
    R = BUILT[built]()
    # rotations to within rounding: measured max |R^T R - I| 11 eps (near-pi products: three products, in the
    # default and libm-sse2 environments; QR 3.75, scipy's 4, Euler products 2), x4
    assert np.abs(R.swapaxes(1, 2) @ R - E).max() <= eps_bound(44) and (np.linalg.det(R) > 0).all()
    w = ONE_AT_A_TIME[path](R)
    assert np.linalg.norm(w, axis=1).max() <= np.pi + PAST_PI
    assert np.abs(exp3(w) - R).max() <= eps_bound(24)  # measured 6 eps (near-pi products, openblas-sandybridge), x4


@pytest.mark.parametrize("built", BUILT)
def test_log3_agrees_with_scipy_on_rotations_built_without_exp3(built):
    import scipy.spatial.transform

    R = BUILT[built]()
    by_scipy = scipy.spatial.transform.Rotation.from_matrix(R).as_rotvec()
    # measured 5 eps (QR) in every environment, x4
    assert rotation_vector_distance(log3(R), by_scipy).max() <= eps_bound(20)


def test_log3_finds_the_axis_and_angle_of_conjugated_near_half_turns():
    R, w = near_half_turns(np.random.default_rng(25), 300)
    assert rotation_vector_distance(log3(R), w).max() <= eps_bound(32)  # measured 8 eps in every environment, x4


# --- angular velocity ---------------------------------------------------------------------

A_RATE, B_RATE = np.array([0.3, -0.2, 0.9]), np.array([1.1, 0.4, -0.5])


def trajectory(t):
    """R(t) = exp([a] t) exp([b] t): [omega_s] = [a] + [exp([a] t) b], omega_b = exp(-[b] t) a + b."""
    t = np.asarray(t, dtype=float)[..., None]
    return exp3(A_RATE * t) @ exp3(B_RATE * t)


def central_difference(t, h=1e-5):
    return (trajectory(t + h) - trajectory(t - h)) / (2 * h)


@pytest.mark.parametrize("t", [0.0, 0.7, 2.0])
def test_spatial_and_body_angular_velocity_against_finite_differences(t):
    R, Rdot = trajectory(t), central_difference(t)
    omega_s = A_RATE + exp3(A_RATE * t) @ B_RATE
    omega_b = exp3(-B_RATE * t) @ A_RATE + B_RATE
    assert np.allclose(spatial_angular_velocity(R, Rdot), omega_s, atol=1e-8, rtol=0)
    assert np.allclose(body_angular_velocity(R, Rdot), omega_b, atol=1e-8, rtol=0)


def test_angular_velocities_on_a_batch_are_related_by_R():
    t = np.linspace(0.0, 3.0, 12).reshape(3, 4)
    R, Rdot = trajectory(t), central_difference(t)
    omega_s, omega_b = spatial_angular_velocity(R, Rdot), body_angular_velocity(R, Rdot)
    assert omega_s.shape == omega_b.shape == (3, 4, 3)
    assert np.allclose(np.einsum("...ij,...j->...i", R, omega_b), omega_s, atol=1e-12)
    assert spatial_angular_velocity(np.zeros((0, 3, 3)), np.zeros((0, 3, 3))).shape == (0, 3)


# --- the matrix series --------------------------------------------------------------------

def test_expm_series_converges_to_exp3_for_skew_matrices():
    rounding = eps_bound(18)  # of the converged series against exp3: measured 4.5 eps in every environment, x4
    for w in hard_rotation_vectors()[::7]:
        errors = [np.abs(expm_series(skew(w), n) - exp3(w)).max() for n in (5, 10, 20, 30)]
        assert errors[-1] <= rounding
        assert all(b <= a + rounding for a, b in itertools.pairwise(errors))  # converged sums differ by rounding


def test_expm_series_converges_to_scipy_expm_for_a_general_matrix():
    A = np.random.default_rng(10).normal(size=(4, 4)) / 2
    assert np.allclose(expm_series(A, 40), scipy.linalg.expm(A), atol=1e-13, rtol=1e-13)
    batch = np.stack([A, 2 * A])
    assert np.allclose(expm_series(batch, 60), scipy.linalg.expm(batch), rtol=1e-12)


def test_expm_series_first_terms():
    A = np.array([[1.0, 2.0], [3.0, 4.0]])
    # exact: I A / 1 sums products by 0 and 1 (exact in any order), and I + A is the same rounding on both sides
    assert np.array_equal(expm_series(A, 1), np.eye(2))
    assert np.array_equal(expm_series(A, 2), np.eye(2) + A)
    assert np.allclose(expm_series(A, 3), np.eye(2) + A + A @ A / 2)


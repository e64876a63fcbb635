"""The two paths of every rigidbody function held to each other: the one-item path (``rigidbody.formulas``,
Python floats, taken by a call with one vector or one matrix) and the batch path (``_batch.py``,
taken by a call with a batch, here a batch of one) agree on the hard cases and on random inputs
(hypothesis, derandomized), and raise the same errors.

The paths compute the same formula in a different order (and the batch one with tan(θ/4) in
place of sin and cos), so they agree to a few units in the last place, not bit for bit: within
``ULPS`` eps times the result's scale (tests/support/floating.py), a bound measured as the worst over the hard
cases, the random ones and 3000 examples of each hypothesis strategy in every environment of
tests/fp_environments.py, times at least 4. A new library function gets a line in ``PATHS``.

The written-out common call and the general one-item path (the end of this file) compute the same
Python float operations in the same process, so they are compared bit for bit: that holds on every
machine, whatever its rounding."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import rigidbody as rb
from rigidbody import formulas
from tests.support.floating import EPS, eps_bound
from tests.support.rigidbody_reference import (
    HARD_ANGLES,
    HARD_AXES,
    hard_rotation_vectors,
    random_rotation_vectors,
    rotation_vector_distance,
)

#: measured at most 3 eps times the scale (slerp in openblas-sandybridge; exp3, rot and rotation_from_quaternion
#: 2.5), x4
ULPS = 12
HARD = hard_rotation_vectors()
HARD_R = rb.exp3(HARD)
deterministic = settings(max_examples=300, derandomize=True, database=None, deadline=None)


def as_batch_of_one(*args):
    return tuple(np.asarray(a, dtype=float)[None] for a in args)


def agree_within_scale(one, batch, scale, ulps=ULPS):
    """|one - batch| <= ulps eps scale in every entry (scale broadcasts: the size of what is compared)."""
    return bool(np.all(np.abs(np.asarray(one, dtype=float) - batch) <= ulps * EPS * scale))


def exp3_paths_agree(w):
    """Entries of R are O(1), and the error of θ = |w| grows with θ; for small θ the skew part
    sin θ ω̂ must also agree relative to θ."""
    one, (batch,) = rb.exp3(w), rb.exp3(w[None])
    theta = math.hypot(*w)
    skew_one, skew_batch = rb.vee((one - one.T) / 2, tol=1.0), rb.vee((batch - batch.T) / 2, tol=1.0)
    return agree_within_scale(one, batch, max(1.0, theta)) and agree_within_scale(skew_one, skew_batch, max(theta, 1e-300))


def log3_paths_agree(R):
    """The results agree relative to θ, up to the sign that θ = π leaves open."""
    one, (batch,) = rb.log3(R), rb.log3(R[None])
    theta = np.linalg.norm(batch)
    return rotation_vector_distance(one, batch) <= ULPS * EPS * max(theta, 1e-290)


def vector_paths_agree(function):
    def agree(*args):
        one, batch = function(*args), function(*as_batch_of_one(*args))[0]
        return agree_within_scale(one, batch, max(1.0, np.abs(batch).max()))
    return agree


def jacobian_inverse_paths_agree(function):
    """As vector_paths_agree, with the scale times θ / (2 |sin(θ/2)|): near 2π the coefficient
    C = 1 - (θ/2) cot(θ/2) has a derivative of order θ / sin²(θ/2), so one unit in the last place
    of θ (the paths compute |φ| in different orders) moves the result by that factor."""
    def agree(phi):
        one, batch = function(phi), function(np.asarray(phi)[None])[0]
        theta = math.hypot(*phi)
        condition = theta / (2 * abs(math.sin(theta / 2))) if theta > 0 else 1.0
        return agree_within_scale(one, batch, max(1.0, np.abs(batch).max()) * condition)
    return agree


def rotation_paths_agree(R, tol=1e-9):
    """The same answer, unless max |R^T R - I| or |det R - 1| is within rounding of tol (hypothesis finds
    such R), where each path rounds it to its own side."""
    if rb.is_rotation(R, tol) == rb.is_rotation(R[None], tol)[0]:
        return True
    r = tuple(np.asarray(R, dtype=float).ravel())
    defects = np.array([formulas.orthogonality_error(r), abs(formulas.det(r) - 1)])
    # analysis: each path rounds a defect (a few rounded operations on entries of size 1) within 3 eps, so the
    # two differ by 6 eps at most; x2
    return bool(np.any(np.abs(defects - tol) <= eps_bound(12)))


def axis_angle_paths_agree(w):
    (axis_one, theta_one), (axis_batch, theta_batch) = rb.axis_angle(w), rb.axis_angle(w[None])
    return agree_within_scale(axis_one, axis_batch[0], 1.0) and agree_within_scale(theta_one, theta_batch[0], theta_batch[0])


def rot_paths_agree(axis, theta):
    one, batch = rb.rot(axis, theta), rb.rot(np.asarray(axis)[None], theta)[0]
    return agree_within_scale(one, batch, max(1.0, abs(theta)))


def tangent(R, v):
    """Ṙ = [v] R, the derivative of a rotation R(t) with ω_s = v."""
    return rb.skew(v) @ R


TANGENT_CASES = [(R, tangent(R, w)) for R, w in zip(HARD_R, HARD[::-1], strict=True)]

#: Rates for the update rules: the hard vectors scaled to at most 3 rad/s, so that a step of 0.01 s
#: turns by at most 0.03 rad (a step that overflows is an error on both paths, tested elsewhere).
RATES = [w * (3.0 / max(3.0, float(np.linalg.norm(w)))) for w in HARD[::-1]]
RATE_CASES = [(R, w) for R, w in zip(HARD_R, RATES, strict=True)]
#: Matrices that drifted off SO(3): each hard rotation after one Euler step of 0.1 s, and perturbed.
DRIFTED = [R @ (np.eye(3) + 0.1 * rb.skew(w)) for R, w in RATE_CASES] + [R + 1e-3 * np.cos(np.arange(9.0)).reshape(3, 3)
                                                                         for R in HARD_R]


#: The one-item path finds the nearest rotation by Newton's iteration, the batch path by LAPACK's
#: SVD: two algorithms, which agree to a few tens of units in the last place, not to ULPS. The bound
#: for each re-orthonormalisation, in eps (entries of size 1): measured at most 17 (svd: integrate;
#: orthonormalize 10.8), 4 (None: three steps of integrate) and 2 (qr) in every environment, x4.
POLAR_ULPS = {None: 16, "svd": 72, "qr": 12}


def integrate_paths_agree(R0, w):
    """Every rule and re-orthonormalisation over three samples (w, w/2, -w), one trajectory and a batch of one."""
    samples = np.stack([w, 0.5 * w, -w])
    for rule in ("euler", "exp", "midpoint", "rk4"):
        for method in (None, "svd", "qr"):
            one = rb.integrate(R0, samples, 0.01, rule=rule, reorthonormalize=method)
            batch = rb.integrate(R0[None], samples[None], 0.01, rule=rule, reorthonormalize=method)[0]
            if not agree_within_scale(one, batch, 1.0, POLAR_ULPS[method]):
                return False
    return True


def orthonormalize_paths_agree(M):
    """Newton's iteration (one item) and LAPACK's SVD (a batch) give the same nearest rotation; Gram-Schmidt too."""
    return all(agree_within_scale(rb.orthonormalize(M, method), rb.orthonormalize(M[None], method)[0],
                                  1.0, POLAR_ULPS[method]) for method in ("svd", "qr"))

#: function name -> (agreement test, its arguments on the hard cases)
PATHS = {
    "skew": (vector_paths_agree(rb.skew), [(w,) for w in HARD]),
    "vee": (vector_paths_agree(rb.vee), [(rb.skew(w),) for w in HARD]),
    "is_rotation": (rotation_paths_agree, [(R,) for R in HARD_R] + [(R + 1e-9,) for R in HARD_R]),
    "exp3": (exp3_paths_agree, [(w,) for w in HARD]),
    "rot": (rot_paths_agree, [(axis, angle) for axis in HARD_AXES for angle in (*HARD_ANGLES, -2.0, 40.0)]),
    "axis_angle": (axis_angle_paths_agree, [(w,) for w in HARD]),
    "log3": (log3_paths_agree, [(R,) for R in HARD_R]),
    "spatial_angular_velocity": (vector_paths_agree(rb.spatial_angular_velocity), TANGENT_CASES),
    "body_angular_velocity": (vector_paths_agree(rb.body_angular_velocity), TANGENT_CASES),
    "euler_step": (vector_paths_agree(lambda R, w: rb.euler_step(R, w, 0.01)), RATE_CASES),
    "exp_step": (vector_paths_agree(lambda R, w: rb.exp_step(R, w, 0.01)), RATE_CASES),
    "rk4_step": (vector_paths_agree(lambda R, w: rb.rk4_step(R, w, 0.9 * w, -w, 0.01, frame="space")), RATE_CASES),
    "integrate": (integrate_paths_agree, RATE_CASES),
    "orthonormalize": (orthonormalize_paths_agree, [(M,) for M in DRIFTED]),
    "left_jacobian": (vector_paths_agree(rb.left_jacobian), [(w,) for w in HARD] + [(w,) for w in 1.9 * HARD]),
    "right_jacobian": (vector_paths_agree(rb.right_jacobian), [(w,) for w in HARD] + [(w,) for w in 1.9 * HARD]),
    "left_jacobian_inverse": (jacobian_inverse_paths_agree(rb.left_jacobian_inverse), [(w,) for w in HARD] + [(w,) for w in 1.9 * HARD]),
    "right_jacobian_inverse": (jacobian_inverse_paths_agree(rb.right_jacobian_inverse), [(w,) for w in HARD] + [(w,) for w in 1.9 * HARD]),
    "rotation_distance": (vector_paths_agree(rb.rotation_distance), list(zip(HARD_R, HARD_R[::-1], strict=True))),
    "slerp": (vector_paths_agree(rb.slerp), [(R1, R2, s) for R1, R2 in zip(HARD_R, HARD_R[::-1], strict=True) for s in (0.0, 0.5, 1.0)]),
    "quaternion_from_rotation": (vector_paths_agree(rb.quaternion_from_rotation), [(R,) for R in HARD_R]),
    "rotation_from_quaternion": (vector_paths_agree(rb.rotation_from_quaternion), [(rb.quaternion_from_rotation(R),) for R in HARD_R]),
    "quaternion_product": (vector_paths_agree(rb.quaternion_product),
                           [(rb.quaternion_from_rotation(R1), rb.quaternion_from_rotation(R2)) for R1, R2 in zip(HARD_R, HARD_R[::-1], strict=True)]),
    "quaternion_conjugate": (vector_paths_agree(rb.quaternion_conjugate), [(rb.quaternion_from_rotation(R),) for R in HARD_R]),
    "rotation_from_euler_zyx": (vector_paths_agree(rb.rotation_from_euler_zyx), [(angles,) for angles in HARD]),
    "euler_zyx_from_rotation": (vector_paths_agree(rb.euler_zyx_from_rotation), [(R,) for R in HARD_R]),
    "euler_zyx_rate_map": (vector_paths_agree(rb.euler_zyx_rate_map), [(angles,) for angles in HARD]),
}


def test_every_public_function_with_one_item_path_is_held_to_its_batch_path():
    with_two_paths = set(rb.__all__) - {"expm_series"}  # expm_series has one path for any n x n
    assert set(PATHS) == with_two_paths


@pytest.mark.parametrize("name", PATHS)
def test_the_paths_agree_on_the_hard_cases(name):
    agree, cases = PATHS[name]
    disagreeing = [case for case in cases if not agree(*case)]
    assert not disagreeing, f"{name}: {len(disagreeing)} of {len(cases)} hard cases disagree, e.g. {disagreeing[0]}"


@pytest.mark.parametrize("name", ["exp3", "log3", "axis_angle"])
def test_the_paths_agree_on_random_rotations(name):
    agree, _ = PATHS[name]
    w = np.concatenate([random_rotation_vectors(500, seed=21), 6 * random_rotation_vectors(200, seed=22)])
    items = rb.exp3(w) if name == "log3" else w
    assert all(agree(item) for item in items)


# --- hypothesis: any finite input, of any magnitude -------------------------------------------

magnitudes = st.sampled_from([1e-300, 1e-160, 1e-12, 1e-6, 1.0, np.pi, 1e3, 1e100, 1e300])
components = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)
directions = arrays(np.float64, 3, elements=components).filter(lambda v: np.abs(v).max() > 1e-6)
any_vectors = st.builds(lambda v, m: v * m, directions, magnitudes)
near_pi = st.builds(lambda v, gap: v / np.linalg.norm(v) * (np.pi - gap), directions, st.sampled_from([0.0, 1e-15, 1e-9, 1e-4]))
noise = arrays(np.float64, (3, 3), elements=st.floats(-1e-9, 1e-9))


@deterministic
@given(st.one_of(any_vectors, near_pi))
def test_exp3_skew_and_axis_angle_paths_agree(w):
    assert PATHS["exp3"][0](w) and PATHS["skew"][0](w) and PATHS["axis_angle"][0](w)


@deterministic
@given(st.one_of(any_vectors, near_pi), noise)
def test_log3_is_rotation_and_vee_paths_agree(w, E):
    R = rb.exp3(w)
    assert PATHS["log3"][0](R) and PATHS["log3"][0](R + 1e-3 * E)
    assert PATHS["is_rotation"][0](R) and PATHS["is_rotation"][0](R + E)
    assert PATHS["vee"][0](rb.skew(w) + 0.5 * E)  # within the tolerance 1e-9 of vee


@deterministic
@given(directions, st.one_of(st.floats(-100.0, 100.0), st.sampled_from([0.0, np.pi, -np.pi, 1e-300, 1e10])))
def test_rot_paths_agree(axis, theta):
    assert PATHS["rot"][0](axis, theta)


@deterministic
@given(st.one_of(any_vectors, near_pi), arrays(np.float64, 3, elements=st.floats(-10.0, 10.0)))
def test_angular_velocity_paths_agree(w, v):
    R = rb.exp3(w)
    assert PATHS["spatial_angular_velocity"][0](R, tangent(R, v))
    assert PATHS["body_angular_velocity"][0](R, tangent(R, v))


# --- the same errors on both paths ----------------------------------------------------------

E3 = np.eye(3)
REFLECTION = np.diag([1.0, 1.0, -1.0])
NOT_SKEW = rb.skew([1.0, 2.0, 3.0]) + np.diag([0.5, 0.0, 0.0])

Z3 = np.zeros((3, 3))
V = np.ones(3)

#: (call, a good item, a bad item, the message, and the name that a batch indexes)
BAD_ITEMS = [
    (rb.exp3, V, [1.0, np.nan, 0.0], "w must be finite; got a NaN or infinite entry", None),
    (rb.exp3, V, [1.7e308, 1.7e308, 1.7e308], "w is too large: its norm |w| overflows float64; expected |w| < 1e308", None),
    (rb.skew, V, [np.inf, 0.0, 0.0], "w must be finite; got a NaN or infinite entry", None),
    (rb.axis_angle, V, [0.0, -np.inf, 0.0], "w must be finite; got a NaN or infinite entry", None),
    (lambda a: rb.rot(a, 1.0), V, [0.0, 0.0, 0.0], "axis must be a nonzero vector; got a zero vector, which has no direction", None),
    (lambda a: rb.rot(a, 1.0), V, [0.0, np.nan, 1.0], "axis must be finite; got a NaN or infinite entry", None),
    (rb.vee, Z3, NOT_SKEW, "{name} is not skew-symmetric: |W + W^T|/2 reaches 0.5; expected at most 1e-09", "W"),
    (rb.vee, Z3, np.full((3, 3), np.nan), "W must be finite; got a NaN or infinite entry", None),
    (rb.is_rotation, E3, np.full((3, 3), np.inf), "R must be finite; got a NaN or infinite entry", None),
    (rb.log3, E3, 2 * E3, "{name} is not a rotation matrix: max |R^T R - I| is 3; expected at most 1e-06", "R"),
    (rb.log3, E3, REFLECTION, "{name} is not a rotation matrix: det R is -1 (a reflection); expected det R = +1", "R"),
    (rb.log3, E3, np.full((3, 3), 1e200), "{name} is not a rotation matrix: max |R^T R - I| is inf; expected at most 1e-06", "R"),
    (rb.log3, E3, np.full((3, 3), -np.inf), "R must be finite; got a NaN or infinite entry", None),
    (lambda R: rb.log3(R, check=False), E3, np.full((3, 3), np.nan), "R must be finite; got a NaN or infinite entry", None),
    (lambda R: rb.spatial_angular_velocity(R, Z3), E3, 2 * E3, "{name} is not a rotation matrix: max |R^T R - I| is 3", "R"),
    (lambda R: rb.body_angular_velocity(R, Z3), E3, REFLECTION, "{name} is not a rotation matrix: det R is -1", "R"),
    (lambda Rdot: rb.spatial_angular_velocity(E3, Rdot), Z3, E3,
     "Rdot R^T is not skew-symmetric, so Rdot is not the derivative of a rotation R(t): {name} is not skew-symmetric:"
     " |W + W^T|/2 reaches 1; expected at most 1e-06", "W"),
    (lambda Rdot: rb.body_angular_velocity(E3, Rdot), Z3, 5 * E3, "R^T Rdot is not skew-symmetric, so Rdot is not the"
     " derivative of a rotation R(t): {name} is not skew-symmetric: |W + W^T|/2 reaches 5; expected at most 5e-06", "W"),
    (lambda Rdot: rb.spatial_angular_velocity(E3, Rdot), Z3, np.full((3, 3), np.nan), "Rdot must be finite; got a NaN or infinite entry", None),
]


@pytest.mark.parametrize("call, good, bad, message, name", BAD_ITEMS)
def test_both_paths_raise_the_same_error(call, good, bad, message, name):
    """The bad item alone, and second in a batch after a good one: the same message, naming the
    item in the batch where the message names a matrix."""
    bad = np.asarray(bad, dtype=float)
    with pytest.raises(ValueError) as one:
        call(bad)
    with pytest.raises(ValueError) as batch:
        call(np.stack([good, bad]))
    assert str(one.value).startswith(message.format(name=name))
    assert str(batch.value).startswith(message.format(name=f"{name}[1]"))


# --- the common call, against the general one-item path ---------------------------------------
# A C-contiguous float64 item is read straight from its buffer by the public function the
# dispatcher made (skew, the steps) or, where the common call is written out in one frame
# (``_dispatch.written_out``: vee, the angular velocities, euler_zyx_from_rotation), computed there
# with its fused copy of the formulas; a view that is not C-contiguous takes the general one-item
# path through ``formulas``. The two compute the same Python float operations in the same process:
# they agree bit for bit, on every machine.


def strided(a):
    """The same values as a view that is not C-contiguous, so that the general one-item path reads it."""
    view = np.repeat(np.asarray(a, dtype=float), 2, axis=-1)[..., ::2]
    assert not view.flags.c_contiguous
    return view


def contiguous(a):
    return np.ascontiguousarray(a, dtype=float)


#: (name, call(w, R, Rdot, read)) with ``read`` making each array argument either C-contiguous or strided
COMMON_CALLS = [
    ("skew", lambda w, R, Rdot, read: rb.skew(read(w))),
    ("vee", lambda w, R, Rdot, read: rb.vee(read(rb.skew(w)))),
    ("spatial_angular_velocity", lambda w, R, Rdot, read: rb.spatial_angular_velocity(read(R), read(Rdot))),
    ("body_angular_velocity", lambda w, R, Rdot, read: rb.body_angular_velocity(read(R), read(Rdot))),
    ("euler_zyx_from_rotation", lambda w, R, Rdot, read: rb.euler_zyx_from_rotation(read(R))),
    ("exp_step", lambda w, R, Rdot, read: rb.exp_step(read(R), read(rate(w)), 0.01, frame="space")),
    ("euler_step", lambda w, R, Rdot, read: rb.euler_step(read(R), read(rate(w)), 0.01)),
    ("rk4_step", lambda w, R, Rdot, read: rb.rk4_step(read(R), read(rate(w)), read(rate(w[::-1])), read(rate(w) / 2), 0.01)),
]


def rate(w):
    """w scaled to at most 3 rad/s, as RATES (a rate of any size is the business of the error tests)."""
    w = np.asarray(w, dtype=float)
    norm = math.hypot(*w)
    return w * (3.0 / norm) if norm > 3.0 else w


@deterministic
@given(st.one_of(any_vectors, near_pi), arrays(np.float64, 3, elements=st.floats(-10.0, 10.0)))
def test_the_written_out_common_call_is_the_general_one_item_path_bit_for_bit(w, v):
    R = rb.exp3(w)
    Rdot = tangent(R, v)
    for name, call in COMMON_CALLS:
        assert np.array_equal(call(w, R, Rdot, contiguous), call(w, R, Rdot, strided)), name


@pytest.mark.parametrize("name, call", COMMON_CALLS, ids=[name for name, _ in COMMON_CALLS])
@pytest.mark.parametrize("w, R, Rdot", [
    ([1.0, np.nan, 0.0], E3, Z3),  # not finite
    ([1e308, 1e308, 0.0], 2 * E3, E3),  # a sum overflows; not a rotation
    ([0.0, 0.0, 0.0], REFLECTION, NOT_SKEW),  # det R = -1; not tangent
    ([0.0, 0.0, 0.0], E3 + 1e-7, rb.skew([1.0, 2.0, 3.0]) + 1e-7),  # within the tolerances, not within the quick tests
    ([0.0, 0.0, 0.0], np.full((3, 3), np.inf), np.full((3, 3), np.nan)),
], ids=["nan", "overflow", "reflection", "near", "inf"])
def test_the_written_out_common_call_fails_and_passes_as_the_general_path(name, call, w, R, Rdot):
    """Where the quick tests of the written-out call fail, the general path decides: the same
    result or the same error for a C-contiguous item as for a strided one."""
    def outcome(read):
        try:
            return call(np.array(w), R, Rdot, read)
        except ValueError as error:
            return str(error)
    fast, general = outcome(contiguous), outcome(strided)
    assert type(fast) is type(general)
    assert fast == general if isinstance(fast, str) else np.array_equal(fast, general, equal_nan=True)

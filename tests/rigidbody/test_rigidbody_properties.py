"""Property tests (hypothesis, derandomized so every run is the same) of the rigidbody identities.

Bounds are error bounds in units of eps (tests/support/floating.py), measured as the worst over 3000 examples
of each strategy in every environment of tests/fp_environments.py (the examples change when a test's
code does), times at least 4. The exact comparisons compare computations that run the same
floating-point operations in this process, or that involve no rounding at all (negation, halving 2w)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from rigidbody import exp3, is_rotation, log3, skew, vee
from tests.support.floating import eps_bound
from tests.support.rigidbody_reference import HARD_ANGLES, HARD_AXES, rotation_vector_distance

deterministic = settings(max_examples=150, derandomize=True, database=None, deadline=None)

components = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
vectors = arrays(np.float64, 3, elements=components)
axes = st.one_of(
    st.sampled_from(list(HARD_AXES)),
    vectors.filter(lambda v: np.linalg.norm(v) > 1e-3),
).map(lambda v: v / np.linalg.norm(v))
principal_angles = st.one_of(st.sampled_from(HARD_ANGLES), st.floats(0.0, np.pi))
rotation_vectors = st.builds(lambda axis, angle: axis * angle, axes, principal_angles)
noise = arrays(np.float64, (3, 3), elements=st.floats(-1e-10, 1e-10))


@deterministic
@given(vectors, vectors)
def test_skew_is_the_cross_product(w, v):
    assert np.allclose(skew(w) @ v, np.cross(w, v), atol=1e-12, rtol=0)  # 4500 eps: measured 128 eps, x35


@deterministic
@given(vectors)
def test_vee_inverts_skew_and_skew_is_antisymmetric(w):
    W = skew(w)
    assert np.array_equal(W, -W.T)  # exact: skew only copies and negates
    assert np.array_equal(vee(W), w)  # exact: (w - (-w))/2 = w


@deterministic
@given(rotation_vectors, vectors)
def test_conjugating_a_skew_matrix_rotates_its_vector(w, v):
    R = exp3(w)
    assert np.allclose(R @ skew(v) @ R.T, skew(R @ v), atol=1e-13, rtol=0)  # 450 eps: measured 24 eps, x19


@deterministic
@given(vectors)
def test_exp3_is_a_rotation_with_axis_w(w):
    R = exp3(w)
    assert is_rotation(R, tol=1e-14)  # 45 eps: measured 5 eps on R^T R - I and 7 eps on det R, x6
    assert np.allclose(R @ w, w, atol=1e-13, rtol=0)  # 450 eps: measured 24 eps, x19


@deterministic
@given(rotation_vectors)
def test_log3_inverts_exp3(w):
    """For |w| <= pi, log3(exp3(w)) = w; within ~1e-15 of |w| = pi, also -w is right."""
    out = log3(exp3(w))
    assert np.linalg.norm(out) <= np.pi + eps_bound(8)  # measured 2 eps past pi (at |w| = pi), x4
    assert rotation_vector_distance(out, w) <= eps_bound(16)  # measured 4 eps, x4


@deterministic
@given(vectors)
def test_exp3_inverts_log3_on_every_rotation(w):
    R = exp3(w)  # |w| up to 17: angles past pi wrap to the principal logarithm
    assert np.abs(exp3(log3(R)) - R).max() < 5e-15  # 22.5 eps: measured 3.25 eps, x6.9


@deterministic
@given(st.floats(-5.0, 5.0), st.floats(-5.0, 5.0), axes)
def test_rotations_about_one_axis_compose_by_adding_angles(a, b, axis):
    # 45 eps: measured 9.1 eps (the error of the angle grows with |a| + |b| <= 10), x4.9
    assert np.allclose(exp3(a * axis) @ exp3(b * axis), exp3((a + b) * axis), atol=1e-14, rtol=0)


@deterministic
@given(rotation_vectors, noise)
def test_log3_of_a_noisy_rotation_is_finite_and_close(w, E):
    out = log3(exp3(w) + E)
    assert np.isfinite(out).all()
    assert rotation_vector_distance(out, w) < 1e-9


@deterministic
@given(st.lists(rotation_vectors, min_size=0, max_size=6), st.sampled_from([(-1,), (2, -1), (-1, 1)]))
def test_batches_of_any_shape_agree_with_their_items_alone(ws, shape):
    """Bit for bit with each item as a batch of one (the batch path: the same elementwise operations in
    this process, so on every machine); tests/rigidbody/test_rigidbody_paths.py holds the one-item path to the batch path."""
    w = np.array(ws, dtype=float).reshape(len(ws), 3)
    if shape != (-1,) and len(ws) % 2:
        w = w[:-1]
    w = w.reshape((*shape, 3))
    R = exp3(w)
    flat_w, flat_R = w.reshape(-1, 3), R.reshape(-1, 3, 3)
    assert R.shape == (*w.shape, 3)
    assert all(np.array_equal(flat_R[i], exp3(flat_w[i : i + 1])[0]) for i in range(len(flat_w)))
    assert np.array_equal(log3(R).reshape(-1, 3), np.array([log3(r[None])[0] for r in flat_R]).reshape(-1, 3))
    assert np.array_equal(is_rotation(R), np.ones(w.shape[:-1], dtype=bool))

"""Every ValueError of rigidbody, with a message that says what was wrong and what was expected."""

import re

import numpy as np
import pytest

import rigidbody as rb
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

E = np.eye(3)
REFLECTION = np.diag([1.0, 1.0, -1.0])


def rot_about(axis):
    return rot(axis, 1.0)


@pytest.mark.parametrize("function", [skew, exp3, axis_angle, rot_about])
@pytest.mark.parametrize(
    "bad, message",
    [
        ([1.0, 2.0], r"must have shape \(\.\.\., 3\); got shape \(2,\)"),
        (np.zeros((4, 2)), r"must have shape \(\.\.\., 3\); got shape \(4, 2\)"),
        (5.0, r"must have shape \(\.\.\., 3\); got shape \(\)"),
        ([1.0, np.nan, 0.0], "must be finite; got a NaN or infinite entry"),
        ([np.inf, 0.0, 0.0], "must be finite; got a NaN or infinite entry"),
        ("abc", r"must be an array of shape \(\.\.\., 3\) of real numbers; got 'abc'"),
        ([[1, 2, 3], [4, 5]], r"must be an array of shape \(\.\.\., 3\) of real numbers; got \[\[1, 2, 3\], \[4, 5\]\]"),
        ([1j, 0, 0], "must be an array of shape"),
    ],
)
def test_bad_vectors(function, bad, message):
    with pytest.raises(ValueError, match=message):
        function(bad)


def spatial_of(R):
    return spatial_angular_velocity(R, np.zeros((3, 3)))


def body_of(Rdot):
    return body_angular_velocity(np.eye(3), Rdot)


@pytest.mark.parametrize("function", [vee, is_rotation, log3, spatial_of, body_of])
@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros(3), r"must have shape \(\.\.\., 3, 3\); got shape \(3,\)"),
        (np.zeros((2, 3, 4)), r"must have shape \(\.\.\., 3, 3\); got shape \(2, 3, 4\)"),
        (np.full((3, 3), np.nan), "must be finite; got a NaN or infinite entry"),
        ("R", r"must be an array of shape \(\.\.\., 3, 3\) of real numbers; got 'R'"),
    ],
)
def test_bad_matrices(function, bad, message):
    with pytest.raises(ValueError, match=message):
        function(bad)


def test_long_inputs_are_quoted_shortened():
    with pytest.raises(ValueError, match=r"got '(x){20,}\.\.\.x+'") as info:
        exp3("x" * 10_000)
    assert len(str(info.value)) < 150


def test_vee_of_a_matrix_that_is_not_skew_symmetric():
    with pytest.raises(ValueError, match=r"W is not skew-symmetric: \|W \+ W\^T\|/2 reaches 0\.5; expected at most 1e-09"):
        vee(skew([1, 2, 3]) + np.diag([0.5, 0.0, 0.0]))
    with pytest.raises(ValueError, match=r"reaches 0\.001; expected at most 0\.0001"):
        vee(skew([1, 2, 3]) + np.diag([1e-3, 0.0, 0.0]), tol=1e-4)


def test_vee_names_the_worst_matrix_of_a_batch():
    W = skew(np.ones((2, 4, 3)))
    W[1, 2, 0, 0] = 0.25
    with pytest.raises(ValueError, match=r"W\[1, 2\] is not skew-symmetric: \|W \+ W\^T\|/2 reaches 0\.25"):
        vee(W)


def test_exp3_of_a_vector_whose_norm_overflows():
    with pytest.raises(ValueError, match=r"w is too large: its norm \|w\| overflows float64; expected \|w\| < 1e308"):
        exp3([1.7e308, 1.7e308, 1.7e308])


def test_zero_axis():
    message = "axis must be a nonzero vector; got a zero vector, which has no direction"
    with pytest.raises(ValueError, match=message):
        rot([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match=message):
        rot([[0, 0, 1], [0, 0, 0]], 1.0)


@pytest.mark.parametrize("theta", [np.nan, np.inf, [0.0, -np.inf]])
def test_rot_with_an_angle_that_is_not_finite(theta):
    with pytest.raises(ValueError, match="theta must be finite; got a NaN or infinite angle"):
        rot([0, 0, 1], theta)


def test_rot_with_an_angle_that_is_not_a_number():
    with pytest.raises(ValueError, match="theta must be a real number or an array of them; got 'half a turn'"):
        rot([0, 0, 1], "half a turn")


def test_rot_with_angles_that_do_not_broadcast():
    with pytest.raises(ValueError, match=re.escape("theta of shape (3,) does not broadcast with the batch shape (2,) of axis")):
        rot([[0, 0, 1], [1, 0, 0]], [0.1, 0.2, 0.3])


@pytest.mark.parametrize("n_terms", [0, -1, 2.5, True, "3"])
def test_expm_series_with_a_bad_number_of_terms(n_terms):
    with pytest.raises(ValueError, match=re.escape(f"n_terms must be a whole number >= 1; got {n_terms!r}")):
        expm_series(np.eye(2), n_terms)


@pytest.mark.parametrize("bad, shape", [(np.zeros((2, 3)), "(2, 3)"), (np.zeros(4), "(4,)"), (np.zeros((0, 0)), "(0, 0)")])
def test_expm_series_of_a_matrix_that_is_not_square(bad, shape):
    with pytest.raises(ValueError, match=re.escape(f"A must be square, of shape (..., n, n) with n >= 1; got shape {shape}")):
        expm_series(bad, 3)


def test_expm_series_of_a_matrix_with_nan():
    with pytest.raises(ValueError, match="A must be finite; got a NaN or infinite entry"):
        expm_series([[np.nan]], 3)


def test_log3_says_how_far_from_a_rotation():
    with pytest.raises(ValueError, match=r"R is not a rotation matrix: max \|R\^T R - I\| is 3; expected at most 1e-06"):
        log3(2 * E)
    off = exp3([0.1, 0.2, 0.3]) + 1e-4
    with pytest.raises(ValueError, match=r"max \|R\^T R - I\| is 0\.000[0-9]+; expected at most 1e-06"):
        log3(off)
    with pytest.raises(ValueError, match=r"expected at most 1e-12"):
        log3(exp3([0.1, 0.2, 0.3]) + 1e-10, tol=1e-12)


def test_log3_names_the_worst_matrix_of_a_batch():
    R = exp3(np.zeros((2, 20_000, 3)))
    R[1, 12_345] *= 1.01
    with pytest.raises(ValueError, match=r"R\[1, 12345\] is not a rotation matrix: max \|R\^T R - I\| is 0\.0201"):
        log3(R)


def test_log3_of_a_reflection():
    with pytest.raises(ValueError, match=r"R is not a rotation matrix: det R is -1 \(a reflection\); expected det R = \+1"):
        log3(REFLECTION)
    batch = exp3(np.zeros((9000, 3)))
    batch[8500] = -E
    with pytest.raises(ValueError, match=r"R\[8500\] is not a rotation matrix: det R is -1"):
        log3(batch)


def test_log3_of_huge_entries_is_refused_not_nan():
    with pytest.raises(ValueError, match="R is not a rotation matrix: max"):
        log3(np.full((3, 3), 1e200))


def test_angular_velocity_needs_matching_shapes():
    with pytest.raises(ValueError, match=re.escape("R and Rdot must have the same batch shape (or broadcast); got shapes (2, 3, 3) and (3, 3, 3)")):
        spatial_angular_velocity(np.stack([E, E]), np.zeros((3, 3, 3)))


@pytest.mark.parametrize("function", [spatial_angular_velocity, body_angular_velocity])
def test_angular_velocity_needs_a_rotation(function):
    with pytest.raises(ValueError, match=r"R is not a rotation matrix: max \|R\^T R - I\| is 3; expected at most 1e-06"):
        function(2 * E, np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"Rdot must have shape \(\.\.\., 3, 3\); got shape \(3,\)"):
        function(E, np.zeros(3))


@pytest.mark.parametrize("function, product", [(spatial_angular_velocity, "Rdot R^T"), (body_angular_velocity, "R^T Rdot")])
def test_angular_velocity_needs_a_tangent_vector(function, product):
    with pytest.raises(
        ValueError,
        match=re.escape(f"{product} is not skew-symmetric, so Rdot is not the derivative of a rotation R(t): W is not skew-symmetric"),
    ):
        function(E, np.eye(3))


def test_rotation_tests_refuse_entries_whose_products_overflow():
    R = np.array([[1e200, -1e200, 0.0], [1e200, 1e200, 0.0], [0.0, 0.0, 1.0]])  # R^T R has inf - inf = NaN
    for item in (R, R[None]):  # the one-item and the batch path
        with pytest.raises(ValueError, match=r"R is not a rotation matrix|R\[0\] is not a rotation matrix"):
            log3(item)
        with pytest.raises(ValueError, match="is not a rotation matrix"):
            spatial_angular_velocity(item, np.zeros((3, 3)))
        assert not np.any(is_rotation(item))


# --- the functions of chapter 6 -------------------------------------------------------------------


@pytest.mark.parametrize("function", [rb.left_jacobian, rb.right_jacobian, rb.left_jacobian_inverse, rb.right_jacobian_inverse,
                                      rb.rotation_from_euler_zyx, rb.euler_zyx_rate_map])
@pytest.mark.parametrize(
    "bad, message",
    [
        ([1.0, 2.0], r"must have shape \(\.\.\., 3\); got shape \(2,\)"),
        ([1.0, np.nan, 0.0], "must be finite; got a NaN or infinite entry"),
        (np.array([[0.0, 0, 1], [np.inf, 0, 0]]), "must be finite; got a NaN or infinite entry"),
        ("abc", r"must be an array of shape \(\.\.\., 3\) of real numbers"),
    ],
)
def test_bad_vectors_of_chapter_6(function, bad, message):
    with pytest.raises(ValueError, match=message):
        function(bad)


@pytest.mark.parametrize("function", [rb.quaternion_from_rotation, rb.euler_zyx_from_rotation,
                                      lambda R: rb.rotation_distance(R, E), lambda R: rb.slerp(E, R, 0.5)])
@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros(3), r"must have shape \(\.\.\., 3, 3\); got shape \(3,\)"),
        (REFLECTION, "not a rotation"),
        (2 * E, "not a rotation"),
        (np.full((3, 3), np.nan), "must be finite"),
    ],
)
def test_bad_rotations_of_chapter_6(function, bad, message):
    with pytest.raises(ValueError, match=message):
        function(bad)


def test_a_quaternion_must_have_unit_length_and_four_entries():
    with pytest.raises(ValueError, match=r"q is not a unit quaternion: its length is 1.41421; expected 1 within 1e-06"):
        rb.rotation_from_quaternion([1.0, 1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"q is not a unit quaternion: its length is 0;"):
        rb.rotation_from_quaternion([0.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"q\[1\] is not a unit quaternion: its length is 2;"):
        rb.rotation_from_quaternion([[1.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="shape"):
        rb.rotation_from_quaternion([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        rb.quaternion_product([np.nan, 0, 0, 0], [1.0, 0, 0, 0])


def test_the_rate_map_names_its_frames():
    with pytest.raises(ValueError, match=r'frame must be "s" \(the fixed frame\) or "b" \(the body frame\); got \'x\''):
        rb.euler_zyx_rate_map([0.0, 0.0, 0.0], frame="x")


def test_slerp_says_when_s_does_not_fit_the_batch():
    with pytest.raises(ValueError, match="does not broadcast"):
        rb.slerp(np.stack([E, E]), np.stack([E, E]), [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="same batch shape"):
        rb.rotation_distance(np.stack([E, E]), np.stack([E, E, E]))

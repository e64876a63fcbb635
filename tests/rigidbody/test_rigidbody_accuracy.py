"""Accuracy of exp3 and log3 against a 50-digit mpmath reference, on exactly rounded rotations
(R computed in mpmath, then rounded to float64), hard cases included: both paths, the one-item
path (each item alone) and the batch path (all items in one call), to the same bound.

The bounds are error bounds in units of eps times the scale of the result (tests/support/floating.py): the
worst error measured in every environment of tests/fp_environments.py, times at least 4."""

import mpmath as mp
import numpy as np
import pytest

from rigidbody import exp3, left_jacobian, left_jacobian_inverse, log3
from tests.support.floating import eps_bound
from tests.support.rigidbody_reference import (
    DIGITS,
    exp_errors,
    hard_rotation_vectors,
    log_errors,
    mp_exp3,
    mp_log3,
    random_rotation_vectors,
    representative_error,
)

#: The bound on the max abs error of exp3 and log3, in eps times max(1, |w|) (the rounding of θ = |w| grows
#: with θ, which reaches 4π in "angles-past-pi"): measured 2.4 (exp3, "random", batch path; log3 1.5) in every
#: environment, x4. About the issue's 9 units in the last place of 1.
ULPS = 10
CASES = {
    "hard": hard_rotation_vectors(),
    "random": random_rotation_vectors(1000, seed=13),
    "angles-past-pi": 4 * random_rotation_vectors(100, seed=14),
}


@pytest.mark.parametrize("w", [hard_rotation_vectors()[::5], random_rotation_vectors(5, seed=15)], ids=["hard", "random"])
def test_reference_exp_agrees_with_mpmath_expm(w):
    with mp.workdps(DIGITS):
        for v in w:
            x, y, z = (mp.mpf(float(c)) for c in v)
            expm = mp.expm(mp.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]]))
            assert mp.mnorm(mp_exp3(v) - expm, 1) < mp.mpf("1e-40")


@pytest.mark.parametrize("w", [hard_rotation_vectors(), random_rotation_vectors(50, seed=16)], ids=["hard", "random"])
def test_reference_log_inverts_reference_exp(w):
    with mp.workdps(DIGITS):
        for v in w:
            assert representative_error(mp_log3(mp_exp3(v)), v) < mp.mpf("1e-40")


def one_by_one(function):
    """``function`` applied to each item alone, so that every call takes the one-item path."""
    return lambda items: np.array([function(item) for item in items])


PATHS = {"batch": lambda function: function, "one-item": one_by_one}


@pytest.mark.parametrize("path", PATHS)
@pytest.mark.parametrize("name", CASES)
def test_exp3_is_accurate_to_the_bound(name, path):
    w = CASES[name]
    assert (exp_errors(PATHS[path](exp3), w) <= eps_bound(ULPS, np.maximum(1.0, np.linalg.norm(w, axis=1)))).all()


@pytest.mark.parametrize("path", PATHS)
@pytest.mark.parametrize("name", ["hard", "random"])
def test_log3_is_accurate_to_the_bound(name, path):
    w = CASES[name]
    assert (log_errors(PATHS[path](log3), w) <= eps_bound(ULPS, np.maximum(1.0, np.linalg.norm(w, axis=1)))).all()


# --- the Jacobians of the exponential (chapter 6) ------------------------------------------------

def mp_left_jacobian(phi, inverse=False):
    """J_l(phi) (or its inverse) to 50 digits from the closed forms, phi exact in mpmath."""
    with mp.workdps(DIGITS):
        x, y, z = (mp.mpf(float(c)) for c in phi)
        theta = mp.sqrt(x * x + y * y + z * z)
        W = mp.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
        if inverse:
            a, b = mp.mpf(-1) / 2, 1 / theta**2 - (1 + mp.cos(theta)) / (2 * theta * mp.sin(theta))
        else:
            a, b = (1 - mp.cos(theta)) / theta**2, (theta - mp.sin(theta)) / theta**3
        return mp.eye(3) + a * W + b * W * W


#: |phi| from 1e-8 to 2 pi - 0.1 along random axes, where the series and the closed forms meet (near 2) included
JACOBIAN_CASES = random_rotation_vectors(60, seed=17) / np.pi * np.concatenate(
    [np.logspace(-8, 0, 20), np.linspace(1.5, 2.5, 20), np.linspace(2.6, 2 * np.pi - 0.1, 20)])[:, None]


@pytest.mark.parametrize("inverse", [False, True], ids=["J_l", "J_l^-1"])
def test_the_left_jacobian_and_its_inverse_are_accurate(inverse):
    function = left_jacobian_inverse if inverse else left_jacobian
    batch = function(JACOBIAN_CASES)
    for phi, J_batch in zip(JACOBIAN_CASES, batch, strict=True):
        reference = np.array(mp_left_jacobian(phi, inverse).tolist(), dtype=float)
        scale = np.abs(reference).max()  # the entries of J_l^-1 grow like 1/sin(θ/2) near 2 pi
        for J in (function(phi), J_batch):
            # measured 2.4 eps (J_l^-1; J_l 1.5) in every environment, x4
            assert np.abs(J - reference).max() <= eps_bound(10, scale), (phi, np.abs(J - reference).max() / scale)

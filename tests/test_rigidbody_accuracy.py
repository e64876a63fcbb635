"""Accuracy of exp3 and log3 against a 50-digit mpmath reference, on exactly rounded rotations
(R computed in mpmath, then rounded to float64), hard cases included: both paths, the one-item
path (each item alone) and the batch path (all items in one call), to the same bound."""

import mpmath as mp
import numpy as np
import pytest

from rigidbody import exp3, log3
from rigidbody_reference import (
    DIGITS,
    exp_errors,
    hard_rotation_vectors,
    log_errors,
    mp_exp3,
    mp_log3,
    random_rotation_vectors,
    representative_error,
)

#: The issue's bound on the max abs error (about 9 units in the last place of 1).
BOUND = 2e-15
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
    assert exp_errors(PATHS[path](exp3), CASES[name]).max() < BOUND


@pytest.mark.parametrize("path", PATHS)
@pytest.mark.parametrize("name", ["hard", "random"])
def test_log3_is_accurate_to_the_bound(name, path):
    assert log_errors(PATHS[path](log3), CASES[name]).max() < BOUND

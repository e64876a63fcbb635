"""Exercise 3, the matrix exponential (Chapter 3): the series, x(t) = e^{At} x0, e^A e^B versus e^{A+B}."""

import numpy as np

from rigidbody import skew

from ..compare import Allclose, SameRotation
from ..spec import Case, Question, RandomCases

EXERCISE = "ex03-matrix-exponential"

NILPOTENT = [[0, 1], [0, 0]]


def random_series(rng):
    return (0.5 * rng.normal(size=(3, 3))).tolist(), int(rng.integers(5, 25))


def random_ode(rng):
    return (0.5 * rng.normal(size=(3, 3))).tolist(), rng.normal(size=3).tolist(), float(rng.uniform(0.2, 2.0))


def random_pair(rng):
    return (0.5 * rng.normal(size=(3, 3))).tolist(), (0.5 * rng.normal(size=(3, 3))).tolist()


QUESTIONS = [
    Question("q1", "expm_series", 3, compare=Allclose(atol=1e-9, rtol=1e-9), title="the truncated series", cases=[
        Case("a nilpotent 2x2, 5 terms", (NILPOTENT, 5), "visible"),
        Case("[z] pi/2, 20 terms", ((np.pi / 2 * skew([0, 0, 1])).tolist(), 20), "visible"),
        Case("a 1x1 matrix", ([[2.0]], 12)),
        Case("a diagonal matrix, 2 terms", ([[1.0, 0, 0], [0, -2.0, 0], [0, 0, 0.5]], 2)),
        Case("[w] with theta = pi, 30 terms", ((np.pi * skew([2, -1, 2]) / 3).tolist(), 30)),
    ], random=RandomCases(seed=301, count=4, make=random_series)),
    Question("q2", "ode_solution", 2, compare=Allclose(atol=1e-8), title="x(t) = e^{At} x(0)", cases=[
        Case("a harmonic oscillator", ([[0, 1], [-1, 0]], [1, 0], np.pi / 3), "visible"),
        Case("a decaying system", ([[-1, 0.5, 0], [0, -2, 0], [0, 0, -0.5]], [1, 1, 1], 1.5)),
    ], random=RandomCases(seed=302, count=4, make=random_ode)),
    Question("q3", "exp_sum_gap", 2, compare=Allclose(atol=1e-9), title="e^A e^B - e^{A+B}", cases=[
        Case("two nilpotent 2x2", (NILPOTENT, [[0, 0], [1, 0]]), "visible"),
        Case("rotations about x and y", ((0.5 * skew([1, 0, 0])).tolist(), (0.5 * skew([0, 1, 0])).tolist())),
    ], random=RandomCases(seed=303, count=4, make=random_pair)),
    Question("q4", "quarter_turn", 1, kind="value", compare=SameRotation(atol=1e-9),
             title="e^{[z] pi/2} from the series", cases=[Case("the value quarter_turn")]),
]

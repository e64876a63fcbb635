"""Exercise 3, the matrix exponential (Chapter 3): the series (n_terms = 1 included), x(t) = e^{At} x0 at
many times, e^A e^B versus e^{A+B}, an exponential for every matrix (scaling and squaring), the
exponential of a Jordan block derived in SymPy, concepts."""

import numpy as np

from rigidbody import skew

from ..compare import Allclose, Choice, Mistake, SameRotation
from ..spec import Case, Question, RandomCases

EXERCISE = "ex03-matrix-exponential"

NILPOTENT = [[0, 1], [0, 0]]


def random_series(rng):
    return (0.5 * rng.normal(size=(3, 3))).tolist(), int(rng.integers(1, 25))


def random_ode(rng):
    times = rng.uniform(0.2, 2.0, size=int(rng.integers(1, 4)))
    return (0.5 * rng.normal(size=(3, 3))).tolist(), rng.normal(size=3).tolist(), times.tolist()


def random_pair(rng):
    return (0.5 * rng.normal(size=(3, 3))).tolist(), (0.5 * rng.normal(size=(3, 3))).tolist()


def random_large(rng):
    n = int(rng.integers(2, 5))
    return ((10 ** rng.uniform(0.5, 1.5)) * rng.normal(size=(n, n)) / n).tolist(),


def random_jordan(rng):
    return ([float(rng.uniform(-2, 2)), float(rng.uniform(0, 3))],)


def one_term_more(expected, args, master):
    """The series with one term too many (the loop counts from 0 to n_terms)."""
    return master["expm_series"](args[0], args[1] + 1)


def one_term_less(expected, args, master):
    return master["expm_series"](args[0], args[1] - 1) if args[1] > 1 else None


def thirty_terms(expected, args, master):
    return master["expm_series"](args[0], 30)


def without_exp_factor(expected, args, master):
    return np.array([[1.0, args[0][1]], [0.0, 1.0]])


def entrywise(expected, args, master):
    lam, t = args[0]
    return np.exp(np.array([[lam, 1.0], [0.0, lam]]) * t)


class Relative(Allclose):
    """Entrywise, relative to the largest entry of the expected matrix (exponentials span many magnitudes)."""

    def matches(self, arr, expected, atol):
        scale = max(1.0, float(np.max(np.abs(expected))))
        return bool(np.all(np.abs(arr - expected) <= self.rtol * scale)), f" (relative to the largest entry, {scale:.3g})"


QUESTIONS = [
    Question("q1", "expm_series", 3, compare=Allclose(atol=1e-9, rtol=1e-9), title="the truncated series",
             mistakes=(Mistake("one term too many (the loop runs n_terms + 1 times)", one_term_more),
                       Mistake("one term too few", one_term_less)), cases=[
        Case("a nilpotent 2x2, 5 terms", (NILPOTENT, 5), "visible"),
        Case("[z] pi/2, 20 terms", ((np.pi / 2 * skew([0, 0, 1])).tolist(), 20), "visible"),
        Case("a 2x2, one term: I", ([[1.0, 2], [3, 4]], 1), "visible"),
        Case("zero terms", ([[1.0, 2], [3, 4]], 0), "visible", raises="ValueError"),
        Case("a 1x1 matrix", ([[2.0]], 12)),
        Case("a diagonal matrix, 2 terms", ([[1.0, 0, 0], [0, -2.0, 0], [0, 0, 0.5]], 2)),
        Case("a 4x4, 3 terms", ((np.arange(16.0).reshape(4, 4) / 10).tolist(), 3)),
        Case("[w] with theta = pi, 30 terms", ((np.pi * skew([2, -1, 2]) / 3).tolist(), 30)),
        Case("a negative number of terms", ([[1.0]], -3), raises="ValueError"),
    ], random=RandomCases(seed=301, count=4, make=random_series)),
    Question("q2", "ode_solution", 2, compare=Allclose(atol=1e-8), title="x(t) = e^{At} x(0), one time or many", cases=[
        Case("a harmonic oscillator", ([[0, 1], [-1, 0]], [1, 0], np.pi / 3), "visible"),
        Case("the oscillator at four times", ([[0, 1], [-1, 0]], [1, 0], [0.0, 0.5, 1.0, 2.0]), "visible"),
        Case("a decaying system", ([[-1, 0.5, 0], [0, -2, 0], [0, 0, -0.5]], [1, 1, 1], 1.5)),
        Case("one time in an array", ([[0.2, 1], [0, -0.3]], [2, -1], [0.7])),
    ], random=RandomCases(seed=302, count=4, make=random_ode)),
    Question("q3", "exp_sum_gap", 2, compare=Allclose(atol=1e-9), title="e^A e^B - e^{A+B}", cases=[
        Case("two nilpotent 2x2", (NILPOTENT, [[0, 0], [1, 0]]), "visible"),
        Case("rotations about x and y", ((0.5 * skew([1, 0, 0])).tolist(), (0.5 * skew([0, 1, 0])).tolist())),
    ], random=RandomCases(seed=303, count=4, make=random_pair)),
    Question("q4", "quarter_turn", 1, kind="value", compare=SameRotation(atol=1e-9),
             title="e^{[z] pi/2} from the series", cases=[Case("the value quarter_turn")]),
    Question("q5", "expm", 6, compare=Relative(rtol=1e-9), title="e^A for every A",
             mistakes=(Mistake("thirty terms of the series, which fail for large matrices", thirty_terms),), cases=[
        Case("a small matrix", ([[0.1, 0.2], [-0.3, 0.05]],), "visible"),
        Case("[z] times 40: a rotation by 40 rad", ((40 * skew([0, 0, 1])).tolist(),), "visible"),
        Case("diag(-30, 1)", ([[-30.0, 0], [0, 1.0]],), "visible"),
        Case("[w] times 100 about (1, 2, 2)/3", ((100 * skew([1, 2, 2]) / 3).tolist(),)),
        Case("a 1x1 matrix, 20", ([[20.0]],)),
        Case("a nilpotent 3x3 with large entries", ([[0, 50.0, 0], [0, 0, 50.0], [0, 0, 0]],)),
        Case("a Jordan block at -10 with 1000 above", ([[-10.0, 1000.0], [0, -10.0]],)),
        Case("a stiff 3x3", ([[-50.0, 1, 0], [0, -1, 2], [0, 0, 0.5]],)),
        Case("the rotation of 7 rad about (3, 0, -4)/5", ((7 * skew([0.6, 0, -0.8])).tolist(),)),
    ], random=RandomCases(seed=305, count=4, make=random_large)),
    Question("q6", "jordan_exponential", 3, kind="expression", symbols=("lam", "t"), compare=Allclose(atol=1e-9),
             title="e^{At} of a Jordan block",
             mistakes=(Mistake("e^{Nt} without the factor e^{lam t}", without_exp_factor),
                       Mistake("the exponential of each entry, which is not the matrix exponential", entrywise)), cases=[
        Case("lam = -1, t = 0.5", ([-1.0, 0.5],), "visible"),
        Case("lam = 0.3, t = 2", ([0.3, 2.0],)),
        Case("lam = 2, t = 1.5", ([2.0, 1.5],)),
    ], random=RandomCases(seed=306, count=4, make=random_jordan)),
    Question("q7", "q7_answers", 3, kind="choices", compare=Choice(), title="concepts", cases=[
        Case("statement 1: when exponents add", (0,)),
        Case("statement 2: when the series converges", (1,)),
        Case("statement 3: is e^A invertible?", (2,)),
    ]),
]


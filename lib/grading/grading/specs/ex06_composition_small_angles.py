"""Exercise 6, composition and small angles (Chapter 6): the left Jacobian and its inverse, the distance
between rotations, slerp, the determinant of J_l (derivation), quaternions near half turns, concepts."""

import numpy as np

from rigidbody import rot

from ..compare import Allclose, Choice, Mistake, UnitQuaternion
from ..spec import Case, Question, RandomCases

EXERCISE = "ex06-composition-small-angles"

UNIT = np.array([2.0, -1.0, 2.0]) / 3
#: A general rotation, so that no case is about the identity alone.
Q_GENERAL = rot([1.0, -2.0, 0.5], 1.1)


def R(axis, theta):
    return rot(axis, theta).tolist()


def half_turn_product(axis, gap, seed):
    """Q Rot(Q^T a, pi - gap) Q^T for a random rotation Q, each product rounded: a near-half-turn as real
    ones arise, whose skew part has lost its relative accuracy."""
    rng = np.random.default_rng(seed)
    Q = rot(rng.normal(size=3), rng.uniform(0.5, 3.0))
    return (Q @ rot(Q.T @ np.asarray(axis, float), np.pi - gap) @ Q.T).tolist()


def random_phi(rng):
    """A random direction, |phi| in [0.1, 6]: below 2 pi - 1e-6, where J_l^-1 exists."""
    axis = rng.normal(size=3)
    return ((axis / np.linalg.norm(axis) * rng.uniform(0.1, 6.0)).tolist(),)


def random_pair(rng):
    return R(rng.normal(size=3), rng.uniform(0.1, 3.0)), R(rng.normal(size=3), rng.uniform(0.1, 3.0))


def random_slerp(rng):
    return (*random_pair(rng), np.sort(rng.uniform(0.05, 0.95, size=3)).tolist())


def random_theta(rng):
    return ([float(rng.uniform(0.1, 6.0))],)


def random_rotation(rng):
    return (R(rng.normal(size=3), rng.uniform(0.05, np.pi - 0.05)),)


def chord(expected, args, master):
    """The Frobenius norm of R_2 - R_1: the chord, not the angle."""
    return np.asarray(np.linalg.norm(np.asarray(args[1], float) - np.asarray(args[0], float)))


def right_multiplied_in_s(expected, args, master):
    """R_1 e^{s log(R_2 R_1^T)}: the difference written in {s}, applied on the right as if it were in {b}."""
    R1, R2 = np.asarray(args[0], float), np.asarray(args[1], float)
    w = master["log3"](R2 @ R1.T)
    return np.array([R1 @ master["exp3"](s * w) for s in args[2]])


def scalar_last(expected, args, master):
    """(q_1, q_2, q_3, q_0): the scalar part last, as SciPy stores it."""
    return np.roll(expected, -1)


QUESTIONS = [
    Question("q1", "left_jacobian", 3, compare=Allclose(atol=1e-12, rtol=1e-9), title="J_l(phi)", cases=[
        Case("phi = (0, 0, pi/2)", ([0, 0, np.pi / 2],), "visible"),
        Case("phi = (0.3, -0.4, 1.2)", ([0.3, -0.4, 1.2],), "visible"),
        Case("a tiny phi, |phi| = 3e-9", ([1e-9, -2e-9, 2e-9],), "visible", atol=1e-16),
        Case("|phi| = 1e-5", ((1e-5 * UNIT).tolist(),), atol=1e-16),
        Case("|phi| = pi", ((np.pi * UNIT).tolist(),)),
        Case("|phi| = 5, past pi", ([0, 5.0, 0],)),
        Case("|phi| = 2 pi: rank one", ((2 * np.pi * UNIT).tolist(),)),
    ], random=RandomCases(seed=601, count=4, make=random_phi)),
    Question("q2", "left_jacobian_inverse", 3, compare=Allclose(atol=1e-10, rtol=1e-8), title="J_l(phi)^-1", cases=[
        Case("phi = (0, 0, pi/2)", ([0, 0, np.pi / 2],), "visible"),
        Case("a tiny phi, |phi| = 3e-9", ([1e-9, -2e-9, 2e-9],), "visible", atol=1e-16),
        Case("|phi| = 2 pi: J_l is singular", ([0, 0, 2 * np.pi],), "visible", raises="ValueError"),
        Case("|phi| = pi", ((np.pi * UNIT).tolist(),)),
        Case("|phi| = 5.5", ([3.3, 0, -4.4],)),
        Case("|phi| = 2 pi - 1e-3: large entries", (((2 * np.pi - 1e-3) * UNIT).tolist(),)),
        Case("|phi| = 2 pi - 1e-7", ([0, 2 * np.pi - 1e-7, 0],), raises="ValueError"),
        Case("|phi| = 10, past 2 pi: J_l is invertible", ([6.0, 0, 8.0],)),
        Case("|phi| = 4 pi: J_l is singular", ([0, 0, 4 * np.pi],), raises="ValueError"),
    ], random=RandomCases(seed=602, count=4, make=random_phi)),
    Question("q3", "rotation_distance", 3, compare=Allclose(atol=1e-13, rtol=1e-12), title="d(R_1, R_2)",
             mistakes=(Mistake("the Frobenius norm of R_2 - R_1 (a chord), not the angle", chord),), cases=[
        Case("I and Rot(z, 2.5)", (np.eye(3).tolist(), R([0, 0, 1], 2.5)), "visible"),
        Case("I and Rot(z, 4): the short way round", (np.eye(3).tolist(), R([0, 0, 1], 4.0)), "visible"),
        Case("R and R Rot(a, 1e-9)", (Q_GENERAL.tolist(), (Q_GENERAL @ rot([1, 2, 2], 1e-9)).tolist()), "visible"),
        Case("R and Rot(a, 1e-9) R", (Q_GENERAL.tolist(), (rot([3, -1, 2], 1e-9) @ Q_GENERAL).tolist())),
        Case("I and a product near a half turn, pi - 1e-10", (np.eye(3).tolist(), half_turn_product(UNIT, 1e-10, 61))),
        Case("R and R times a near half turn", (Q_GENERAL.tolist(), (Q_GENERAL @ np.array(half_turn_product([0, 1, 1], 1e-9, 62))).tolist())),
        Case("two general rotations", (R([1, 0, 1], 0.7), R([-2, 1, 0], 2.9))),
    ], random=RandomCases(seed=603, count=4, make=random_pair)),
    Question("q4", "slerp", 4, compare=Allclose(atol=1e-9, rtol=1e-9), title="R(s) from R_1 to R_2, for an array of s",
             mistakes=(Mistake("the difference R_2 R_1^T (written in {s}) applied on the right of R_1", right_multiplied_in_s),), cases=[
        Case("I to Rot(z, 2) at s = 0, 0.5, 1", (np.eye(3).tolist(), R([0, 0, 1], 2.0), [0.0, 0.5, 1.0]), "visible"),
        Case("general R_1 to R_2 at s = 0.25, 0.75", (R([1, 0, 1], 0.7), R([-2, 1, 0], 2.9), [0.25, 0.75]), "visible"),
        Case("I to Rot(z, 4): the short way, s = 0.5", (np.eye(3).tolist(), R([0, 0, 1], 4.0), [0.5])),
        Case("one fraction, s = 0.3, between general rotations", (Q_GENERAL.tolist(), R([0, 1, -1], 2.0), [0.3])),
        Case("past the ends: s = -0.5 and 1.5", (R([1, 2, 3], 1.0), R([3, 2, 1], 1.5), [-0.5, 1.5])),
        Case("a small step, s from 0.1 to 0.9", (Q_GENERAL.tolist(), (Q_GENERAL @ rot(UNIT, 1e-6)).tolist(),
                                                    np.linspace(0.1, 0.9, 5).tolist())),
    ], random=RandomCases(seed=604, count=4, make=random_slerp)),
    Question("q5", "det_J_l", 2, kind="expression", symbols=("theta",), compare=Allclose(atol=1e-12),
             title="det J_l as a function of theta = |phi|", cases=[
        Case("theta = 0.5", ([0.5],), "visible"),
        Case("theta = 2", ([2.0],)),
        Case("theta = 5", ([5.0],)),
    ], random=RandomCases(seed=605, count=4, make=random_theta)),
    Question("q6", "quaternion_from_rotation", 3, compare=UnitQuaternion(atol=1e-9), title="the unit quaternion of R",
             mistakes=(Mistake("the scalar part last, as SciPy stores it", scalar_last),), cases=[
        Case("Rot(z, 90 deg)", (R([0, 0, 1], np.pi / 2),), "visible"),
        Case("the half turn about x", ([[1.0, 0, 0], [0, -1.0, 0], [0, 0, -1.0]],), "visible"),
        Case("Rot((1, 2, 2)/3, 2.0)", (R([1, 2, 2], 2.0),)),
        Case("a product near a half turn, pi - 1e-10", (half_turn_product([1, -3, 2], 1e-10, 66),)),
        Case("a product near a half turn, pi - 1e-7", (half_turn_product([0, 1, 1], 1e-7, 67),)),
        Case("the half turn about (2, -1, 2)/3", (R(UNIT, np.pi),)),
        Case("a small turn, 1e-8", (R([3, 1, -2], 1e-8),)),
    ], random=RandomCases(seed=606, count=4, make=random_rotation)),
    Question("q7", "q7_answers", 2, kind="choices", compare=Choice(), title="concepts", cases=[
        Case("statement 1: when do exponential coordinates add?", (0,)),
        Case("statement 2: gimbal lock", (1,)),
        Case("statement 3: q and -q", (2,)),
        Case("statement 4: when is omega_s = phi-dot?", (3,)),
    ]),
]

"""Exercise 2, angular velocity (Chapter 2): skew, vee of a matrix that is only nearly skew, omega_s and
omega_b from (R, Rdot), change of frame, omega_b derived in SymPy, both velocities of a recorded
motion (stacks, corrupted logs), concepts."""

import numpy as np

from rigidbody import rot, skew

from ..compare import Allclose, Choice, Mistake
from ..spec import Case, Question, RandomCases

EXERCISE = "ex02-angular-velocity"


def motion(axis, theta, omega, frame="s"):
    """(R, Rdot) for R = Rot(axis, theta) turning with angular velocity omega read in ``frame``."""
    R = rot(axis, theta)
    W = skew(omega)
    Rdot = W @ R if frame == "s" else R @ W
    return R.tolist(), Rdot.tolist()


def random_vector(rng):
    return ((3 * rng.normal(size=3)).tolist(),)


def random_skew(rng):
    return (skew(3 * rng.normal(size=3)).tolist(),)


def random_motion(frame):
    def make(rng):
        return motion(rng.normal(size=3), rng.uniform(0.1, np.pi), 2 * rng.normal(size=3), frame)

    return make


def nearly_skew(w, symmetric):
    """[w] plus a symmetric matrix: what vee must read as w."""
    S = np.asarray(symmetric, float)
    return ((skew(w) + S + S.T) / 1.0).tolist(),


def random_time(rng):
    return ([float(rng.uniform(-2.0, 2.0))],)


def log(axes, angles, omegas, frame="s"):
    """A recorded motion: stacks of (R, Rdot)."""
    pairs = [motion(a, th, w, frame) for a, th, w in zip(axes, angles, omegas, strict=True)]
    return [p[0] for p in pairs], [p[1] for p in pairs]


def random_log(rng):
    n = int(rng.integers(2, 6))
    return log(rng.normal(size=(n, 3)), rng.uniform(0, np.pi, n), 3 * rng.normal(size=(n, 3)), str(rng.choice(["s", "b"])))


def spatial_for_body(expected, args, master):
    """omega_s where omega_b was asked (or the other way): the frames swapped."""
    R, Rdot = args
    return master["spatial_angular_velocity"](R, Rdot) if np.shape(R) == (3, 3) else None


def omega_s_of_t(expected, args, master):
    t = args[0][0]
    R = rot([0, 0, 1], 2 * t) @ rot([1, 0, 0], t**2)
    return (R @ expected.reshape(3)).reshape(3, 1)


def velocities_swapped(expected, args, master):
    return expected[..., ::-1, :]


def lower_triangle(expected, args, master):
    W = args[0]
    return np.array([W[2, 1], -W[2, 0], W[1, 0]])


def upper_triangle(expected, args, master):
    W = args[0]
    return np.array([-W[1, 2], W[0, 2], -W[0, 1]])


def random_change(rng):
    return rot(rng.normal(size=3), rng.uniform(0.1, np.pi)).tolist(), (2 * rng.normal(size=3)).tolist()


QUESTIONS = [
    Question("q1", "skew", 2, compare=Allclose(atol=1e-12), title="[w]", cases=[
        Case("w = (1, 2, 3)", ([1, 2, 3],), "visible"),
        Case("the x axis", ([1, 0, 0],), "visible"),
        Case("a long vector", ([0, -4.5, 1e-3],)),
        Case("a tiny vector", ([1e-9, 2e-9, -3e-9],)),
    ], random=RandomCases(seed=201, count=4, make=random_vector)),
    Question("q2", "vee", 2, compare=Allclose(atol=1e-12), title="the inverse of skew, for nearly skew matrices",
             mistakes=(Mistake("w read from the lower triangle of W only (not its skew-symmetric part)", lower_triangle),
                       Mistake("w read from the upper triangle of W only (not its skew-symmetric part)", upper_triangle)), cases=[
        Case("[(1, 2, 3)]", (skew([1, 2, 3]).tolist(),), "visible"),
        Case("[(0, 0, -2)]", (skew([0, 0, -2]).tolist(),)),
        Case("a tiny vector", (skew([3e-9, -1e-9, 2e-9]).tolist(),)),
        Case("[(1, -2, 0.5)] plus a symmetric error", nearly_skew([1, -2, 0.5], [[1e-3, 2e-3, -1e-3], [0, 5e-4, 3e-3], [0, 0, 0]])),
        Case("a matrix far from skew", nearly_skew([0.3, 0.1, -0.7], [[1, 2, 3], [4, 5, 6], [7, 8, 9]])),
    ], random=RandomCases(seed=202, count=2, make=random_skew)),  # 7 cases in all, as before the two nearly skew ones
    Question("q3", "spatial_angular_velocity", 2, compare=Allclose(atol=1e-9), title="omega_s from (R, Rdot)", cases=[
        Case("R = I", motion([0, 0, 1], 0.0, [1, 2, 3]), "visible"),
        Case("R = Rot(z, 90 deg)", motion([0, 0, 1], np.pi / 2, [1, 0, 0]), "visible"),
        Case("R near a half turn", motion([1, 1, 0], np.pi - 1e-6, [0.5, -1, 2])),
        Case("slow turning", motion([2, 0, 1], 1.0, [1e-6, 0, -2e-6])),
    ], random=RandomCases(seed=203, count=4, make=random_motion("s"))),
    Question("q4", "body_angular_velocity", 2, compare=Allclose(atol=1e-9), title="omega_b from (R, Rdot)",
             mistakes=(Mistake("omega_s, not omega_b: {s} and {b} swapped", spatial_for_body),), cases=[
        Case("R = I", motion([0, 0, 1], 0.0, [1, 2, 3], "b"), "visible"),
        Case("R = Rot(z, 90 deg)", motion([0, 0, 1], np.pi / 2, [1, 0, 0], "b"), "visible"),
        Case("R near a half turn", motion([1, 1, 0], np.pi - 1e-6, [0.5, -1, 2], "b")),
    ], random=RandomCases(seed=204, count=4, make=random_motion("b"))),
    Question("q5", "body_to_spatial", 2, compare=Allclose(atol=1e-9), title="omega_s = R omega_b", cases=[
        Case("R = Rot(z, 90 deg)", (rot([0, 0, 1], np.pi / 2).tolist(), [1, 0, 0]), "visible"),
        Case("a general R", (rot([1, 2, 3], 2.0).tolist(), [0.3, -1, 2])),
    ], random=RandomCases(seed=205, count=4, make=random_change)),
    Question("q6", "omega_b_of_t", 3, kind="expression", symbols=("t",), compare=Allclose(atol=1e-9),
             title="omega_b of Rot(z, 2t) Rot(x, t^2)",
             mistakes=(Mistake("omega_s, not omega_b: {s} and {b} swapped", omega_s_of_t),), cases=[
        Case("t = 0.5", ([0.5],), "visible"),
        Case("t = 1.5", ([1.5],)),
        Case("t = -1", ([-1.0],)),
    ], random=RandomCases(seed=206, count=4, make=random_time)),
    Question("q7", "angular_velocities", 4, compare=Allclose(atol=1e-9), title="omega_s and omega_b of a recorded motion",
             mistakes=(Mistake("omega_b before omega_s: {s} and {b} swapped", velocities_swapped),), cases=[
        Case("one sample", motion([0, 0, 1], np.pi / 2, [1, 0, 0]), "visible"),
        Case("a log of three samples", log([[1, 0, 0], [0, 1, 1], [1, 2, 3]], [0.5, 2.0, 3.0], [[0, 0, 1], [1, -1, 0], [2, 1, 1]]),
             "visible"),
        Case("a log whose second R is not a rotation",
             ([rot([1, 0, 0], 0.3).tolist(), (1.01 * rot([0, 1, 0], 1.0)).tolist()],
              [skew([1, 0, 0]).tolist(), skew([0, 1, 0]).tolist()]), "visible", raises="ValueError"),
        Case("a log of shape (2, 2, 3, 3)", tuple(np.array(a).reshape(2, 2, 3, 3).tolist() for a in log(
            [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], [0.1, 1.0, 2.0, 3.1], [[1, 2, 3], [0, 0, 1], [-1, 0, 0], [5, 0, 1]], "b"))),
        Case("a log near half turns, turning fast", log([[1, 1, 0], [0, 2, 1]], [np.pi - 1e-7, np.pi], [[30, 0, -20], [0, 50, 1]])),
        Case("Rdot = R: not the derivative of a motion", ([rot([1, 2, 0], 1.0).tolist()], [rot([1, 2, 0], 1.0).tolist()]),
             raises="ValueError"),
        Case("a reflection in the log", ([np.eye(3).tolist(), np.diag([1.0, 1, -1]).tolist()],
                                         [np.zeros((3, 3)).tolist(), np.zeros((3, 3)).tolist()]), raises="ValueError"),
    ], random=RandomCases(seed=207, count=4, make=random_log)),
    Question("q8", "q8_answers", 3, kind="choices", compare=Choice(), title="concepts", cases=[
        Case("statement 1: what a gyroscope measures", (0,)),
        Case("statement 2: omega_s and omega_b", (1,)),
        Case("statement 3: is Rdot R^T skew-symmetric?", (2,)),
    ]),
]

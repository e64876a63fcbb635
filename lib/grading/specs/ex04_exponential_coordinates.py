"""Exercise 4, exponential coordinates (Chapter 4): Rodrigues' formula, the angle, log3 up to theta = pi."""

import numpy as np

from rigidbody import rot

from ..compare import Allclose, ExponentialCoordinates, SameRotation
from ..spec import Case, Question, RandomCases

EXERCISE = "ex04-exponential-coordinates"


def R(axis, theta):
    return (rot(axis, theta).tolist(),)


def random_axis_angle(rng):
    return (2 * rng.normal(size=3)).tolist(), float(rng.uniform(0.1, np.pi))


def random_rotation(rng):
    return R(rng.normal(size=3), rng.uniform(0.05, np.pi - 0.05))


QUESTIONS = [
    Question("q1", "rodrigues", 3, compare=SameRotation(atol=1e-9), title="Rot(omega_hat, theta)", cases=[
        Case("the z axis, 90 deg", ([0, 0, 1], np.pi / 2), "visible"),
        Case("the book's example, 30 deg", ([0, 0.866, 0.5], np.pi / 6), "visible"),
        Case("an axis of length 5", ([0, 0, 5], 1.0)),
        Case("an axis (1, 1, 1), not unit", ([1, 1, 1], 2.1)),
        Case("theta near 0", ([1, 2, 2], 1e-6)),
        Case("theta = pi", ([2, -1, 2], np.pi)),
        Case("theta just below pi", ([0.6, 0, 0.8], np.pi - 1e-7)),
        Case("a negative angle", ([0, 1, 0], -1.2)),
    ], random=RandomCases(seed=401, count=4, make=random_axis_angle)),
    Question("q2", "rotation_angle", 2, compare=Allclose(atol=1e-9, rtol=1e-6), title="theta of R", cases=[
        Case("Rot(z, 90 deg)", R([0, 0, 1], np.pi / 2), "visible"),
        Case("Rot((1, 2, 2)/3, 2.0)", R([1, 2, 2], 2.0), "visible"),
        Case("theta near 0", R([1, 2, 2], 1e-9), atol=1e-13),
        Case("theta = pi", ([[1, 0, 0], [0, -1, 0], [0, 0, -1]],)),
        Case("theta just below pi", R([0.6, 0, 0.8], np.pi - 1e-6)),
    ], random=RandomCases(seed=402, count=4, make=random_rotation)),
    Question("q3", "log3", 4, compare=ExponentialCoordinates(atol=1e-7), title="exponential coordinates of R", cases=[
        Case("Rot(z, 90 deg)", R([0, 0, 1], np.pi / 2), "visible"),
        Case("Rot((1, 2, 2)/3, 2.0)", R([1, 2, 2], 2.0), "visible"),
        Case("theta near 0", R([1, 2, 2], 1e-9), atol=1e-13),
        Case("theta = pi about x", ([[1, 0, 0], [0, -1, 0], [0, 0, -1]],)),
        Case("theta = pi about (2, -1, 2)/3", R([2, -1, 2], np.pi)),
        Case("theta just below pi", R([0.6, 0, 0.8], np.pi - 1e-6)),
        Case("a rotation with 1e-10 noise", ((rot([3, 1, -2], 1.3) + 1e-10 * np.eye(3)[::-1]).tolist(),)),
    ], random=RandomCases(seed=403, count=4, make=random_rotation)),
    Question("q4", "R_example", 1, kind="value", compare=SameRotation(atol=1e-9),
             title="the rotation of omega_hat = (0, 0.866, 0.5), theta = 30 deg", cases=[Case("the value R_example")]),
]

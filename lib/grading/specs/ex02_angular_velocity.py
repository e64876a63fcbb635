"""Exercise 2, angular velocity (Chapter 2): skew, vee, omega_s and omega_b from (R, Rdot), change of frame."""

import numpy as np

from rigidbody import rot, skew

from ..compare import Allclose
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


def random_change(rng):
    return rot(rng.normal(size=3), rng.uniform(0.1, np.pi)).tolist(), (2 * rng.normal(size=3)).tolist()


QUESTIONS = [
    Question("q1", "skew", 2, compare=Allclose(atol=1e-12), title="[w]", cases=[
        Case("w = (1, 2, 3)", ([1, 2, 3],), "visible"),
        Case("the x axis", ([1, 0, 0],), "visible"),
        Case("a long vector", ([0, -4.5, 1e-3],)),
        Case("a tiny vector", ([1e-9, 2e-9, -3e-9],)),
    ], random=RandomCases(seed=201, count=4, make=random_vector)),
    Question("q2", "vee", 2, compare=Allclose(atol=1e-12), title="the inverse of skew", cases=[
        Case("[(1, 2, 3)]", (skew([1, 2, 3]).tolist(),), "visible"),
        Case("[(0, 0, -2)]", (skew([0, 0, -2]).tolist(),)),
        Case("a tiny vector", (skew([3e-9, -1e-9, 2e-9]).tolist(),)),
    ], random=RandomCases(seed=202, count=4, make=random_skew)),
    Question("q3", "spatial_angular_velocity", 2, compare=Allclose(atol=1e-9), title="omega_s from (R, Rdot)", cases=[
        Case("R = I", motion([0, 0, 1], 0.0, [1, 2, 3]), "visible"),
        Case("R = Rot(z, 90 deg)", motion([0, 0, 1], np.pi / 2, [1, 0, 0]), "visible"),
        Case("R near a half turn", motion([1, 1, 0], np.pi - 1e-6, [0.5, -1, 2])),
        Case("slow turning", motion([2, 0, 1], 1.0, [1e-6, 0, -2e-6])),
    ], random=RandomCases(seed=203, count=4, make=random_motion("s"))),
    Question("q4", "body_angular_velocity", 2, compare=Allclose(atol=1e-9), title="omega_b from (R, Rdot)", cases=[
        Case("R = I", motion([0, 0, 1], 0.0, [1, 2, 3], "b"), "visible"),
        Case("R = Rot(z, 90 deg)", motion([0, 0, 1], np.pi / 2, [1, 0, 0], "b"), "visible"),
        Case("R near a half turn", motion([1, 1, 0], np.pi - 1e-6, [0.5, -1, 2], "b")),
    ], random=RandomCases(seed=204, count=4, make=random_motion("b"))),
    Question("q5", "body_to_spatial", 2, compare=Allclose(atol=1e-9), title="omega_s = R omega_b", cases=[
        Case("R = Rot(z, 90 deg)", (rot([0, 0, 1], np.pi / 2).tolist(), [1, 0, 0]), "visible"),
        Case("a general R", (rot([1, 2, 3], 2.0).tolist(), [0.3, -1, 2])),
    ], random=RandomCases(seed=205, count=4, make=random_change)),
]

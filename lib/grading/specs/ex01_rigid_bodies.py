"""Exercise 1, rigid bodies (Chapter 1): SO(3), an elementary rotation, rotating a frame in {s} or {b}."""

import numpy as np

from rigidbody import rot

from ..compare import Allclose, SameRotation
from ..spec import Case, Question, RandomCases

EXERCISE = "ex01-rigid-bodies"

RX90 = rot([1, 0, 0], np.pi / 2).round(15).tolist()
RZ90 = rot([0, 0, 1], np.pi / 2).round(15).tolist()


def random_matrix(rng):
    return (rng.normal(size=(3, 3)).round(6).tolist(),)


def random_angle(rng):
    return (float(rng.uniform(0.1, np.pi) * rng.choice([-1, 1])),)


def random_frames(rng):
    def r():
        return rot(rng.normal(size=3), rng.uniform(0.3, np.pi)).tolist()

    return r(), r(), str(rng.choice(["s", "b"]))


QUESTIONS = [
    Question("q1", "so3_defects", 2, compare=Allclose(atol=1e-9), title="how far from SO(3)", cases=[
        Case("a rotation about z", (rot([0, 0, 1], 0.5).tolist(),), "visible"),
        Case("the reflection diag(1, 1, -1)", ([[1, 0, 0], [0, 1, 0], [0, 0, -1]],), "visible"),
        Case("twice a rotation", ((2 * rot([1, 2, 3], 1.0)).tolist(),)),
        Case("a shear", ([[1, 0.5, 0], [0, 1, 0], [0, 0, 1]],)),
        Case("a rotation with 1e-7 noise", ((rot([1, -1, 0], 2.0) + 1e-7 * np.arange(9).reshape(3, 3)).tolist(),)),
    ], random=RandomCases(seed=101, count=4, make=random_matrix)),
    Question("q2", "rot_y", 2, compare=SameRotation(atol=1e-9), title="Rot(y, theta)", cases=[
        Case("theta = pi/2", (np.pi / 2,), "visible"),
        Case("theta = 0.3", (0.3,), "visible"),
        Case("theta = pi", (np.pi,)),
        Case("a negative angle", (-2.5,)),
        Case("a small angle", (1e-3,)),
    ], random=RandomCases(seed=102, count=4, make=random_angle)),
    Question("q3", "rotate_frame", 3, compare=SameRotation(atol=1e-9), title="rotating a frame in {s} or {b}", cases=[
        Case("axis read in {s}", (RX90, RZ90, "s"), "visible"),
        Case("axis read in {b}", (RX90, RZ90, "b"), "visible"),
        Case("a general frame, axis in {b}", (rot([1, 1, 0], 1.1).tolist(), rot([0, 1, 2], 0.7).tolist(), "b")),
        Case("a general frame, axis in {s}", (rot([1, 1, 0], 1.1).tolist(), rot([0, 1, 2], 0.7).tolist(), "s")),
    ], random=RandomCases(seed=103, count=4, make=random_frames)),
    Question("q4", "R_sb_double_prime", 1, kind="value", compare=SameRotation(atol=1e-9),
             title="the frame {b''} of Chapter 1's figure", cases=[Case("the value R_sb_double_prime")]),
]

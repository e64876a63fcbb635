"""Exercise 1, rigid bodies (Chapter 1): SO(3) for stacks, an elementary rotation, rotating a frame in
{s} or {b}, a frame from three measured points, an orientation derived in SymPy, concepts."""

import numpy as np

from rigidbody import rot

from ..compare import Allclose, Choice, Mistake, SameRotation
from ..spec import Case, Question, RandomCases

EXERCISE = "ex01-rigid-bodies"

RX90 = rot([1, 0, 0], np.pi / 2).round(15).tolist()
RZ90 = rot([0, 0, 1], np.pi / 2).round(15).tolist()


def random_stack(rng):
    return ((rng.normal(size=(3, 3, 3))).round(6).tolist(),)


def random_angle(rng):
    return (float(rng.uniform(0.1, np.pi) * rng.choice([-1, 1])),)


def random_frames(rng):
    def r():
        return rot(rng.normal(size=3), rng.uniform(0.3, np.pi)).tolist()

    return r(), r(), str(rng.choice(["s", "b"]))


def random_points(rng):
    """Three markers on a random frame: q on its x-axis, r anywhere on its positive-y side of the xy-plane."""
    R, p = rot(rng.normal(size=3), rng.uniform(0.1, np.pi)), 5 * rng.normal(size=3)
    q = p + R @ [rng.uniform(0.2, 3), 0, 0]
    r = p + R @ [rng.uniform(-3, 3), rng.uniform(0.2, 3), 0]
    return p.tolist(), q.tolist(), r.tolist()


def random_angles(rng):
    return ([float(a) for a in rng.uniform(-np.pi, np.pi, size=2)],)


def other_frame(expected, args, master):
    """The rotation applied on the other side: {s} and {b} swapped."""
    if args[2] not in ("s", "b"):
        return None
    return master["rotate_frame"](args[0], args[1], "b" if args[2] == "s" else "s")


def y_along_r(expected, args, master):
    """y taken along r - p itself (not made perpendicular to x), z = x × y."""
    x = (args[1] - args[0]) / np.linalg.norm(args[1] - args[0])
    y = (args[2] - args[0]) / np.linalg.norm(args[2] - args[0])
    return np.column_stack([x, y, np.cross(x, y)])


def fixed_axes_order(expected, args, master):
    a, b = args[0]
    return rot([1, 0, 0], b) @ rot([0, 0, 1], a)


def stack(*matrices):
    return (np.array(matrices, dtype=float).tolist(),)


def marker_points(R, p, q_b, r_b):
    """Points p, p + R q_b, p + R r_b: markers on the frame (R, p) given in its own coordinates."""
    p = np.asarray(p, float)
    return p.tolist(), (p + R @ np.asarray(q_b, float)).tolist(), (p + R @ np.asarray(r_b, float)).tolist()


GENERAL = rot([1, -2, 0.5], 2.2)

QUESTIONS = [
    Question("q1", "so3_defects", 3, compare=Allclose(atol=1e-9), title="how far from SO(3), one or many", cases=[
        Case("the reflection diag(1, 1, -1)", ([[1, 0, 0], [0, 1, 0], [0, 0, -1]],), "visible"),
        Case("a stack: a rotation and twice a rotation", stack(rot([0, 0, 1], 0.5), 2 * rot([1, 2, 3], 1.0)), "visible"),
        Case("twice a rotation", ((2 * rot([1, 2, 3], 1.0)).tolist(),)),
        Case("a shear", ([[1, 0.5, 0], [0, 1, 0], [0, 0, 1]],)),
        Case("a rotation with 1e-7 noise", ((rot([1, -1, 0], 2.0) + 1e-7 * np.arange(9).reshape(3, 3)).tolist(),)),
        Case("a stack of four: rotation, shear, reflection, scaled", stack(
            rot([0, 1, 1], 2.5), [[1, 0, 0.3], [0, 1, 0], [0, 0, 1]], np.diag([-1.0, 1, 1]), 0.5 * rot([3, 0, 1], 1))),
        Case("a stack of shape (2, 2, 3, 3)", (np.array([[rot([1, 0, 0], 1), 3 * np.eye(3)],
                                                          [np.diag([1.0, -1, 1]), rot([1, 1, 1], 2) + 0.01]]).tolist(),)),
    ], random=RandomCases(seed=101, count=4, make=random_stack)),
    Question("q2", "rot_y", 2, compare=SameRotation(atol=1e-9), title="Rot(y, theta)", cases=[
        Case("theta = pi/2", (np.pi / 2,), "visible"),
        Case("theta = 0.3", (0.3,), "visible"),
        Case("theta = pi", (np.pi,)),
        Case("a negative angle", (-2.5,)),
        Case("a small angle", (1e-3,)),
    ], random=RandomCases(seed=102, count=4, make=random_angle)),
    Question("q3", "rotate_frame", 3, compare=SameRotation(atol=1e-9), title="rotating a frame in {s} or {b}",
             mistakes=(Mistake("{s} and {b} swapped: the rotation on the wrong side", other_frame),), cases=[
        Case("axis read in {s}", (RX90, RZ90, "s"), "visible"),
        Case("axis read in {b}", (RX90, RZ90, "b"), "visible"),
        Case("a general frame, axis in {b}", (rot([1, 1, 0], 1.1).tolist(), rot([0, 1, 2], 0.7).tolist(), "b")),
        Case("a general frame, axis in {s}", (rot([1, 1, 0], 1.1).tolist(), rot([0, 1, 2], 0.7).tolist(), "s")),
        Case("frame 'x' is no frame", (RX90, RZ90, "x"), raises="ValueError"),
        Case("frame 'S' (upper case) is no frame", (RX90, RZ90, "S"), raises="ValueError"),
    ], random=RandomCases(seed=103, count=4, make=random_frames)),
    Question("q4", "R_sb_double_prime", 1, kind="value", compare=SameRotation(atol=1e-9),
             title="the frame {b''} of Chapter 1's figure", cases=[Case("the value R_sb_double_prime")]),
    Question("q5", "frame_from_points", 5, compare=SameRotation(atol=1e-9), title="a frame from three markers",
             mistakes=(Mistake("y taken along r - p, not made perpendicular to x", y_along_r),), cases=[
        Case("markers of a quarter turn about z", ([1, 0, 0], [1, 2, 0], [0, 1, 0]), "visible"),
        Case("a general frame, r not perpendicular", marker_points(GENERAL, [1, 2, 3], [2, 0, 0], [1.5, 0.7, 0]), "visible"),
        Case("q and p coincide", ([1, 1, 1], [1, 1, 1], [0, 2, 0]), "visible", raises="ValueError"),
        Case("r on the negative-y side of the x axis", marker_points(GENERAL, [0, 0, 0], [1, 0, 0], [-2, 0.4, 0])),
        Case("far from the origin", marker_points(rot([0, 1, 0], 0.4), [1e4, -2e4, 3e4], [0.5, 0, 0], [0.2, 0.3, 0])),
        Case("markers 1e-3 apart", marker_points(GENERAL, [1, 1, 1], [1e-3, 0, 0], [2e-4, 5e-4, 0])),
        Case("three points on a line", ([0, 0, 0], [1, 2, 3], [2, 4, 6]), raises="ValueError"),
        Case("nearly on a line (1e-12 off)", ([0, 0, 0], [1, 0, 0], [2, 1e-12, 0]), raises="ValueError"),
        Case("r and p coincide", ([1, 0, 0], [2, 0, 0], [1, 0, 0]), raises="ValueError"),
    ], random=RandomCases(seed=105, count=4, make=random_points)),
    Question("q6", "R_alpha_beta", 3, kind="expression", symbols=("alpha", "beta"), compare=SameRotation(atol=1e-9),
             title="Rot(z, alpha) then Rot(x, beta) about the body's own x",
             mistakes=(Mistake("{s} and {b} swapped: the product in the other order", fixed_axes_order),), cases=[
        Case("alpha = 0.3, beta = 0.5", ([0.3, 0.5],), "visible"),
        Case("alpha = 2, beta = -1", ([2.0, -1.0],)),
        Case("alpha = -2.5, beta = 3", ([-2.5, 3.0],)),
    ], random=RandomCases(seed=106, count=4, make=random_angles)),
    Question("q7", "q7_answers", 3, kind="choices", compare=Choice(), title="concepts", cases=[
        Case("statement 1: the columns of R_sb", (0,)),
        Case("statement 2: an axis fixed in {s}", (1,)),
        Case("statement 3: do rotations commute?", (2,)),
    ]),
]

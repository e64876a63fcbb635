"""Exercise 4, exponential coordinates (Chapter 4): Rodrigues' formula, the angle, a log3 that never
fails, the angle of a composition (derivation), coordinates with any angle (batches), concepts."""

import numpy as np

from rigidbody import rot, skew

from ..compare import Allclose, Choice, ExponentialCoordinates, Mistake, SameRotation
from ..spec import Case, Question, RandomCases

EXERCISE = "ex04-exponential-coordinates"


def R(axis, theta):
    return (rot(axis, theta).tolist(),)


def half_turn_product(axis, gap, seed, noise=0.0):
    """Q Rot(Q^T a, pi - gap) Q^T for a random rotation Q, each product rounded: a near-half-turn as real
    ones arise, whose skew part has lost its relative accuracy (plus ``noise`` in every entry)."""
    rng = np.random.default_rng(seed)
    Q = rot(rng.normal(size=3), rng.uniform(0.5, 3.0))
    M = Q @ rot(Q.T @ np.asarray(axis, float), np.pi - gap) @ Q.T
    return (M + noise * rng.normal(size=(3, 3))).tolist(),


def random_axis_angle(rng):
    return (2 * rng.normal(size=3)).tolist(), float(rng.uniform(0.1, np.pi))


def random_rotation(rng):
    return R(rng.normal(size=3), rng.uniform(0.05, np.pi - 0.05))


def random_near_half_turn(rng):
    return half_turn_product(rng.normal(size=3), 10.0 ** rng.uniform(-12, -5), int(rng.integers(1 << 30)))


def random_log_case(rng):
    """A random rotation or, as often, a near-half-turn built as a product."""
    return random_near_half_turn(rng) if rng.uniform() < 0.5 else random_rotation(rng)


def random_time(rng):
    return ([float(rng.uniform(0.05, 3.0))],)


def random_coordinates(rng):
    axes = rng.normal(size=(4, 3))
    angles = rng.uniform(0.1, 6 * np.pi, size=(4, 1))
    return ((axes / np.linalg.norm(axes, axis=-1, keepdims=True) * angles).tolist(),)


def raw_axis_rodrigues(expected, args, master):
    """Rodrigues' formula with the axis as given, not made unit."""
    W = skew(args[0])
    return np.eye(3) + np.sin(args[1]) * W + (1 - np.cos(args[1])) * W @ W


def angles_added(expected, args, master):
    return np.asarray(2 * args[0][0])


def not_flipped(expected, args, master):
    """The angle wrapped to [0, 2 pi) but not brought into [0, pi] (the axis kept)."""
    w = np.asarray(args[0], float)
    theta = np.linalg.norm(w, axis=-1, keepdims=True)
    return np.divide(w, theta, out=np.zeros_like(w), where=theta > 0) * np.mod(theta, 2 * np.pi)


def coordinates(*rows):
    return (np.array(rows, dtype=float).tolist(),)


UNIT = np.array([2.0, -1.0, 2.0]) / 3

QUESTIONS = [
    Question("q1", "rodrigues", 3, compare=SameRotation(atol=1e-9), title="Rot(omega_hat, theta)",
             mistakes=(Mistake("Rodrigues' formula with the axis not normalised", raw_axis_rodrigues),), cases=[
        Case("the z axis, 90 deg", ([0, 0, 1], np.pi / 2), "visible"),
        Case("an axis (1, 1, 1), not unit", ([1, 1, 1], 2.1), "visible"),
        Case("the zero axis: no direction", ([0, 0, 0], 1.0), "visible", raises="ValueError"),
        Case("an axis of length 5", ([0, 0, 5], 1.0)),
        Case("a tiny axis", ([1e-9, -2e-9, 2e-9], 0.7)),
        Case("theta near 0", ([1, 2, 2], 1e-6)),
        Case("theta = pi", ([2, -1, 2], np.pi)),
        Case("a negative angle", ([0, 1, 0], -1.2)),
        Case("theta past 2 pi", ([3, 0, -4], 7.0)),
        Case("the zero axis, angle 0", ([0, 0, 0], 0.0), raises="ValueError"),
    ], random=RandomCases(seed=401, count=4, make=random_axis_angle)),
    Question("q2", "rotation_angle", 2, compare=Allclose(atol=1e-12, rtol=1e-9), title="theta of R", cases=[
        Case("Rot(z, 90 deg)", R([0, 0, 1], np.pi / 2), "visible"),
        Case("theta = 1e-9", R([1, 2, 2], 1e-9), "visible", atol=1e-20),
        Case("theta = 1e-12 about (3, 1, -2)", R([3, 1, -2], 1e-12), atol=1e-23),
        Case("theta = pi", ([[1, 0, 0], [0, -1, 0], [0, 0, -1]],)),
        Case("theta = pi - 1e-6", R([0.6, 0, 0.8], np.pi - 1e-6)),
        Case("a product near a half turn", half_turn_product([1, 2, 3], 1e-7, 11)),
    ], random=RandomCases(seed=402, count=4, make=random_rotation)),
    Question("q3", "log3", 5, compare=ExponentialCoordinates(atol=1e-7), title="exponential coordinates of R", cases=[
        Case("Rot(z, 90 deg)", R([0, 0, 1], np.pi / 2), "visible"),
        Case("Rot((1, 2, 2)/3, 2.0)", R([1, 2, 2], 2.0), "visible"),
        Case("a product near a half turn, pi - 1e-10", half_turn_product(UNIT, 1e-10, 1), "visible"),
        Case("theta near 0", R([1, 2, 2], 1e-9), atol=1e-13),
        Case("theta = pi about x", ([[1, 0, 0], [0, -1, 0], [0, 0, -1]],)),
        Case("theta = pi about (2, -1, 2)/3", R([2, -1, 2], np.pi)),
        Case("a product near a half turn, pi - 1e-8", half_turn_product([0, 1, 1], 1e-8, 2)),
        Case("a product near a half turn, pi - 1e-6", half_turn_product([-1, 0.5, 0.2], 1e-6, 3)),
        Case("a product near a half turn with 1e-13 noise", half_turn_product([1, -3, 2], 1e-9, 4, noise=1e-13)),
        Case("theta = 3 pi / 4 about y", R([0, 1, 0], 0.75 * np.pi)),
        Case("a rotation with 1e-10 noise", ((rot([3, 1, -2], 1.3) + 1e-10 * np.eye(3)[::-1]).tolist(),)),
    ], random=RandomCases(seed=403, count=6, make=random_log_case)),
    Question("q4", "R_example", 1, kind="value", compare=SameRotation(atol=1e-9),
             title="the rotation of omega_hat = (0, 0.866, 0.5), theta = 30 deg", cases=[Case("the value R_example")]),
    Question("q5", "theta_of_t", 3, kind="expression", symbols=("t",), compare=Allclose(atol=1e-9),
             title="the angle of Rot(z, t) Rot(x, t)",
             mistakes=(Mistake("the two angles added: angles about different axes do not add", angles_added),), cases=[
        Case("t = 0.5", ([0.5],), "visible"),
        Case("t = 1", ([1.0],)),
        Case("t = 2.5", ([2.5],)),
    ], random=RandomCases(seed=405, count=4, make=random_time)),
    Question("q6", "canonical_coordinates", 4, compare=ExponentialCoordinates(atol=1e-9),
             title="exponential coordinates with theta in [0, pi]",
             mistakes=(Mistake("the angle wrapped to [0, 2 pi) but the axis not flipped past pi", not_flipped),), cases=[
        Case("theta = 4 about z", ([0, 0, 4.0],), "visible"),
        Case("a batch: theta = 1, 7 and 4 about x", coordinates([1, 0, 0], [7, 0, 0], [4, 0, 0]), "visible"),
        Case("theta = 2 pi is no rotation; theta = 2 pi + 1", coordinates(2 * np.pi * UNIT, (2 * np.pi + 1) * UNIT)),
        Case("theta = 3 pi: a half turn", ((3 * np.pi * UNIT).tolist(),)),
        Case("theta = 5 about (1, 2, 2)/3", ((5.0 * np.array([1, 2, 2]) / 3).tolist(),)),
        Case("theta = 20 about (3, 0, -4)/5", ((20.0 * np.array([3, 0, -4]) / 5).tolist(),)),
        Case("a batch with zero rows", coordinates([0, 0, 0], [0, 4, 0], [0, 0, 0], [-9, 0, 0])),
        Case("a batch of shape (2, 2, 3)", ((np.array([[[1, 0, 0], [0, 5, 0]], [[0, 0, -4], [6, 6, 6]]], float)).tolist(),)),
    ], random=RandomCases(seed=406, count=4, make=random_coordinates)),
    Question("q7", "q7_answers", 2, kind="choices", compare=Choice(), title="concepts", cases=[
        Case("statement 1: the logarithm at theta = pi", (0,)),
        Case("statement 2: atan2, not arccos", (1,)),
        Case("statement 3: is the exponential one-to-one?", (2,)),
    ]),
]

"""Exercise 5, integrating angular velocity (Chapter 5): one exponential step (zero rate, turns past pi,
the side it multiplies), orientation from a gyroscope log to second order, Runge-Kutta's length factor
derived in SymPy, the nearest rotation of a stack, the order of a method from its errors, concepts."""

import numpy as np

from rigidbody import rot

from ..compare import Allclose, Choice, Mistake
from ..spec import Case, Question, RandomCases

EXERCISE = "ex05-integrating-angular-velocity"

I3 = np.eye(3).tolist()


def worked_example_log(n_samples, h):
    """The body rates of Chapter 2's worked example, omega_b(t) = (2, sin 2t, cos 2t), at t_k = k h."""
    times = h * np.arange(n_samples)
    return np.stack([np.full_like(times, 2.0), np.sin(2 * times), np.cos(2 * times)], axis=-1).tolist()


def random_step(rng):
    return rot(rng.normal(size=3), rng.uniform(0, np.pi)).tolist(), (3 * rng.normal(size=3)).tolist(), float(rng.uniform(0.01, 1.0))


def random_log(rng):
    n, h = int(rng.integers(3, 30)), float(rng.uniform(0.01, 0.1))
    times = h * np.arange(n)
    a, b, f = rng.normal(size=3), rng.normal(size=3), rng.uniform(0.5, 3.0)
    samples = a + np.outer(np.sin(f * times), b)  # a rate that changes along the log
    return rot(rng.normal(size=3), rng.uniform(0, np.pi)).tolist(), samples.tolist(), h


def random_x(rng):
    return ([float(rng.uniform(0.05, 2.5))],)


def drifted(R, omega, h):
    """An Euler step R (I + h [omega]) from a rotation: off SO(3)."""
    x, y, z = omega
    return (np.asarray(R) @ (np.eye(3) + h * np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]]))).tolist()


def random_stack(rng):
    n = int(rng.integers(1, 5))
    return ([(rot(rng.normal(size=3), rng.uniform(0, np.pi)) + 0.05 * rng.normal(size=(3, 3))).tolist() for _ in range(n)],)


def random_errors(rng):
    n, p = int(rng.integers(3, 8)), float(rng.uniform(0.5, 5.0))
    steps = 0.5 ** np.arange(1, n + 1) * rng.uniform(0.5, 2.0)
    errors = rng.uniform(0.1, 10.0) * steps**p * np.exp(0.2 * rng.normal(size=n))
    order = rng.permutation(n)
    return steps[order].tolist(), errors[order].tolist()


def turn_on_left(expected, args, master):
    """e^{[omega] h} R: the turn multiplied on the left, as for a fixed-frame rate."""
    R = np.asarray(args[0], dtype=float)
    return (R.T @ expected) @ R if R.shape == (3, 3) else None


def start_sample(expected, args, master):
    """Each step fed the sample at its start (a first-order rule)."""
    R0, samples, h = args
    if np.ndim(samples) != 2 or len(samples) < 2:
        return None
    out = [np.asarray(R0, dtype=float)]
    for w in samples[:-1]:
        out.append(master["exp_step"](out[-1], w, h))
    return np.array(out)


def turns_on_left(expected, args, master):
    """Each step's turn multiplied on the left of R_k."""
    R0, samples, h = args
    if np.ndim(samples) != 2 or len(samples) < 2:
        return None
    samples = np.asarray(samples, dtype=float)
    out = [np.asarray(R0, dtype=float)]
    for k in range(len(samples) - 1):
        out.append(master["exp_step"](np.eye(3), (samples[k] + samples[k + 1]) / 2, h) @ out[-1])
    return np.array(out)


def length_not_squared(expected, args, master):
    return np.sqrt(expected)


def euler_factor(expected, args, master):
    """1 + x^2, the squared stretch of an Euler step (eq-euler-gram), not Runge-Kutta's."""
    return np.asarray(1 + args[0][0] ** 2)


def gram_schmidt(expected, args, master):
    """Gram-Schmidt on the columns: a rotation near M, not the nearest."""
    M = np.asarray(args[0], dtype=float)
    q1 = M[..., :, 0] / np.linalg.norm(M[..., :, 0], axis=-1, keepdims=True)
    m2 = M[..., :, 1] - np.sum(q1 * M[..., :, 1], axis=-1, keepdims=True) * q1
    q2 = m2 / np.linalg.norm(m2, axis=-1, keepdims=True)
    return np.stack([q1, q2, np.cross(q1, q2)], axis=-1)


def end_points(expected, args, master):
    """The slope between the first and the last point only, not the least-squares fit."""
    steps, errors = (np.asarray(a, dtype=float) for a in args)
    if len(steps) < 3 or np.any(steps <= 0) or np.any(errors <= 0):
        return None
    return np.asarray((np.log(errors[-1]) - np.log(errors[0])) / (np.log(steps[-1]) - np.log(steps[0])))


GENERAL = rot([1, -2, 2], 2.5).tolist()
QUESTIONS = [
    Question("q1", "exp_step", 3, compare=Allclose(atol=1e-9, rtol=0.0),
             title="one exponential step", mistakes=(Mistake("the turn on the left of R, as for a fixed-frame rate", turn_on_left),),
             cases=[
        Case("a quarter turn about z from I", (I3, [0.0, 0.0, np.pi / 2], 1.0), "visible"),
        Case("about the body's x-axis from Rot(z, 0.3)", (rot([0, 0, 1], 0.3).tolist(), [1.0, 0.0, 0.0], 0.5), "visible"),
        Case("a turn of 4 rad, past pi", (GENERAL, [0.0, 2.0, 0.0], 2.0), "visible"),
        Case("a rate of 1e-9 rad/s", (GENERAL, [1e-9, -2e-9, 0.0], 0.5), atol=1e-14),
        Case("a general rotation and rate", (GENERAL, [0.3, -1.2, 2.0], 0.25)),
    ], random=RandomCases(seed=501, count=4, make=random_step)),
    Question("q2", "integrate_gyro", 5, compare=Allclose(atol=1e-9), title="orientation from a gyroscope log",
             mistakes=(Mistake("each step fed the sample at its start, a first-order rule", start_sample),
                       Mistake("each turn multiplied on the left of R_k", turns_on_left)), cases=[
        Case("a constant rate about z, 5 samples", (I3, [[0.0, 0.0, np.pi / 2]] * 5, 0.5), "visible"),
        Case("the worked example's motion, 11 samples at h = 0.1", (I3, worked_example_log(11, 0.1), 0.1), "visible"),
        Case("one sample: R_0 alone", (GENERAL, [[1.0, 2.0, 3.0]], 0.1), "visible"),
        Case("a log of shape (4, 2)", (I3, [[1.0, 2.0]] * 4, 0.1), raises="ValueError"),
        Case("the worked example from a turned start, 201 samples at h = 0.01", (GENERAL, worked_example_log(201, 0.01), 0.01)),
        Case("a rate that reverses", (I3, [[0.0, 3.0 - k, 0.5 * k] for k in range(7)], 0.2)),
    ], random=RandomCases(seed=502, count=3, make=random_log)),
    Question("q3", "rk4_length_factor", 3, kind="expression", symbols=("x",), compare=Allclose(atol=1e-12, rtol=0.0),
             title="Runge-Kutta's length factor",
             mistakes=(Mistake("|p(ix)|, not its square", length_not_squared),
                       Mistake("1 + x^2, Euler's squared stretch", euler_factor)), cases=[
        Case("x = 0.5", ([0.5],), "visible"),
        Case("x = 0.1", ([0.1],)),
        Case("x = 1", ([1.0],)),
        Case("x = 2", ([2.0],)),
    ], random=RandomCases(seed=503, count=3, make=random_x)),
    Question("q4", "nearest_rotation", 3, compare=Allclose(atol=1e-9), title="the nearest rotation, for a stack",
             mistakes=(Mistake("Gram-Schmidt on the columns, a rotation near M but not the nearest", gram_schmidt),), cases=[
        Case("a rotation stretched along two of its axes", ((np.asarray(GENERAL) @ np.diag([1.1, 1.0, 0.9])).tolist(),),
             "visible"),
        Case("an Euler step from a rotation", (drifted(GENERAL, [0.5, -1.0, 2.0], 0.1),), "visible"),
        Case("a reflection", (np.diag([1.0, 1.0, -1.0]).tolist(),), "visible", raises="ValueError"),
        Case("a stack of three drifted matrices",
             ([drifted(rot([0, 0, 1], 0.4 * k), [1.0, k, -0.5], 0.2) for k in range(3)],)),
        Case("twice a rotation", ((2 * np.asarray(GENERAL)).tolist(),)),
        Case("a stack with a reflection in it", ([GENERAL, np.diag([-1.0, 1.0, 1.0]).tolist()],), raises="ValueError"),
    ], random=RandomCases(seed=504, count=3, make=random_stack)),
    Question("q5", "convergence_order", 3, compare=Allclose(atol=1e-9), title="the order from the errors",
             mistakes=(Mistake("the slope between the first and last points, not the least-squares fit", end_points),), cases=[
        Case("errors 3 h^2, exactly", ([0.1, 0.05, 0.025, 0.0125], [3e-2, 7.5e-3, 1.875e-3, 4.6875e-4]), "visible"),
        Case("a fourth-order method, measured",
             ([0.125, 0.0625, 0.03125, 0.015625], [3.1e-4, 1.7e-5, 1.25e-6, 7.0e-8]), "visible"),
        Case("a zero error", ([0.1, 0.05], [1e-3, 0.0]), "visible", raises="ValueError"),
        Case("steps in no order", ([0.02, 0.08, 0.01, 0.04], [2.2e-4, 3.1e-3, 5.0e-5, 8.9e-4])),
        Case("two runs", ([0.2, 0.1], [0.05, 0.02])),
        Case("a negative step", ([0.1, -0.05, 0.025], [1e-2, 5e-3, 2.5e-3]), raises="ValueError"),
    ], random=RandomCases(seed=505, count=3, make=random_errors)),
    Question("q6", "q6_answers", 3, kind="choices", compare=Choice(), title="concepts", cases=[
        Case("statement 1: which side the turn multiplies", (0,)),
        Case("statement 2: Euler put back onto SO(3)", (1,)),
        Case("statement 3: a bias at rest", (2,)),
    ]),
]

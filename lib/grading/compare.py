"""How a student's answer is compared with the reference, in the grader's own process and numpy.

A comparator returns a :class:`Verdict`: ``ok``, a short ``kind`` of failure that is safe to show
for hidden cases (it never contains the expected value), and a ``detail`` shown for public cases.

>>> Allclose(atol=1e-9)([1.0, 2.0], np.array([1.0, 2.0])).ok
True
>>> v = SameRotation()(np.eye(3).tolist(), np.diag([1.0, -1.0, -1.0]))
>>> v.ok, v.kind
(False, 'wrong value')
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Verdict:
    ok: bool
    kind: str = ""
    detail: str = ""


PASS = Verdict(True)


def as_numbers(actual, expected):
    """The answer as a float array of the expected shape, or the Verdict saying why it is not one.

    >>> as_numbers("abc", np.zeros(3)).kind
    'not numbers'
    >>> as_numbers([1, 2], np.zeros(3)).kind
    'wrong shape'
    """
    try:
        arr = np.asarray(actual, dtype=float)
    except (TypeError, ValueError, OverflowError):
        return Verdict(False, "not numbers", f"the answer is not an array of numbers: {str(actual)[:200]}")
    if arr.shape != expected.shape:
        return Verdict(False, "wrong shape", f"shape {arr.shape}, expected shape {expected.shape}")
    if not np.all(np.isfinite(arr)):
        return Verdict(False, "not finite", "the answer has a NaN or infinite entry")
    return arr


def show(x):
    return np.array2string(np.asarray(x, dtype=float), precision=6, suppress_small=True, separator=", ")


class Comparator:
    """Turns the answer into numbers of the expected shape, then asks ``matches`` (ok, note)."""

    def __call__(self, actual, expected, atol=None):
        arr = as_numbers(actual, expected)
        if isinstance(arr, Verdict):
            return arr
        ok, note = self.matches(arr, expected, self.atol if atol is None else atol)
        return PASS if ok else Verdict(False, "wrong value", f"got {show(arr)}, expected {show(expected)}{note}")


@dataclass(frozen=True)
class Allclose(Comparator):
    """Entrywise |actual - expected| <= atol + rtol |expected|."""

    atol: float = 1e-9
    rtol: float = 1e-7

    def matches(self, arr, expected, atol):
        return np.allclose(arr, expected, rtol=self.rtol, atol=atol), ""


@dataclass(frozen=True)
class SameRotation(Comparator):
    """Rotations compared by R R_true^T = I (max entry error <= atol); R must also be 3x3."""

    atol: float = 1e-9

    def matches(self, arr, expected, atol):
        err = np.max(np.abs(arr @ expected.T - np.eye(3)))
        return err <= atol, f" (max |R R_true^T - I| = {err:.2g})"


@dataclass(frozen=True)
class ExponentialCoordinates(Comparator):
    """w = omega_hat theta compared entrywise; when theta is pi (within ``pi_tol``) -w is accepted too."""

    atol: float = 1e-7
    pi_tol: float = 1e-9

    def matches(self, arr, expected, atol):
        at_pi = abs(np.linalg.norm(expected) - np.pi) <= self.pi_tol
        ok = np.allclose(arr, expected, rtol=0, atol=atol) or (at_pi and np.allclose(arr, -expected, rtol=0, atol=atol))
        return ok, " (or its negative, since theta = pi)" if at_pi else ""

"""How a student's answer is compared with the reference, in the grader's own process and numpy.

A comparator returns a :class:`Verdict`: ``ok``, a short ``kind`` of failure that is safe to show
for hidden cases (it never contains the expected value), and a ``detail`` shown for public cases.
Each comparator knows the common mistakes of its kind of answer (``mistakes``: a transposed
rotation, a negated vector, ...); :func:`diagnose` names the one a wrong answer matches.

>>> Allclose(atol=1e-9)([1.0, 2.0], np.array([1.0, 2.0])).ok
True
>>> v = SameRotation()(np.eye(3).tolist(), np.diag([1.0, -1.0, -1.0]))
>>> v.ok, v.kind
(False, 'wrong value')
>>> SameRotation()(np.diag([1.0, -1.0, 1.0]) @ [[0, -1, 0], [1, 0, 0], [0, 0, 1]], np.array([[0., -1, 0], [1, 0, 0], [0, 0, 1]])).ok
False
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Verdict:
    ok: bool
    kind: str = ""
    detail: str = ""


PASS = Verdict(True)


@dataclass(frozen=True)
class Mistake:
    """A common mistake: ``answer(expected, args, master)`` is what it gives (None: not applicable here)."""

    name: str
    answer: object


def transposed(expected, args, master):
    return expected.T if expected.ndim == 2 and expected.shape[0] == expected.shape[1] else None


def negated(expected, args, master):
    return -expected if np.any(expected) else None


TRANSPOSED = Mistake("the transpose of the answer: the inverse rotation, or a product in the wrong order", transposed)
NEGATED = Mistake("the negative of the answer: a flipped sign (of theta, of the axis, or of a cross product)", negated)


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
    """Numbers as a student reads them, on one line: seven significant digits, tiny ones too (1e-09, not 0.).

    >>> show([[1e-9, 2.0], [-0.0, 3]])
    '[[1e-09, 2], [0, 3]]'
    """
    text = np.array2string(np.asarray(x, dtype=float), separator=", ", max_line_width=10**6,
                           formatter={"float_kind": lambda v: f"{v + 0.0:.7g}"})
    return " ".join(text.split())


class Comparator:
    """Turns the answer into numbers of the expected shape, then asks ``matches`` (ok, note)."""

    mistakes = ()

    def __call__(self, actual, expected, atol=None):
        arr = as_numbers(actual, expected)
        if isinstance(arr, Verdict):
            return arr
        ok, note = self.matches(arr, expected, self.atol if atol is None else atol)
        if ok:
            return PASS
        gap = f" (largest difference {np.max(np.abs(arr - expected)):.2g})" if not note else ""
        return Verdict(False, "wrong value", f"got {show(arr)}, expected {show(expected)}{note}{gap}")


@dataclass(frozen=True)
class Allclose(Comparator):
    """Entrywise |actual - expected| <= atol + rtol |expected|."""

    atol: float = 1e-9
    rtol: float = 1e-7
    mistakes: tuple = (TRANSPOSED, NEGATED)

    def matches(self, arr, expected, atol):
        return np.allclose(arr, expected, rtol=self.rtol, atol=atol), ""


@dataclass(frozen=True)
class SameRotation(Comparator):
    """Rotations compared by R R_true^T = I (max entry error <= atol); R must also be 3x3."""

    atol: float = 1e-9
    mistakes: tuple = (TRANSPOSED,)

    def matches(self, arr, expected, atol):
        err = np.max(np.abs(arr @ expected.T - np.eye(3)))
        return err <= atol, f" (max |R R_true^T - I| = {err:.2g})"


@dataclass(frozen=True)
class ExponentialCoordinates(Comparator):
    """w = omega_hat theta compared entrywise (over the last axis of a batch); at theta = pi
    (within ``pi_tol``) -w is accepted too."""

    atol: float = 1e-7
    pi_tol: float = 1e-9
    mistakes: tuple = (NEGATED,)

    def matches(self, arr, expected, atol):
        at_pi = np.abs(np.linalg.norm(expected, axis=-1, keepdims=True) - np.pi) <= self.pi_tol
        close = np.all(np.abs(arr - expected) <= atol, axis=-1, keepdims=True)
        flipped = np.all(np.abs(arr + expected) <= atol, axis=-1, keepdims=True)
        return bool(np.all(close | (at_pi & flipped))), " (or its negative, since theta = pi)" if at_pi.any() else ""


@dataclass(frozen=True)
class UnitQuaternion(Comparator):
    """A unit quaternion (scalar first) compared entrywise, -q accepted too: q and -q are the same
    rotation (the double cover), so either is right.

    >>> UnitQuaternion()([0.0, -1.0, 0.0, 0.0], np.array([0.0, 1.0, 0.0, 0.0])).ok
    True
    """

    atol: float = 1e-9
    mistakes: tuple = ()

    def matches(self, arr, expected, atol):
        return bool(np.all(np.abs(arr - expected) <= atol) or np.all(np.abs(arr + expected) <= atol)), " (or its negative)"


@dataclass(frozen=True)
class Choice:
    """A conceptual question's letter: case k compares letter k of the answer (a string such as "bda")."""

    mistakes: tuple = ()

    def __call__(self, actual, expected, atol=None):
        index, want = int(expected[0]), str(expected[1])
        if not isinstance(actual, str) or not actual.isascii():
            return Verdict(False, "not letters", f'the answer is not a string of letters such as "{"a" * (index + 1)}"')
        letters = actual.replace(" ", "").replace(",", "").lower()
        if len(letters) <= index:
            return Verdict(False, "no letter", f"the answer has {len(letters)} letters; statement {index + 1} has none")
        got = letters[index]
        return PASS if got == want else Verdict(False, "wrong choice", f"statement {index + 1}: chose ({got})")


def raised_verdict(result, expected_error):
    """The Verdict of a case whose right outcome is raising ``expected_error`` (an exception's name)."""
    error = result.get("error", "") if isinstance(result, dict) else ""
    if error.split(":", 1)[0] == expected_error:
        return PASS
    if error:
        return Verdict(False, "wrong exception", f"raised {error}, expected {expected_error} with a message saying what is wrong")
    return Verdict(False, "no exception", f"returned a value, expected {expected_error} (this input has no right answer)")


def unearned(raises, passed):
    """For each case of one group (``raises[k]``: the exception case k must raise, or None; ``passed[k]``: whether
    it passed), the Verdict that fails an error case which raised as it should when a case of its group that
    asks for a value failed, else None: raising the right error is no work by itself, so it counts only beside
    right values (a stub that raises everywhere earns nothing).

    >>> first, second = unearned([None, "ValueError"], [False, True])
    >>> first, second.ok, second.detail
    (None, False, 'raised ValueError as it should, but an error case counts only when the other cases of its group pass (1 failed)')
    >>> unearned([None, "ValueError"], [True, True])
    [None, None]
    """
    failed = sum(1 for error, ok in zip(raises, passed, strict=True) if error is None and not ok)
    return [Verdict(False, "right error, values wrong", f"raised {error} as it should, but an error case counts only "
                    f"when the other cases of its group pass ({failed} failed)") if failed and error and ok else None
            for error, ok in zip(raises, passed, strict=True)]


def looks_like(arr, mistake, atol=None):
    """Whether an answer matches a common mistake's answer: entrywise, to 1e-6 relative (a mistake's
    answer need not be a rotation, so the question's own comparison would not do).

    >>> looks_like(np.array([1.0, 2.0]), np.array([1.0, 2.0 + 1e-9])), looks_like(np.array([1.0]), np.array([1.1]))
    (True, False)
    """
    return bool(np.allclose(arr, mistake, rtol=1e-6, atol=max(atol or 0.0, 1e-8)))


def diagnose(question, actual, expected, alternatives, atol=None):
    """The name of the first common mistake that ``actual`` matches (``alternatives``: their answers), or ''.

    A mistake must be wrong by the question's own comparison; the answer matches it by :func:`looks_like`
    and fits it strictly better than it fits the right answer (an answer of 0 against an expected 1e-9
    is a plain miss, not "the negative of the answer").
    """
    for name, alternative in alternatives:
        if alternative is None or question.compare(alternative, expected, atol=atol).ok:
            continue
        arr = as_numbers(actual, alternative)
        if (not isinstance(arr, Verdict) and looks_like(arr, alternative, atol)
                and np.max(np.abs(arr - alternative), initial=0.0) < np.max(np.abs(arr - expected), initial=0.0)):
            return name
    return ""

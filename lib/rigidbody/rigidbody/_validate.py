"""Input checks shared by the one-item and the batch path: clear errors instead of NaN or deep tracebacks.

The dispatcher (``_dispatch.py``) turns each input into a float array of the right trailing shape
(:func:`as_vectors`, :func:`as_matrices`) and checks it for NaN and infinity
(:func:`require_finite`). The messages are built here, so that both paths raise the same
ValueError for the same bad input, and a batch names its worst item (:func:`worst_item`).
"""

import math
import reprlib

import numpy as np

_repr = reprlib.Repr()
_repr.maxstring = _repr.maxother = 60
_short = _repr.repr  # error messages quote the input, shortened


def _not_real(x, name, expected):
    """The ValueError for an input that numpy cannot read as real numbers."""
    return ValueError(f"{name} must be {expected} of real numbers; got {_short(x)}")


def as_vectors(x, name="w", n=3):
    """``x`` as a float array of shape (..., n), or a ValueError saying what is wrong with its shape.

    Finiteness is checked afterwards (:func:`require_finite`). Quaternions are vectors with ``n=4``.

    >>> as_vectors([1, 2, 3]).shape
    (3,)
    >>> as_vectors([1, 2])
    Traceback (most recent call last):
    ...
    ValueError: w must have shape (..., 3); got shape (2,)
    >>> as_vectors([1, 0, 0], "q", n=4)
    Traceback (most recent call last):
    ...
    ValueError: q must have shape (..., 4); got shape (3,)
    """
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise _not_real(x, name, f"an array of shape (..., {n})") from exc
    if arr.ndim == 0 or arr.shape[-1] != n:
        raise ValueError(f"{name} must have shape (..., {n}); got shape {arr.shape}")
    return arr


def as_matrices(M, name="R", n=3):
    """``M`` as a float array of shape (..., n, n), or a ValueError saying what is wrong with its shape.

    >>> as_matrices(np.eye(3)).shape
    (3, 3)
    """
    try:
        arr = np.asarray(M, dtype=float)
    except (TypeError, ValueError) as exc:
        raise _not_real(M, name, f"an array of shape (..., {n}, {n})") from exc
    if arr.shape == (n, n):  # one matrix: the common call
        return arr
    if arr.ndim < 2 or arr.shape[-2:] != (n, n):
        raise ValueError(f"{name} must have shape (..., {n}, {n}); got shape {arr.shape}")
    return arr


def as_square_matrices(A, name="A"):
    """``A`` as a finite float array of shape (..., n, n) for any n >= 1.

    >>> as_square_matrices([[0.0, 1.0], [-1.0, 0.0]]).shape
    (2, 2)
    """
    try:
        arr = np.asarray(A, dtype=float)
    except (TypeError, ValueError) as exc:
        raise _not_real(A, name, "a square matrix") from exc
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or arr.shape[-1] == 0:
        raise ValueError(f"{name} must be square, of shape (..., n, n) with n >= 1; got shape {arr.shape}")
    require_finite(arr, name)
    return arr


def not_finite(name):
    """The ValueError for an input with a NaN or infinite entry (both paths raise this one)."""
    return ValueError(f"{name} must be finite; got a NaN or infinite entry")


def require_finite(arr, name):
    """Raise :func:`not_finite` unless every entry of ``arr`` is finite.

    >>> require_finite(np.array([[1.0, np.inf]]), "w")
    Traceback (most recent call last):
    ...
    ValueError: w must be finite; got a NaN or infinite entry
    """
    if not np.isfinite(arr).all():
        raise not_finite(name)


def every(condition):
    """True when a check holds for one item (a bool) or for every item of a batch (an array of bools).

    >>> every(True), every(np.array([True, False]))
    (True, False)
    """
    return condition if condition.__class__ is bool else bool(np.all(condition))


def vector_norms(v):
    """Euclidean norms of (..., 3) vectors, without overflow or underflow in the squares.

    >>> big, tiny = vector_norms(np.array([3e300, 4e300, 0.0])), vector_norms(np.array([3e-300, 4e-300, 0.0]))
    >>> round(float(big / 5e300), 12), round(float(tiny / 5e-300), 12)  # 5e300 and 5e-300, not inf and 0
    (1.0, 1.0)
    """
    return np.hypot(np.hypot(v[..., 0], v[..., 1]), v[..., 2])


def worst_item(name, badness):
    """``name`` for a single item, ``name[i, j]`` naming the worst item of a batch (largest badness).

    >>> worst_item("R", np.array(0.5)), worst_item("R", np.array([[0.0, 2.0], [1.0, 0.0]]))
    ('R', 'R[0, 1]')
    """
    if np.ndim(badness) == 0:
        return name
    index = np.unravel_index(np.argmax(badness), badness.shape)
    return f"{name}[{', '.join(str(int(i)) for i in index)}]"


def norm_overflows(name):
    """The ValueError for a vector whose norm is past float64 range (both paths raise this one)."""
    return ValueError(f"{name} is too large: its norm |{name}| overflows float64; expected |{name}| < 1e308")


def not_a_rotation(name, orthogonality_error, det, tol):
    """The ValueError for a matrix that is not in SO(3) (both paths raise this one).

    ``orthogonality_error`` is max |R^T R - I| and ``det`` is det R, a float each for one matrix or
    arrays of the batch shape, of which the message names the worst matrix.

    >>> not_a_rotation("R", 3.0, 8.0, 1e-6)
    ValueError('R is not a rotation matrix: max |R^T R - I| is 3; expected at most 1e-06')
    >>> not_a_rotation("R", np.array([0.0, 0.0]), np.array([1.0, -1.0]), 1e-6)
    ValueError('R[1] is not a rotation matrix: det R is -1 (a reflection); expected det R = +1')
    """
    error, det = np.asarray(orthogonality_error), np.asarray(det)
    worst = error if not error.max() <= tol else -det  # a NaN error is the worst
    index = np.unravel_index(np.argmax(worst), worst.shape)  # argmax finds a NaN first
    where, orthogonality_error, det = worst_item(name, worst), error[index], det[index]
    if not orthogonality_error <= tol:  # a NaN fails too
        return ValueError(
            f"{where} is not a rotation matrix: max |R^T R - I| is {orthogonality_error:.3g}; expected at most {tol:g}"
        )
    return ValueError(f"{where} is not a rotation matrix: det R is {det:.3g} (a reflection); expected det R = +1")


def not_skew(name, defect, tol):
    """The ValueError for a matrix W that is not skew-symmetric: ``defect`` is max |W + W^T|/2 (a float,
    or an array over a batch, of which the message names the worst matrix).

    >>> not_skew("W", 1.0, 1e-9)
    ValueError('W is not skew-symmetric: |W + W^T|/2 reaches 1; expected at most 1e-09')
    """
    where, defect = worst_item(name, defect), np.max(defect)
    return ValueError(f"{where} is not skew-symmetric: |W + W^T|/2 reaches {defect:.3g}; expected at most {tol:g}")


def zero_vector(name):
    """The ValueError for a zero vector where a direction is needed (an axis)."""
    return ValueError(f"{name} must be a nonzero vector; got a zero vector, which has no direction")


def unit_axes(axis, name="axis"):
    """The unit vectors along ``axis`` (..., 3); raises ValueError for a zero, non-finite or misshaped axis.

    The norm is computed without overflow or underflow, so [1e-200, 0, 0] and [1e300, 0, 0] work.

    >>> unit_axes([0, 0, 2])
    array([0., 0., 1.])
    """
    axis = as_vectors(axis, name)
    require_finite(axis, name)
    norm = vector_norms(axis)[..., None]
    if np.any(norm == 0):
        raise zero_vector(name)
    return axis / norm


def all_finite(x):
    """True when every entry is finite, of a tuple of Python floats (one item) or of an array (a batch).

    >>> all_finite((1.0, 2.0)), all_finite(np.array([1.0, np.inf]))
    (True, False)
    """
    if x.__class__ is tuple:
        return math.isfinite(sum(x)) or all(map(math.isfinite, x))  # a sum is finite if every term is
    return bool(np.isfinite(x).all())

"""Input checks shared by the numeric functions: clear errors instead of NaN or deep tracebacks."""

import numpy as np


def as_vectors(x, name="w"):
    """Return ``x`` as a float array of shape (..., 3), or raise ValueError saying what is wrong.

    >>> as_vectors([1, 2, 3]).shape
    (3,)
    """
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of real numbers of shape (..., 3); got {x!r}") from exc
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., 3); got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got a NaN or infinite entry")
    return arr


def as_matrices(M, name="R", n=3):
    """Return ``M`` as a float array of shape (..., n, n), or raise ValueError saying what is wrong.

    >>> as_matrices(np.eye(3)).shape
    (3, 3)
    """
    try:
        arr = np.asarray(M, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of real numbers of shape (..., {n}, {n}); got {M!r}") from exc
    if arr.ndim < 2 or arr.shape[-2:] != (n, n):
        raise ValueError(f"{name} must have shape (..., {n}, {n}); got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got a NaN or infinite entry")
    return arr


def as_square_matrices(A, name="A"):
    """Return ``A`` as a float array of shape (..., n, n) for any n >= 1.

    >>> as_square_matrices([[0.0, 1.0], [-1.0, 0.0]]).shape
    (2, 2)
    """
    try:
        arr = np.asarray(A, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a square matrix of real numbers; got {A!r}") from exc
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or arr.shape[-1] == 0:
        raise ValueError(f"{name} must be square, of shape (..., n, n); got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got a NaN or infinite entry")
    return arr

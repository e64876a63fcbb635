"""Input checks shared by the numeric functions: clear errors instead of NaN or deep tracebacks."""

import reprlib

import numpy as np

_repr = reprlib.Repr()
_repr.maxstring = _repr.maxother = 60
_short = _repr.repr  # error messages quote the input, shortened


def _as_float_array(x, name, expected):
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be {expected} of real numbers; got {_short(x)}") from exc


def _require_finite(arr, name):
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite; got a NaN or infinite entry")


def as_vectors(x, name="w"):
    """Return ``x`` as a float array of shape (..., 3), or raise ValueError saying what is wrong.

    >>> as_vectors([1, 2, 3]).shape
    (3,)
    >>> as_vectors([1, 2])
    Traceback (most recent call last):
    ...
    ValueError: w must have shape (..., 3); got shape (2,)
    """
    arr = _as_float_array(x, name, "an array of shape (..., 3)")
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., 3); got shape {arr.shape}")
    _require_finite(arr, name)
    return arr


def as_matrices(M, name="R", n=3):
    """Return ``M`` as a float array of shape (..., n, n), or raise ValueError saying what is wrong.

    >>> as_matrices(np.eye(3)).shape
    (3, 3)
    """
    arr = _as_float_array(M, name, f"an array of shape (..., {n}, {n})")
    if arr.ndim < 2 or arr.shape[-2:] != (n, n):
        raise ValueError(f"{name} must have shape (..., {n}, {n}); got shape {arr.shape}")
    _require_finite(arr, name)
    return arr


def as_square_matrices(A, name="A"):
    """Return ``A`` as a float array of shape (..., n, n) for any n >= 1.

    >>> as_square_matrices([[0.0, 1.0], [-1.0, 0.0]]).shape
    (2, 2)
    """
    arr = _as_float_array(A, name, "a square matrix")
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or arr.shape[-1] == 0:
        raise ValueError(f"{name} must be square, of shape (..., n, n) with n >= 1; got shape {arr.shape}")
    _require_finite(arr, name)
    return arr


def vector_norms(v):
    """Euclidean norms of (..., 3) vectors, without overflow or underflow in the squares.

    >>> float(vector_norms(np.array([3e300, 4e300, 0.0]))), float(vector_norms(np.array([3e-300, 4e-300, 0.0])))
    (5e+300, 5e-300)
    """
    return np.hypot(np.hypot(v[..., 0], v[..., 1]), v[..., 2])


def worst_item(name, badness):
    """``name`` for a single item, ``name[i, j]`` naming the worst item of a batch (largest badness).

    >>> worst_item("R", np.array(0.5)), worst_item("R", np.array([[0.0, 2.0], [1.0, 0.0]]))
    ('R', 'R[0, 1]')
    """
    if badness.ndim == 0:
        return name
    index = np.unravel_index(np.argmax(badness), badness.shape)
    return f"{name}[{', '.join(str(int(i)) for i in index)}]"

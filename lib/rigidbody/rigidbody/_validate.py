"""Input checks shared by the one-item and the batch path: clear errors instead of NaN or deep tracebacks.

Every public function first turns its input into a float array of the right trailing shape
(:func:`as_vectors`, :func:`as_matrices`). One item then goes to the one-item path as Python
floats (:func:`components`, :func:`entries`); a batch is checked for NaN and infinity here
(:func:`require_finite`). The messages are built here too, so that both paths raise the same
ValueError for the same bad input.
"""

import math
import reprlib
import struct

import numpy as np

_repr = reprlib.Repr()
_repr.maxstring = _repr.maxother = 60
_short = _repr.repr  # error messages quote the input, shortened
_three_floats = struct.Struct("3d").unpack  # the components of a C-contiguous float64 (3,) array
_nine_floats = struct.Struct("9d").unpack  # the entries of a C-contiguous 3x3 float64 array
# write floats straight into the buffer of a new float64 array, numpy.empty(3) or empty((3, 3)):
# the cheapest way to make a one-item result (60 to 160 ns less than numpy.array of a tuple)
_pack_vector_into = struct.Struct("3d").pack_into
_pack_matrix_into = struct.Struct("9d").pack_into


def _not_real(x, name, expected):
    """The ValueError for an input that numpy cannot read as real numbers."""
    return ValueError(f"{name} must be {expected} of real numbers; got {_short(x)}")


def as_vectors(x, name="w", n=3):
    """``x`` as a float array of shape (..., n), or a ValueError saying what is wrong with its shape.

    Finiteness is checked afterwards: :func:`components` (or :func:`finite_floats`) for one
    vector, :func:`require_finite` for a batch. Quaternions are vectors with ``n=4``.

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


def components(w, name="w"):
    """The three components of one vector (a float array of shape (3,)) as finite Python floats.

    >>> components(np.array([1.0, 2.0, 3.0]))
    (1.0, 2.0, 3.0)
    """
    x, y, z = w.tolist()
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        raise not_finite(name)
    return x, y, z


def finite_floats(v, name):
    """The entries of one small float array (a quaternion, three angles) as finite Python floats.

    >>> finite_floats(np.array([1.0, 0.0, 0.0, 0.0]), "q")
    (1.0, 0.0, 0.0, 0.0)
    >>> finite_floats(np.array([1.0, np.nan]), "q")
    Traceback (most recent call last):
    ...
    ValueError: q must be finite; got a NaN or infinite entry
    """
    values = tuple(v.tolist())
    if not all(map(math.isfinite, values)):
        raise not_finite(name)
    return values


def entries(R):
    """The nine entries r11, r12, ..., r33 of one 3x3 float array, row by row, as Python floats.

    Their finiteness is not checked here: every test the one-item path applies to a matrix
    (orthogonality, skew symmetry) fails on a NaN or infinite entry, and then
    :func:`require_finite_entries` says which it was.

    >>> entries(np.arange(9.0).reshape(3, 3)), entries(np.arange(9.0).reshape(3, 3).T)[:3]
    ((0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0), (0.0, 3.0, 6.0))
    """
    try:
        return _nine_floats(R)  # read straight from the buffer: the common, C-contiguous case
    except ValueError:  # a transposed or strided view
        return tuple(R.ravel().tolist())


def require_finite_entries(r, name):
    """Raise :func:`not_finite` unless every float in ``r`` is finite."""
    if not all(map(math.isfinite, r)):
        raise not_finite(name)


def matrix(r):
    """One 3x3 float array from its nine entries, row by row (the result of a one-item call).

    >>> matrix((0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0))[2]
    array([6., 7., 8.])
    """
    out = np.empty((3, 3))
    _pack_matrix_into(out, 0, *r)
    return out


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


def not_a_rotation(where, orthogonality_error, det, tol):
    """The ValueError for a matrix that is not in SO(3) (both paths raise this one).

    ``orthogonality_error`` is max |R^T R - I| and ``det`` is det R, of the worst matrix ``where``.

    >>> not_a_rotation("R", 3.0, 8.0, 1e-6)
    ValueError('R is not a rotation matrix: max |R^T R - I| is 3; expected at most 1e-06')
    >>> not_a_rotation("R[1]", 0.0, -1.0, 1e-6)
    ValueError('R[1] is not a rotation matrix: det R is -1 (a reflection); expected det R = +1')
    """
    if not orthogonality_error <= tol:  # a NaN fails too
        return ValueError(
            f"{where} is not a rotation matrix: max |R^T R - I| is {orthogonality_error:.3g}; expected at most {tol:g}"
        )
    return ValueError(f"{where} is not a rotation matrix: det R is {det:.3g} (a reflection); expected det R = +1")


def not_skew(where, defect, tol):
    """The ValueError for a matrix W that is not skew-symmetric: ``defect`` is max |W + W^T|/2.

    >>> not_skew("W", 1.0, 1e-9)
    ValueError('W is not skew-symmetric: |W + W^T|/2 reaches 1; expected at most 1e-09')
    """
    return ValueError(f"{where} is not skew-symmetric: |W + W^T|/2 reaches {defect:.3g}; expected at most {tol:g}")

"""Membership in SO(3): R^T R = I and det R = +1 (book eq. eq-so3)."""

import numpy as np

from . import _batch, _one
from ._validate import as_matrices, entries, not_a_rotation, require_finite, require_finite_entries, worst_item

#: Functions that need a rotation (log3, angular velocities) accept R when max |R^T R - I| <= this.
ROTATION_TOLERANCE = 1e-6


def is_rotation(R, tol=1e-9):
    r"""True where :math:`R` is in :math:`SO(3)`: :math:`R^{\mathsf T}R = I` and :math:`\det R = 1`, within ``tol`` (:eq:`eq-so3`).

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        One matrix, or a batch of them.
    tol : float, optional
        Every entry of :math:`R^{\mathsf T}R - I`, and :math:`\det R - 1`, must be at most
        ``tol`` in absolute value.

    Returns
    -------
    bool or ndarray of bool, shape (...)
        A bool for one matrix, an array of bools for a batch.

    Raises
    ------
    ValueError
        If ``R`` is not real, not of shape (..., 3, 3), or has a NaN or infinite entry.

    Notes
    -----
    One matrix takes the one-item path (``_one.is_orthogonal`` and ``_one.det``, Python
    floats); a batch the vectorised one (``_batch.rotation_test``).

    Examples
    --------
    >>> is_rotation(np.eye(3))
    True
    >>> is_rotation(np.diag([1.0, 1.0, -1.0]))
    False
    >>> is_rotation(np.stack([np.eye(3), 2 * np.eye(3)]))
    array([ True, False])
    """
    R = as_matrices(R, "R")
    if R.ndim == 2:
        r = entries(R)
        if _one.is_orthogonal(r, tol) and abs(_one.det(r) - 1) <= tol:
            return True
        require_finite_entries(r, "R")
        return False
    require_finite(R, "R")
    error, det = _batch.rotation_test(R)
    return (error <= tol) & (np.abs(det - 1) <= tol)


def _require_rotation(R, tol, name="R"):
    """Raise ValueError, naming the worst matrix and how far off it is, unless every matrix of
    ``R`` (a float array (..., 3, 3)) is in SO(3) within ``tol``: max |R^T R - I| <= tol and det R > 0.

    For one matrix, returns its entries (as ``_validate.entries``), which the caller goes on with.

    >>> _require_rotation(np.stack([np.eye(3), np.diag([1.0, 1.0, -1.0])]), 1e-6)
    Traceback (most recent call last):
    ...
    ValueError: R[1] is not a rotation matrix: det R is -1 (a reflection); expected det R = +1
    """
    if R.ndim == 2:
        r = entries(R)
        if not (_one.is_orthogonal(r, tol) and _one.det(r) > 0):
            require_finite_entries(r, name)
            raise not_a_rotation(name, _one.orthogonality_error(r), _one.det(r), tol)
        return r
    require_finite(R, name)
    _check_rotations(*_batch.rotation_test(R), tol, name)
    return None


def _check_rotations(error, det, tol, name):
    """Raise the not-a-rotation error for the worst item unless every error <= tol and det > 0 (arrays of one shape)."""
    if error.size and not (error.max() <= tol and det.min() > 0):  # written so that a NaN fails too
        worst = error if not error.max() <= tol else -det
        index = np.unravel_index(np.argmax(worst), worst.shape)
        raise not_a_rotation(worst_item(name, worst), error[index], det[index], tol)

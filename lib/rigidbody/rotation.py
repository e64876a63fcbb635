"""Membership in SO(3): R^T R = I and det R = +1 (book eq. eq-so3)."""

import numpy as np

from ._validate import as_matrices, worst_item

#: Functions that need a rotation (log3, angular velocities) accept R when max |R^T R - I| <= this.
ROTATION_TOLERANCE = 1e-6


def orthogonality_error(R):
    """max |R^T R - I| over the entries, for one matrix or a batch (book eq. eq-so3).

    >>> float(orthogonality_error(np.eye(3)))
    0.0
    >>> orthogonality_error(np.stack([np.eye(3), 2 * np.eye(3)]))
    array([0., 3.])
    """
    R = as_matrices(R, "R")
    with np.errstate(over="ignore", invalid="ignore"):  # huge entries give inf or NaN: not a rotation
        RtR = np.swapaxes(R, -1, -2) @ R
    return np.max(np.abs(RtR - np.eye(3)), axis=(-2, -1))


def is_rotation(R, tol=1e-9):
    """True where R is in SO(3): R^T R = I within ``tol`` and det R = +1 (book eq. eq-so3).

    Returns a bool for one matrix, an array of bools for a batch (..., 3, 3).

    >>> is_rotation(np.eye(3))
    True
    >>> is_rotation(np.diag([1.0, 1.0, -1.0]))
    False
    >>> is_rotation(np.stack([np.eye(3), 2 * np.eye(3)]))
    array([ True, False])
    """
    R = as_matrices(R, "R")
    with np.errstate(over="ignore", invalid="ignore"):
        ok = (orthogonality_error(R) <= tol) & (np.abs(np.linalg.det(R) - 1.0) <= tol)
    return bool(ok) if ok.ndim == 0 else ok


def require_rotation(R, tol=ROTATION_TOLERANCE, name="R"):
    """Raise ValueError, saying which matrix and how far off, unless every R is in SO(3) within ``tol`` (book eq. eq-so3).

    The test is max |R^T R - I| <= tol and det R > 0.

    >>> require_rotation(np.eye(3))
    >>> require_rotation(np.stack([np.eye(3), np.diag([1.0, 1.0, -1.0])]))
    Traceback (most recent call last):
    ...
    ValueError: R[1] is not a rotation matrix: det R is -1 (a reflection); expected det R = +1
    """
    R = as_matrices(R, name)
    err = orthogonality_error(R)
    if err.size and not err.max() <= tol:  # NaN (from overflow) fails too
        where = worst_item(name, err)
        raise ValueError(
            f"{where} is not a rotation matrix: max |R^T R - I| is {err.max():.3g}; expected at most {tol:g}"
        )
    det = np.linalg.det(R)
    if det.size and not det.min() > 0:
        where = worst_item(name, -det)
        raise ValueError(f"{where} is not a rotation matrix: det R is {det.min():.3g} (a reflection); expected det R = +1")


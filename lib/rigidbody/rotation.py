"""Membership in SO(3): R^T R = I and det R = +1 (book eq. eq-so3)."""

import numpy as np

from ._validate import as_matrices


def orthogonality_error(R):
    """max |R^T R - I| over the entries, for one matrix or a batch.

    >>> float(orthogonality_error(np.eye(3)))
    0.0
    """
    R = as_matrices(R, "R")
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
    ok = (orthogonality_error(R) <= tol) & (np.abs(np.linalg.det(R) - 1.0) <= tol)
    return bool(ok) if ok.ndim == 0 else ok

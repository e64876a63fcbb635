"""Membership in SO(3): R^T R = I and det R = +1 (book eq. eq-so3)."""

from ._dispatch import MATRIX, ROTATION_TOLERANCE, one_or_batch

__all__ = ["ROTATION_TOLERANCE", "is_rotation"]


@one_or_batch(R=MATRIX)
def is_rotation(path, R, tol=1e-9):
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
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> is_rotation(np.eye(3))
    True
    >>> is_rotation(np.diag([1.0, 1.0, -1.0]))
    False
    >>> is_rotation(np.stack([np.eye(3), 2 * np.eye(3)]))
    array([ True, False])
    """
    return path.is_rotation(R, tol)

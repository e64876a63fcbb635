"""The matrix logarithm on SO(3): from R back to exponential coordinates (book eqs. eq-log-theta, eq-log-atan2).

θ = atan2(|v|, (tr R - 1)/2) with v = vee((R - R^T)/2), never the arccos of a clipped trace; past
π/2 the axis comes from the symmetric part (R + R^T)/2 - cos θ I (eq-log-pi). ``_one.log3`` writes
it formula by formula for one matrix; ``_batch.log3`` computes the same over a batch.
"""

import numpy as np

from . import _batch, _one
from ._validate import as_matrices, entries, not_a_rotation, require_finite, require_finite_entries
from .rotation import ROTATION_TOLERANCE, _check_rotations


def log3(R, tol=ROTATION_TOLERANCE, check=True):
    r"""Exponential coordinates :math:`w = \hat\omega\theta` of a rotation :math:`R`, with :math:`\theta \in [0, \pi]` (:eq:`eq-log-theta`).

    :math:`\theta = \operatorname{atan2}(\|v\|, (\operatorname{tr}R - 1)/2)` with
    :math:`v = \operatorname{vee}((R - R^{\mathsf T})/2)` (:eq:`eq-log-atan2`), accurate at both
    ends; past :math:`\theta = \pi/2` the axis is taken from the symmetric part of :math:`R`
    (:eq:`eq-log-pi`). At :math:`\theta = \pi` both :math:`w` and :math:`-w` are correct; either
    may be returned.

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        One rotation matrix, or a batch of them.
    tol : float, optional
        How far from a rotation ``R`` may be: max :math:`|R^{\mathsf T}R - I|` at most ``tol``,
        and :math:`\det R > 0`.
    check : bool, optional
        Test that ``R`` is a rotation (the default). ``check=False`` skips the test (about a
        quarter of the time of a batch) for input known to be in :math:`SO(3)`, and then
        returns a meaningless :math:`w` for a matrix that is not.

    Returns
    -------
    ndarray, shape (3,) or (..., 3)

    Raises
    ------
    ValueError
        If ``R`` is not real, not of shape (..., 3, 3), has a NaN or infinite entry, or (with
        ``check``) is not a rotation within ``tol`` or is a reflection; the message names the
        worst matrix of a batch and how far off it is.

    Notes
    -----
    One matrix takes the one-item path (``_one.log3``, Python floats); a batch the vectorised
    kernel ``_batch.log3``, which tests the rotations in the same pass over each block.

    Examples
    --------
    >>> np.round(log3([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), 12)
    array([0.        , 0.        , 1.57079633])
    >>> log3(np.eye(3))
    array([0., 0., 0.])
    >>> log3(2 * np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation matrix: max |R^T R - I| is 3; expected at most 1e-06
    """
    R = as_matrices(R, "R")
    if R.ndim == 2:
        r = entries(R)
        if not check:
            require_finite_entries(r, "R")
        elif not (_one.is_orthogonal(r, tol) and _one.det(r) > 0):
            require_finite_entries(r, "R")
            raise not_a_rotation("R", _one.orthogonality_error(r), _one.det(r), tol)
        return np.array(_one.log3(r))
    require_finite(R, "R")
    w, summary = _batch.log3(R.reshape(-1, 3, 3), check)
    if check:
        error, det = summary
        if not (error <= tol and det > 0):  # written so that a NaN fails too
            _check_rotations(*_batch.rotation_test(R), tol, "R")  # per item, to name the worst one
    return w.reshape(R.shape[:-1])

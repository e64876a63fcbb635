"""The matrix logarithm on SO(3): from R back to exponential coordinates (book eqs. eq-log-theta, eq-log-atan2).

θ = atan2(|v|, (tr R - 1)/2) with v = vee((R - R^T)/2), never the arccos of a clipped trace; past
π/2 the axis comes from the symmetric part (R + R^T)/2 - cos θ I (eq-log-pi). ``formulas.log3`` writes
it formula by formula for one matrix; ``_batch.log3`` computes the same over a batch.
"""

from ._dispatch import MATRIX, ROTATION_TOLERANCE, VECTOR, one_or_batch, require_rotation


@one_or_batch(VECTOR, R=MATRIX)
def log3(path, R, tol=ROTATION_TOLERANCE, check=True):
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
        fifth of the time of a batch) for input known to be in :math:`SO(3)`, and then
        returns a meaningless :math:`w` for a matrix that is not.

    Returns
    -------
    %(returns_vector)s

    Raises
    ------
    ValueError
        If ``R`` is not real, not of shape (..., 3, 3), has a NaN or infinite entry, or (with
        ``check``) is not a rotation within ``tol`` or is a reflection; the message names the
        worst matrix of a batch and how far off it is.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> np.round(log3([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), 12)
    array([0.        , 0.        , 1.57079633])
    >>> log3(np.eye(3))
    array([0., 0., 0.])
    >>> log3(2 * np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation matrix: max |R^T R - I| is 3; expected at most 1e-06
    """
    if check:
        require_rotation(path, R, "R", tol)
    return path.log3(R)

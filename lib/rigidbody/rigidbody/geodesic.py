"""The distance between two rotations and the geodesic between them (slerp).

With R_1^T R_2 = e^{[ω̂]θ}, θ in [0, π], the distance is θ = |log(R_1^T R_2)| (book eq.
eq-distance-trace: cos θ = (tr(R_1^T R_2) - 1)/2), the same measured in either frame; the geodesic
R(s) = R_1 e^{[ω̂] s θ} (eq-slerp) turns about one axis at a constant rate from R_1 to R_2.
``formulas`` writes both for one pair; ``_batch`` computes them over a batch.
"""

from ._dispatch import MATRIX, ROTATION, VALUE, one_or_batch


@one_or_batch(R1=ROTATION, R2=ROTATION)
def rotation_distance(path, R1, R2):
    r"""The distance :math:`\theta \in [0, \pi]` between two rotations: the angle of :math:`R_1^{\mathsf T}R_2` (:eq:`eq-distance-trace`).

    :math:`\theta = \|\log(R_1^{\mathsf T}R_2)\|`, computed by :func:`log3` (``atan2``, accurate at
    both ends). It is the same for :math:`R_2R_1^{\mathsf T}` (the difference written in the fixed
    frame), and :math:`d(QR_1, QR_2) = d(R_1Q, R_2Q) = d(R_1, R_2)` for every rotation :math:`Q`.

    Parameters
    ----------
    %(param_rotations)s

    Returns
    -------
    float or ndarray, shape (...)
        A float for one pair.

    Raises
    ------
    ValueError
        If either input is not a finite real (..., 3, 3) array, is not a rotation within 1e-6
        (the message names the worst matrix), or the batch shapes do not broadcast.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> from rigidbody import rot
    >>> round(rotation_distance(np.eye(3), rot([0, 0, 1], 2.5)), 12)
    2.5
    >>> # the short way round: 2 pi - 4
    >>> round(rotation_distance(np.eye(3), rot([0, 0, 1], 4.0)), 12)
    2.28318530718
    """
    return path.rotation_distance(R1, R2)


@one_or_batch(MATRIX, R1=ROTATION, R2=ROTATION, s=VALUE)
def slerp(path, R1, R2, s):
    r"""The geodesic :math:`R(s) = R_1\,e^{[\hat\omega]s\theta}` from :math:`R_1` to :math:`R_2` (slerp) (:eq:`eq-slerp`).

    :math:`\hat\omega\theta = \log(R_1^{\mathsf T}R_2)`; :math:`R(0) = R_1` and :math:`R(1) = R_2`.

    The body turns about one axis, fixed in the body, at the constant rate :math:`\theta`: the
    angle from :math:`R_1` to :math:`R(s)` is :math:`s\theta` (:func:`rotation_distance`). When
    :math:`R_1^{\mathsf T}R_2` is a half turn (:math:`\theta = \pi`) both ways round are shortest and
    :func:`log3` picks one. Values of ``s`` outside [0, 1] continue the same motion.

    Parameters
    ----------
    R1, R2 : array_like, shape (3, 3) or (..., 3, 3)
        Rotations (within 1e-6 of :math:`SO(3)`), or batches of them.
    s : float or array_like
        Where on the path, or an array of such numbers; its shape broadcasts with the batch
        shapes of ``R1`` and ``R2``.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)
        The batch shape is that of ``R1``, ``R2`` and ``s`` broadcast together.

    Raises
    ------
    ValueError
        If ``R1`` or ``R2`` is not a finite real (..., 3, 3) array or not a rotation within 1e-6,
        ``s`` is not a finite real number (or array of them), or the shapes do not broadcast.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> from rigidbody import rot
    >>> R = slerp(np.eye(3), rot([0, 0, 1], 2.0), 0.25)
    >>> # 1.5 eps measured in make test-fp's environments,
    >>> # x4 (tests/support/floating.py), so 6 eps:
    >>> bool(np.allclose(R, rot([0, 0, 1], 0.5), rtol=0, atol=6 * np.finfo(float).eps))
    True
    >>> slerp(np.eye(3), rot([0, 0, 1], 2.0), np.linspace(0, 1, 5)).shape
    (5, 3, 3)
    """
    return path.slerp(R1, R2, s)

"""The matrix exponential on so(3): Rodrigues' formula, and the series for any square matrix.

Book equations: eq-expm-series (the series), eq-rodrigues (its closed form on so(3)), evaluated in
half angles (eq-half-angle) so that no 1 - cos θ is ever formed: ``formulas.rot`` for one item,
``_batch.exp3`` for a batch.
"""

import numpy as np

from ._dispatch import ANGLE, AXIS, MATRIX, ROTATION_VECTOR, VECTOR, one_or_batch
from ._validate import as_square_matrices


@one_or_batch(MATRIX, w=ROTATION_VECTOR)
def exp3(path, w):
    r"""The rotation :math:`e^{[w]}` for exponential coordinates :math:`w = \hat\omega\theta` (:eq:`eq-rodrigues`).

    Rodrigues' formula :math:`e^{[\hat\omega]\theta} = I + \sin\theta\,[\hat\omega] +
    (1 - \cos\theta)[\hat\omega]^2` with :math:`\theta = \|w\|`, evaluated in half angles
    (:eq:`eq-half-angle`): accurate to a few units in the last place for every finite ``w``,
    :math:`\theta \to 0` and :math:`\theta \to \pi` included. :math:`e^{[0]} = I`.

    Parameters
    ----------
    w : array_like, shape (3,) or (..., 3)
        One rotation vector, or a batch of them along leading axes. Any length: angles past
        :math:`\pi` give the same rotation as their principal angle.

    Returns
    -------
    %(returns_matrix)s

    Raises
    ------
    ValueError
        If ``w`` is not real, not of shape (..., 3), has a NaN or infinite entry, or its norm
        overflows float64.

    Notes
    -----
    %(paths)s The batch kernel computes it in cache-sized blocks.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(exp3([0, 0, np.pi / 2]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> exp3(np.zeros((4, 3))).shape
    (4, 3, 3)
    """
    return path.exp3(w)


@one_or_batch(MATRIX, axis=AXIS, theta=ANGLE)
def rot(path, axis, theta):
    r"""The rotation :math:`\operatorname{Rot}(\hat\omega, \theta)` about ``axis`` (normalised here) by ``theta`` radians (:eq:`eq-rodrigues`).

    Parameters
    ----------
    axis : array_like, shape (3,) or (..., 3)
        A nonzero vector along the axis, of any length, or a batch of them.
    theta : float or array_like
        The angle in radians, or an array of angles broadcasting with the batch shape of ``axis``.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)
        :math:`e^{[\hat\omega]\theta}` with :math:`\hat\omega` = ``axis`` / ‖ ``axis`` ‖.

    Raises
    ------
    ValueError
        If ``axis`` is not a finite real (..., 3) array, has a zero vector, or ``theta`` is not
        a finite real number (or array of them) broadcasting with it.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rot([0, 0, 5], np.pi / 2) @ [1, 0, 0], 12) + 0.0
    array([0., 1., 0.])
    >>> rot([0, 0, 0], 1.0)
    Traceback (most recent call last):
    ...
    ValueError: axis must be a nonzero vector; got a zero vector, which has no direction
    """
    return path.rot(path.unit(axis), theta)


@one_or_batch((VECTOR, None), w=VECTOR)
def axis_angle(path, w):
    r"""Split exponential coordinates :math:`w = \hat\omega\theta` into the axis and angle, :math:`\theta \ge 0` (:eq:`eq-exp-coordinates`).

    Convention for :math:`\theta = 0`: the axis is undefined, and this returns
    :math:`\hat\omega = (1, 0, 0)`, so that ``rot(*axis_angle(w))`` always reproduces ``exp3(w)``.

    Parameters
    ----------
    w : array_like, shape (3,) or (..., 3)

    Returns
    -------
    omega_hat : ndarray, shape (3,) or (..., 3)
        The unit axis.
    theta : float or ndarray, shape (...)
        The angle :math:`\|w\|`: a float for one vector.

    Raises
    ------
    ValueError
        %(raises_vector:w)s

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> axis_angle([0, 0, 2])
    (array([0., 0., 1.]), 2.0)
    >>> axis_angle([0, 0, 0])
    (array([1., 0., 0.]), 0.0)
    """
    return path.axis_angle(w)


def expm_series(A, n_terms):
    r"""The truncated series :math:`I + A + A^2/2! + \dots + A^{n-1}/(n-1)!` for a square matrix (:eq:`eq-expm-series`).

    For teaching: it converges for every :math:`A`, slowly when :math:`\|A\|` is large; use
    :func:`exp3` for rotations.

    Parameters
    ----------
    A : array_like, shape (n, n) or (..., n, n)
        Any square matrix, or a batch of them.
    n_terms : int
        How many terms to keep, at least 1 (``n_terms = 1`` gives :math:`I`).

    Returns
    -------
    ndarray, the shape of ``A``

    Raises
    ------
    ValueError
        If ``A`` is not a finite real square matrix (or batch), or ``n_terms`` is not a whole
        number >= 1.

    Examples
    --------
    >>> expm_series([[0.0, 1.0], [0.0, 0.0]], 5)
    array([[1., 1.],
           [0., 1.]])
    """
    A = as_square_matrices(A, "A")
    if isinstance(n_terms, bool) or not isinstance(n_terms, (int, np.integer)) or n_terms < 1:
        raise ValueError(f"n_terms must be a whole number >= 1; got {n_terms!r}")
    term = np.broadcast_to(np.eye(A.shape[-1]), A.shape).copy()
    total = term.copy()
    for k in range(1, int(n_terms)):
        term = term @ A / k
        total += term
    return total

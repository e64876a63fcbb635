"""The matrix exponential on so(3): Rodrigues' formula, and the series for any square matrix.

Book equations: eq-expm-series (the series), eq-rodrigues (its closed form on so(3)), evaluated in
half angles (eq-half-angle) so that no 1 - cos θ is ever formed: ``_one.rot`` for one item,
``_batch.exp3`` for a batch.
"""

import math

import numpy as np

from . import _batch, _one
from ._validate import as_square_matrices, as_vectors, components, matrix, norm_overflows, require_finite, vector_norms


def exp3(w):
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
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        If ``w`` is not real, not of shape (..., 3), has a NaN or infinite entry, or its norm
        overflows float64.

    Notes
    -----
    One vector takes the one-item path (``_one.exp3``: :math:`\theta = \|w\|`,
    :math:`\hat\omega = w/\theta`, then ``_one.rot``, in Python floats); a batch the vectorised
    kernel ``_batch.exp3``, which computes the same formula in cache-sized blocks.

    Examples
    --------
    >>> np.round(exp3([0, 0, np.pi / 2]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> exp3(np.zeros((4, 3))).shape
    (4, 3, 3)
    """
    w = as_vectors(w, "w")
    if w.ndim == 1:
        x, y, z = components(w, "w")
        if math.isinf(math.hypot(x, y, z)):
            raise norm_overflows("w")
        return matrix(_one.exp3(x, y, z))
    require_finite(w, "w")
    return _batch.exp3(w.reshape(-1, 3)).reshape((*w.shape, 3))


def rot(axis, theta):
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
    One axis and one angle take the one-item path (``_one.rot``, Python floats); otherwise
    :math:`\hat\omega\theta` goes to the batch kernel of :func:`exp3`.

    Examples
    --------
    >>> np.round(rot([0, 0, 5], np.pi / 2) @ [1, 0, 0], 12) + 0.0
    array([0., 1., 0.])
    >>> rot([0, 0, 0], 1.0)
    Traceback (most recent call last):
    ...
    ValueError: axis must be a nonzero vector; got a zero vector, which has no direction
    """
    axis = as_vectors(axis, "axis")
    theta = _as_angles(theta)
    if axis.ndim == 1 and isinstance(theta, float):
        x, y, z = components(axis, "axis")
        norm = math.hypot(x, y, z)
        if norm == 0.0:
            raise _zero_axis("axis")
        return matrix(_one.rot(x / norm, y / norm, z / norm, theta))
    omega_hat = _unit_axes(axis, "axis")
    try:
        w = omega_hat * np.asarray(theta)[..., None]
    except ValueError as exc:
        raise ValueError(
            f"theta of shape {np.shape(theta)} does not broadcast with the batch shape {omega_hat.shape[:-1]} of axis"
        ) from exc
    return exp3(w)


def _as_angles(theta, name="theta", what="angle"):
    """``theta`` as a Python float (one number) or a float array, finite, or a ValueError naming ``name``
    (a NaN or infinite ``what``)."""
    if isinstance(theta, (int, float)):  # one number (np.float64 is a float): the common call
        theta = float(theta)
        if not math.isfinite(theta):
            raise ValueError(f"{name} must be finite; got a NaN or infinite {what}")
        return theta
    try:
        angles = np.asarray(theta, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real number or an array of them; got {theta!r}") from exc
    if not np.all(np.isfinite(angles)):
        raise ValueError(f"{name} must be finite; got a NaN or infinite {what}")
    return float(angles) if angles.ndim == 0 else angles


def _zero_axis(name):
    return ValueError(f"{name} must be a nonzero vector; got a zero vector, which has no direction")


def _unit_axes(axis, name="axis"):
    """The unit vectors along ``axis`` (..., 3); raises ValueError for a zero, non-finite or misshaped axis.

    The norm is computed without overflow or underflow, so [1e-200, 0, 0] and [1e300, 0, 0] work.

    >>> _unit_axes([0, 0, 2])
    array([0., 0., 1.])
    """
    axis = as_vectors(axis, name)
    require_finite(axis, name)
    norm = vector_norms(axis)[..., None]
    if np.any(norm == 0):
        raise _zero_axis(name)
    return axis / norm


def axis_angle(w):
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
        If ``w`` is not real, not of shape (..., 3), or has a NaN or infinite entry.

    Notes
    -----
    One vector takes the one-item path (``_one.axis_angle``, Python floats); a batch the
    vectorised one (``_batch.axis_angle``).

    Examples
    --------
    >>> axis_angle([0, 0, 2])
    (array([0., 0., 1.]), 2.0)
    >>> axis_angle([0, 0, 0])
    (array([1., 0., 0.]), 0.0)
    """
    w = as_vectors(w, "w")
    if w.ndim == 1:
        omega_hat, theta = _one.axis_angle(*components(w, "w"))
        return np.array(omega_hat), theta
    require_finite(w, "w")
    return _batch.axis_angle(w)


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

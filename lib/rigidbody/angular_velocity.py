"""Angular velocity from a rotation and its time derivative (book eqs. eq-omega-s, eq-omega-b).

[ω_s] = Ṙ R^{-1} (in the fixed frame {s}); [ω_b] = R^{-1} Ṙ (in the body frame {b}). For R in
SO(3), R^{-1} = R^T.
"""

import numpy as np

from . import _batch, _one
from ._validate import _nine_floats, as_matrices, entries, not_skew, require_finite, require_finite_entries, worst_item
from .rotation import ROTATION_TOLERANCE, _require_rotation

# the one-item path's names, bound once (each look-up costs a noticeable part of a call this short)
_NDARRAY, _FLOAT64, _array, _velocity_if_valid = np.ndarray, np.dtype(np.float64), np.array, _one.angular_velocity_if_valid

#: How far from skew-symmetric Ṙ R^T may be, relative to max(1, max |Ṙ|), before it is refused.
TANGENT_TOLERANCE = 1e-6


def spatial_angular_velocity(R, Rdot):
    r"""The angular velocity :math:`\omega_s` in the fixed frame, with :math:`[\omega_s] = \dot R R^{-1}` (:eq:`eq-omega-s`).

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        The rotation(s) :math:`R(t)`, within 1e-6 of :math:`SO(3)`.
    Rdot : array_like, shape (3, 3) or (..., 3, 3)
        Their time derivatives :math:`\dot R(t)`; the batch shapes of ``R`` and ``Rdot`` broadcast.

    Returns
    -------
    ndarray, shape (3,) or (..., 3)

    Raises
    ------
    ValueError
        If either input is not a finite real (..., 3, 3) array, the batch shapes do not
        broadcast, ``R`` is not a rotation, or :math:`\dot R R^{\mathsf T}` is not skew-symmetric
        within 1e-6 relative to :math:`\max(1, \max|\dot R|)` (then ``Rdot`` is not the
        derivative of a rotation).

    Notes
    -----
    One pair of matrices takes the one-item path (``_one.spatial_velocity_matrix`` and ``_one.vee``,
    Python floats); batches the vectorised one.

    Examples
    --------
    >>> R = np.eye(3)
    >>> Rdot = np.array([[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    >>> spatial_angular_velocity(R, Rdot)
    array([0., 0., 2.])
    """
    return _angular_velocity(R, Rdot, _one.spatial_velocity_matrix, _batch.spatial_velocity_matrix, "Rdot R^T")


def body_angular_velocity(R, Rdot):
    r"""The angular velocity :math:`\omega_b` in the body frame, with :math:`[\omega_b] = R^{-1}\dot R` (:eq:`eq-omega-b`).

    Parameters and errors as for :func:`spatial_angular_velocity`, with
    :math:`R^{\mathsf T}\dot R` in place of :math:`\dot R R^{\mathsf T}`.

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
    Rdot : array_like, shape (3, 3) or (..., 3, 3)

    Returns
    -------
    ndarray, shape (3,) or (..., 3)

    Raises
    ------
    ValueError
        As :func:`spatial_angular_velocity`.

    Notes
    -----
    One pair of matrices takes the one-item path (``_one.body_velocity_matrix`` and ``_one.vee``,
    Python floats); batches the vectorised one.

    Examples
    --------
    >>> R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    >>> Rdot = R @ np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    >>> body_angular_velocity(R, Rdot)
    array([1., 0., 0.])
    """
    return _angular_velocity(R, Rdot, _one.body_velocity_matrix, _batch.body_velocity_matrix, "R^T Rdot")


def _angular_velocity(R, Rdot, one_item, batch, what):
    """vee of the velocity matrix (Ṙ R^T or R^T Ṙ, computed by ``one_item`` or ``batch``), R and Ṙ tested first."""
    if (R.__class__ is _NDARRAY and Rdot.__class__ is _NDARRAY and R.shape == Rdot.shape == (3, 3)
            and R.dtype is _FLOAT64 and Rdot.dtype is _FLOAT64):  # the common call: two float matrices, valid
        try:
            v = _velocity_if_valid(_nine_floats(R), _nine_floats(Rdot), one_item, ROTATION_TOLERANCE, TANGENT_TOLERANCE)
        except ValueError:  # not C-contiguous: read below
            v = None
        if v is not None:
            return _array(v)
    R, Rdot = as_matrices(R, "R"), as_matrices(Rdot, "Rdot")
    if R.ndim == 2 and Rdot.ndim == 2:
        r = _require_rotation(R, ROTATION_TOLERANCE)
        rdot = entries(Rdot)
        W = one_item(r, rdot)
        if _one.is_skew(W, TANGENT_TOLERANCE):  # within the smallest tolerance: no need to scale it
            return np.array(_one.vee(W))
        require_finite_entries(rdot, "Rdot")
        tol = TANGENT_TOLERANCE * max(1.0, *map(abs, rdot))
        if not _one.is_skew(W, tol):
            raise _not_tangent(what, not_skew("W", _one.skew_defect(W), tol))
        return np.array(_one.vee(W))
    try:
        np.broadcast_shapes(R.shape, Rdot.shape)
    except ValueError:
        raise ValueError(
            f"R and Rdot must have the same batch shape (or broadcast); got shapes {R.shape} and {Rdot.shape}"
        ) from None
    _require_rotation(R, ROTATION_TOLERANCE)
    require_finite(Rdot, "Rdot")
    W = batch(R, Rdot)
    tol = TANGENT_TOLERANCE * max(1.0, float(np.max(np.abs(Rdot), initial=0.0)))
    defect = _batch.skew_defect(W)
    if defect.size and not defect.max() <= tol:
        raise _not_tangent(what, not_skew(worst_item("W", defect), defect.max(), tol))
    return _batch.vee(W)


def _not_tangent(what, reason):
    return ValueError(f"{what} is not skew-symmetric, so Rdot is not the derivative of a rotation R(t): {reason}")

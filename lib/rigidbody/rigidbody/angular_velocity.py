"""Angular velocity from a rotation and its time derivative (book eqs. eq-omega-s, eq-omega-b).

[ω_s] = Ṙ R^{-1} (in the fixed frame {s}); [ω_b] = R^{-1} Ṙ (in the body frame {b}). For R in
SO(3), R^{-1} = R^T.
"""

import math

import numpy as np

from . import _batch, _one
from ._validate import (
    _nine_floats,
    _pack_vector_into,
    as_matrices,
    entries,
    not_skew,
    require_finite,
    require_finite_entries,
    worst_item,
)
from .rotation import ROTATION_TOLERANCE, _require_rotation

# the one-item path's names, bound once (each look-up costs a noticeable part of a call this short)
_NDARRAY, _FLOAT64, _empty, _hypot, _rotation_quick = np.ndarray, np.dtype(np.float64), np.empty, math.hypot, _one.is_rotation_quick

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
    Python floats, written out in one pass for a C-contiguous float64 pair that passes the quick
    tests); batches the vectorised one.

    Examples
    --------
    >>> R = np.eye(3)
    >>> Rdot = np.array([[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    >>> spatial_angular_velocity(R, Rdot)
    array([0., 0., 2.])
    """
    return _angular_velocity(R, Rdot, body=False)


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
    Python floats, written out in one pass for a C-contiguous float64 pair that passes the quick
    tests); batches the vectorised one.

    Examples
    --------
    >>> R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    >>> Rdot = R @ np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    >>> body_angular_velocity(R, Rdot)
    array([1., 0., 0.])
    """
    return _angular_velocity(R, Rdot, body=True)


def _angular_velocity(R, Rdot, body):
    """vee of the velocity matrix [ω], Ṙ R^T (or R^T Ṙ for ``body``), R and Ṙ tested first."""
    if (R.__class__ is _NDARRAY and Rdot.__class__ is _NDARRAY and R.shape == Rdot.shape == (3, 3)
            and R.dtype is _FLOAT64 and Rdot.dtype is _FLOAT64):  # the common call: two float matrices
        try:
            r, a = _nine_floats(R), _nine_floats(Rdot)
        except ValueError:  # not C-contiguous: read below
            r = None
        # In one pass, when R passes the quick rotation test and [ω] the quick skew test of vee
        # (either failing, the full tests below decide and say what is wrong).
        if r is not None and _rotation_quick(r, ROTATION_TOLERANCE):
            r11, r12, r13, r21, r22, r23, r31, r32, r33 = r
            a11, a12, a13, a21, a22, a23, a31, a32, a33 = a
            if body:  # _one.body_velocity_matrix: entry (i, j) is column i of R dotted with column j of Ṙ
                w11, w12, w13 = r11 * a11 + r21 * a21 + r31 * a31, r11 * a12 + r21 * a22 + r31 * a32, r11 * a13 + r21 * a23 + r31 * a33
                w21, w22, w23 = r12 * a11 + r22 * a21 + r32 * a31, r12 * a12 + r22 * a22 + r32 * a32, r12 * a13 + r22 * a23 + r32 * a33
                w31, w32, w33 = r13 * a11 + r23 * a21 + r33 * a31, r13 * a12 + r23 * a22 + r33 * a32, r13 * a13 + r23 * a23 + r33 * a33
            else:  # _one.spatial_velocity_matrix: entry (i, j) is row i of Ṙ dotted with row j of R
                w11, w12, w13 = a11 * r11 + a12 * r12 + a13 * r13, a11 * r21 + a12 * r22 + a13 * r23, a11 * r31 + a12 * r32 + a13 * r33
                w21, w22, w23 = a21 * r11 + a22 * r12 + a23 * r13, a21 * r21 + a22 * r22 + a23 * r23, a21 * r31 + a22 * r32 + a23 * r33
                w31, w32, w33 = a31 * r11 + a32 * r12 + a33 * r13, a31 * r21 + a32 * r22 + a33 * r23, a31 * r31 + a32 * r32 + a33 * r33
            if _hypot(w11, w22, w33, w12 + w21, w13 + w31, w23 + w32) <= TANGENT_TOLERANCE:
                w = _empty(3)
                _pack_vector_into(w, 0, (w32 - w23) / 2, (w13 - w31) / 2, (w21 - w12) / 2)  # _one.vee
                return w
    one_item, batch, what = ((_one.body_velocity_matrix, _batch.body_velocity_matrix, "R^T Rdot") if body
                             else (_one.spatial_velocity_matrix, _batch.spatial_velocity_matrix, "Rdot R^T"))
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

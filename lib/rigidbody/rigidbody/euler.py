"""Euler angles ZYX: R = Rot(ẑ, α) Rot(ŷ, β) Rot(x̂, γ), and the map from their rates to ω.

Read from the left: a turn by α about ẑ, then by β about the new y-axis, then by γ about the
newest x-axis (yaw, pitch, roll; scipy's intrinsic sequence ``"ZYX"``). Book eqs. eq-euler-zyx
(the matrix), eq-euler-from-rotation and eq-euler-gamma (the angles back), eq-euler-rates-s and
eq-euler-rates-b (ω_s = E_s (α̇, β̇, γ̇), ω_b = E_b (α̇, β̇, γ̇)), eq-euler-det (det E = -cos β: gimbal
lock at β = ±π/2). ``_one`` writes each formula for one item; ``_batch`` computes the same over a batch.
"""

import numpy as np

from . import _batch, _one
from ._validate import _nine_floats, _pack_vector_into, as_matrices, as_vectors, finite_floats, matrix, require_finite
from .rotation import ROTATION_TOLERANCE, _require_rotation

# the one-item path's names, bound once (each look-up costs a noticeable part of a call this short)
_NDARRAY, _FLOAT64, _empty, _rotation_quick, _angles_of = (
    np.ndarray, np.dtype(np.float64), np.empty, _one.is_rotation_quick, _one.euler_zyx_from_rotation)


def rotation_from_euler_zyx(angles):
    r"""The rotation :math:`R = R_z(\alpha)R_y(\beta)R_x(\gamma)` of ZYX Euler angles (:eq:`eq-euler-zyx`).

    :math:`R_z(\alpha) = \operatorname{Rot}(\hat z, \alpha)`, and so on: a turn by :math:`\alpha` about
    :math:`\hat z`, then by :math:`\beta` about the new :math:`y`-axis, then by :math:`\gamma` about the
    newest :math:`x`-axis.

    Parameters
    ----------
    angles : array_like, shape (3,) or (..., 3)
        :math:`(\alpha, \beta, \gamma)` in radians, or a batch of them.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        If ``angles`` is not real, not of shape (..., 3), or has a NaN or infinite entry.

    Notes
    -----
    One triple takes the one-item path (``_one.rotation_from_euler_zyx``, Python floats); a batch
    the vectorised one (``_batch.rotation_from_euler_zyx``). The same as scipy's
    ``Rotation.from_euler("ZYX", angles)``.

    Examples
    --------
    >>> np.round(rotation_from_euler_zyx([np.pi / 2, 0, 0]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    angles = as_vectors(angles, "angles")
    if angles.ndim == 1:
        return matrix(_one.rotation_from_euler_zyx(*finite_floats(angles, "angles")))
    require_finite(angles, "angles")
    return _batch.rotation_from_euler_zyx(angles)


def euler_zyx_from_rotation(R):
    r"""The ZYX Euler angles :math:`(\alpha, \beta, \gamma)` of a rotation :math:`R_z(\alpha)R_y(\beta)R_x(\gamma)` (:eq:`eq-euler-from-rotation`).

    :math:`\alpha = \operatorname{atan2}(r_{21}, r_{11}) \in [-\pi, \pi]`,
    :math:`\beta = \operatorname{atan2}(-r_{31}, \sqrt{r_{11}^2 + r_{21}^2}) \in [-\pi/2, \pi/2]`, and
    :math:`\gamma \in [-\pi, \pi]` from :math:`\operatorname{Rot}(\hat z, \alpha)^{\mathsf T}R`
    (:eq:`eq-euler-gamma`), so that the three angles rebuild :math:`R` to rounding even near gimbal
    lock. At gimbal lock (:math:`\beta = \pm\pi/2`, :math:`r_{11} = r_{21} = 0`) only
    :math:`\alpha \mp \gamma` is determined; this returns :math:`\alpha = 0` there (scipy sets
    :math:`\gamma = 0` instead, and warns).

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        A rotation (within 1e-6 of :math:`SO(3)`), or a batch of them.

    Returns
    -------
    ndarray, shape (3,) or (..., 3)

    Raises
    ------
    ValueError
        If ``R`` is not a finite real (..., 3, 3) array, or is not a rotation within 1e-6.

    Notes
    -----
    One matrix takes the one-item path (``_one.euler_zyx_from_rotation``, Python floats); a batch
    the vectorised one (``_batch.euler_zyx_from_rotation``).

    Examples
    --------
    >>> np.round(euler_zyx_from_rotation(rotation_from_euler_zyx([0.1, -0.2, 0.3])), 12)
    array([ 0.1, -0.2,  0.3])
    >>> c, s = np.cos(0.5), np.sin(0.5)
    >>> locked = [[0.0, -s, c], [0.0, c, s], [-1.0, 0.0, 0.0]]  # Rot(z, 0.5) Rot(y, pi/2): alpha - gamma = 0.5
    >>> np.round(euler_zyx_from_rotation(locked), 12) + 0.0
    array([ 0.        ,  1.57079633, -0.5       ])
    """
    if R.__class__ is _NDARRAY and R.shape == (3, 3) and R.dtype is _FLOAT64:  # the common call: one float matrix
        try:
            r = _nine_floats(R)
        except ValueError:  # not C-contiguous: read below
            r = None
        if r is not None and _rotation_quick(r, ROTATION_TOLERANCE):
            alpha, beta, gamma = _angles_of(r)
            angles = _empty(3)
            _pack_vector_into(angles, 0, alpha, beta, gamma)
            return angles
    R = as_matrices(R, "R")
    if R.ndim == 2:
        return np.array(_one.euler_zyx_from_rotation(_require_rotation(R, ROTATION_TOLERANCE)))
    _require_rotation(R, ROTATION_TOLERANCE)
    return _batch.euler_zyx_from_rotation(R)


def euler_zyx_rate_map(angles, frame="s"):
    r"""The rate map of ZYX Euler angles: :math:`E_s`, with :math:`\omega_s = E_s(\dot\alpha, \dot\beta, \dot\gamma)` (:eq:`eq-euler-rates-s`).

    With ``frame="b"``, the body-frame map :math:`E_b`, with :math:`\omega_b = E_b(\dot\alpha, \dot\beta, \dot\gamma)`
    (:eq:`eq-euler-rates-b`).

    Its columns are the axes of the three turns, written in the frame asked for. Both have
    determinant :math:`-\cos\beta` (:eq:`eq-euler-det`): at :math:`\beta = \pm\pi/2` (gimbal lock)
    two columns are parallel, and the rates of some angular velocities do not exist.

    Parameters
    ----------
    angles : array_like, shape (3,) or (..., 3)
        :math:`(\alpha, \beta, \gamma)` in radians, or a batch of them.
    frame : {"s", "b"}, optional
        The frame of the angular velocity: the fixed frame {s} (the default) or the body frame {b}.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        If ``angles`` is not real, not of shape (..., 3), has a NaN or infinite entry, or
        ``frame`` is neither "s" nor "b".

    Notes
    -----
    One triple takes the one-item path (``_one.euler_zyx_rate_map``, Python floats); a batch the
    vectorised one (``_batch.euler_zyx_rate_map``).

    Examples
    --------
    >>> euler_zyx_rate_map([0.0, 0.0, 0.0]) + 0.0
    array([[0., 0., 1.],
           [0., 1., 0.],
           [1., 0., 0.]])
    >>> round(float(np.linalg.det(euler_zyx_rate_map([0.3, np.pi / 2, -1.0], frame="b"))), 12) + 0.0
    0.0
    """
    if frame not in ("s", "b"):
        raise ValueError(f'frame must be "s" (the fixed frame) or "b" (the body frame); got {frame!r}')
    angles = as_vectors(angles, "angles")
    if angles.ndim == 1:
        return matrix(_one.euler_zyx_rate_map(*finite_floats(angles, "angles"), frame))
    require_finite(angles, "angles")
    return _batch.euler_zyx_rate_map(angles, frame)

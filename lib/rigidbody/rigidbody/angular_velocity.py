"""Angular velocity from a rotation and its time derivative (book eqs. eq-omega-s, eq-omega-b).

[ω_s] = Ṙ R^{-1} (in the fixed frame {s}); [ω_b] = R^{-1} Ṙ (in the body frame {b}). For R in
SO(3), R^{-1} = R^T.
"""

import math

from . import formulas
from ._dispatch import (
    _FLOAT64,
    _NDARRAY,
    _STRIDED,
    MATRIX,
    ROTATION,
    ROTATION_TOLERANCE,
    VECTOR,
    _empty,
    one_or_batch,
    written_out,
)
from ._validate import not_skew

_nine_floats, _pack_vector_into, _hypot = MATRIX.unpack, VECTOR.pack_into, math.hypot

#: How far from skew-symmetric Ṙ R^T may be, relative to max(1, max |Ṙ|), before it is refused.
TANGENT_TOLERANCE = 1e-6


@one_or_batch(VECTOR, R=ROTATION, Rdot=MATRIX)
def spatial_angular_velocity(path, R, Rdot):
    r"""The angular velocity :math:`\omega_s` in the fixed frame, with :math:`[\omega_s] = \dot R R^{-1}` (:eq:`eq-omega-s`).

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        The rotation(s) :math:`R(t)`, within 1e-6 of :math:`SO(3)`.
    Rdot : array_like, shape (3, 3) or (..., 3, 3)
        Their time derivatives :math:`\dot R(t)`; the batch shapes of ``R`` and ``Rdot`` broadcast.

    Returns
    -------
    %(returns_vector)s

    Raises
    ------
    ValueError
        If either input is not a finite real (..., 3, 3) array, the batch shapes do not
        broadcast, ``R`` is not a rotation, or :math:`\dot R R^{\mathsf T}` is not skew-symmetric
        within 1e-6 relative to :math:`\max(1, \max|\dot R|)` (then ``Rdot`` is not the
        derivative of a rotation).

    Notes
    -----
    One pair takes the one-item path, ``formulas.spatial_velocity_matrix`` then ``formulas.vee``
    (Python floats); a batch the same formulas vectorised (``_batch``).

    Examples
    --------
    >>> import numpy as np
    >>> R = np.eye(3)
    >>> Rdot = np.array([[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    >>> spatial_angular_velocity(R, Rdot)
    array([0., 0., 2.])
    """
    return _vee_of_tangent(path, path.spatial_velocity_matrix(R, Rdot), Rdot, "Rdot R^T")


@one_or_batch(VECTOR, R=ROTATION, Rdot=MATRIX)
def body_angular_velocity(path, R, Rdot):
    r"""The angular velocity :math:`\omega_b` in the body frame, with :math:`[\omega_b] = R^{-1}\dot R` (:eq:`eq-omega-b`).

    Parameters and errors as for :func:`spatial_angular_velocity`, with
    :math:`R^{\mathsf T}\dot R` in place of :math:`\dot R R^{\mathsf T}`.

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
    Rdot : array_like, shape (3, 3) or (..., 3, 3)

    Returns
    -------
    %(returns_vector)s

    Raises
    ------
    ValueError
        As :func:`spatial_angular_velocity`.

    Notes
    -----
    One pair takes the one-item path, ``formulas.body_velocity_matrix`` then ``formulas.vee``
    (Python floats); a batch the same formulas vectorised (``_batch``).

    Examples
    --------
    >>> import numpy as np
    >>> R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    >>> Rdot = R @ np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    >>> body_angular_velocity(R, Rdot)
    array([1., 0., 0.])
    """
    return _vee_of_tangent(path, path.body_velocity_matrix(R, Rdot), Rdot, "R^T Rdot")


def _vee_of_tangent(path, W, Rdot, what):
    """vee(W) of the velocity matrix W (``what``), once W is skew-symmetric within the tolerance."""
    if not path.is_skew(W, TANGENT_TOLERANCE):  # within the smallest tolerance: no need to scale it
        tol = TANGENT_TOLERANCE * max(1.0, path.largest_magnitude(Rdot))
        if not path.is_skew(W, tol):
            raise ValueError(f"{what} is not skew-symmetric, so Rdot is not the derivative of a rotation R(t): "
                             f"{not_skew('W', path.skew_defect(W), tol)}")
    return path.vee(W)


# --- the common call, written out ---------------------------------------------------------------
# Dispatched, the angular velocities take 1.1-1.2x the time of the fastest peer (modern_robotics'
# so3ToVec(Ṙ RotInv(R)), which tests nothing); fused, 0.86-0.89x (bench/bench_rigidbody.py): one
# frame reads both matrices, tests R with formulas.is_rotation_quick, forms [ω] with the formula,
# and tests and reads it with a copy of formulas.is_skew (its one-pass test) and formulas.vee. Any
# other call, and a pair that fails a one-pass test, goes to the dispatched function, which decides.

_dispatched_spatial, _dispatched_body = spatial_angular_velocity, body_angular_velocity
_rotation_quick = formulas.is_rotation_quick


@written_out(_dispatched_spatial)
def spatial_angular_velocity(R, Rdot):
    return _written_out(R, Rdot, formulas.spatial_velocity_matrix, _dispatched_spatial)


@written_out(_dispatched_body)
def body_angular_velocity(R, Rdot):
    return _written_out(R, Rdot, formulas.body_velocity_matrix, _dispatched_body)


def _written_out(R, Rdot, velocity_matrix, dispatched):
    """vee([ω]) of the common call, [ω] = velocity_matrix(R, Ṙ), else ``dispatched(R, Rdot)``."""
    if (R.__class__ is _NDARRAY and Rdot.__class__ is _NDARRAY and R.dtype is _FLOAT64 and Rdot.dtype is _FLOAT64
            and R.shape == (3, 3) and Rdot.shape == (3, 3)):
        try:
            r, a = _nine_floats(R), _nine_floats(Rdot)
        except _STRIDED:
            r = None
        if r is not None and _rotation_quick(r, ROTATION_TOLERANCE):  # NaN and inf fail it
            w11, w12, w13, w21, w22, w23, w31, w32, w33 = velocity_matrix(r, a)
            # formulas.is_skew within TANGENT_TOLERANCE, the smallest tolerance (a NaN or inf of Ṙ fails it)
            if _hypot(w11, w22, w33, (w12 + w21) / 2, (w13 + w31) / 2, (w23 + w32) / 2) <= TANGENT_TOLERANCE:
                w = _empty(3)
                _pack_vector_into(w, 0, (w32 - w23) / 2, (w13 - w31) / 2, (w21 - w12) / 2)  # formulas.vee
                return w
    return dispatched(R, Rdot)

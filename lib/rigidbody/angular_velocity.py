"""Angular velocity from a rotation and its time derivative (book eqs. eq-omega-s, eq-omega-b).

[omega_s] = Rdot R^{-1} (in the fixed frame {s}); [omega_b] = R^{-1} Rdot (in the body frame {b}).
For R in SO(3), R^{-1} = R^T.
"""

import numpy as np

from ._validate import as_matrices
from .rotation import ROTATION_TOLERANCE, require_rotation
from .skew import vee

#: How far from skew-symmetric Rdot R^T may be, relative to |Rdot|, before it is refused.
TANGENT_TOLERANCE = 1e-6


def spatial_angular_velocity(R, Rdot):
    """omega_s with [omega_s] = Rdot R^{-1}: the angular velocity in the fixed frame (book eq. eq-omega-s).

    >>> R = np.eye(3)
    >>> Rdot = np.array([[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    >>> spatial_angular_velocity(R, Rdot)
    array([0., 0., 2.])
    """
    R, Rdot = _rotation_and_derivative(R, Rdot)
    return _tangent_vee(Rdot @ np.swapaxes(R, -1, -2), Rdot, "Rdot R^T")


def body_angular_velocity(R, Rdot):
    """omega_b with [omega_b] = R^{-1} Rdot: the angular velocity in the body frame (book eq. eq-omega-b).

    >>> R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    >>> Rdot = R @ np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    >>> body_angular_velocity(R, Rdot)
    array([1., 0., 0.])
    """
    R, Rdot = _rotation_and_derivative(R, Rdot)
    return _tangent_vee(np.swapaxes(R, -1, -2) @ Rdot, Rdot, "R^T Rdot")


def _rotation_and_derivative(R, Rdot):
    R = as_matrices(R, "R")
    Rdot = as_matrices(Rdot, "Rdot")
    try:
        np.broadcast_shapes(R.shape, Rdot.shape)
    except ValueError:
        raise ValueError(
            f"R and Rdot must have the same batch shape (or broadcast); got shapes {R.shape} and {Rdot.shape}"
        ) from None
    require_rotation(R, ROTATION_TOLERANCE)
    return R, Rdot


def _tangent_vee(W, Rdot, what):
    scale = max(1.0, float(np.max(np.abs(Rdot), initial=0.0)))
    try:
        return vee(W, tol=TANGENT_TOLERANCE * scale)
    except ValueError as exc:
        raise ValueError(
            f"{what} is not skew-symmetric, so Rdot is not the derivative of a rotation R(t): {exc}"
        ) from None

"""The matrix logarithm on SO(3): from R back to exponential coordinates (book eq. eq-log-theta).

theta = atan2(|v|, (tr R - 1)/2) with v = vee((R - R^T)/2) = sin(theta) omega_hat, never the
arccos of a clipped trace. Past theta = pi/2 the axis comes from the symmetric part
(R + R^T)/2 - cos(theta) I = (1 - cos(theta)) omega_hat omega_hat^T, whose largest diagonal
column is well conditioned even at theta = pi; its sign is fixed by v.
"""

import numpy as np

from ._validate import as_matrices
from .rotation import orthogonality_error
from .skew import skew_part_vector

#: log3 accepts R when max |R^T R - I| <= this, and det R > 0.
ROTATION_TOLERANCE = 1e-6


def log3(R, tol=ROTATION_TOLERANCE):
    """Exponential coordinates w = omega_hat * theta of R, with theta in [0, pi] (book eq. eq-log-theta).

    At theta = pi both w and -w are correct; either may be returned. Raises ValueError when
    R is not a rotation within ``tol`` (max |R^T R - I|) or is a reflection.

    >>> np.round(log3([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), 12)
    array([0.        , 0.        , 1.57079633])
    >>> log3(np.eye(3))
    array([0., 0., 0.])
    >>> log3(2 * np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation matrix: max |R^T R - I| is 3 (tolerance 1e-06)
    """
    R = as_matrices(R, "R")
    _check_rotation(R, tol)
    v = skew_part_vector(R)
    sin_theta = np.sqrt(np.sum(v * v, axis=-1))
    cos_theta = 0.5 * (R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2] - 1.0)
    theta = np.arctan2(sin_theta, cos_theta)
    scale = theta / np.where(sin_theta > 0, sin_theta, 1.0)
    w = v * scale[..., None]
    obtuse = cos_theta < 0
    if np.any(obtuse):
        w[obtuse] = _axis_from_symmetric_part(R[obtuse], v[obtuse], cos_theta[obtuse]) * theta[obtuse][..., None]
    return w


def _axis_from_symmetric_part(R, v, cos_theta):
    """Unit axis of rotations with theta > pi/2, from (R + R^T)/2 - cos(theta) I, signed by v."""
    S = 0.5 * (R + np.swapaxes(R, -1, -2))
    diag = np.stack([S[:, 0, 0], S[:, 1, 1], S[:, 2, 2]], axis=-1) - cos_theta[:, None]
    j = np.argmax(diag, axis=-1)
    rows = np.arange(len(j))
    column = S[rows, :, j]
    column[rows, j] = diag[rows, j]
    axis = column / np.linalg.norm(column, axis=-1, keepdims=True)
    flip = np.sum(axis * v, axis=-1) < 0
    axis[flip] = -axis[flip]
    return axis


def _check_rotation(R, tol):
    err = orthogonality_error(R)
    worst = float(np.max(err))
    if worst > tol:
        raise ValueError(f"R is not a rotation matrix: max |R^T R - I| is {worst:.3g} (tolerance {tol:g})")
    if np.any(np.linalg.det(R) < 0):
        raise ValueError("R is not a rotation matrix: det R is -1 (a reflection); expected det R = +1")

"""Angular velocity from a rotation and its time derivative (book eqs. eq-omega-s, eq-omega-b).

[ω_s] = Ṙ R^{-1} (in the fixed frame {s}); [ω_b] = R^{-1} Ṙ (in the body frame {b}). For R in
SO(3), R^{-1} = R^T.
"""

from ._dispatch import MATRIX, ROTATION, VECTOR, one_or_batch
from ._validate import not_skew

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

"""The derivative of the exponential: the left and right Jacobians of SO(3) and their inverses.

For R(t) = e^{[φ(t)]}, ω_s = J_l(φ) φ̇ and ω_b = J_r(φ) φ̇ (book eq. eq-exp-velocity), with
J_l(φ) = I + (1 - cos θ)/θ² [φ] + (θ - sin θ)/θ³ [φ]² and J_r(φ) = J_l(-φ) = J_l(φ)^T
(eq-left-jacobian, eq-right-jacobian), θ = |φ|. Their inverses (eq-jacobian-inverse) turn an
angular velocity back into the rate of the exponential coordinates; they grow without bound
as θ nears 2π, where det J_l = 2 (1 - cos θ)/θ² vanishes (eq-jacobian-det). ``formulas`` writes each
formula for one vector; ``_batch`` computes the same over a batch.
"""

import numpy as np

from ._dispatch import MATRIX, ROTATION_VECTOR, one_or_batch
from ._validate import all_finite


@one_or_batch(MATRIX, phi=ROTATION_VECTOR)
def left_jacobian(path, phi):
    r"""The left Jacobian :math:`J_l(\phi)`, with :math:`\omega_s = J_l(\phi)\,\dot\phi` for :math:`R = e^{[\phi]}` (:eq:`eq-left-jacobian`).

    :math:`J_l(\phi) = I + \frac{1 - \cos\theta}{\theta^2}[\phi] + \frac{\theta - \sin\theta}{\theta^3}[\phi]^2`
    with :math:`\theta = \|\phi\|` (:eq:`eq-exp-velocity`); :math:`J_l(0) = I`. Accurate to a few units
    in the last place for every finite :math:`\phi`: the coefficient of :math:`[\phi]^2`, whose closed
    form loses its digits to cancellation as :math:`\theta \to 0`, is summed from its Taylor series
    for :math:`\theta < 2`.

    Parameters
    ----------
    %(param_phi)s

    Returns
    -------
    %(returns_matrix)s

    Raises
    ------
    ValueError
        %(raises_phi)s

    Notes
    -----
    %(paths)s :math:`\det J_l = 2(1 - \cos\theta)/\theta^2`
    (:eq:`eq-jacobian-det`) vanishes at :math:`\theta = 2\pi`.

    Examples
    --------
    >>> left_jacobian([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> np.round(left_jacobian([0.0, 0.0, np.pi / 2]), 4) + 0.0
    array([[ 0.6366, -0.6366,  0.    ],
           [ 0.6366,  0.6366,  0.    ],
           [ 0.    ,  0.    ,  1.    ]])
    """
    return path.left_jacobian(phi)


@one_or_batch(MATRIX, phi=ROTATION_VECTOR)
def right_jacobian(path, phi):
    r"""The right Jacobian :math:`J_r(\phi) = J_l(\phi)^{\mathsf T}`, with :math:`\omega_b = J_r(\phi)\,\dot\phi` (:eq:`eq-right-jacobian`).

    :math:`J_r(\phi) = J_l(-\phi)`: the same coefficients, the sign of :math:`[\phi]` reversed.

    Parameters
    ----------
    %(param_phi)s

    Returns
    -------
    %(returns_matrix)s

    Raises
    ------
    ValueError
        As :func:`left_jacobian`.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> phi = [0.3, -0.2, 0.5]
    >>> # equal by construction (the same operations on -phi):
    >>> # 0 measured in make test-fp's environments
    >>> bool(np.allclose(right_jacobian(phi), left_jacobian(phi).T, rtol=0, atol=1e-15))
    True
    """
    return path.right_jacobian(phi)


@one_or_batch(MATRIX, phi=ROTATION_VECTOR)
def left_jacobian_inverse(path, phi):
    r"""The inverse :math:`J_l(\phi)^{-1}`, with :math:`\dot\phi = J_l(\phi)^{-1}\omega_s` (:eq:`eq-jacobian-inverse`).

    :math:`J_l^{-1} = I - \frac{1}{2}[\phi] + \Big(\frac{1}{\theta^2} - \frac{1 + \cos\theta}{2\theta\sin\theta}\Big)[\phi]^2`,
    :math:`\theta = \|\phi\|`; :math:`J_l(0)^{-1} = I`. It exists wherever :math:`\theta \neq 2\pi k`
    (:eq:`eq-jacobian-det`); near :math:`2\pi` its entries grow like :math:`1/|\sin(\theta/2)|`, and stay
    accurate to a few units in the last place of their size. Exponential coordinates from :func:`log3`
    have :math:`\theta \le \pi`, where the condition number of :math:`J_l` is at most :math:`\pi/2`.

    Parameters
    ----------
    %(param_phi)s

    Returns
    -------
    %(returns_matrix)s

    Raises
    ------
    ValueError
        As :func:`left_jacobian`; also if an entry of the inverse overflows float64 (only for
        :math:`\theta` beyond about 1e290, within rounding of a multiple of :math:`2\pi`).

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> phi = [0.3, -0.2, 0.5]
    >>> # 0.45 eps measured in make test-fp's environments;
    >>> # 1e-15 (4.5 eps) is x10 (tests/support/floating.py)
    >>> bool(np.allclose(left_jacobian_inverse(phi) @ left_jacobian(phi), np.eye(3),
    ...                  rtol=0, atol=1e-15))
    True
    >>> bool(np.abs(left_jacobian_inverse([0.0, 0.0, 2 * np.pi - 1e-6])).max() > 1e6)
    True
    """
    return _finite_inverse(path, path.left_jacobian_inverse(phi), phi)


@one_or_batch(MATRIX, phi=ROTATION_VECTOR)
def right_jacobian_inverse(path, phi):
    r"""The inverse :math:`J_r(\phi)^{-1} = J_l(-\phi)^{-1}`, with :math:`\dot\phi = J_r(\phi)^{-1}\omega_b` (:eq:`eq-jacobian-inverse`).

    Parameters
    ----------
    %(param_phi)s

    Returns
    -------
    %(returns_matrix)s

    Raises
    ------
    ValueError
        As :func:`left_jacobian_inverse`.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> phi = [0.3, -0.2, 0.5]
    >>> # 0.5 eps measured in make test-fp's environments;
    >>> # 1e-15 (4.5 eps) is x9 (tests/support/floating.py)
    >>> bool(np.allclose(right_jacobian_inverse(phi) @ right_jacobian(phi), np.eye(3),
    ...                  rtol=0, atol=1e-15))
    True
    """
    return _finite_inverse(path, path.right_jacobian_inverse(phi), phi)


def _finite_inverse(path, J, phi):
    """J, once every entry of it is finite (else the ValueError naming the largest such |phi|)."""
    if not all_finite(J):
        theta = np.asarray(path.norm(phi))
        overflowed = ~np.isfinite(np.reshape(J, (*theta.shape, 9))).all(axis=-1)
        raise _inverse_overflows(theta[overflowed].max())
    return J


def _inverse_overflows(theta):
    return ValueError(f"the inverse Jacobian at |phi| = {theta:.6g} overflows float64: |phi| lies within rounding of a "
                      "multiple of 2 pi, where J_l is singular; expected |phi| away from 2 pi k")

"""The matrix exponential on so(3): Rodrigues' formula, and the series for any square matrix.

Book equations: eq-expm-series (the series), eq-rodrigues (its closed form on so(3)).
"""

import numpy as np

from ._validate import as_square_matrices, as_vectors

#: Below this angle exp3 uses Taylor series for its coefficients, only to avoid 0/0 at theta = 0.
_SMALL_ANGLE = 1e-4

def rodrigues_coefficients(theta_sq):
    """A = sin(theta)/theta and B = (1 - cos(theta))/theta^2, given theta^2.

    B is computed as (1/2) (sin(theta/2) / (theta/2))^2, which has no cancellation;
    below a tiny angle both come from their Taylor series.

    >>> a, b = rodrigues_coefficients(np.array([0.0, np.pi**2]))
    >>> bool(np.allclose(a, [1.0, 0.0])), bool(np.allclose(b, [0.5, 2 / np.pi**2]))
    (True, True)
    """
    theta_sq = np.asarray(theta_sq, dtype=float)
    theta = np.sqrt(theta_sq)
    small = theta < _SMALL_ANGLE
    safe = np.where(small, 1.0, theta)
    half = 0.5 * safe
    sinc_half = np.sin(half) / half
    A = np.where(small, 1.0 - theta_sq / 6.0 + theta_sq * theta_sq / 120.0, np.sin(safe) / safe)
    B = np.where(small, 0.5 - theta_sq / 24.0 + theta_sq * theta_sq / 720.0, 0.5 * sinc_half * sinc_half)
    return A, B

def exp3(w):
    """The rotation e^[w] for exponential coordinates w = omega_hat * theta (book eq. eq-rodrigues).

    R = I + A [w] + B [w]^2 with A = sin(theta)/theta, B = (1 - cos(theta))/theta^2.
    One vector (3,) gives (3, 3); a batch (..., 3) gives (..., 3, 3).

    >>> np.round(exp3([0, 0, np.pi / 2]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> exp3(np.zeros((4, 3))).shape
    (4, 3, 3)
    """
    w = as_vectors(w, "w")
    x, y, z = w[..., 0], w[..., 1], w[..., 2]
    xx, yy, zz = x * x, y * y, z * z
    A, B = rodrigues_coefficients(xx + yy + zz)
    Ax, Ay, Az = A * x, A * y, A * z
    Bxy, Bxz, Byz = B * x * y, B * x * z, B * y * z
    R = np.empty(w.shape + (3,))
    R[..., 0, 0] = 1.0 - B * (yy + zz)
    R[..., 0, 1] = Bxy - Az
    R[..., 0, 2] = Bxz + Ay
    R[..., 1, 0] = Bxy + Az
    R[..., 1, 1] = 1.0 - B * (xx + zz)
    R[..., 1, 2] = Byz - Ax
    R[..., 2, 0] = Bxz - Ay
    R[..., 2, 1] = Byz + Ax
    R[..., 2, 2] = 1.0 - B * (xx + yy)
    return R

def unit_axis(axis, name="axis"):
    """The unit vector along ``axis``; raises ValueError for a zero, non-finite or misshaped axis.

    >>> unit_axis([0, 0, 2])
    array([0., 0., 1.])
    """
    axis = as_vectors(axis, name)
    norm = np.linalg.norm(axis, axis=-1, keepdims=True)
    if np.any(norm == 0):
        raise ValueError(f"{name} must be a nonzero vector; got a zero vector, which has no direction")
    return axis / norm

def rot(axis, theta):
    """Rot(omega_hat, theta): rotation about ``axis`` (normalized here) by ``theta`` radians (book eq. eq-rodrigues).

    ``theta`` may be a scalar or an array broadcasting with the batch shape of ``axis``.

    >>> np.round(rot([0, 0, 5], np.pi / 2) @ [1, 0, 0], 12) + 0.0
    array([0., 1., 0.])
    >>> rot([0, 0, 0], 1.0)
    Traceback (most recent call last):
    ...
    ValueError: axis must be a nonzero vector; got a zero vector, which has no direction
    """
    omega_hat = unit_axis(axis)
    theta = np.asarray(theta, dtype=float)
    if not np.all(np.isfinite(theta)):
        raise ValueError("theta must be finite; got a NaN or infinite angle")
    return exp3(omega_hat * theta[..., None])

def axis_angle(w):
    """Split exponential coordinates w = omega_hat * theta into (omega_hat, theta) with theta >= 0.

    Convention for theta = 0: the axis is undefined, and this returns omega_hat = (1, 0, 0),
    so that ``rot(*axis_angle(w))`` always reproduces ``exp3(w)``.

    >>> axis_angle([0, 0, 2])
    (array([0., 0., 1.]), 2.0)
    >>> axis_angle([0, 0, 0])
    (array([1., 0., 0.]), 0.0)
    """
    w = as_vectors(w, "w")
    theta = np.linalg.norm(w, axis=-1)
    zero = theta == 0
    omega_hat = np.where(zero[..., None], np.array([1.0, 0.0, 0.0]), w / np.where(zero, 1.0, theta)[..., None])
    if theta.ndim == 0:
        return omega_hat, float(theta)
    return omega_hat, theta

def expm_series(A, n_terms):
    """The truncated series I + A + A^2/2! + ... + A^(n-1)/(n-1)! for a square matrix (book eq. eq-expm-series).

    ``n_terms`` counts the terms kept (n_terms = 1 gives I). For teaching: it converges for every A,
    slowly when |A| is large; use :func:`exp3` for rotations.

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
        total = total + term
    return total

__all__ = ["exp3", "rot", "axis_angle", "expm_series", "unit_axis", "rodrigues_coefficients"]

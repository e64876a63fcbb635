"""The matrix exponential on so(3): Rodrigues' formula, and the series for any square matrix.

Book equations: eq-expm-series (the series), eq-rodrigues (its closed form on so(3)).

exp3 evaluates Rodrigues' formula R = I + sin(theta) [omega_hat] + (1 - cos(theta)) [omega_hat]^2
in half angles, with sin(theta) = 2 sin(theta/2) cos(theta/2) and 1 - cos(theta) = 2 sin^2(theta/2)
(no 1 - cos cancellation): with q = sin(theta/2) omega_hat = (sin(theta/2)/theta) w and
q0 = cos(theta/2), R = I + 2 q0 [q] + 2 [q]^2, whose diagonal is R_ii = q0^2 + q_i^2 - q_j^2 - q_k^2
(using q0^2 + |q|^2 = 1; one rounding fewer than 1 - 2 (q_j^2 + q_k^2) where R_ii is near -1).
Both half-angle functions come from one tangent, tau = tan(theta/4):
sin(theta/2) = 2 tau/(1 + tau^2), cos(theta/2) = (1 - tau)(1 + tau)/(1 + tau^2).
For every theta > 0 these quotients are accurate in floating point (for tiny theta, tan rounds
to its argument), so the only special case is theta = 0, handled by clamping theta to 1e-300,
which gives the limit sin(theta/2)/theta = 1/2 exactly.
"""

import numpy as np

from ._blocks import map_blocks
from ._validate import as_square_matrices, as_vectors, vector_norms

#: exp3 computes with theta clamped to at least this (0/0 at theta = 0 becomes the exact limit).
_TINY_ANGLE = 1e-300


def _half_angle_terms(theta):
    """sin(theta/2)/theta and cos(theta/2) for theta >= 0, from tau = tan(theta/4).

    Overwrites ``theta`` (a float array) to save temporaries; exp3 calls this on every block.
    """
    np.maximum(theta, _TINY_ANGLE, out=theta)
    tau = np.multiply(theta, 0.25)
    np.tan(tau, out=tau)
    denominator = tau * tau
    denominator += 1.0
    sin_half = np.multiply(tau, 2.0)
    sin_half /= denominator
    sin_half /= theta
    cos_half = np.subtract(1.0, tau, out=theta)
    tau += 1.0
    cos_half *= tau
    cos_half /= denominator
    return sin_half, cos_half


def rodrigues_coefficients(theta_sq):
    """A = sin(theta)/theta and B = (1 - cos(theta))/theta^2, given theta^2 (book eq. eq-rodrigues).

    Computed as A = 2 s c and B = 2 s^2 with s = sin(theta/2)/theta, c = cos(theta/2): no
    cancellation, and no 0/0 at theta = 0 (A = 1, B = 1/2 there).

    >>> a, b = rodrigues_coefficients(np.array([0.0, np.pi**2]))
    >>> bool(np.allclose(a, [1.0, 0.0])), bool(np.allclose(b, [0.5, 2 / np.pi**2]))
    (True, True)
    """
    theta_sq = np.asarray(theta_sq, dtype=float)
    s, c = _half_angle_terms(np.sqrt(theta_sq.reshape(-1)))
    return (2.0 * s * c).reshape(theta_sq.shape), (2.0 * s * s).reshape(theta_sq.shape)


def _exp_rows(w, R):
    """Kernel of exp3 on one block: w is (3, m) (overwritten), R receives the 9 entries (9, m)."""
    squares = w * w
    theta = squares[0] + squares[1]
    theta += squares[2]
    if not theta.max() < np.inf:  # |w|^2 overflowed
        _reduce_large_angles(w, theta)
        np.multiply(w, w, out=squares)
        np.add(squares[0], squares[1], out=theta)
        theta += squares[2]
    np.sqrt(theta, out=theta)
    s, q0 = _half_angle_terms(theta)
    q = np.multiply(w, s, out=w)
    xx, yy, zz = np.multiply(q, q, out=squares)
    q00 = q0 * q0
    for i, (ii, jj, kk) in enumerate(((xx, yy, zz), (yy, xx, zz), (zz, xx, yy))):
        np.add(q00, ii, out=R[4 * i])
        R[4 * i] -= np.add(jj, kk, out=s)
    qx, qy, qz = q
    q0 += q0
    for upper, lower, qi, qj, qk in ((1, 3, qx, qy, qz), (5, 7, qy, qz, qx), (6, 2, qz, qx, qy)):
        product = qi * qj
        product += product
        turn = np.multiply(q0, qk, out=s)
        np.subtract(product, turn, out=R[upper])
        np.add(product, turn, out=R[lower])


def _reduce_large_angles(w, theta_sq):
    """Replace each w with |w|^2 past float range by an equivalent rotation vector, |w'| < 2 pi."""
    large = ~np.isfinite(theta_sq)
    theta = vector_norms(w[:, large].T)
    if not np.isfinite(theta).all():
        raise ValueError("w is too large: its norm |w| overflows float64; expected |w| < 1e308")
    reduced = 4.0 * np.arctan(np.tan(0.25 * theta))  # congruent to theta modulo 4 pi
    w[:, large] *= reduced / theta


def exp3(w):
    """The rotation e^[w] for exponential coordinates w = omega_hat * theta (book eq. eq-rodrigues).

    R = I + A [w] + B [w]^2 with A = sin(theta)/theta, B = (1 - cos(theta))/theta^2 (evaluated
    in half angles, see the module docstring), accurate to a few units in the last place for
    every finite w, theta -> 0 and theta -> pi included.
    One vector (3,) gives (3, 3); a batch (..., 3) gives (..., 3, 3).

    >>> np.round(exp3([0, 0, np.pi / 2]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> exp3(np.zeros((4, 3))).shape
    (4, 3, 3)
    """
    w = as_vectors(w, "w")
    with np.errstate(over="ignore"):  # |w|^2 may overflow; _reduce_large_angles handles it
        R, _ = map_blocks(_exp_rows, w.reshape(-1, 3), 9)
    return R.reshape(w.shape[:-1] + (3, 3))


def unit_axis(axis, name="axis"):
    """The unit vector along ``axis``; raises ValueError for a zero, non-finite or misshaped axis.

    The norm is computed without overflow or underflow, so [1e-200, 0, 0] and [1e300, 0, 0] work.

    >>> unit_axis([0, 0, 2])
    array([0., 0., 1.])
    """
    axis = as_vectors(axis, name)
    norm = vector_norms(axis)[..., None]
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
    try:
        theta = np.asarray(theta, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"theta must be a real number or an array of them; got {theta!r}") from exc
    if not np.all(np.isfinite(theta)):
        raise ValueError("theta must be finite; got a NaN or infinite angle")
    try:
        w = omega_hat * theta[..., None]
    except ValueError as exc:
        raise ValueError(
            f"theta of shape {theta.shape} does not broadcast with the batch shape {omega_hat.shape[:-1]} of axis"
        ) from exc
    return exp3(w)


def axis_angle(w):
    """Split exponential coordinates w = omega_hat * theta into (omega_hat, theta) with theta >= 0 (book eq. eq-rodrigues).

    Convention for theta = 0: the axis is undefined, and this returns omega_hat = (1, 0, 0),
    so that ``rot(*axis_angle(w))`` always reproduces ``exp3(w)``.

    >>> axis_angle([0, 0, 2])
    (array([0., 0., 1.]), 2.0)
    >>> axis_angle([0, 0, 0])
    (array([1., 0., 0.]), 0.0)
    """
    w = as_vectors(w, "w")
    theta = vector_norms(w)
    zero = theta == 0
    omega_hat = np.where(zero[..., None], np.array([1.0, 0.0, 0.0]), w / np.where(zero, 1.0, theta)[..., None])
    if theta.ndim == 0:
        return omega_hat, float(theta)
    return omega_hat, theta


def expm_series(A, n_terms):
    """The truncated series I + A + A^2/2! + ... + A^(n-1)/(n-1)! for a square matrix (book eq. eq-expm-series).

    ``n_terms`` counts the terms kept (n_terms = 1 gives I). For teaching: it converges for every A,
    slowly when |A| is large; use :func:`exp3` for rotations. Works on a batch (..., n, n).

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


__all__ = ["exp3", "rot", "axis_angle", "expm_series", "unit_axis", "rodrigues_coefficients"]

"""The matrix logarithm on SO(3): from R back to exponential coordinates (book eq. eq-log-theta).

With u = vee(R - R^T) = 2 sin(theta) omega_hat and t = tr R - 1 = 2 cos(theta),
theta = atan2(|u|, t), never the arccos of a clipped trace: it is accurate at both ends and
stays defined when rounding puts tr R just outside [-1, 3].

Up to theta = pi/2 the vector is w = u theta / |u|. Past pi/2, where |u| shrinks to the
rounding noise at theta = pi, the axis comes from the symmetric part instead:
K = R + R^T - t I = 2 (1 - cos(theta)) omega_hat omega_hat^T. Its column j with the largest
diagonal entry K_jj = 2 (1 - cos(theta)) omega_hat_j^2 >= 2/3 is parallel to omega_hat and well
conditioned, even at theta = pi; its sign is fixed by u (at theta = pi exactly, where u carries
no sign, w and -w are both correct).
"""

import numpy as np

from ._blocks import map_blocks
from ._validate import as_matrices
from .rotation import ROTATION_TOLERANCE, require_rotation

#: Divisors are clamped to at least this, so the branch not taken never divides 0 by 0.
_TINY = 1e-300


def _block_report(r):
    """max |R^T R - I| and min det R over a block of rows r (9, m) with r[3 i + j] = R_ij."""
    columns = (r[0::3], r[1::3], r[2::3])
    deviations = []
    for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
        gram = np.einsum("km,km->m", columns[i], columns[j])
        deviations += [gram.max() - (i == j), (i == j) - gram.min()]
    det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6])
    return np.max(deviations), det.min()


def _dot(a, b):
    """Row-wise dot product of (3, m) arrays, elementwise so that each item's result does not
    depend on the batch it came in (einsum may sum in a different order for other sizes)."""
    product = a[0] * b[0]
    product += a[1] * b[1]
    product += a[2] * b[2]
    return product


def _log_rows(r, w, check):
    """Kernel of log3 on one block: r (9, m) holds R_ij in r[3 i + j]; w receives (3, m)."""
    report = _block_report(r) if check else None
    t = r[0] + r[4]
    t += r[8]
    t -= 1.0
    u = np.empty_like(w)
    for row, (a, b) in zip(u, ((7, 5), (2, 6), (3, 1))):
        np.subtract(r[a], r[b], out=row)
    u_norm = np.sqrt(_dot(u, u))
    theta = np.arctan2(u_norm, t)
    # theta > pi/2: the column of K = R + R^T - t I with the largest diagonal entry
    d0, d1, d2 = d = r[::4] * 2.0
    d -= t
    px, py, pz = r[5] + r[7], r[2] + r[6], r[1] + r[3]
    first = d0 >= d1
    first &= d0 >= d2
    second = d1 >= d2
    k = np.stack([
        np.where(first, d0, np.where(second, pz, py)),
        np.where(first, pz, np.where(second, d1, px)),
        np.where(first, py, np.where(second, px, d2)),
    ])
    k_norm = np.sqrt(_dot(k, k))  # >= 2/3 where it is used
    k_scale = np.divide(theta, np.maximum(k_norm, _TINY, out=k_norm), out=k_norm)
    np.copysign(k_scale, _dot(k, u), out=k_scale)
    u_scale = np.divide(theta, np.maximum(u_norm, _TINY, out=u_norm), out=u_norm)
    obtuse = t < 0.0
    np.copyto(u, k, where=obtuse)
    np.copyto(u_scale, k_scale, where=obtuse)
    np.multiply(u, u_scale, out=w)
    return report


def log3(R, tol=ROTATION_TOLERANCE, check=True):
    """Exponential coordinates w = omega_hat * theta of R, with theta in [0, pi] (book eq. eq-log-theta).

    At theta = pi both w and -w are correct; either may be returned. With ``check`` (the default)
    it raises ValueError when R is not a rotation within ``tol`` (max |R^T R - I|) or is a
    reflection; ``check=False`` skips that test (about a quarter of the time) for input known to be
    in SO(3), and then returns a meaningless w for a matrix that is not.

    >>> np.round(log3([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), 12)
    array([0.        , 0.        , 1.57079633])
    >>> log3(np.eye(3))
    array([0., 0., 0.])
    >>> log3(2 * np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: R is not a rotation matrix: max |R^T R - I| is 3; expected at most 1e-06
    """
    R = as_matrices(R, "R")
    with np.errstate(over="ignore", invalid="ignore"):  # entries far from [-1, 1] fail the check below
        w, reports = map_blocks(lambda r, out: _log_rows(r, out, check), R.reshape(-1, 9), 3)
    if check and reports:
        deviation, det = np.array(reports).T
        if not (deviation.max() <= tol and det.min() > 0):  # written so that a NaN fails too
            require_rotation(R, tol)
    return w.reshape(R.shape[:-1])

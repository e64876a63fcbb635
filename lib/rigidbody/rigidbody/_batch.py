"""The batch path: the formulas of :mod:`rigidbody.formulas`, vectorised over a batch.

Each function has the name and the parameters of its twin in ``formulas``; where that one takes
a tuple of floats, this one takes an array with the same trailing shape and any leading (batch)
axes, (..., 3) for vectors, (..., 4) for quaternions, (..., 3, 3) for matrices, all of one
batch shape, and returns its result with that batch shape. A call with a batch runs these. The simple
ones are a few whole-array numpy operations. exp3 and log3 compute each entry of their result
from a few entries of their input with some fifty elementwise operations; on 10^6 items they
run block by block (``_blocks.map_blocks``) on rows that stay in cache: a block holds the items
as rows, ``w[i]`` the component w_i of every item and ``r[3 i + j]`` the entry R_ij (0-based:
``r[0]`` is r11, ``r[5]`` is r23), and the kernel writes into preallocated buffers. Each line
says which term of the formula its buffer holds; a buffer reused for another term gets a new name.

Inputs are already checked for shape and finiteness (``_dispatch.py``); tests/rigidbody/test_rigidbody_paths.py
holds every function here to its one-item twin in ``formulas``.
"""

import numpy as np

from ._blocks import map_blocks
from ._validate import vector_norms
from .formulas import ONE_MINUS_HALF_COT_SERIES, ONE_MINUS_SINC_SERIES, SERIES_BELOW

#: exp3 clamps θ to at least this: sin(θ/2)/θ at θ = 0 becomes its exact limit 1/2.
TINY = 1e-300
#: log3 clamps its divisors to at least this (the smallest positive float): 0/0 becomes 0.
SMALLEST = np.finfo(float).smallest_subnormal


def entry(i, j):
    """The row of a block holding the entry R_ij (0-based i, j): R is stored row by row.

    >>> entry(0, 0), entry(1, 2), entry(2, 1)
    (0, 5, 7)
    """
    return 3 * i + j


# --- skew and vee (eq-skew) ----------------------------------------------------------------

def skew(w):
    """[w] for each row of w (n, 3) -> (n, 3, 3) (eq-skew)."""
    x, y, z = w[..., 0], w[..., 1], w[..., 2]
    W = np.zeros((*w.shape, 3))
    W[..., 0, 1], W[..., 0, 2] = -z, y
    W[..., 1, 0], W[..., 1, 2] = z, -x
    W[..., 2, 0], W[..., 2, 1] = -y, x
    return W


def vee(W):
    """vee((W - W^T)/2) for each W (..., 3, 3) -> (..., 3): the vector of the skew part (eq-skew)."""
    return np.stack(
        [(W[..., 2, 1] - W[..., 1, 2]) / 2, (W[..., 0, 2] - W[..., 2, 0]) / 2, (W[..., 1, 0] - W[..., 0, 1]) / 2],
        axis=-1,
    )


def skew_defect(W):
    """max |W + W^T|/2 over the entries of each W (..., 3, 3)."""
    return np.max(np.abs(W + np.swapaxes(W, -1, -2)), axis=(-2, -1)) / 2


def is_skew(W, tol):
    """True when every W of the batch is skew-symmetric within ``tol`` (False on a NaN)."""
    defect = skew_defect(W)
    return bool(defect.size == 0 or defect.max() <= tol)


# --- SO(3) (eq-so3) ------------------------------------------------------------------------

def _orthogonality_deviations(r, gram):
    """The six distinct entries (i <= j) of R^T R - I for each item of a block r (9, m), one
    after another in the buffer ``gram`` (length m): use each before asking for the next (eq-so3).

    Entry (i, j) of R^T R is column i of R dotted with column j, as in ``formulas.is_orthogonal``.
    """
    columns = (r[0::3], r[1::3], r[2::3])  # columns[j] is the (3, m) column j of every R
    for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
        np.einsum("km,km->m", columns[i], columns[j], out=gram)  # (R^T R)_ij
        if i == j:
            gram -= 1.0  # (R^T R - I)_ii
        yield gram


def _det(r, det, scratch):
    """det R, expanded along the first row as in ``formulas.det``, for each item of a block r (9, m),
    into ``det``; ``scratch`` is a (2, m) buffer. (Computed with a temporary per product, the
    rotation test took twice as long.)"""
    minor, product = scratch
    np.multiply(r[entry(1, 1)], r[entry(2, 2)], out=det)
    det -= np.multiply(r[entry(1, 2)], r[entry(2, 1)], out=product)  # r22 r33 - r23 r32
    det *= r[entry(0, 0)]  # r11 (r22 r33 - r23 r32)
    np.multiply(r[entry(1, 0)], r[entry(2, 2)], out=minor)
    minor -= np.multiply(r[entry(1, 2)], r[entry(2, 0)], out=product)  # r21 r33 - r23 r31
    minor *= r[entry(0, 1)]
    det -= minor  # - r12 (r21 r33 - r23 r31)
    np.multiply(r[entry(1, 0)], r[entry(2, 1)], out=minor)
    minor -= np.multiply(r[entry(1, 1)], r[entry(2, 0)], out=product)  # r21 r32 - r22 r31
    minor *= r[entry(0, 2)]
    det += minor  # + r13 (r21 r32 - r22 r31)
    return det


def _rotation_defects(r, error, det):
    """Write max |R^T R - I| into ``error`` and det R into ``det`` for each item of a block r (9, m)."""
    scratch = np.empty((2, r.shape[1]))
    error.fill(0.0)
    for deviation in _orthogonality_deviations(r, scratch[0]):
        np.maximum(error, np.abs(deviation, out=deviation), out=error)  # max |R^T R - I| so far
    _det(r, det, scratch)


def _block_rotation_summary(r):
    """(max |R^T R - I|, min det R) over all the items of a block r (9, m): the same test as
    ``_rotation_defects``, reduced over the block (which is cheaper than keeping a figure per item)."""
    scratch = np.empty((3, r.shape[1]))
    error = 0.0
    for deviation in _orthogonality_deviations(r, scratch[0]):
        error = np.maximum(error, np.maximum(deviation.max(), -deviation.min()))  # NaN propagates
    return error, _det(r, scratch[0], scratch[1:]).min()


def rotation_test(R):
    """(max |R^T R - I|, det R) for each matrix of a batch R (..., 3, 3): two arrays of its batch shape."""
    with np.errstate(over="ignore", invalid="ignore"):  # huge entries give inf or NaN: not a rotation
        error, det = map_blocks(lambda r, out: _rotation_defects(r, out[0], out[1]), R.reshape(-1, 9), (1, 1))
    return error.reshape(R.shape[:-2]), det.reshape(R.shape[:-2])


def is_rotation(R, tol):
    """For each R (..., 3, 3): R^T R = I and det R = 1 within ``tol`` (as ``formulas.is_rotation``)."""
    error, det = rotation_test(R)
    return (error <= tol) & (np.abs(det - 1) <= tol)


def is_rotation_within(R, tol):
    """True when every R of the batch has max |R^T R - I| <= tol and det R > 0, from the block
    summaries of ``_block_rotation_summary`` (cheaper than a figure per item)."""
    summaries = []
    with np.errstate(over="ignore", invalid="ignore"):
        map_blocks(lambda r, out: summaries.append(_block_rotation_summary(r)), R.reshape(-1, 9), ())
    return all(error <= tol and det > 0 for error, det in summaries)  # written so that a NaN fails too


def norm(v):
    """|v| for each row of v (..., k), without overflow or underflow (as ``formulas.norm``)."""
    return vector_norms(v) if v.shape[-1] == 3 else np.hypot.reduce(v, axis=-1)


def unit(v):
    """v/|v| for each nonzero row of v (..., k)."""
    return v / norm(v)[..., None]


def largest_magnitude(A):
    """max |a| over every entry of the batch A, as a Python float (0 for an empty batch)."""
    return float(np.max(np.abs(A), initial=0.0))


def _dot(a, b):
    """Row-wise dot product of (3, m) arrays, elementwise so that each item's result does not
    depend on the batch it came in (einsum may sum in a different order for other sizes)."""
    product = a[0] * b[0]
    product += a[1] * b[1]
    product += a[2] * b[2]
    return product


# --- the exponential: Rodrigues' formula in half angles (eq-rodrigues, eq-half-angle) ---------

def exp3(w):
    """e^[w] for each row of w (..., 3) -> (..., 3, 3): the formula of ``formulas.rot``, block by block."""
    with np.errstate(over="ignore"):  # |w|^2 may overflow; _reduce_large_angles handles it
        (R,) = map_blocks(_exp3_block, w.reshape(-1, 3), (9,))
    return R.reshape((*w.shape, 3))


def rot(axis, theta):
    """Rot(ω̂, θ) for each unit axis (..., 3) and angle (...): e^[ω̂θ] (as ``formulas.rot``)."""
    return exp3(axis * theta[..., None])


def _exp3_block(w, R):
    """One block of exp3: w (3, m) holds w_x, w_y, w_z (a scratch copy, overwritten); R (9, m) receives R_ij.

    R = I + 2c [q] + 2 [q]^2 with q = sin(θ/2) ω̂ = (sin(θ/2)/θ) w and c = cos(θ/2), entry by entry
    as in ``formulas.rot``: R_ii = c^2 + q_i^2 - (q_j^2 + q_k^2), R_ij = 2 q_i q_j - 2c q_k and
    R_ji = 2 q_i q_j + 2c q_k for (i, j, k) = (x, y, z), (y, z, x), (z, x, y).
    """
    squares = w * w  # w_x^2, w_y^2, w_z^2
    theta = squares[0] + squares[1]
    theta += squares[2]  # θ^2 = |w|^2
    if not theta.max() < np.inf:  # |w|^2 overflowed: reduce those angles, then square again
        _reduce_large_angles(w, theta)
        np.multiply(w, w, out=squares)
        np.add(squares[0], squares[1], out=theta)
        theta += squares[2]
    np.sqrt(theta, out=theta)  # θ
    sin_half_over_theta, cos_half = _half_angle_terms(theta)
    q = np.multiply(w, sin_half_over_theta, out=w)  # q = sin(θ/2) ω̂ (in w's buffer)
    # the rotation of the unit quaternion (c, q); the buffers of θ and sin(θ/2)/θ are no longer needed
    _rotation_from_quaternion_block(cos_half, q, R, squares, theta, sin_half_over_theta)


def _rotation_from_quaternion_block(cos_half, q, R, q_squares, cos_half_squared, scratch):
    """R = I + 2c [q] + 2 [q]^2 for unit quaternions (c, q): c = ``cos_half`` (m,), q (3, m); R (9, m)
    receives R_ij. ``q_squares`` (3, m), ``cos_half_squared`` and ``scratch`` (m,) are buffers for the
    terms below, and ``cos_half`` is overwritten (it ends holding 2c).

    Entry by entry as in ``formulas.rotation_from_quaternion``: R_ii = c^2 + q_i^2 - (q_j^2 + q_k^2),
    R_ij = 2 q_i q_j - 2c q_k and R_ji = 2 q_i q_j + 2c q_k for (i, j, k) = (x, y, z), (y, z, x), (z, x, y).
    """
    np.multiply(q, q, out=q_squares)  # q_x^2, q_y^2, q_z^2
    np.multiply(cos_half, cos_half, out=cos_half_squared)  # c^2
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        others = np.add(q_squares[j], q_squares[k], out=scratch)  # q_j^2 + q_k^2
        diagonal = np.add(cos_half_squared, q_squares[i], out=R[entry(i, i)])  # c^2 + q_i^2
        diagonal -= others  # R_ii = c^2 + q_i^2 - (q_j^2 + q_k^2)
    two_cos_half = np.multiply(cos_half, 2.0, out=cos_half)  # 2c (in cos_half's buffer)
    symmetric = cos_half_squared  # c^2 is no longer needed: its buffer holds 2 q_i q_j in turn
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        np.multiply(q[i], q[j], out=symmetric)  # q_i q_j
        symmetric += symmetric  # 2 q_i q_j
        turn = np.multiply(two_cos_half, q[k], out=scratch)  # 2c q_k
        np.subtract(symmetric, turn, out=R[entry(i, j)])  # R_ij = 2 q_i q_j - 2c q_k
        np.add(symmetric, turn, out=R[entry(j, i)])  # R_ji = 2 q_i q_j + 2c q_k


def _half_angle_terms(theta):
    """sin(θ/2)/θ and cos(θ/2) for θ >= 0 (a 1-D array, left unchanged), from one tangent τ = tan(θ/4).

    sin(θ/2) = 2τ/(1 + τ^2) and cos(θ/2) = (1 - τ)(1 + τ)/(1 + τ^2): one np.tan costs a third of
    np.sin and np.cos together, and for every θ > 0 these quotients are accurate in floating
    point (for tiny θ, tan rounds to its argument). θ is clamped to 1e-300, where
    sin(θ/2)/θ rounds to its limit 1/2 exactly: that is all θ = 0 needs.
    """
    theta = np.maximum(theta, TINY)  # θ, and 1e-300 for θ = 0
    tau = np.multiply(theta, 0.25)
    np.tan(tau, out=tau)  # τ = tan(θ/4)
    one_plus_tau_squared = tau * tau
    one_plus_tau_squared += 1.0  # 1 + τ^2
    sin_half_over_theta = np.multiply(tau, 2.0)  # 2τ
    sin_half_over_theta /= one_plus_tau_squared  # sin(θ/2)
    sin_half_over_theta /= theta  # sin(θ/2)/θ
    cos_half = np.subtract(1.0, tau)  # 1 - τ
    tau += 1.0  # tau's buffer now holds 1 + τ
    one_plus_tau = tau
    cos_half *= one_plus_tau  # (1 - τ)(1 + τ)
    cos_half /= one_plus_tau_squared  # cos(θ/2)
    return sin_half_over_theta, cos_half


def _reduce_large_angles(w, theta_squared):
    """Replace each w with |w|^2 past float range by an equivalent rotation vector, |w'| < 2π
    (|w| itself is finite: the caller checked)."""
    large = ~np.isfinite(theta_squared)
    theta = vector_norms(w[:, large].T)
    reduced = 4.0 * np.arctan(np.tan(0.25 * theta))  # congruent to θ modulo 4π: the same rotation
    w[:, large] *= reduced / theta


def axis_angle(w):
    """(ω̂, θ) for each row of w (..., 3), with ω̂ = (1, 0, 0) where θ = 0."""
    theta = vector_norms(w)
    zero = theta == 0
    omega_hat = np.where(zero[..., None], np.array([1.0, 0.0, 0.0]), w / np.where(zero, 1.0, theta)[..., None])
    return omega_hat, theta


# --- the logarithm (eq-log-theta, eq-log-atan2, eq-log-pi) -----------------------------------

def log3(R):
    """Exponential coordinates of each R (..., 3, 3) -> (..., 3), block by block."""
    with np.errstate(over="ignore", invalid="ignore"):
        (w,) = map_blocks(_log3_block, R.reshape(-1, 9), (3,))
    return w.reshape(R.shape[:-1])


def _log3_block(r, w):
    """One block of log3: r (9, m) holds R_ij in r[entry(i, j)]; w (3, m) receives ω̂θ.

    The formula of ``formulas.log3`` on doubled quantities, which leave θ and the axis unchanged:
    t = tr R - 1 = 2 cos θ, u = vee(R - R^T) = 2 sin θ ω̂, θ = atan2(|u|, t); up to π/2,
    w = (θ/|u|) u; past it, the column of K = R + R^T - t I = 2 (1 - cos θ) ω̂ ω̂^T with the
    largest diagonal entry, scaled to length θ and signed by u. Both are computed for every
    item and the right one kept, so that the block needs no branch.
    """
    t = r[entry(0, 0)] + r[entry(1, 1)]
    t += r[entry(2, 2)]
    t -= 1.0  # t = tr R - 1 = 2 cos θ
    u = np.empty_like(w)
    np.subtract(r[entry(2, 1)], r[entry(1, 2)], out=u[0])  # u = vee(R - R^T) = 2 sin θ ω̂
    np.subtract(r[entry(0, 2)], r[entry(2, 0)], out=u[1])
    np.subtract(r[entry(1, 0)], r[entry(0, 1)], out=u[2])
    u_norm = np.sqrt(_dot(u, u))  # |u| = 2 sin θ
    if u_norm.min() < 1e-150:  # there u_i^2 lost digits to underflow (θ < 1e-150): |u| without squares
        underflowed = u_norm < 1e-150
        u_norm[underflowed] = vector_norms(u[:, underflowed].T)
    theta = np.arctan2(u_norm, t)  # θ in [0, π]
    # Past π/2: K = R + R^T - t I. Its diagonal K_jj = 2 R_jj - t and off-diagonal K_ij = R_ij + R_ji
    k11, k22, k33 = diagonal = r[0::4] * 2.0  # 2 R_11, 2 R_22, 2 R_33 (rows 0, 4, 8)
    diagonal -= t  # K_11, K_22, K_33
    k23 = r[entry(1, 2)] + r[entry(2, 1)]
    k13 = r[entry(0, 2)] + r[entry(2, 0)]
    k12 = r[entry(0, 1)] + r[entry(1, 0)]
    first = k11 >= k22
    first &= k11 >= k33  # column 1 has the largest diagonal entry
    second = k22 >= k33  # else column 2, unless column 3
    k = np.stack([  # that column, (K_1j, K_2j, K_3j)
        np.where(first, k11, np.where(second, k12, k13)),
        np.where(first, k12, np.where(second, k22, k23)),
        np.where(first, k13, np.where(second, k23, k33)),
    ])
    k_norm = np.sqrt(_dot(k, k))  # |K_j| >= K_jj = 2 (1 - cos θ) ω̂_j^2 >= 2/3 where it is used
    k_scale = np.divide(theta, np.maximum(k_norm, SMALLEST, out=k_norm), out=k_norm)  # θ/|K_j|
    np.copysign(k_scale, _dot(k, u), out=k_scale)  # signed so that w points along u
    u_scale = np.divide(theta, np.maximum(u_norm, SMALLEST, out=u_norm), out=u_norm)  # θ/|u| (0 where u = 0)
    obtuse = t < 0.0  # θ > π/2: take the column of K
    np.copyto(u, k, where=obtuse)
    np.copyto(u_scale, k_scale, where=obtuse)
    np.multiply(u, u_scale, out=w)  # w = ω̂θ


# --- angular velocity (eq-omega-s, eq-omega-b) -------------------------------------------------

def spatial_velocity_matrix(R, Rdot):
    """[ω_s] = Ṙ R^T for each pair (..., 3, 3) (eq-omega-s)."""
    return Rdot @ np.swapaxes(R, -1, -2)


def transpose_product(A, B):
    """A^T B for each pair (..., 3, 3)."""
    return np.swapaxes(A, -1, -2) @ B


#: [ω_b] = R^T Ṙ for each pair (..., 3, 3) (eq-omega-b): the product R^T Ṙ
body_velocity_matrix = transpose_product


# --- integrating angular velocity: the update rules (eq-euler-step, eq-exp-body, eq-rk4) -------

def rate_product(R, w, body):
    """R[ω] (``body``: each row of R crossed with ω) or [ω]R (else: ω crossed with each column of R),
    for R (..., 3, 3) and w (..., 3), as ``formulas.rate_product``."""
    if body:
        return np.cross(R, w[..., None, :])
    return np.swapaxes(np.cross(w[..., None, :], np.swapaxes(R, -1, -2)), -1, -2)


def euler_step(R, w, dt, body):
    """R + dt R[ω] or R + dt [ω]R for each item (eq-euler-step)."""
    return R + dt * rate_product(R, w, body)


def exp_step(R, w, dt, body):
    """R e^[ω dt] or e^[ω dt] R for each item (eq-exp-body, eq-exp-space)."""
    turn = exp3(w * dt)
    return R @ turn if body else turn @ R


def rk4_step(R, w_start, w_mid, w_end, dt, body):
    """The classical Runge-Kutta step on the entries of each R (eq-rk4), as ``formulas.rk4_step``."""
    k1 = rate_product(R, w_start, body)
    k2 = rate_product(R + dt / 2 * k1, w_mid, body)
    k3 = rate_product(R + dt / 2 * k2, w_mid, body)
    k4 = rate_product(R + dt * k3, w_end, body)
    return R + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


# --- back onto SO(3): the nearest rotation and Gram-Schmidt (eq-gram-schmidt) ------------------

def det(M):
    """det M for each M (..., 3, 3), expanded along the first row as ``formulas.det`` does."""
    m = np.moveaxis(M.reshape((*M.shape[:-2], 9)), -1, 0)
    return (m[0] * (m[4] * m[8] - m[5] * m[7]) + m[1] * (m[5] * m[6] - m[3] * m[8])
            + m[2] * (m[3] * m[7] - m[4] * m[6]))


def frobenius(M):
    """|M|_F for each M (..., 3, 3)."""
    return np.sqrt(np.einsum("...ij,...ij->...", M, M))


def scaled_by_largest(M):
    """(M/m, m) for each M (..., 3, 3), m = max |M_ij| (as ``formulas.scaled_by_largest``)."""
    largest = np.abs(M).max(axis=(-2, -1), initial=0.0)
    return M / np.where(largest > 0, largest, 1.0)[..., None, None], largest


def polar(M):
    """The orthogonal polar factor U V^T of each M = U Σ V^T (..., 3, 3), det M > 0: LAPACK's SVD,
    where the one-item path (``formulas.polar``) iterates; both give the rotation nearest to M."""
    U, _, Vt = np.linalg.svd(M)
    return U @ Vt


def gram_schmidt(M):
    """Gram-Schmidt on the columns of each M (..., 3, 3), det M > 0, as ``formulas.gram_schmidt``."""
    m1, m2 = M[..., :, 0], M[..., :, 1]
    q1 = m1 / vector_norms(m1)[..., None]
    across = m2 - np.einsum("...i,...i->...", q1, m2)[..., None] * q1  # m2 - (q1 · m2) q1
    q2 = across / vector_norms(across)[..., None]
    return np.stack([q1, q2, np.cross(q1, q2)], axis=-1)


# --- distance and interpolation (eq-distance-trace, eq-slerp) --------------------------------

def rotation_distance(R1, R2):
    """|log3(R_1^T R_2)| for each pair of a batch (..., 3, 3) -> (...)."""
    return vector_norms(log3(transpose_product(R1, R2)))


def slerp(R1, R2, s):
    """R_1 e^{[s w]} with w = log3(R_1^T R_2), for R1, R2 (..., 3, 3) and s (...) -> (..., 3, 3)."""
    return R1 @ exp3(log3(transpose_product(R1, R2)) * s[..., None])


# --- the derivative of the exponential (eq-left-jacobian, eq-jacobian-inverse) ------------------

def _series(coefficients, theta):
    """sum_k coefficients[k] θ^(2k+2) for each θ, by Horner's rule in θ^2 (as ``formulas._series``)."""
    t = theta * theta
    total = np.zeros_like(theta)
    for c in reversed(coefficients):
        total *= t
        total += c
    total *= t
    return total


def _one_minus_sinc(theta):
    """B(θ) = 1 - sin θ/θ for each θ >= 0 (as ``formulas.one_minus_sinc``)."""
    large = np.maximum(theta, SERIES_BELOW)  # where the closed form is used; no division by 0
    return np.where(theta < SERIES_BELOW, _series(ONE_MINUS_SINC_SERIES, np.minimum(theta, SERIES_BELOW)),
                    1.0 - np.sin(large) / large)


def _one_minus_half_cot(theta):
    """C(θ) = 1 - (θ/2) cot(θ/2) for each θ >= 0 (as ``formulas.one_minus_half_cot``)."""
    half = np.maximum(theta, SERIES_BELOW) / 2
    with np.errstate(over="ignore"):  # past float range near 2πk for huge θ: the caller refuses it
        closed = 1.0 - half * np.cos(half) / np.sin(half)
    return np.where(theta < SERIES_BELOW, _series(ONE_MINUS_HALF_COT_SERIES, np.minimum(theta, SERIES_BELOW)), closed)


def _identity_plus(u, a, b):
    """I + a [u] + b [u]^2 for unit rows u (..., 3) and a, b (...), with [u]^2 = u u^T - I (as ``formulas.identity_plus``)."""
    squares = u * u
    J = b[..., None, None] * (u[..., :, None] * u[..., None, :])  # b u u^T off the diagonal
    J += a[..., None, None] * skew(u)  # + a [u]
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        J[..., i, i] = 1.0 - b * (squares[..., j] + squares[..., k])  # 1 - b (u_j^2 + u_k^2)
    return J


def _axes_and_angles(phi):
    """(u, θ): θ = |φ| and u = φ/θ for each row of phi (..., 3), u = 0 where θ = 0."""
    theta = vector_norms(phi)
    return phi / np.where(theta > 0, theta, 1.0)[..., None], theta


def left_jacobian(phi):
    """J_l(φ) = I + A [u] + B [u]^2 for each row of phi (..., 3) -> (..., 3, 3) (as ``formulas.left_jacobian``)."""
    u, theta = _axes_and_angles(phi)
    safe = np.maximum(theta, TINY)  # A = 2 sin^2(θ/2)/θ is 0 at θ = 0 (where u = 0 anyway)
    return _identity_plus(u, 2.0 * np.sin(safe / 2) ** 2 / safe, _one_minus_sinc(theta))


def right_jacobian(phi):
    """J_r(φ) = J_l(-φ) for each row of phi (..., 3) (as ``formulas.right_jacobian``)."""
    return left_jacobian(-phi)


def left_jacobian_inverse(phi):
    """J_l(φ)^{-1} = I - (θ/2) [u] + C [u]^2 for each row of phi (..., 3) (as ``formulas.left_jacobian_inverse``)."""
    u, theta = _axes_and_angles(phi)
    return _identity_plus(u, -theta / 2, _one_minus_half_cot(theta))


def right_jacobian_inverse(phi):
    """J_r(φ)^{-1} = J_l(-φ)^{-1} for each row of phi (..., 3) (as ``formulas.right_jacobian_inverse``)."""
    return left_jacobian_inverse(-phi)


# --- unit quaternions (eq-rotation-from-quaternion, eq-quaternion-entries, eq-quaternion-product) ---

def rotation_from_quaternion(q):
    """R for each unit quaternion q (..., 4), scalar first -> (..., 3, 3) (as ``formulas.rotation_from_quaternion``)."""
    (R,) = map_blocks(_quaternion_block, q.reshape(-1, 4), (9,))
    return R.reshape((*q.shape[:-1], 3, 3))


def _quaternion_block(q, R):
    """One block of rotation_from_quaternion: q (4, m) holds q_0 ... q_3 (a scratch copy); R (9, m) receives R_ij."""
    buffers = np.empty((5, q.shape[1]))
    _rotation_from_quaternion_block(q[0], q[1:], R, buffers[:3], buffers[3], buffers[4])


def quaternion_from_rotation(R):
    """The unit quaternion of each R (..., 3, 3), q_0 >= 0 (as ``formulas.quaternion_from_rotation``) -> (..., 4).

    Every item computes the four candidates (one per choice of the largest 4 q_i^2) and keeps the
    one ``formulas.quaternion_from_rotation`` picks; the loop runs over the four choices, not the items.
    """
    r = R.reshape(-1, 9).T  # r[entry(i, j)] is R_ij of every item
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = r
    four_squares = np.stack([1 + r11 + r22 + r33, 1 + r11 - r22 - r33, 1 - r11 + r22 - r33, 1 - r11 - r22 + r33])
    choice = np.argmax(four_squares, axis=0)  # the first of the largest, as the chain of tests of formulas
    differences = (r32 - r23, r13 - r31, r21 - r12)  # 4 q_0 q_1, 4 q_0 q_2, 4 q_0 q_3
    sums = {(1, 2): r12 + r21, (1, 3): r13 + r31, (2, 3): r23 + r32}  # 4 q_i q_j
    q = np.empty((4, r.shape[1]))
    for i in range(4):
        chosen = choice == i
        if not chosen.any():
            continue
        qi = np.sqrt(four_squares[i, chosen]) / 2
        f = 1 / (4 * qi)
        for j in range(4):
            if j == i:
                q[j, chosen] = qi
            elif 0 in (i, j):
                q[j, chosen] = differences[i + j - 1][chosen] * f
            else:
                q[j, chosen] = sums[min(i, j), max(i, j)][chosen] * f
    nonzero = q != 0.0
    first = np.take_along_axis(q, np.argmax(nonzero, axis=0)[None], axis=0)[0]  # the first nonzero component
    q *= np.copysign(1 / np.sqrt(_dot(q[:3], q[:3]) + q[3] * q[3]), first)
    return q.T.reshape((*R.shape[:-2], 4))


def quaternion_product(p, q):
    """p ⊗ q for quaternions (..., 4) that broadcast (as ``formulas.quaternion_product``)."""
    p0, pv = p[..., 0], p[..., 1:]
    q0, qv = q[..., 0], q[..., 1:]
    scalar = p0 * q0 - np.sum(pv * qv, axis=-1)
    vector = p0[..., None] * qv + q0[..., None] * pv + np.cross(pv, qv)
    return np.concatenate([scalar[..., None], vector], axis=-1)


def quaternion_conjugate(q):
    """(q_0, -q⃗) for each quaternion (..., 4)."""
    return q * np.array([1.0, -1.0, -1.0, -1.0])


# --- Euler angles ZYX (eq-euler-zyx, eq-euler-from-rotation, eq-euler-gamma, eq-euler-rates-s, -b) ---

def rotation_from_euler_zyx(angles):
    """Rot(ẑ, α) Rot(ŷ, β) Rot(x̂, γ) for each row (α, β, γ) of angles (..., 3) -> (..., 3, 3)."""
    cos, sin = np.cos(angles), np.sin(angles)
    ca, cb, cg = cos[..., 0], cos[..., 1], cos[..., 2]
    sa, sb, sg = sin[..., 0], sin[..., 1], sin[..., 2]
    R = np.empty((*angles.shape, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 0, 2] = ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg
    R[..., 1, 0], R[..., 1, 1], R[..., 1, 2] = sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg
    R[..., 2, 0], R[..., 2, 1], R[..., 2, 2] = -sb, cb * sg, cb * cg
    return R


def euler_zyx_from_rotation(R):
    """(α, β, γ) for each R (..., 3, 3) -> (..., 3) (as ``formulas.euler_zyx_from_rotation``)."""
    r11, r12, r13 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    r21, r22, r23 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    locked = (r11 == 0.0) & (r21 == 0.0)
    alpha = np.where(locked, 0.0, np.arctan2(r21, r11))
    beta = np.arctan2(-R[..., 2, 0], np.hypot(r11, r21))
    sa, ca = np.sin(alpha), np.cos(alpha)
    gamma = np.arctan2(r13 * sa - r23 * ca, r22 * ca - r12 * sa)
    return np.stack([alpha, beta, gamma], axis=-1)


def euler_zyx_rate_map(angles, frame):
    """E_s or E_b for each row (α, β, γ) of angles (..., 3) -> (..., 3, 3) (as ``formulas.euler_zyx_rate_map``)."""
    cos, sin = np.cos(angles), np.sin(angles)
    E = np.zeros((*angles.shape, 3))
    if frame == "s":
        ca, sa, cb, sb = cos[..., 0], sin[..., 0], cos[..., 1], sin[..., 1]
        E[..., 0, 1], E[..., 0, 2] = -sa, ca * cb
        E[..., 1, 1], E[..., 1, 2] = ca, sa * cb
        E[..., 2, 0], E[..., 2, 2] = 1.0, -sb
        return E
    cb, sb, cg, sg = cos[..., 1], sin[..., 1], cos[..., 2], sin[..., 2]
    E[..., 0, 0], E[..., 0, 2] = -sb, 1.0
    E[..., 1, 0], E[..., 1, 1] = cb * sg, cg
    E[..., 2, 0], E[..., 2, 1] = cb * cg, -sg
    return E

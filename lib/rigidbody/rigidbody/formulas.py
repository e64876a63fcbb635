"""The book's formulas on plain Python floats, as the chapters write them.

Each function is the equation it cites (its label, e.g. eq-rodrigues, is the one the chapter
displays), written line by line as the chapter derives it, plus only what floating point needs.
Read them beside the chapters, or call them on floats of your own:

>>> skew((1.0, 2.0, 3.0))
(0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0)

A vector is a tuple of its components ``(x, y, z)``, a quaternion ``(q0, q1, q2, q3)``, a matrix
the tuple of its nine entries row by row, ``R = (r11, r12, r13, r21, r22, r23, r31, r32, r33)``;
results come back the same way. Nothing here checks its input: the public functions of
``rigidbody`` do (shape, finiteness, R in SO(3)), then run these on one item and the same
formulas vectorised (``_batch.py``, with the same names and parameters) on a batch.
tests/rigidbody/test_rigidbody_paths.py holds the two to each other.
"""

import math
from fractions import Fraction

IDENTITY = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)


# --- skew and vee: [x] y = x × y (eq-skew) --------------------------------------------------

def skew(w):
    """[w] for w = (x, y, z) (eq-skew).

    >>> skew((1.0, 2.0, 3.0))
    (0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0)
    """
    x, y, z = w
    return (0.0, -z, y,
            z, 0.0, -x,
            -y, x, 0.0)


def vee(W):
    """The vector of the skew part (W - W^T)/2 of W, the inverse of skew (eq-skew).

    >>> vee(skew((1.0, 2.0, 3.0)))
    (1.0, 2.0, 3.0)
    """
    _, w12, w13, w21, _, w23, w31, w32, _ = W  # the diagonal is not used
    return (w32 - w23) / 2, (w13 - w31) / 2, (w21 - w12) / 2


def is_skew(W, tol):
    """True when every entry of (W + W^T)/2 is within ``tol`` of zero (False on a NaN).

    The root-sum-square of the six distinct entries bounds their largest, so a W it accepts
    (every skew-symmetric one) needs no more test; the others are tested entry by entry.

    >>> is_skew(skew((1.0, 2.0, 3.0)), 0.0), is_skew(IDENTITY, 0.5), is_skew((0.4, 0, 0, 0, 0.4, 0, 0, 0, 0.4), 0.5)
    (True, False, True)
    """
    w11, w12, w13, w21, w22, w23, w31, w32, w33 = W
    s12, s13, s23 = (w12 + w21) / 2, (w13 + w31) / 2, (w23 + w32) / 2
    return math.hypot(w11, w22, w33, s12, s13, s23) <= tol or (
        abs(w11) <= tol and abs(w22) <= tol and abs(w33) <= tol and abs(s12) <= tol and abs(s13) <= tol and abs(s23) <= tol
    )


def skew_defect(W):
    """max |W + W^T|/2 over the entries: how far W is from skew-symmetric.

    >>> skew_defect(IDENTITY)
    1.0
    """
    w11, w12, w13, w21, w22, w23, w31, w32, w33 = W
    return max(abs(w11), abs(w22), abs(w33), abs(w12 + w21) / 2, abs(w13 + w31) / 2, abs(w23 + w32) / 2)


# --- SO(3): R^T R = I, det R = 1 (eq-so3) ----------------------------------------------------

def is_orthogonal(R, tol):
    """True when R^T R = I within ``tol`` in every entry (False on a NaN) (eq-so3).

    Entry (i, j) of R^T R is column i of R dotted with column j.

    >>> is_orthogonal(IDENTITY, 0.0), is_orthogonal(skew((1.0, 0.0, 0.0)), 0.5)
    (True, False)
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    return (abs(r11 * r11 + r21 * r21 + r31 * r31 - 1) <= tol
            and abs(r12 * r12 + r22 * r22 + r32 * r32 - 1) <= tol
            and abs(r13 * r13 + r23 * r23 + r33 * r33 - 1) <= tol
            and abs(r11 * r12 + r21 * r22 + r31 * r32) <= tol
            and abs(r11 * r13 + r21 * r23 + r31 * r33) <= tol
            and abs(r12 * r13 + r22 * r23 + r32 * r33) <= tol)


def orthogonality_error(R):
    """max |R^T R - I| over the entries (NaN if an entry of R^T R is NaN): the figure an error message quotes.

    >>> orthogonality_error(IDENTITY), orthogonality_error((2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0))
    (0.0, 3.0)
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    errors = (
        abs(r11 * r11 + r21 * r21 + r31 * r31 - 1),
        abs(r12 * r12 + r22 * r22 + r32 * r32 - 1),
        abs(r13 * r13 + r23 * r23 + r33 * r33 - 1),
        abs(r11 * r12 + r21 * r22 + r31 * r32),
        abs(r11 * r13 + r21 * r23 + r31 * r33),
        abs(r12 * r13 + r22 * r23 + r32 * r33),
    )
    return math.nan if any(map(math.isnan, errors)) else max(errors)


def det(R):
    """det R, expanded along the first row (eq-det-triple: the triple product of the rows).

    >>> det(IDENTITY)
    1.0
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    return r11 * (r22 * r33 - r23 * r32) - r12 * (r21 * r33 - r23 * r31) + r13 * (r21 * r32 - r22 * r31)


def is_rotation(R, tol):
    """True when R^T R = I and det R = 1, each within ``tol`` (eq-so3).

    >>> is_rotation(IDENTITY, 1e-9), is_rotation((1.0, 0, 0, 0, 1.0, 0, 0, 0, -1.0), 1e-9)
    (True, False)
    """
    return is_orthogonal(R, tol) and abs(det(R) - 1) <= tol


def is_rotation_within(R, tol):
    """True when R^T R = I within ``tol`` and det R > 0: R may stand for a rotation (eq-so3).

    The quick test first (:func:`is_rotation_quick`), which a rotation passes in one pass.

    >>> is_rotation_within(IDENTITY, 1e-6), is_rotation_within((1.0, 0, 0, 0, 1.0, 0, 0, 0, -1.0), 1e-6)
    (True, False)
    """
    return is_rotation_quick(R, tol) or (is_orthogonal(R, tol) and det(R) > 0)


def rotation_test(R):
    """(max |R^T R - I|, det R): how far R is from SO(3), the figures an error message quotes (eq-so3).

    >>> rotation_test((2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0))
    (3.0, 2.0)
    """
    return orthogonality_error(R), det(R)


def norm(v):
    """|v|, the length of a vector or a quaternion (math.hypot: no overflow, no underflow).

    >>> norm((3.0, 4.0, 0.0))
    5.0
    """
    return math.hypot(*v)


def unit(v):
    """v/|v| for a nonzero vector v = (x, y, z) or quaternion (q0, q1, q2, q3).

    Written out for each length: a generator over the components takes five times as long.

    >>> unit((0.0, 0.0, 2.0)), unit((0.0, 0.0, 0.0, -3.0))
    ((0.0, 0.0, 1.0), (0.0, 0.0, 0.0, -1.0))
    """
    length = math.hypot(*v)
    if len(v) == 3:
        x, y, z = v
        return x / length, y / length, z / length
    q0, q1, q2, q3 = v
    return q0 / length, q1 / length, q2 / length, q3 / length


def largest_magnitude(A):
    """max |a| over the entries of A.

    >>> largest_magnitude((1.0, -3.0, 2.0))
    3.0
    """
    return max(map(abs, A))


# --- the exponential: Rodrigues' formula (eq-rodrigues) in half angles (eq-half-angle) ---------

def rot(axis, theta):
    """Rot(ω̂, θ) for a unit axis ω̂ = ``axis`` and an angle θ, in half angles
    (eq-rodrigues).

    Rodrigues' formula R = I + sin θ [ω̂] + (1 - cos θ) [ω̂]^2, with
    sin θ = 2 sin(θ/2) cos(θ/2) and 1 - cos θ = 2 sin^2(θ/2) (eq-half-angle), is
    R = I + 2c [q] + 2 [q]^2 with q = sin(θ/2) ω̂ and c = cos(θ/2): the rotation of the
    unit quaternion (c, q) (:func:`rotation_from_quaternion`). No 1 - cos θ is ever
    formed, so small angles keep every digit, and θ = 0 needs no special case.

    >>> [round(r, 12) + 0.0 for r in rot((0.0, 0.0, 1.0), math.pi / 2)]
    [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    """
    wx, wy, wz = axis
    s = math.sin(theta / 2)
    return rotation_from_quaternion((math.cos(theta / 2), s * wx, s * wy, s * wz))


def rotation_from_quaternion(q):
    """R = I + 2c [q⃗] + 2 [q⃗]^2 for a unit quaternion q = (c, q⃗) = (c, qx, qy, qz) (eq-rotation-from-quaternion).

    With [q]^2 = q q^T - |q|^2 I (eq-skew-square) its entries are R_ij = 2 q_i q_j ∓ 2c q_k off
    the diagonal and R_ii = 1 - 2 (q_j^2 + q_k^2) on it, written c^2 + q_i^2 - (q_j^2 + q_k^2)
    (equal, as c^2 + |q|^2 = 1), which is more accurate where R_ii is near -1.

    >>> rotation_from_quaternion((1.0, 0.0, 0.0, 0.0)) == IDENTITY
    True
    """
    c, qx, qy, qz = q
    cc, xx, yy, zz = c * c, qx * qx, qy * qy, qz * qz
    return ((cc + xx) - (yy + zz), 2 * (qx * qy - c * qz), 2 * (qx * qz + c * qy),
            2 * (qx * qy + c * qz), (cc + yy) - (xx + zz), 2 * (qy * qz - c * qx),
            2 * (qx * qz - c * qy), 2 * (qy * qz + c * qx), (cc + zz) - (xx + yy))


def exp3(w):
    """e^[w] for exponential coordinates w = (x, y, z) = ω̂θ: θ = |w|, ω̂ = w/θ, then
    Rot(ω̂, θ) (eq-rodrigues).

    At θ = 0 the axis is undefined and e^[0] = I. math.hypot neither overflows nor
    underflows, and math.sin reduces any finite angle exactly, so every finite w is
    accurate.

    >>> exp3((0.0, 0.0, 0.0)) == IDENTITY
    True
    """
    x, y, z = w
    theta = math.hypot(x, y, z)
    if theta == 0.0:
        return IDENTITY
    return rot((x / theta, y / theta, z / theta), theta)


def axis_angle(w):
    """Split w = (x, y, z) into (ω̂, θ) with θ = |w| >= 0 (eq-exp-coordinates); by convention ω̂ = (1, 0, 0) at θ = 0.

    >>> axis_angle((0.0, 0.0, 2.0))
    ((0.0, 0.0, 1.0), 2.0)
    """
    x, y, z = w
    theta = math.hypot(x, y, z)
    if theta == 0.0:
        return (1.0, 0.0, 0.0), 0.0
    return (x / theta, y / theta, z / theta), theta


# --- the logarithm: θ by atan2 (eq-log-atan2), the axis from R - R^T or, past π/2, R + R^T ------

def log3(R):
    """Exponential coordinates ω̂θ of a rotation R, θ in [0, π]
    (eq-log-theta, eq-log-atan2).

    The skew part gives v = vee((R - R^T)/2) = sin θ ω̂ (eq-log-axis) and the trace
    cos θ = (tr R - 1)/2 (eq-trace), so θ = atan2(|v|, cos θ), accurate at both ends.
    Up to θ = π/2 the axis is v/|v|. Past it, where |v| = sin θ shrinks to rounding
    noise, the axis comes from the symmetric part
    (R + R^T)/2 - cos θ I = (1 - cos θ) ω̂ ω̂^T (eq-log-pi at θ = π): its column j with
    the largest diagonal entry (1 - cos θ) ω̂_j^2 >= (1 - cos θ)/3 is
    (1 - cos θ) ω̂_j ω̂, parallel to ω̂ and well conditioned even at θ = π; v gives its
    sign (at θ = π exactly, where v carries no sign, ω̂π and -ω̂π are both correct).

    >>> [round(c, 12) + 0.0 for c in log3(rot((0.0, 0.0, 1.0), 2.0))]
    [0.0, 0.0, 2.0]
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    vx, vy, vz = (r32 - r23) / 2, (r13 - r31) / 2, (r21 - r12) / 2
    cos_theta = (r11 + r22 + r33 - 1) / 2
    sin_theta = math.hypot(vx, vy, vz)
    theta = math.atan2(sin_theta, cos_theta)
    if cos_theta >= 0:  # θ <= π/2: ω̂ = v/|v| (and w = 0 at θ = 0)
        scale = theta / sin_theta if sin_theta > 0 else 0.0
        return vx * scale, vy * scale, vz * scale
    # the diagonal of the symmetric part
    d1, d2, d3 = r11 - cos_theta, r22 - cos_theta, r33 - cos_theta
    if d1 >= d2 and d1 >= d3:
        column = (d1, (r21 + r12) / 2, (r31 + r13) / 2)
    elif d2 >= d3:
        column = ((r12 + r21) / 2, d2, (r32 + r23) / 2)
    else:
        column = ((r13 + r31) / 2, (r23 + r32) / 2, d3)
    kx, ky, kz = column
    scale = math.copysign(theta / math.hypot(kx, ky, kz), kx * vx + ky * vy + kz * vz)
    return kx * scale, ky * scale, kz * scale


# --- angular velocity: [ω_s] = Ṙ R^T (eq-omega-s), [ω_b] = R^T Ṙ (eq-omega-b) -----------------

def spatial_velocity_matrix(R, Rdot):
    """[ω_s] = Ṙ R^{-1} = Ṙ R^T (eq-omega-s): entry (i, j) is row i of Ṙ dotted with row j of R.

    >>> spatial_velocity_matrix(IDENTITY, skew((0.0, 0.0, 1.0)))
    (0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    a11, a12, a13, a21, a22, a23, a31, a32, a33 = Rdot
    return (a11 * r11 + a12 * r12 + a13 * r13, a11 * r21 + a12 * r22 + a13 * r23, a11 * r31 + a12 * r32 + a13 * r33,
            a21 * r11 + a22 * r12 + a23 * r13, a21 * r21 + a22 * r22 + a23 * r23, a21 * r31 + a22 * r32 + a23 * r33,
            a31 * r11 + a32 * r12 + a33 * r13, a31 * r21 + a32 * r22 + a33 * r23, a31 * r31 + a32 * r32 + a33 * r33)


def transpose_product(A, B):
    """A^T B: entry (i, j) is column i of A dotted with column j of B.

    >>> transpose_product(IDENTITY, skew((0.0, 0.0, 1.0)))
    (0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = A
    a11, a12, a13, a21, a22, a23, a31, a32, a33 = B
    return (r11 * a11 + r21 * a21 + r31 * a31, r11 * a12 + r21 * a22 + r31 * a32, r11 * a13 + r21 * a23 + r31 * a33,
            r12 * a11 + r22 * a21 + r32 * a31, r12 * a12 + r22 * a22 + r32 * a32, r12 * a13 + r22 * a23 + r32 * a33,
            r13 * a11 + r23 * a21 + r33 * a31, r13 * a12 + r23 * a22 + r33 * a32, r13 * a13 + r23 * a23 + r33 * a33)


#: [ω_b] = R^{-1} Ṙ = R^T Ṙ (eq-omega-b): the product R^T Ṙ
body_velocity_matrix = transpose_product


def is_rotation_quick(R, tol):
    """A sufficient test of R in SO(3) within ``tol``, in one pass: columns c1, c2 orthonormal and
    c3 = c1 × c2 (the frame right-handed), each within tol/5 (root-sum-square of the residuals).

    Then every entry of R^T R - I is at most 4 (tol/5) (1 + tol/5) < tol and det R > 0 (eq-so3);
    False only means that the full test must decide.

    >>> is_rotation_quick(IDENTITY, 1e-6), is_rotation_quick((1.0, 0, 0, 0, 1.0, 0, 0, 0, -1.0), 1e-6)
    (True, False)
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    return math.hypot(r11 * r11 + r21 * r21 + r31 * r31 - 1, r12 * r12 + r22 * r22 + r32 * r32 - 1,
                      r11 * r12 + r21 * r22 + r31 * r32,
                      r21 * r32 - r31 * r22 - r13, r31 * r12 - r11 * r32 - r23, r11 * r22 - r21 * r12 - r33) <= tol / 5


def product(A, B):
    """A B: entry (i, j) is row i of A dotted with column j of B.

    >>> product(skew((0.0, 0.0, 1.0)), skew((0.0, 0.0, 1.0)))
    (-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0)
    """
    a11, a12, a13, a21, a22, a23, a31, a32, a33 = A
    b11, b12, b13, b21, b22, b23, b31, b32, b33 = B
    return (a11 * b11 + a12 * b21 + a13 * b31, a11 * b12 + a12 * b22 + a13 * b32, a11 * b13 + a12 * b23 + a13 * b33,
            a21 * b11 + a22 * b21 + a23 * b31, a21 * b12 + a22 * b22 + a23 * b32, a21 * b13 + a22 * b23 + a23 * b33,
            a31 * b11 + a32 * b21 + a33 * b31, a31 * b12 + a32 * b22 + a33 * b32, a31 * b13 + a32 * b23 + a33 * b33)


# --- integrating angular velocity: one step of each update rule (chapter 5) ------------------

def rate_product(R, w, body):
    """R[ω] (``body``: row i of R[ω] is row i of R crossed with ω) or [ω]R (else: column j of
    [ω]R is ω crossed with column j of R), the right-hand side of Ṙ = R[ω_b] = [ω_s]R (eq-kinematics).

    >>> rate_product(IDENTITY, (0.0, 0.0, 1.0), True) == skew((0.0, 0.0, 1.0))
    True
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    x, y, z = w
    if body:  # (r_i1, r_i2, r_i3) × (x, y, z)
        return (r12 * z - r13 * y, r13 * x - r11 * z, r11 * y - r12 * x,
                r22 * z - r23 * y, r23 * x - r21 * z, r21 * y - r22 * x,
                r32 * z - r33 * y, r33 * x - r31 * z, r31 * y - r32 * x)
    return (y * r31 - z * r21, y * r32 - z * r22, y * r33 - z * r23,  # (x, y, z) × (r_1j, r_2j, r_3j)
            z * r11 - x * r31, z * r12 - x * r32, z * r13 - x * r33,
            x * r21 - y * r11, x * r22 - y * r12, x * r23 - y * r13)


def plus(R, s, K):
    """R + s K, entry by entry.

    >>> plus(IDENTITY, 2.0, IDENTITY)[:3]
    (3.0, 0.0, 0.0)
    """
    return tuple(r + s * k for r, k in zip(R, K, strict=True))


def euler_step(R, w, dt, body):
    """R + dt R[ω] (body rates) or R + dt [ω]R (fixed-frame rates): explicit Euler (eq-euler-step).

    >>> euler_step(IDENTITY, (0.0, 0.0, 1.0), 0.5, True)[:3]
    (1.0, -0.5, 0.0)
    """
    return plus(R, dt, rate_product(R, w, body))


def exp_step(R, w, dt, body):
    """R e^[ω dt] (body rates, eq-exp-body) or e^[ω dt] R (fixed-frame rates, eq-exp-space).

    >>> [round(r, 12) + 0.0 for r in exp_step(IDENTITY, (0.0, 0.0, 1.0), math.pi / 2, True)][:3]
    [0.0, -1.0, 0.0]
    """
    x, y, z = w
    turn = exp3((x * dt, y * dt, z * dt))
    return product(R, turn) if body else product(turn, R)


def rk4_step(R, w_start, w_mid, w_end, dt, body):
    """The classical Runge-Kutta step on the entries of R (eq-rk4), with the rates at the start,
    the middle and the end of the step.

    >>> rk4_step(IDENTITY, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.1, True) == IDENTITY
    True
    """
    k1 = rate_product(R, w_start, body)
    k2 = rate_product(plus(R, dt / 2, k1), w_mid, body)
    k3 = rate_product(plus(R, dt / 2, k2), w_mid, body)
    k4 = rate_product(plus(R, dt, k3), w_end, body)
    return tuple(r + dt / 6 * (a + 2 * b + 2 * c + d) for r, a, b, c, d in zip(R, k1, k2, k3, k4, strict=True))


# --- back onto SO(3): the nearest rotation and Gram-Schmidt (chapter 5) ----------------------

def cofactors(M):
    """The cofactor matrix cof(M) = det(M) M^{-T} and det M (eq-cross-rotate: cof(M)(a × b) = (Ma) × (Mb)).

    Row i of cof(M) is column j of M crossed with column k of M, for (i, j, k) = (1, 2, 3), (2, 3, 1), (3, 1, 2).

    >>> cofactors((2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0))
    ((1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0), 2.0)
    """
    m11, m12, m13, m21, m22, m23, m31, m32, m33 = M
    c11, c12, c13 = m22 * m33 - m23 * m32, m23 * m31 - m21 * m33, m21 * m32 - m22 * m31
    c21, c22, c23 = m13 * m32 - m12 * m33, m11 * m33 - m13 * m31, m12 * m31 - m11 * m32
    c31, c32, c33 = m12 * m23 - m13 * m22, m13 * m21 - m11 * m23, m11 * m22 - m12 * m21
    return (c11, c12, c13, c21, c22, c23, c31, c32, c33), m11 * c11 + m12 * c12 + m13 * c13


def frobenius(M):
    """|M|_F, the root of the sum of the squared entries (math.hypot: no overflow, no underflow)."""
    return math.hypot(*M)


def scaled_by_largest(M):
    """(M/m, m) with m = max |M_ij| (M itself where M = 0): a scaling that changes neither the
    polar factor nor Gram-Schmidt, and keeps every product of entries in float range.

    >>> scaled_by_largest((2.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 1.0))[1]
    4.0
    """
    largest = max(map(abs, M))
    return (tuple(m / largest for m in M) if largest > 0 else M), largest


#: Newton's iteration for the polar factor drops its scaling once an iteration changes X by less than this.
POLAR_UNSCALED = 1e-2
#: ... and stops once an iteration changes no entry by more than this (a few units in the last place).
POLAR_CONVERGED = 8 * 2.0 ** -52


def polar(M):
    """The rotation nearest to M (det M > 0): the orthogonal factor Q of the polar decomposition M = Q S,
    by Newton's iteration X <- (X + X^{-T})/2 from X = M (chapter 5, section "Back onto SO(3)").

    Far from convergence each X is first scaled by γ = (|X^{-1}|_F / |X|_F)^{1/2}, which leaves Q
    unchanged and makes the iteration converge in a few steps from any M (Higham 1986); near it,
    the iteration converges quadratically, and it stops when no entry moves by more than a few
    units in the last place. X^{-T} = cof(X)/det X.

    >>> [round(q, 12) + 0.0 for q in polar((2.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0))]
    [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    """
    X, scaled = M, True
    for _ in range(100):  # converges in under 10 for every M with det M / (|M|_F^2/3)^(3/2) >= 1e-12
        cof, det = cofactors(X)
        inverse_transpose = tuple(c / det for c in cof)
        gamma = math.sqrt(frobenius(inverse_transpose) / frobenius(X)) if scaled else 1.0
        nxt = tuple((gamma * x + y / gamma) / 2 for x, y in zip(X, inverse_transpose, strict=True))
        change = max(abs(a - b) for a, b in zip(nxt, X, strict=True))
        X = nxt
        scaled = scaled and change > POLAR_UNSCALED
        if change <= POLAR_CONVERGED:
            break
    return X


def gram_schmidt(M):
    """The rotation whose first column is along column 1 of M and whose first two span columns 1
    and 2 of M (eq-gram-schmidt): q1 = m1/|m1|, q2 = the part of m2 across q1, normalised, q3 = q1 × q2.

    >>> gram_schmidt((2.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 3.0))
    (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    """
    m11, m12, _, m21, m22, _, m31, m32, _ = M  # the third column only decides the sign: det M > 0
    norm1 = math.hypot(m11, m21, m31)
    a1, a2, a3 = m11 / norm1, m21 / norm1, m31 / norm1  # q1
    along = a1 * m12 + a2 * m22 + a3 * m32  # q1 · m2
    u1, u2, u3 = m12 - along * a1, m22 - along * a2, m32 - along * a3  # m2 - (q1 · m2) q1
    norm2 = math.hypot(u1, u2, u3)
    b1, b2, b3 = u1 / norm2, u2 / norm2, u3 / norm2  # q2
    c1, c2, c3 = a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1  # q3 = q1 × q2
    return (a1, b1, c1,
            a2, b2, c2,
            a3, b3, c3)


# --- distance and interpolation: θ of R_1^T R_2 (eq-distance-trace), R_1 e^{[ω̂] s θ} (eq-slerp) ------

def rotation_distance(R1, R2):
    """The angle θ in [0, π] of the relative rotation R_1^T R_2 = e^{[ω̂]θ}: |log3(R_1^T R_2)| (eq-distance-trace).

    >>> round(rotation_distance(IDENTITY, rot((0.0, 0.0, 1.0), 2.0)), 12)
    2.0
    """
    return math.hypot(*log3(transpose_product(R1, R2)))


def slerp(R1, R2, s):
    """R(s) = R_1 e^{[ω̂] s θ}, the geodesic from R_1 (s = 0) to R_2 (s = 1), with ω̂θ = log3(R_1^T R_2) (eq-slerp).

    >>> [round(r, 12) + 0.0 for r in slerp(IDENTITY, rot((0.0, 0.0, 1.0), 2.0), 0.5)] == [
    ...     round(r, 12) + 0.0 for r in rot((0.0, 0.0, 1.0), 1.0)]
    True
    """
    x, y, z = log3(transpose_product(R1, R2))
    return product(R1, exp3((s * x, s * y, s * z)))


# --- the derivative of the exponential: J_l, J_r and their inverses (eq-left-jacobian, eq-jacobian-inverse) ---
#
# With θ = |φ| and the unit axis u = φ/θ, all four are I + a [u] + b [u]^2 (eq-left-jacobian,
# eq-right-jacobian, eq-jacobian-inverse): J_l = I + A [u] + B [u]^2 with A = (1 - cos θ)/θ and
# B = 1 - sin θ/θ; J_r = J_l(-φ); J_l^{-1} = I - (θ/2) [u] + C [u]^2 with C = 1 - (θ/2) cot(θ/2);
# J_r^{-1} = J_l^{-1}(-φ). A = 2 sin^2(θ/2)/θ has no cancellation. B and C do, for small θ
# (both start with θ^2): below SERIES_BELOW they come from their Taylor series, which there
# converge to rounding within the terms kept (measured against 50-digit mpmath: B and C within
# 2 units in the last place for every θ).

#: Below this angle B(θ) and C(θ) are summed from their Taylor series in θ^2.
SERIES_BELOW = 2.0


def _bernoulli(n):
    """The Bernoulli numbers B_0 ... B_n (B_1 = -1/2), exactly: B_m = -sum_{k<m} C(m+1, k) B_k/(m+1).

    >>> [str(b) for b in _bernoulli(4)]
    ['1', '-1/2', '1/6', '0', '-1/30']
    """
    numbers = [Fraction(1)]
    for m in range(1, n + 1):
        numbers.append(-sum(math.comb(m + 1, k) * numbers[k] for k in range(m)) / (m + 1))
    return numbers


#: 1 - sin θ/θ = θ^2/3! - θ^4/5! + θ^6/7! - ...: the coefficients of θ^2, θ^4, ...
ONE_MINUS_SINC_SERIES = tuple((-1) ** (k + 1) / math.factorial(2 * k + 1) for k in range(1, 13))
#: 1 - (θ/2) cot(θ/2) = θ^2/12 + θ^4/720 + ... = sum over n >= 1 of |B_2n| θ^2n/(2n)!
ONE_MINUS_HALF_COT_SERIES = tuple(float(abs(b) / math.factorial(2 * n)) for n, b in enumerate(_bernoulli(36)[2::2], 1))


def _series(coefficients, theta):
    """sum_k coefficients[k] θ^(2k+2), by Horner's rule in θ^2.

    >>> _series((1.0, 1.0), 2.0)
    20.0
    """
    t = theta * theta
    total = 0.0
    for c in reversed(coefficients):
        total = total * t + c
    return total * t


def one_minus_sinc(theta):
    """B(θ) = 1 - sin θ/θ for θ > 0, to rounding (the coefficient of [u]^2 in J_l).

    >>> f"{one_minus_sinc(1e-4):.12e}", round(one_minus_sinc(math.pi), 15)  # θ^2/6 - θ^4/120 + ...
    ('1.666666665833e-09', 1.0)
    """
    return _series(ONE_MINUS_SINC_SERIES, theta) if theta < SERIES_BELOW else 1.0 - math.sin(theta) / theta


def one_minus_half_cot(theta):
    """C(θ) = 1 - (θ/2) cot(θ/2) for θ > 0, to rounding (the coefficient of [u]^2 in J_l^{-1});
    it grows without bound as θ nears 2π, where J_l is singular.

    >>> f"{one_minus_half_cot(1e-4):.12e}", round(one_minus_half_cot(math.pi), 15)  # θ^2/12 + θ^4/720 + ...
    ('8.333333334722e-10', 1.0)
    """
    if theta < SERIES_BELOW:
        return _series(ONE_MINUS_HALF_COT_SERIES, theta)
    half = theta / 2
    return 1.0 - half * math.cos(half) / math.sin(half)


def identity_plus(u, a, b):
    """I + a [u] + b [u]^2 for a unit vector u = (ux, uy, uz), with [u]^2 = u u^T - I (eq-skew-square).

    >>> identity_plus((0.0, 0.0, 1.0), 1.0, 0.0) == (1.0, -1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    True
    """
    ux, uy, uz = u
    bxy, bxz, byz = b * ux * uy, b * ux * uz, b * uy * uz
    ax, ay, az = a * ux, a * uy, a * uz
    return (1.0 - b * (uy * uy + uz * uz), bxy - az, bxz + ay,
            bxy + az, 1.0 - b * (ux * ux + uz * uz), byz - ax,
            bxz - ay, byz + ax, 1.0 - b * (ux * ux + uy * uy))


def left_jacobian(phi):
    """J_l(φ) = I + (1 - cos θ)/θ^2 [φ] + (θ - sin θ)/θ^3 [φ]^2 for φ = (x, y, z), θ = |φ| (eq-left-jacobian).

    Written with u = φ/θ as I + A [u] + B [u]^2, A = 2 sin^2(θ/2)/θ, B = 1 - sin θ/θ; J_l(0) = I.

    >>> [round(j, 12) + 0.0 for j in left_jacobian((0.0, 0.0, math.pi))]
    [0.0, -0.636619772368, 0.0, 0.636619772368, 0.0, 0.0, 0.0, 0.0, 1.0]
    """
    x, y, z = phi
    theta = math.hypot(x, y, z)
    if theta == 0.0:
        return IDENTITY
    return identity_plus((x / theta, y / theta, z / theta), 2 * math.sin(theta / 2) ** 2 / theta, one_minus_sinc(theta))


def right_jacobian(phi):
    """J_r(φ) = J_l(-φ) = J_l(φ)^T (eq-right-jacobian).

    >>> right_jacobian((0.0, 0.0, 1.0)) == tuple(left_jacobian((0.0, 0.0, 1.0))[i] for i in (0, 3, 6, 1, 4, 7, 2, 5, 8))
    True
    """
    x, y, z = phi
    return left_jacobian((-x, -y, -z))


def left_jacobian_inverse(phi):
    """J_l(φ)^{-1} = I - [φ]/2 + (1/θ^2 - (1 + cos θ)/(2θ sin θ)) [φ]^2 (eq-jacobian-inverse).

    Written with u = φ/θ as I - (θ/2) [u] + C [u]^2, C = 1 - (θ/2) cot(θ/2); J_l(0)^{-1} = I.

    >>> [round(j, 12) + 0.0 for j in left_jacobian_inverse((0.0, 0.0, math.pi))]
    [0.0, 1.570796326795, 0.0, -1.570796326795, 0.0, 0.0, 0.0, 0.0, 1.0]
    """
    x, y, z = phi
    theta = math.hypot(x, y, z)
    if theta == 0.0:
        return IDENTITY
    return identity_plus((x / theta, y / theta, z / theta), -theta / 2, one_minus_half_cot(theta))


def right_jacobian_inverse(phi):
    """J_r(φ)^{-1} = J_l(-φ)^{-1} (eq-jacobian-inverse).

    >>> right_jacobian_inverse((0.0, 0.0, 0.0)) == IDENTITY
    True
    """
    x, y, z = phi
    return left_jacobian_inverse((-x, -y, -z))


# --- unit quaternions: q = (q_0, q_1, q_2, q_3) = (cos(θ/2), sin(θ/2) ω̂), scalar first ---------------

def quaternion_from_rotation(R):
    """The unit quaternion (q_0, q_1, q_2, q_3) of a rotation R, with q_0 >= 0 (eq-quaternion-entries).

    The diagonal gives 4 q_i^2 (eq-quaternion-entries); the largest of the four is at least 1,
    so its q_i >= 1/2 is accurate, and the other components come from the sums and differences
    of the off-diagonal entries divided by 4 q_i. The result is normalised (R may be a rotation
    only to within rounding) and given the sign with q_0 > 0, or, at q_0 = 0, with its first
    nonzero component positive (scipy's canonical choice).

    >>> [round(c, 12) + 0.0 for c in quaternion_from_rotation(rot((0.0, 0.0, 1.0), math.pi / 2))]
    [0.707106781187, 0.0, 0.0, 0.707106781187]
    """
    r11, r12, r13, r21, r22, r23, r31, r32, r33 = R
    four_squares = (1 + r11 + r22 + r33, 1 + r11 - r22 - r33, 1 - r11 + r22 - r33, 1 - r11 - r22 + r33)
    largest = max(four_squares)
    if largest == four_squares[0]:
        q0 = math.sqrt(largest) / 2
        f = 1 / (4 * q0)
        q = (q0, (r32 - r23) * f, (r13 - r31) * f, (r21 - r12) * f)
    elif largest == four_squares[1]:
        q1 = math.sqrt(largest) / 2
        f = 1 / (4 * q1)
        q = ((r32 - r23) * f, q1, (r12 + r21) * f, (r13 + r31) * f)
    elif largest == four_squares[2]:
        q2 = math.sqrt(largest) / 2
        f = 1 / (4 * q2)
        q = ((r13 - r31) * f, (r12 + r21) * f, q2, (r23 + r32) * f)
    else:
        q3 = math.sqrt(largest) / 2
        f = 1 / (4 * q3)
        q = ((r21 - r12) * f, (r13 + r31) * f, (r23 + r32) * f, q3)
    first = next(c for c in q if c != 0.0)  # q_0, or at q_0 = 0 the first nonzero component
    scale = math.copysign(1 / math.hypot(*q), first)
    return tuple(c * scale for c in q)


def quaternion_product(p, q):
    """p ⊗ q = (p_0 q_0 - p⃗·q⃗, p_0 q⃗ + q_0 p⃗ + p⃗ × q⃗) (eq-quaternion-product).

    >>> quaternion_product((0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0))  # i j = k
    (0.0, 0.0, 0.0, 1.0)
    """
    p0, p1, p2, p3 = p
    q0, q1, q2, q3 = q
    return (p0 * q0 - (p1 * q1 + p2 * q2 + p3 * q3),
            p0 * q1 + q0 * p1 + (p2 * q3 - p3 * q2),
            p0 * q2 + q0 * p2 + (p3 * q1 - p1 * q3),
            p0 * q3 + q0 * p3 + (p1 * q2 - p2 * q1))


def quaternion_conjugate(q):
    """q* = (q_0, -q⃗), the inverse of a unit quaternion: the rotation R^T (eq-quaternion-product).

    >>> quaternion_conjugate((1.0, 2.0, 3.0, 4.0))
    (1.0, -2.0, -3.0, -4.0)
    """
    q0, q1, q2, q3 = q
    return q0, -q1, -q2, -q3


# --- Euler angles ZYX: R = Rot(z, α) Rot(y, β) Rot(x, γ) (eq-euler-zyx) ---------------------------

def rotation_from_euler_zyx(angles):
    """R = Rot(ẑ, α) Rot(ŷ, β) Rot(x̂, γ) for angles = (α, β, γ), entry by entry (eq-euler-zyx).

    >>> [round(r, 12) + 0.0 for r in rotation_from_euler_zyx((math.pi / 2, 0.0, 0.0))]
    [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    """
    alpha, beta, gamma = angles
    ca, sa, cb, sb, cg, sg = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    return (ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg,
            sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg,
            -sb, cb * sg, cb * cg)


def euler_zyx_from_rotation(R):
    """(α, β, γ) with R = Rot(ẑ, α) Rot(ŷ, β) Rot(x̂, γ), β in [-π/2, π/2] (eq-euler-from-rotation, eq-euler-gamma).

    α = atan2(r21, r11) and β = atan2(-r31, sqrt(r11^2 + r21^2)); γ is read from Rot(ẑ, α)^T R,
    whose entries are of order 1 even at gimbal lock, so that (α, β, γ) always rebuilds R. At
    gimbal lock (r11 = r21 = 0, β = ±π/2) only α ∓ γ is determined; then α = 0.

    >>> [round(a, 12) + 0.0 for a in euler_zyx_from_rotation(rotation_from_euler_zyx((0.1, 0.2, 0.3)))]
    [0.1, 0.2, 0.3]
    """
    r11, r12, r13, r21, r22, r23, r31, _, _ = R
    alpha = math.atan2(r21, r11) if (r11 != 0.0 or r21 != 0.0) else 0.0
    beta = math.atan2(-r31, math.hypot(r11, r21))
    sa, ca = math.sin(alpha), math.cos(alpha)
    gamma = math.atan2(r13 * sa - r23 * ca, r22 * ca - r12 * sa)
    return alpha, beta, gamma


def euler_zyx_rate_map(angles, frame):
    """E_s (frame "s") or E_b (frame "b"), with ω_s = E_s (α̇, β̇, γ̇) and ω_b = E_b (α̇, β̇, γ̇) (eq-euler-rates-s, eq-euler-rates-b).

    The columns of E_s are ẑ, the y-axis after Rot(ẑ, α) and the x-axis after Rot(ẑ, α) Rot(ŷ, β).

    >>> euler_zyx_rate_map((0.0, 0.0, 0.0), "s")
    (0.0, -0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, -0.0)
    """
    alpha, beta, gamma = angles
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    if frame == "s":
        return (0.0, -sa, ca * cb,
                0.0, ca, sa * cb,
                1.0, 0.0, -sb)
    cg, sg = math.cos(gamma), math.sin(gamma)
    return (-sb, 0.0, 1.0,
            cb * sg, cg, 0.0,
            cb * cg, -sg, 0.0)

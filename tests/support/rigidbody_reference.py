"""A high-precision reference for exp3 and log3 (mpmath, 50 digits), and the hard inputs to try.

Used by tests/rigidbody/test_rigidbody_accuracy.py and by bench/bench_rigidbody.py. The reference works on
exact numbers: a float64 rotation vector w is exact in mpmath, R = exp([w]) is computed to
50 digits, and "exactly rounded" R is that matrix rounded entry by entry to float64. The error of
log3 on such an R is measured against w itself, the exact logarithm of the rotation R rounds.
"""

import mpmath as mp
import numpy as np

DIGITS = 50

#: Angles where public implementations lose accuracy: near 0, around pi/2 (where log3 switches
#: formula) and near pi, down to the float64 nearest pi.
HARD_ANGLES = (
    0.0, 1e-300, 1e-12, 1e-8, 1e-6, 1e-4, 0.5, np.pi / 2 - 1e-9, np.pi / 2, np.pi / 2 + 1e-9, 2.0,
    np.pi - 1e-2, np.pi - 1e-4, np.pi - 1e-6, np.pi - 1e-8, np.pi - 1e-10, np.pi - 1e-12, np.pi,
)

#: Axes: the coordinate axes and their negatives, the diagonal, axes within 1e-8 of a coordinate axis.
HARD_AXES = np.array(
    [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1], [1, 1, 1], [-1, 1, -1],
     [1, 1e-8, 0], [1e-8, -1e-8, -1], [0, 0.6, -0.8], [0.36, -0.48, 0.8]],
    dtype=float,
)


def hard_rotation_vectors():
    """Every hard angle along every hard axis, as (n, 3) float64 rotation vectors.

    >>> w = hard_rotation_vectors()  # |w| is pi within rounding: measured 2 eps in every environment, x4
    >>> w.shape, bool(abs(np.linalg.norm(w, axis=1).max() - np.pi) <= 8 * np.finfo(float).eps)
    ((216, 3), True)
    """
    axes = HARD_AXES / np.linalg.norm(HARD_AXES, axis=1, keepdims=True)
    return (np.array(HARD_ANGLES)[:, None, None] * axes[None]).reshape(-1, 3)


def random_rotation_vectors(n, seed=0):
    """n rotation vectors with uniformly random axes and angles uniform in [0, pi].

    >>> random_rotation_vectors(4).shape
    (4, 3)
    """
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    return axes * rng.uniform(0.0, np.pi, size=(n, 1))


def _skew(w):
    x, y, z = w
    return mp.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def mp_exp3(w):
    """exp([w]) to DIGITS digits for one float vector w, by Rodrigues' formula in exact arithmetic.

    Uses B = 2 sin^2(theta/2)/theta^2, so no digits are lost to 1 - cos(theta).

    >>> with mp.workdps(DIGITS):
    ...     R = mp_exp3([0.0, 0.0, 0.5])
    ...     print(mp.nstr(R[1, 0] - mp.sin(mp.mpf(0.5)), 5))
    0.0
    """
    with mp.workdps(DIGITS):
        w = [mp.mpf(float(c)) for c in w]
        theta = mp.sqrt(sum(c * c for c in w))
        W = _skew(w)
        if theta == 0:
            return mp.eye(3)
        A = mp.sin(theta) / theta
        B = 2 * mp.sin(theta / 2) ** 2 / theta**2
        return mp.eye(3) + A * W + B * W * W


def mp_log3(R):
    """The rotation vector of an exact rotation R (an mpmath 3x3 matrix), theta in [0, pi].

    theta = atan2(|u|, tr R - 1) with u = vee(R - R^T); below pi/2 the axis is u/|u|, above it
    the largest column of R + R^T - (tr R - 1) I signed by u. At DIGITS digits every step is
    far more accurate than float64 (tests check mp_log3(mp_exp3(w)) = w to 1e-40).

    >>> [mp.nstr(c, 5) for c in mp_log3(mp_exp3([0.0, -2.0, 0.0]))]
    ['0.0', '-2.0', '0.0']
    """
    with mp.workdps(DIGITS):
        u = [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]
        t = R[0, 0] + R[1, 1] + R[2, 2] - 1
        u_norm = mp.sqrt(sum(c * c for c in u))
        theta = mp.atan2(u_norm, t)
        if theta == 0:
            return [mp.mpf(0)] * 3
        if t >= 0:
            return [c * theta / u_norm for c in u]
        K = R + R.T - t * mp.eye(3)
        j = max(range(3), key=lambda i: K[i, i])
        column = [K[i, j] for i in range(3)]
        norm = mp.sqrt(sum(c * c for c in column))
        sign = 1 if sum(a * b for a, b in zip(column, u, strict=True)) >= 0 else -1
        return [sign * theta * c / norm for c in column]


def rounded(M):
    """An mpmath matrix rounded entry by entry to the nearest float64.

    >>> rounded(mp.eye(3)).dtype
    dtype('float64')
    """
    return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)])


def exactly_rounded_rotations(w):
    """exp([w]) for each row of w, computed to DIGITS digits and rounded to float64: (n, 3, 3).

    >>> float(np.abs(exactly_rounded_rotations(np.zeros((1, 3)))[0] - np.eye(3)).max())
    0.0
    """
    return np.array([rounded(mp_exp3(v)) for v in w]).reshape(len(w), 3, 3)


def exp_errors(exp3, w):
    """max |exp3(w) - exp([w])| per row of w, against the DIGITS-digit reference.

    >>> from rigidbody import exp3  # the first five are w = 0, whose exp3 is I exactly: any bound will do
    >>> bool(exp_errors(exp3, hard_rotation_vectors()[:5]).max() < 1e-15)
    True
    """
    ours = exp3(w)
    with mp.workdps(DIGITS):
        return np.array([
            float(max(abs(mp.mpf(float(ours[n, i, j])) - R[i, j]) for i in range(3) for j in range(3)))
            for n, R in enumerate(mp_exp3(v) for v in w)
        ])


def log_errors(log3, w):
    """max |log3(R) - w| per row of w (over the 3 components), R the exactly rounded rotation of w.

    Near theta = pi the float64 R does not fix the sign of the axis, so the error is measured
    to the nearer of w and w - 2 pi w/|w| (the other rotation vector of the same rotation,
    of length 2 pi - theta): a sign error is still caught unless theta is within the error of pi.

    >>> from rigidbody import log3  # the first five are w = 0, whose log3(I) is 0 exactly: any bound will do
    >>> bool(log_errors(log3, hard_rotation_vectors()[:5]).max() < 1e-15)
    True
    """
    ours = log3(exactly_rounded_rotations(w))
    return np.array([float(representative_error([mp.mpf(float(c)) for c in out], v)) for out, v in zip(ours, w, strict=True)])


def representative_error(out, w):
    """max |out - w| (mpmath, over the components), or to w - 2 pi w/|w| if that is nearer.

    >>> float(representative_error([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]))
    2.0
    >>> # analysis: 1 - 2 fl(pi) rounded once (2 eps) plus 2 |fl(pi) - pi| (0.55 eps): 2.55 eps; x2
    >>> bool(float(representative_error([0.0, 0.0, 1.0], [0.0, 0.0, 1.0 - 2 * np.pi])) <= 6 * np.finfo(float).eps)
    True
    """
    with mp.workdps(DIGITS):
        exact = [mp.mpf(float(c)) for c in w]
        theta = mp.sqrt(sum(c * c for c in exact))
        candidates = [exact] + ([[c - 2 * mp.pi * c / theta for c in exact]] if theta > 0 else [])
        return min(max(abs(o - c) for o, c in zip(out, cand, strict=True)) for cand in candidates)


def rotation_vector_distance(a, b):
    """max |a - b| over components, or to b's other representative b - 2 pi b/|b| if that is nearer.

    Both name the same rotation; they are close to each other only when |b| is near pi, where
    either sign of the answer is correct. (..., 3) arrays in float64.

    >>> float(rotation_vector_distance(np.array([0.0, 0.0, -np.pi]), np.array([0.0, 0.0, np.pi])))
    0.0
    >>> float(rotation_vector_distance(np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 1.0])))
    2.0
    """
    norm = np.linalg.norm(b, axis=-1, keepdims=True)
    other = b - 2 * np.pi * b / np.where(norm > 0, norm, 1.0)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a - other).max(axis=-1))

"""The skew-symmetric matrix [x] of a vector x, and its inverse vee (book eq. eq-skew)."""

import numpy as np

from ._validate import as_matrices, as_vectors, worst_item

#: How far from skew-symmetric a matrix may be before ``vee`` refuses it (absolute, per entry).
SKEW_TOLERANCE = 1e-9


def skew(w):
    """The 3x3 skew-symmetric matrix [w] with [w] y = w x y (book eq. eq-skew).

    Works on one vector (3,) or a batch (..., 3) -> (..., 3, 3).

    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    w = as_vectors(w, "w")
    W = np.zeros(w.shape + (3,))
    x, y, z = w[..., 0], w[..., 1], w[..., 2]
    W[..., 0, 1], W[..., 0, 2] = -z, y
    W[..., 1, 0], W[..., 1, 2] = z, -x
    W[..., 2, 0], W[..., 2, 1] = -y, x
    return W


def vee(W, tol=SKEW_TOLERANCE):
    """The vector w with [w] = W, the inverse of :func:`skew` (book eq. eq-skew).

    Uses the skew part (W - W^T)/2. Raises ValueError if W is not skew-symmetric:
    |W + W^T|/2 must be at most ``tol`` in every entry.

    >>> vee([[0, -3, 2], [3, 0, -1], [-2, 1, 0]])
    array([1., 2., 3.])
    >>> vee(np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: W is not skew-symmetric: |W + W^T|/2 reaches 1; expected at most 1e-09
    >>> vee(np.stack([np.zeros((3, 3)), np.eye(3)]))
    Traceback (most recent call last):
    ...
    ValueError: W[1] is not skew-symmetric: |W + W^T|/2 reaches 1; expected at most 1e-09
    """
    W = as_matrices(W, "W")
    sym_part = np.max(np.abs(W + np.swapaxes(W, -1, -2)), axis=(-2, -1)) / 2
    if sym_part.size and sym_part.max() > tol:
        raise ValueError(
            f"{worst_item('W', sym_part)} is not skew-symmetric: |W + W^T|/2 reaches {sym_part.max():.3g};"
            f" expected at most {tol:g}"
        )
    return skew_part_vector(W)


def skew_part_vector(W):
    """vee((W - W^T)/2) without any check: the axial vector of the skew part of W.

    >>> skew_part_vector(np.array([[1.0, -3.0, 2.0], [3.0, 1.0, -1.0], [-2.0, 1.0, 1.0]]))
    array([1., 2., 3.])
    """
    return 0.5 * np.stack(
        [W[..., 2, 1] - W[..., 1, 2], W[..., 0, 2] - W[..., 2, 0], W[..., 1, 0] - W[..., 0, 1]],
        axis=-1,
    )

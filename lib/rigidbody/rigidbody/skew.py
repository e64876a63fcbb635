"""The skew-symmetric matrix [x] of a vector x, and its inverse vee (book eq. eq-skew)."""

import math

from ._dispatch import _FLOAT64, _NDARRAY, _STRIDED, MATRIX, VECTOR, _empty, one_or_batch, written_out
from ._validate import not_skew

_nine_floats, _pack_vector_into, _hypot = MATRIX.unpack, VECTOR.pack_into, math.hypot

#: How far from skew-symmetric a matrix may be before ``vee`` refuses it (absolute, per entry).
SKEW_TOLERANCE = 1e-9


@one_or_batch(MATRIX, w=VECTOR)
def skew(path, w):
    r"""The skew-symmetric matrix :math:`[w]`, with :math:`[w]\,y = w \times y` (:eq:`eq-skew`).

    Parameters
    ----------
    w : array_like, shape (3,) or (..., 3)
        One vector, or a batch of vectors along leading axes.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)
        :math:`[w]`, for each vector of a batch.

    Raises
    ------
    ValueError
        %(raises_vector:w)s

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    return path.skew(w)


@one_or_batch(VECTOR, W=MATRIX)
def vee(path, W, tol=SKEW_TOLERANCE):
    r"""The vector :math:`w` with :math:`[w] = W`, the inverse of :func:`skew` (:eq:`eq-skew`).

    Parameters
    ----------
    W : array_like, shape (3, 3) or (..., 3, 3)
        One skew-symmetric matrix, or a batch of them.
    tol : float, optional
        How far from skew-symmetric ``W`` may be: every entry of :math:`|W + W^{\mathsf T}|/2`
        must be at most ``tol``. Within it, the skew part :math:`(W - W^{\mathsf T})/2` is used.

    Returns
    -------
    %(returns_vector)s

    Raises
    ------
    ValueError
        If ``W`` is not real, not of shape (..., 3, 3), has a NaN or infinite entry, or is not
        skew-symmetric within ``tol`` (the message names the worst matrix of a batch).

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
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
    if not path.is_skew(W, tol):
        raise not_skew("W", path.skew_defect(W), tol)
    return path.vee(W)


_dispatched_vee = vee


@written_out(_dispatched_vee)
def vee(W, tol=SKEW_TOLERANCE):
    # A copy of formulas.is_skew (its one-pass test) and formulas.vee, fused in one frame for the common
    # call: dispatched, vee takes 1.8x the time of the fastest peer (modern_robotics' so3ToVec, which
    # tests nothing); fused, 0.96-0.99x (bench/bench_rigidbody.py, one process). Any other call, and a W
    # that fails the one-pass test, goes to the dispatched vee, which decides (and says what is wrong).
    if W.__class__ is _NDARRAY and W.dtype is _FLOAT64 and W.shape == (3, 3):
        try:
            w11, w12, w13, w21, w22, w23, w31, w32, w33 = _nine_floats(W)
        except _STRIDED:
            w11 = None
        # formulas.is_skew's one-pass test with the sums w_ij + w_ji in place of their halves: a larger
        # root-sum-square (a W that passes it passes formulas.is_skew), three divisions fewer; NaN and inf fail it
        if w11 is not None and _hypot(w11, w22, w33, w12 + w21, w13 + w31, w23 + w32) <= tol:
            w = _empty(3)
            _pack_vector_into(w, 0, (w32 - w23) / 2, (w13 - w31) / 2, (w21 - w12) / 2)  # formulas.vee
            return w
    return _dispatched_vee(W, tol)

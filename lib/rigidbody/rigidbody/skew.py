"""The skew-symmetric matrix [x] of a vector x, and its inverse vee (book eq. eq-skew)."""

import math

import numpy as np

from . import _batch, _one
from ._validate import (
    _nine_floats,
    _pack_matrix_into,
    _pack_vector_into,
    _three_floats,
    as_matrices,
    as_vectors,
    components,
    entries,
    matrix,
    not_skew,
    require_finite,
    require_finite_entries,
    worst_item,
)

# the one-matrix path's names, bound once (each look-up costs a noticeable part of a call this short)
_NDARRAY, _FLOAT64, _empty, _hypot, _isfinite = np.ndarray, np.dtype(np.float64), np.empty, math.hypot, math.isfinite

#: How far from skew-symmetric a matrix may be before ``vee`` refuses it (absolute, per entry).
SKEW_TOLERANCE = 1e-9


def skew(w):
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
        If ``w`` is not real, not of shape (..., 3), or has a NaN or infinite entry.

    Notes
    -----
    One vector takes the one-item path (``_one.skew``, Python floats, written out for a
    C-contiguous float64 vector); a batch the vectorised one (``_batch.skew``).

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    if w.__class__ is _NDARRAY and w.shape == (3,) and w.dtype is _FLOAT64:  # the common call: one float vector
        try:
            x, y, z = _three_floats(w)
        except ValueError:  # not C-contiguous: read below
            x = None
        if x is not None and _isfinite(x + y + z):  # a sum is finite only if every term is
            W = _empty((3, 3))
            _pack_matrix_into(W, 0, 0.0, -z, y, z, 0.0, -x, -y, x, 0.0)  # _one.skew
            return W
    w = as_vectors(w, "w")
    if w.ndim == 1:
        return matrix(_one.skew(*components(w, "w")))
    require_finite(w, "w")
    return _batch.skew(w)


def vee(W, tol=SKEW_TOLERANCE):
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
    ndarray, shape (3,) or (..., 3)

    Raises
    ------
    ValueError
        If ``W`` is not real, not of shape (..., 3, 3), has a NaN or infinite entry, or is not
        skew-symmetric within ``tol`` (the message names the worst matrix of a batch).

    Notes
    -----
    One matrix takes the one-item path (``_one.is_skew`` and ``_one.vee``, Python floats, written
    out in one pass for a C-contiguous float64 matrix); a batch the vectorised one (``_batch.vee``).

    Examples
    --------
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
    if W.__class__ is _NDARRAY and W.shape == (3, 3) and W.dtype is _FLOAT64:  # the common call: one float matrix
        try:
            w11, w12, w13, w21, w22, w23, w31, w32, w33 = _nine_floats(W)
        except ValueError:  # not C-contiguous: read below
            w11 = None
        # In one pass, when the root-sum-square of the diagonal and of the sums w_ij + w_ji is at
        # most tol: it bounds every entry of (W + W^T)/2, so _one.is_skew holds. Else the full test.
        if w11 is not None and _hypot(w11, w22, w33, w12 + w21, w13 + w31, w23 + w32) <= tol:
            w = _empty(3)
            _pack_vector_into(w, 0, (w32 - w23) / 2, (w13 - w31) / 2, (w21 - w12) / 2)  # _one.vee
            return w
    W = as_matrices(W, "W")
    if W.ndim == 2:
        w = entries(W)
        if _one.is_skew(w, tol):
            return np.array(_one.vee(w))
        require_finite_entries(w, "W")
        raise not_skew("W", _one.skew_defect(w), tol)
    require_finite(W, "W")
    defect = _batch.skew_defect(W)
    if defect.size and not defect.max() <= tol:
        raise not_skew(worst_item("W", defect), defect.max(), tol)
    return _batch.vee(W)

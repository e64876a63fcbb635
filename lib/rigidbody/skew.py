"""The skew-symmetric matrix [x] of a vector x, and its inverse vee (book eq. eq-skew)."""

import numpy as np

from . import _batch, _one
from ._validate import (
    _nine_floats,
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
_NDARRAY, _FLOAT64, _array, _vee_if_skew = np.ndarray, np.dtype(np.float64), np.array, _one.vee_if_skew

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
    One vector takes the one-item path (``_one.skew``, Python floats); a batch the vectorised
    one (``_batch.skew``).

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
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
    One matrix takes the one-item path (``_one.vee``, Python floats); a batch the vectorised
    one (``_batch.vee``).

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
            v = _vee_if_skew(_nine_floats(W), tol)
        except ValueError:  # not C-contiguous: read below
            v = None
        if v is not None:
            return _array(v)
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

"""Unit quaternions: the half-angle form of a rotation, q = (cos(θ/2), sin(θ/2) ω̂), scalar first.

A quaternion is an array (..., 4) holding (q_0, q_1, q_2, q_3), the scalar part q_0 first, as
Lynch and Park write it (scipy's ``Rotation`` takes the scalar last unless ``scalar_first=True``).
R = I + 2 q_0 [q⃗] + 2 [q⃗]² (book eq. eq-rotation-from-quaternion) is the half-angle Rodrigues'
formula that ``exp3`` evaluates; q and -q give the same R. The product p ⊗ q (eq-quaternion-product)
is the rotation R(p) R(q). ``_one`` writes each formula for one quaternion; ``_batch`` computes the
same over a batch.
"""

import math

import numpy as np

from . import _batch, _one
from ._validate import as_matrices, as_vectors, finite_floats, matrix, require_finite
from .rotation import ROTATION_TOLERANCE, _require_rotation

#: How far from 1 the length of a quaternion may be before rotation_from_quaternion refuses it.
UNIT_TOLERANCE = 1e-6


def quaternion_from_rotation(R):
    r"""The unit quaternion :math:`q = (q_0, \vec q)` of a rotation, scalar first, with :math:`q_0 \ge 0` (:eq:`eq-quaternion-entries`).

    Of the two quaternions :math:`\pm q` of every rotation this returns the one with
    :math:`q_0 > 0`, or at :math:`q_0 = 0` (half turns) the one whose first nonzero component is
    positive: scipy's canonical choice. The largest of the four :math:`4q_i^2` on the diagonal of
    :eq:`eq-quaternion-entries` is taken first, so every rotation, half turns included, is accurate.

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        A rotation (within 1e-6 of :math:`SO(3)`), or a batch of them.

    Returns
    -------
    ndarray, shape (4,) or (..., 4)
        :math:`(q_0, q_1, q_2, q_3)`, of length 1.

    Raises
    ------
    ValueError
        If ``R`` is not a finite real (..., 3, 3) array, or is not a rotation within 1e-6 (the
        message names the worst matrix of a batch).

    Notes
    -----
    One matrix takes the one-item path (``_one.quaternion_from_rotation``, Python floats); a batch
    the vectorised one (``_batch.quaternion_from_rotation``).

    Examples
    --------
    >>> from rigidbody import rot
    >>> np.round(quaternion_from_rotation(rot([0, 0, 1], np.pi / 2)), 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> quaternion_from_rotation(np.diag([1.0, -1.0, -1.0]))  # the half turn about x
    array([0., 1., 0., 0.])
    """
    R = as_matrices(R, "R")
    if R.ndim == 2:
        return np.array(_one.quaternion_from_rotation(_require_rotation(R, ROTATION_TOLERANCE)))
    _require_rotation(R, ROTATION_TOLERANCE)
    return _batch.quaternion_from_rotation(R).reshape((*R.shape[:-2], 4))


def rotation_from_quaternion(q, tol=UNIT_TOLERANCE):
    r"""The rotation :math:`R = I + 2q_0[\vec q] + 2[\vec q]^2` of a unit quaternion, scalar first (:eq:`eq-rotation-from-quaternion`).

    :math:`q` and :math:`-q` give the same rotation. A quaternion whose length is within ``tol``
    of 1 is divided by its length first, so that the result is a rotation to rounding.

    Parameters
    ----------
    q : array_like, shape (4,) or (..., 4)
        :math:`(q_0, q_1, q_2, q_3)`, or a batch of them.
    tol : float, optional
        How far from 1 the length :math:`\|q\|` may be.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        If ``q`` is not real, not of shape (..., 4), has a NaN or infinite entry, or its length
        differs from 1 by more than ``tol`` (the message names the worst quaternion of a batch).

    Notes
    -----
    One quaternion takes the one-item path (``_one.rotation_from_quaternion``, Python floats, the
    formula ``exp3`` uses in half angles); a batch the vectorised one (``_batch.rotation_from_quaternion``).

    Examples
    --------
    >>> np.round(rotation_from_quaternion([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> rotation_from_quaternion([2.0, 0.0, 0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: q is not a unit quaternion: its length is 2; expected 1 within 1e-06
    """
    q = as_vectors(q, "q", n=4)
    if q.ndim == 1:
        q0, q1, q2, q3 = finite_floats(q, "q")
        length = math.hypot(q0, q1, q2, q3)
        if not abs(length - 1.0) <= tol:
            raise _not_unit("q", length, tol)
        return matrix(_one.rotation_from_quaternion(q0 / length, q1 / length, q2 / length, q3 / length))
    require_finite(q, "q")
    flat = q.reshape(-1, 4)
    length = np.sqrt(np.sum(flat * flat, axis=1))
    defect = np.abs(length - 1.0)
    if defect.size and not defect.max() <= tol:
        worst = np.unravel_index(np.argmax(defect), q.shape[:-1])
        raise _not_unit(f"q[{', '.join(str(int(i)) for i in worst)}]", length[np.argmax(defect)], tol)
    return _batch.rotation_from_quaternion(flat / length[:, None]).reshape((*q.shape[:-1], 3, 3))


def quaternion_product(p, q):
    r"""The quaternion product :math:`p \otimes q`, scalar first (:eq:`eq-quaternion-product`).

    :math:`p \otimes q = (p_0q_0 - \vec p\cdot\vec q,\ p_0\vec q + q_0\vec p + \vec p\times\vec q)`.

    For unit quaternions it is the quaternion of the product of the rotations:
    :math:`R(p \otimes q) = R(p)R(q)`. It is associative and not commutative.

    Parameters
    ----------
    p, q : array_like, shape (4,) or (..., 4)
        Quaternions, scalar first (of any length), or batches whose batch shapes broadcast.

    Returns
    -------
    ndarray, shape (4,) or (..., 4)

    Raises
    ------
    ValueError
        If either is not real, not of shape (..., 4), has a NaN or infinite entry, or the batch
        shapes do not broadcast.

    Notes
    -----
    Two quaternions take the one-item path (``_one.quaternion_product``, Python floats); batches
    the vectorised one (``_batch.quaternion_product``).

    Examples
    --------
    >>> quaternion_product([0, 1, 0, 0], [0, 0, 1, 0])  # i j = k
    array([0., 0., 0., 1.])
    >>> quaternion_product([0, 0, 1, 0], [0, 1, 0, 0])  # j i = -k
    array([ 0.,  0.,  0., -1.])
    """
    p, q = as_vectors(p, "p", n=4), as_vectors(q, "q", n=4)
    if p.ndim == 1 and q.ndim == 1:
        return np.array(_one.quaternion_product(*finite_floats(p, "p"), *finite_floats(q, "q")))
    try:
        np.broadcast_shapes(p.shape, q.shape)
    except ValueError:
        raise ValueError(f"p and q must have the same batch shape (or broadcast); got shapes {p.shape} and {q.shape}") from None
    require_finite(p, "p")
    require_finite(q, "q")
    return _batch.quaternion_product(p, q)


def quaternion_conjugate(q):
    r"""The conjugate :math:`q^* = (q_0, -\vec q)`, the inverse of a unit quaternion (:eq:`eq-quaternion-product`).

    Its rotation is :math:`R^{\mathsf T}`.

    :math:`q \otimes q^* = (\|q\|^2, 0, 0, 0)`.

    Parameters
    ----------
    q : array_like, shape (4,) or (..., 4)
        A quaternion, scalar first, or a batch of them.

    Returns
    -------
    ndarray, shape (4,) or (..., 4)

    Raises
    ------
    ValueError
        If ``q`` is not real, not of shape (..., 4), or has a NaN or infinite entry.

    Notes
    -----
    One quaternion takes the one-item path (``_one.quaternion_conjugate``, Python floats); a batch
    the vectorised one (``_batch.quaternion_conjugate``).

    Examples
    --------
    >>> quaternion_conjugate([0.5, 0.5, -0.5, 0.5])
    array([ 0.5, -0.5,  0.5, -0.5])
    """
    q = as_vectors(q, "q", n=4)
    if q.ndim == 1:
        return np.array(_one.quaternion_conjugate(*finite_floats(q, "q")))
    require_finite(q, "q")
    return _batch.quaternion_conjugate(q)


def _not_unit(where, length, tol):
    return ValueError(f"{where} is not a unit quaternion: its length is {length:.6g}; expected 1 within {tol:g}")

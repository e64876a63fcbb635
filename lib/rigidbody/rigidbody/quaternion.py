"""Unit quaternions: the half-angle form of a rotation, q = (cos(θ/2), sin(θ/2) ω̂), scalar first.

A quaternion is an array (..., 4) holding (q_0, q_1, q_2, q_3), the scalar part q_0 first, as
Lynch and Park write it (scipy's ``Rotation`` takes the scalar last unless ``scalar_first=True``).
R = I + 2 q_0 [q⃗] + 2 [q⃗]² (book eq. eq-rotation-from-quaternion) is the half-angle Rodrigues'
formula that ``exp3`` evaluates; q and -q give the same R. The product p ⊗ q (eq-quaternion-product)
is the rotation R(p) R(q). ``formulas`` writes each formula for one quaternion; ``_batch`` computes the
same over a batch.
"""

import numpy as np

from ._dispatch import MATRIX, QUATERNION, ROTATION, one_or_batch
from ._validate import every, worst_item

#: How far from 1 the length of a quaternion may be before rotation_from_quaternion refuses it.
UNIT_TOLERANCE = 1e-6


@one_or_batch(QUATERNION, R=ROTATION)
def quaternion_from_rotation(path, R):
    r"""The unit quaternion :math:`q = (q_0, \vec q)` of a rotation, scalar first, with :math:`q_0 \ge 0` (:eq:`eq-quaternion-entries`).

    Of the two quaternions :math:`\pm q` of every rotation this returns the one with
    :math:`q_0 > 0`, or at :math:`q_0 = 0` (half turns) the one whose first nonzero component is
    positive: scipy's canonical choice. The largest of the four :math:`4q_i^2` on the diagonal of
    :eq:`eq-quaternion-entries` is taken first, so every rotation, half turns included, is accurate.

    Parameters
    ----------
    %(param_rotation)s

    Returns
    -------
    ndarray, shape (4,) or (..., 4)
        :math:`(q_0, q_1, q_2, q_3)`, of length 1.

    Raises
    ------
    ValueError
        %(raises_rotation)s

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> from rigidbody import rot
    >>> np.round(quaternion_from_rotation(rot([0, 0, 1], np.pi / 2)), 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> quaternion_from_rotation(np.diag([1.0, -1.0, -1.0]))  # the half turn about x
    array([0., 1., 0., 0.])
    """
    return path.quaternion_from_rotation(R)


@one_or_batch(MATRIX, q=QUATERNION)
def rotation_from_quaternion(path, q, tol=UNIT_TOLERANCE):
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
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> np.round(rotation_from_quaternion(q), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> rotation_from_quaternion([2.0, 0.0, 0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: q is not a unit quaternion: its length is 2; expected 1 within 1e-06
    """
    length = path.norm(q)
    if not every(abs(length - 1.0) <= tol):
        raise _not_unit("q", length, tol)
    return path.rotation_from_quaternion(path.unit(q))


@one_or_batch(QUATERNION, p=QUATERNION, q=QUATERNION)
def quaternion_product(path, p, q):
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
    %(paths)s

    Examples
    --------
    >>> quaternion_product([0, 1, 0, 0], [0, 0, 1, 0])  # i j = k
    array([0., 0., 0., 1.])
    >>> quaternion_product([0, 0, 1, 0], [0, 1, 0, 0])  # j i = -k
    array([ 0.,  0.,  0., -1.])
    """
    return path.quaternion_product(p, q)


@one_or_batch(QUATERNION, q=QUATERNION)
def quaternion_conjugate(path, q):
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
    %(paths)s

    Examples
    --------
    >>> quaternion_conjugate([0.5, 0.5, -0.5, 0.5])
    array([ 0.5, -0.5,  0.5, -0.5])
    """
    return path.quaternion_conjugate(q)


def _not_unit(name, length, tol):
    where, length = worst_item(name, np.abs(length - 1.0)), np.asarray(length).flat[np.argmax(np.abs(length - 1.0))]
    return ValueError(f"{where} is not a unit quaternion: its length is {length:.6g}; expected 1 within {tol:g}")

r"""The book's own notation: what the TeX of rotations means, registered with booktie.

Each :class:`~booktie.reader.Entry` below is a row of the book's Notation page *and* the meaning
the checks read (its :class:`~booktie.reader.Meaning`), so the page cannot say one thing while the
checks read another. :data:`TABLE` is what the Notation page prints: booktie's notation every book
shares, then these rows.

>>> import sympy as sp
>>> from booktie.reader import read
>>> w = sp.Matrix(sp.symbols("w1:4"))
>>> read(r"[\hat\omega]\,\hat\omega", bind={r"\hat\omega": w}).T
Matrix([[0, 0, 0]])
>>> read(r"q \otimes q^*", bind={"q": sp.Matrix([0, 1, 0, 0])}).T  # a unit quaternion times its conjugate
Matrix([[1, 0, 0, 0]])
"""

import sympy as sp

from booktie import reader
from booktie.reader import Entry, Meaning, NotationError, indices, lookup, shape
from booktie.syntax import name_key
from rigidbody import sym


def _is_column(value, rows):
    return isinstance(value, sp.MatrixBase) and value.shape == (rows, 1)


def skew(x):
    """[x]: the skew-symmetric matrix of a 3-vector (eq-skew), :func:`rigidbody.sym.skew`."""
    if not _is_column(x, 3):
        raise NotationError(f"[x] needs a 3-vector x; got {shape(x)}")
    return sym.skew(x)


def vee(W):
    """vee(W): the vector of the skew part of a 3x3 matrix, :func:`rigidbody.sym.vee`."""
    if not (isinstance(W, sp.MatrixBase) and W.shape == (3, 3)):
        raise NotationError(f"\\operatorname{{vee}} needs a 3x3 matrix; got {shape(W)}")
    return sym.vee(W)


def rotation(axis, angle):
    """Rot(axis, angle): the book's geometric rotation, :func:`rigidbody.sym.rot` (eq-rot-geometric),
    for a 3-vector axis of length 1."""
    if not _is_column(axis, 3):
        raise NotationError(r"\operatorname{Rot} takes a 3-vector axis and an angle")
    return sym.rot(axis, angle)


def hamilton_product(p, q):
    """The quaternion product p ⊗ q of two 4-vectors, scalar part first (eq-quaternion-product).

    >>> hamilton_product(sp.Matrix([0, 1, 0, 0]), sp.Matrix([0, 0, 1, 0])).T  # i j = k
    Matrix([[0, 0, 0, 1]])
    """
    if not (_is_column(p, 4) and _is_column(q, 4)):
        raise NotationError(f"\\otimes of {shape(p)} and {shape(q)}: the quaternion product needs two 4-vectors")
    p0, p_vec, q0, q_vec = p[0], p[1:, :], q[0], q[1:, :]
    return sp.Matrix([p0 * q0 - p_vec.dot(q_vec)]).col_join(p0 * q_vec + q0 * p_vec + p_vec.cross(q_vec))


def conjugate(q):
    """The conjugate (q_0, -q_1, -q_2, -q_3) of a quaternion, a 4-vector scalar first.

    >>> conjugate(sp.Matrix([1, 2, 3, 4])).T
    Matrix([[1, -2, -3, -4]])
    """
    if not _is_column(q, 4):
        raise NotationError(f"the conjugate ^* of {shape(q)}: a quaternion is a 4-vector")
    return q[:1, :].col_join(-q[1:, :])


_UNIT_AXES = {r"\hat{x}": 0, r"\hat{y}": 1, r"\hat{z}": 2}


def unit_axis(key, reading):
    """\\hat x, \\hat y, \\hat z: the columns of I, when nothing else is bound to them."""
    if key in _UNIT_AXES and reading.dim == 3:
        return sp.eye(3)[:, _UNIT_AXES[key]]
    return None


def frames_reversed(name, base, pieces, reading):
    """R_{ba} when R_{ab} is bound: its transpose (eq-subscript-cancel), unless the subscript is an index."""
    if len(pieces) != 2 or base.accents:
        return None
    swapped = name_key(base) + "_{" + pieces[1] + pieces[0] + "}"
    bound = reading.bind.get(swapped)
    if isinstance(bound, sp.MatrixBase) and not indices(pieces, reading):
        return bound.T
    return None


def cosine_sine(name, base, pieces, reading):
    """c_theta and s_theta: cos(theta) and sin(theta), when c and s themselves are not bound."""
    if base.key not in ("c", "s") or len(pieces) != 1 or base.key in reading.bind:
        return None
    angle = lookup(pieces[0], reading)
    return sp.cos(angle) if base.key == "c" else sp.sin(angle)


#: The notation of rotations, each row with what it means to the checks.
ROTATIONS = (
    Entry(r"R_{ba}", r"the orientation of {a} in {b}, when R_{ab} is bound: R_{ba} = R_{ab}^{\mathsf T}",
          "the transpose of the bound R_{ab} (eq-subscript-cancel)", defines=Meaning("subscript", "R_{ba}", frames_reversed)),
    Entry(r"c_\theta, s_\theta", r"\cos\theta and \sin\theta", "sympy.cos(theta), sympy.sin(theta)",
          defines=Meaning("subscript", r"c_\theta", cosine_sine)),
    Entry(r"\hat x, \hat y, \hat z", "the unit axes, when not bound to something else", "the columns of I",
          defines=Meaning("symbol", r"\hat x", unit_axis)),
    Entry(r"[x]", "the skew-symmetric matrix of a 3-vector, [x] y = x × y (eq-skew)", "rigidbody.sym.skew(x)",
          defines=Meaning("bracket", "[x]", skew)),
    Entry(r"q^*", "the conjugate of a quaternion (q_0, -q_1, -q_2, -q_3); of a number, its complex conjugate",
          "rotations_book.notation.conjugate(q)", defines=Meaning("conjugate", "^*", conjugate)),
    Entry(r"q \otimes q'", "the product of quaternions, 4-vectors scalar first (eq-quaternion-product)",
          "rotations_book.notation.hamilton_product(q, q')", defines=Meaning("operator", r"\otimes", hamilton_product)),
    Entry(r"\operatorname{Rot}(\hat\omega, \theta)", "the rotation about the unit axis by theta: the part along the axis "
          "kept, the part across it turned (eq-rotate-vector)",
          "omega omega^T + cos(theta) (I - omega omega^T) + sin(theta) [omega]", defines=Meaning("function", "Rot", rotation)),
    Entry(r"\operatorname{vee}(W)", "the vector of the skew part of W, vee([x]) = x", "rigidbody.sym.vee(W)",
          defines=Meaning("function", "vee", vee)),
)

#: The book's Notation page: the notation every book reads alike, then the notation of rotations.
TABLE = reader.TABLE + ROTATIONS

reader.register(ROTATIONS)

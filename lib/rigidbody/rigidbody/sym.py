"""Symbolic twins of the numeric operations, on sympy matrices, for the chapters' derivations.

Book equations: eq-skew ([x] y = x × y), eq-unit-cube ([w]^3 = -[w] when |w| = 1),
eq-expm-series (the truncated series), eq-rodrigues. The book's notation reads its TeX into them
(``rotations_book.notation``: [x] is :func:`skew`, Rot is :func:`rot`, vee is :func:`vee`).
"""

import sympy as sp
from sympy.polys.matrices import DomainMatrix


def vector(name, real=True):
    """A 3x1 sympy column of symbols name1, name2, name3.

    >>> vector("w")
    Matrix([
    [w1],
    [w2],
    [w3]])
    """
    return sp.Matrix(sp.symbols(f"{name}1:4", real=real))


def skew(w):
    """The skew-symmetric matrix [w] of a 3-vector of sympy expressions (book eq. eq-skew).

    >>> skew(vector("w"))
    Matrix([
    [  0, -w3,  w2],
    [ w3,   0, -w1],
    [-w2,  w1,   0]])
    """
    w = sp.Matrix(w)
    if w.shape not in ((3, 1), (1, 3)):
        raise ValueError(f"w must have 3 entries; got shape {w.shape}")
    x, y, z = w
    return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def vee(W):
    """The vector w with [w] = W, from the skew part of a 3x3 sympy matrix.

    >>> vee(skew(vector("w"))).T
    Matrix([[w1, w2, w3]])
    """
    W = sp.Matrix(W)
    if W.shape != (3, 3):
        raise ValueError(f"W must be 3x3; got shape {W.shape}")
    return sp.Matrix([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2



def rotation_zyx(alpha, beta, gamma):
    """A general rotation Rot(z, alpha) Rot(y, beta) Rot(x, gamma): every R in SO(3) has this form
    (the book's prop-zyx, proved from eq-zyx-first-column and eq-fixes-x).

    >>> sp.simplify(rotation_zyx(*sp.symbols("a b c")).det())
    1
    """
    ca, sa, cb, sb, cg, sg = sp.cos(alpha), sp.sin(alpha), sp.cos(beta), sp.sin(beta), sp.cos(gamma), sp.sin(gamma)
    Rz = sp.Matrix([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])
    Ry = sp.Matrix([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    Rx = sp.Matrix([[1, 0, 0], [0, cg, -sg], [0, sg, cg]])
    return Rz * Ry * Rx


def rot(axis, theta):
    """Rot(axis, theta) by the book's geometry (eq-rot-geometric): the part along the axis is kept and
    the part across it turned, a a^T + cos(theta) (I - a a^T) + sin(theta) [a]. ``axis`` must have length 1.

    >>> rot(sp.Matrix([0, 0, 1]), sp.pi / 2)
    Matrix([
    [0, -1, 0],
    [1,  0, 0],
    [0,  0, 1]])
    """
    a = sp.Matrix(axis)
    along = a * a.T
    return along + sp.cos(theta) * (sp.eye(3) - along) + sp.sin(theta) * skew(a)


def rodrigues(omega_hat, theta):
    """I + sin(theta) [w] + (1 - cos(theta)) [w]^2, symbolically (book eq. eq-rodrigues).

    >>> rodrigues(sp.Matrix([0, 0, 1]), sp.pi / 2)
    Matrix([
    [0, -1, 0],
    [1,  0, 0],
    [0,  0, 1]])
    """
    K = skew(omega_hat)
    return sp.eye(3) + sp.sin(theta) * K + (1 - sp.cos(theta)) * K * K


def expm_series(A, n_terms, t=1):
    """The truncated series I + At + (At)^2/2! + ... + (At)^(n-1)/(n-1)!, symbolically (book eq. eq-expm-series).

    The symbolic twin of :func:`rigidbody.expm_series`; ``n_terms`` counts the terms kept, and the
    entries are expanded polynomials in the entries of A and in t (multiplied as polynomials, in
    sympy's sparse polynomial rings, when the entries of A t are polynomials).

    >>> a, t = sp.symbols("a t")
    >>> expm_series(sp.Matrix([[a]]), 3, t)
    Matrix([[a**2*t**2/2 + a*t + 1]])
    >>> expm_series(sp.Matrix([[0, 1], [0, 0]]), 0)
    Traceback (most recent call last):
    ...
    ValueError: n_terms must be a whole number >= 1; got 0
    """
    A = sp.Matrix(A)
    if not A.is_square:
        raise ValueError(f"A must be square; got shape {A.shape}")
    if isinstance(n_terms, bool) or not isinstance(n_terms, int) or n_terms < 1:
        raise ValueError(f"n_terms must be a whole number >= 1; got {n_terms!r}")
    At = DomainMatrix.from_Matrix(A * t)
    if At.domain.is_PolynomialRing and At.domain.dom in (sp.ZZ, sp.QQ):
        domain = sp.QQ[At.domain.symbols]  # rational coefficients: room for the 1/k
    else:  # numbers, or entries beyond polynomials (sqrt 2, floats): plain sympy arithmetic, expanded at the end
        domain = sp.QQ if At.domain in (sp.ZZ, sp.QQ) else sp.EXRAW
    At = At.convert_to(domain)
    term = total = DomainMatrix.eye(A.rows, domain)
    for k in range(1, n_terms):
        term = term * At * domain.convert(sp.Rational(1, k))
        total = total + term
    return total.to_Matrix().applyfunc(sp.expand) if domain == sp.EXRAW else total.to_Matrix()

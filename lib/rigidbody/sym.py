"""Symbolic twins of the numeric operations, on sympy matrices, for the chapters' derivations.

Book equations: eq-skew ([x] y = x × y), eq-unit-cube ([w]^3 = -[w] when |w| = 1),
eq-expm-series (the truncated series), eq-rodrigues. The checks that use them are in
:mod:`rigidbody.checks`; the notation table that reads the book's TeX into them is
:mod:`rigidbody.notation`.
"""

import sympy as sp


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


def reduce_unit(expr, w):
    """Reduce a polynomial expression (or matrix) in w1, w2, w3 modulo w1^2 + w2^2 + w3^2 - 1.

    Uses polynomial division (sympy.reduced), so w3^4 and higher powers are handled too;
    other symbols (theta, sin(theta), ...) are treated as coefficients.

    >>> w = vector("w")
    >>> reduce_unit(w[0]**2 + w[1]**2 + w[2]**2, w)
    1
    >>> sp.expand(reduce_unit(w[2]**4, w))
    w1**4 + 2*w1**2*w2**2 - 2*w1**2 + w2**4 - 2*w2**2 + 1
    """
    gens = tuple(sp.Matrix(w))
    constraint = sum(g**2 for g in gens) - 1
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: reduce_unit(e, gens))
    expanded = sp.expand(expr)
    if expanded == 0:
        return sp.Integer(0)
    _, remainder = sp.reduced(expanded, [constraint], *reversed(gens))
    return remainder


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
    entries are expanded polynomials in the entries of A and in t.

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
    term = sp.eye(A.rows)
    total = term
    for k in range(1, n_terms):
        term = (term * A * t / k).applyfunc(sp.expand)
        total = total + term
    return total


def reduce_trig(expr, angles):
    """Normal form of a polynomial in sin and cos of independent ``angles``, modulo sin^2 + cos^2 = 1.

    Multiple angles are expanded first (sin(2a) -> 2 sin(a) cos(a)); then sin(a), cos(a) become
    variables s, c and the polynomial is divided by s^2 + c^2 - 1 for each angle (these divisors
    form a Groebner basis, so the remainder is unique). An expression that vanishes identically
    therefore reduces to exactly 0, much faster than trigsimp or simplify. Works on matrices too.

    >>> a, b = sp.symbols("a b")
    >>> reduce_trig(sp.sin(a)**4 + 2*sp.sin(a)**2*sp.cos(a)**2 + sp.cos(a)**4, [a])
    1
    >>> reduce_trig(rotation_zyx(a, b, 0).T * rotation_zyx(a, b, 0) - sp.eye(3), [a, b])
    Matrix([
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0]])
    >>> reduce_trig(sp.tan(a), [a])
    Traceback (most recent call last):
    ...
    ValueError: reduce_trig needs a polynomial in sin and cos of [a]; got tan(a)
    """
    angles = list(angles)
    pairs = [(sp.Dummy(f"s_{angle}"), sp.Dummy(f"c_{angle}")) for angle in angles]
    forward = {}
    for angle, (s, c) in zip(angles, pairs, strict=False):
        forward[sp.sin(angle)], forward[sp.cos(angle)] = s, c
    back = {variable: function for function, variable in forward.items()}
    generators = [g for pair in pairs for g in pair]
    identities = [s**2 + c**2 - 1 for s, c in pairs]

    def reduce_one(entry):
        polynomial = sp.expand(sp.expand(sp.expand_trig(entry)).xreplace(forward))
        if polynomial == 0:
            return sp.Integer(0)
        leftover = [f for f in polynomial.atoms(sp.Function) if f.has(*angles)]
        if leftover or not polynomial.is_polynomial(*generators):
            raise ValueError(f"reduce_trig needs a polynomial in sin and cos of {angles}; got {entry}")
        _, remainder = sp.reduced(polynomial, identities, *generators)
        return sp.expand(remainder).xreplace(back)

    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(reduce_one)
    return reduce_one(sp.sympify(expr))

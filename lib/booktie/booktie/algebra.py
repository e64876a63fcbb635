"""The reductions a comparison needs: normal forms modulo |w| = 1 and sin^2 + cos^2 = 1, and truncated series.

An identity that holds reduces to exactly 0 here, without sympy's ``simplify`` (which may not
decide it, and is slow on the expressions a book's checks build).
"""

import sympy as sp


def reduce_unit(expr, w):
    """Reduce a polynomial expression (or matrix) in w1, w2, w3 modulo w1^2 + w2^2 + w3^2 - 1.

    Uses polynomial division (sympy.reduced), so w3^4 and higher powers are handled too;
    other symbols (theta, sin(theta), ...) are treated as coefficients.

    >>> w = sp.Matrix(sp.symbols("w1:4"))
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


def reduce_trig(expr, angles):
    """Normal form of a polynomial in sin and cos of independent ``angles``, modulo sin^2 + cos^2 = 1.

    Multiple angles are expanded first (sin(2a) -> 2 sin(a) cos(a)); then sin(a), cos(a) become
    variables s, c and the polynomial is divided by s^2 + c^2 - 1 for each angle (these divisors
    form a Groebner basis, so the remainder is unique). An expression that vanishes identically
    therefore reduces to exactly 0, much faster than trigsimp or simplify. Works on matrices too.

    >>> a, b = sp.symbols("a b")
    >>> reduce_trig(sp.sin(a)**4 + 2*sp.sin(a)**2*sp.cos(a)**2 + sp.cos(a)**4, [a])
    1
    >>> reduce_trig(sp.cos(a + b) - (sp.cos(a) * sp.cos(b) - sp.sin(a) * sp.sin(b)), [a, b])
    0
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


# --- series: truncated as they are built -----------------------------------------------------------------------------------

def truncate(expr, var, order):
    """The Taylor polynomial of ``expr`` in ``var`` up to ``var**order`` (entries of a Matrix too).

    sin, cos, exp, sinh and cosh of arguments that vanish at ``var = 0`` are replaced by their
    Taylor polynomials first (fast and exact); anything else goes through ``sympy.series``.

    >>> t = sp.Symbol("t")
    >>> truncate(sp.cos(t) + t**5, t, 4)
    t**4/24 - t**2/2 + 1
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: truncate(e, var, order))
    expr = sp.expand(expr)
    if not expr.is_polynomial(var):
        expr = sp.expand(expr.xreplace({f: _taylor_polynomial(f, var, order) for f in expr.atoms(*_TAYLOR)
                                        if f.has(var) and f.args[0].is_polynomial(var) and f.args[0].subs(var, 0) == 0}))
    if expr.is_polynomial(var):
        return sp.Add(*[m for m in sp.Add.make_args(expr) if degree(m, var) <= order])
    return sp.expand(sp.series(expr, var, 0, order + 1).removeO())


_TAYLOR = (sp.sin, sp.cos, sp.exp, sp.sinh, sp.cosh)


def degree(monomial, var):
    """The degree in ``var`` of one term of an expanded polynomial: the sum of the powers of ``var``
    among its factors (sympy.degree builds a Poly for it, a hundred times slower), or sympy.degree
    when ``var`` sits inside some other factor.

    >>> t, a = sp.symbols("t a")
    >>> degree(3 * a * t**2, t), degree(a, t), degree(t * (a + t) ** 2, t)
    (2, 0, 3)
    """
    degree = 0
    for factor in sp.Mul.make_args(monomial):
        base, exponent = factor.as_base_exp()
        if base == var and exponent.is_Integer:
            degree += int(exponent)
        elif factor.has(var):
            return sp.degree(monomial, var)
    return degree


def _taylor_polynomial(f, var, order):
    """f(u) as its Taylor polynomial in u up to u**order (u = f's argument, vanishing at var = 0)."""
    u = f.args[0]
    coefficients = {
        sp.sin: lambda k: 0 if k % 2 == 0 else sp.Integer(-1) ** (k // 2) / sp.factorial(k),
        sp.cos: lambda k: 0 if k % 2 else sp.Integer(-1) ** (k // 2) / sp.factorial(k),
        sp.exp: lambda k: 1 / sp.factorial(k),
        sp.sinh: lambda k: 0 if k % 2 == 0 else 1 / sp.factorial(k),
        sp.cosh: lambda k: 0 if k % 2 else 1 / sp.factorial(k),
    }[f.func]
    return sp.Add(*[coefficients(k) * u**k for k in range(order + 1)])

"""The reductions a comparison needs: normal forms modulo |w| = 1 and sin^2 + cos^2 = 1, and truncated series.

An identity that holds reduces to exactly 0 here, without sympy's ``simplify`` (which may not
decide it, and is slow on the expressions a book's checks build).
"""

import sympy as sp
from sympy.polys.matrices import DomainMatrix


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


def _trig_variables(angles):
    """(pairs, forward, back) for ``angles``: a pair of variables (s, c) per angle, the map sin(a) -> s,
    cos(a) -> c, and its inverse."""
    pairs = [(sp.Dummy(f"s_{angle}"), sp.Dummy(f"c_{angle}")) for angle in angles]
    forward = {}
    for angle, (s, c) in zip(angles, pairs, strict=True):
        forward[sp.sin(angle)], forward[sp.cos(angle)] = s, c
    return pairs, forward, {variable: function for function, variable in forward.items()}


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
    pairs, forward, back = _trig_variables(angles)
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


def cancel_trig(expr, angles):
    """``expr``, a rational function of symbols and of sin and cos of ``angles``, as p/q in lowest terms,
    p and q reduced modulo sin^2 + cos^2 = 1 for each angle (the rational twin of :func:`reduce_trig`).

    The work is done in sympy's field of rational functions, sin(a) and cos(a) two of its variables,
    far faster than ``together``, ``expand`` and ``cancel`` on the expression. Works on matrices too.

    >>> a, x = sp.symbols("a x")
    >>> cancel_trig((sp.sin(a)**2 + sp.cos(a)**2) / (x * sp.sin(a)**2 + x * sp.cos(a)**2 + x), [a])
    1/(2*x)
    >>> cancel_trig(sp.sin(a)**3 / (x * sp.sin(a)), [a])  # sin^2 is written 1 - cos^2, as in reduce_trig
    (1 - cos(a)**2)/x
    """
    angles = list(angles)
    pairs, forward, back = _trig_variables(angles)
    trig_variables = [g for pair in pairs for g in pair]

    def cancel_one(entry):
        entry = sp.sympify(entry)
        if entry.has(*angles):
            entry = entry.xreplace({f: sp.expand_trig(f) for f in entry.atoms(sp.sin, sp.cos)}).xreplace(forward)
        if any(f.has(*angles) for f in entry.atoms(sp.Function)):
            raise ValueError(f"cancel_trig needs a rational function of sin and cos of {angles}; got {entry}")
        symbols = sorted(entry.free_symbols - set(trig_variables), key=sp.default_sort_key)
        field = sp.polys.fields.FracField(symbols + trig_variables, sp.QQ)
        value = field.from_expr(entry)
        circles = [field.ring(s) ** 2 + field.ring(c) ** 2 - 1 for s, c in pairs]
        numerator, denominator = value.numer.rem(circles), value.denom.rem(circles)
        return (field(numerator) / field(denominator)).as_expr().xreplace(back)

    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(cancel_one)
    return cancel_one(expr)


def inverse_trig(matrix, angles):
    """The inverse of a square matrix of rational functions of symbols and of sin and cos of ``angles``,
    computed in sympy's field of such functions (a DomainMatrix; sin(a) and cos(a) two of its variables),
    each entry then written as :func:`cancel_trig` writes it. Far faster than adj(M) / det(M) on the
    expressions.

    >>> a = sp.Symbol("a")
    >>> inverse_trig(sp.Matrix([[sp.cos(a), -sp.sin(a)], [sp.sin(a), sp.cos(a)]]), [a])
    Matrix([
    [ cos(a), sin(a)],
    [-sin(a), cos(a)]])
    """
    angles = list(angles)
    _, forward, back = _trig_variables(angles)
    matrix = sp.Matrix(matrix).applyfunc(
        lambda e: sp.sympify(e).xreplace({f: sp.expand_trig(f) for f in sp.sympify(e).atoms(sp.sin, sp.cos)}))
    inverse = DomainMatrix.from_Matrix(matrix.xreplace(forward)).to_field().inv().to_Matrix()
    return cancel_trig(inverse.xreplace(back), angles)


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
    expr = sp.sympify(expr)
    expr = expr.xreplace({f: _taylor_polynomial(f, var, order) for f in expr.atoms(*_TAYLOR)
                          if f.has(var) and f.args[0].is_polynomial(var) and f.args[0].subs(var, 0) == 0})
    polynomial = _as_polynomial(expr, var)
    if polynomial is not None:  # expanded in a sparse polynomial ring, far faster than sympy.expand
        ring, p, back = polynomial
        at = ring.gens.index(ring(var))
        return ring.from_dict({m: c for m, c in p.items() if m[at] <= order}).as_expr().xreplace(back)
    expr = sp.expand(expr)
    if expr.is_polynomial(var):
        return sp.Add(*[m for m in sp.Add.make_args(expr) if degree(m, var) <= order])
    return sp.expand(sp.series(expr, var, 0, order + 1).removeO())


_TAYLOR = (sp.sin, sp.cos, sp.exp, sp.sinh, sp.cosh)


def derivative(expr, var):
    """d expr / d var (entries of a Matrix too): in a sparse polynomial ring when ``expr`` is a polynomial
    in ``var`` (far faster than sympy.diff on a large expanded polynomial), else by sympy.diff.

    >>> t, a = sp.symbols("t a")
    >>> derivative(sp.Matrix([a * t**3 + t, sp.sin(t)]), t)
    Matrix([
    [3*a*t**2 + 1],
    [      cos(t)]])
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: derivative(e, var))
    polynomial = _as_polynomial(sp.sympify(expr), var)
    if polynomial is None:
        return sp.diff(expr, var)
    ring, p, back = polynomial
    return p.diff(ring(var)).as_expr().xreplace(back)


def lowest_degree(expr, var):
    """The lowest power of ``var`` among the terms of ``expr`` (entries of a Matrix too), a polynomial in
    ``var`` once expanded; a term that is not a polynomial in ``var`` counts as degree 0; None for 0.

    >>> t, a = sp.symbols("t a")
    >>> lowest_degree(sp.Matrix([a * t**3 + t**2, 0]), t), lowest_degree(sp.Integer(0), t)
    (2, None)
    """
    entries = list(expr) if isinstance(expr, sp.MatrixBase) else [sp.sympify(expr)]
    lowest = None
    for entry in entries:
        polynomial = _as_polynomial(entry, var)
        if polynomial is not None:
            ring, p, _ = polynomial
            at = ring.gens.index(ring(var))
            degrees = [m[at] for m in p.keys()]
        else:
            degrees = [degree(m, var) if m.is_polynomial(var) else 0 for m in sp.Add.make_args(sp.expand(entry))
                       if m != 0]
        if degrees:
            lowest = min(degrees) if lowest is None else min(lowest, *degrees)
    return lowest


def _as_polynomial(expr, var):
    """(ring, element, back): ``expr`` as a polynomial with rational coefficients in ``var``, its symbols and
    its function values free of ``var`` (each a variable of the ring, ``back`` mapping them to what they
    stand for), or None when it is not one (a sin of ``var``, a 1/var, a float)."""
    if expr.has(sp.Float):  # kept as floats, as sympy.expand keeps them
        return None
    constants = sorted((f for f in expr.atoms(sp.Function) if not f.has(var)), key=sp.default_sort_key)
    back = {sp.Dummy(): f for f in constants}
    expr = expr.xreplace({f: d for d, f in back.items()})
    symbols = sorted(expr.free_symbols | {var}, key=sp.default_sort_key)
    ring = sp.polys.rings.PolyRing(symbols, sp.QQ)
    try:
        return ring, ring.from_expr(expr), back
    except (sp.polys.polyerrors.CoercionFailed, ValueError, TypeError):
        return None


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

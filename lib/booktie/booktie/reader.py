"""What each piece of a book's TeX means, read into sympy.

:mod:`booktie.syntax` reads the *shape* of a display equation; this module says what every piece
*means*, so that a chapter's check can hold the equation as displayed to what it derived
(:mod:`booktie.tie`). :data:`TABLE` lists the notation every book reads alike (sums, products,
powers, transposes, series, the usual functions), one :class:`Entry` per piece; a book adds its
own (a bracket, an operator, named functions, rules for subscripts) with :func:`register`, each
entry carrying the :class:`Meaning` that defines it, so that the table the book prints is the
notation the checks read. :func:`read_side` evaluates one side of a display.

Symbols mean what the check binds them to (``bind={r"\\hat\\omega": w}``); a few have a meaning
of their own (``I``, ``\\pi``, ``e``), and the rules below give meaning to decorated or indexed
symbols (``\\dot R``, ``r_{ij}``, ``x_i``).

>>> import sympy as sp
>>> w = sp.Matrix(sp.symbols("w1:4"))
>>> read(r"\\hat\\omega \\times \\hat\\omega", bind={r"\\hat\\omega": w})
Matrix([
[0],
[0],
[0]])
>>> read(r"\\operatorname{tr} R - 1", bind={"R": sp.eye(3)})
2
"""

import inspect
from dataclasses import dataclass, field, fields, is_dataclass, replace
from fractions import Fraction
from functools import cache
from itertools import pairwise

import sympy as sp
from sympy.matrices.utilities import dotprodsimp

from .algebra import derivative, lowest_degree, truncate
from .syntax import (
    Factor,
    Frac,
    Group,
    Limit,
    MatrixLit,
    Name,
    Num,
    Root,
    Sum,
    Summation,
    Term,
    Word,
    name_key,
    parse_equation,
    parse_symbol,
)


@dataclass(frozen=True)
class Meaning:
    """What a piece of a book's own notation means, for the reader: its kind, its name in the TeX,
    and the callable that gives its value.

    ``kind`` is one of :data:`KINDS`: ``"function"`` (``\\operatorname{name}(args)``, called with the
    arguments), ``"operator"`` (a binary operator such as ``\\otimes``, called with both sides),
    ``"bracket"`` (``[x]``, called with x), ``"conjugate"`` (``x^*`` of a matrix, called with x),
    ``"symbol"`` (a symbol nobody bound, called with its canonical name and the Reading; None when
    it does not apply), ``"subscript"`` (a subscripted symbol nobody bound, called with the name,
    its base, the pieces of its subscript and the Reading; None when it does not apply).
    """

    kind: str
    name: str
    value: object

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"a Meaning's kind must be one of {KINDS}; got {self.kind!r}")


KINDS = ("function", "operator", "bracket", "conjugate", "symbol", "subscript")


@dataclass(frozen=True)
class Entry:
    """One piece of a book's notation: as written, what it means, how a check reads it, and (for the
    book's own notation) the :class:`Meaning` that defines it for the reader."""

    tex: str
    meaning: str
    reads_as: str
    fragment: bool = False  # TeX that is not an expression on its own (spacing, an annotation, a tail)
    defines: Meaning = None


#: The notation every book reads alike (the reader implements it). A book adds its own notation with
#: :func:`register`, and its Notation page prints both.
TABLE = (
    Entry(r"\hat\omega, \theta, R_{sb}, \omega_s, \dots", "a symbol: a letter or Greek letter, with accents, primes and a subscript",
          "what the check binds it to (bind=...); unbound symbols are an error"),
    Entry(r"x_i, \hat\omega_1", "component i of a vector x (from 1)", "x[i - 1]"),
    Entry(r"r_{ij}, r_{11}", "entry (i, j) of a matrix r", "r[i - 1, j - 1]"),
    Entry(r"r_i", "member i of a family r_1, r_2, ... (e.g. the columns of R)", "r[i - 1] of a bound list"),
    Entry(r"I", "the identity matrix", "sympy.eye(3), or the size given by dim="),
    Entry(r"\pi, e", "the numbers", "sympy.pi, sympy.E"),
    Entry(r"0.866", "a decimal, as printed", "the exact rational 866/1000"),
    Entry(r"x(t), x(0)", "a quantity bound as a function of a variable, evaluated", "its expression, the variable replaced"),
    Entry(r"\dot R, \dot{\hat x}", "the time derivative", "d/dt of the bound value (time=...), unless \\dot R itself is bound"),
    Entry(r"\frac{d}{dt}", "the derivative with respect to t of what follows in the term", "sympy.diff"),
    Entry(r"R^{\mathsf T}", "the transpose", "R.T"),
    Entry(r"R^{-1}", "the inverse (of a matrix), the reciprocal (of a number)", "R.inv(), 1/x"),
    Entry(r"R^{-\mathsf T}", "the inverse of the transpose", "R.T.inv()"),
    Entry(r"A^k, [\hat\omega]^{2m+1}", "a power (of a square matrix: a whole number)", "A**k"),
    Entry(r"a \times b", "the cross product of 3-vectors; a product if either is a number", "a.cross(b)"),
    Entry(r"a \cdot b", "the dot product of vectors; a product if either is a number", "a.dot(b)"),
    Entry(r"ab, 2\sin\theta\,[\hat\omega]", "side by side: the product (matrix product, in order)", "a * b"),
    Entry(r"\frac{a}{b}, \tfrac{a}{b}", "a divided by the number b", "a / b"),
    Entry(r"n!", "the factorial", "sympy.factorial(n)"),
    Entry(r"\sqrt{x}, \|v\|, |x|", "the square root, the length of a vector, the absolute value", "sympy.sqrt, sqrt(v.v), Abs"),
    Entry(r"\sin\theta, \cos 2t, \sin^2\frac{\theta}{2}", "a function of what follows (a number and one factor, or a parenthesis)",
          "sympy.sin(...), ...; a power written on the function applies to its value"),
    Entry(r"e^{x}, e^{A}", "the exponential: of a number; of a matrix, its series (eq-expm-series)",
          "sympy.exp(x); for a matrix, I + A + A^2/2! + ... up to the order given by series="),
    Entry(r"\operatorname{tr} R, \det R", "the trace and the determinant", "R.trace(), R.det()"),
    Entry(r"\operatorname{diag}(a, b, \dots)", "the diagonal matrix", "sympy.diag(a, b, ...)"),
    Entry(r"\operatorname{atan2}(y, x)", "the angle of the point (x, y)", "sympy.atan2(y, x)"),
    Entry(r"\begin{bmatrix} a & b \\ c & d \end{bmatrix}", "a matrix; its cells may be numbers or column vectors",
          "sympy.Matrix, cells side by side"),
    Entry(r"(a, b, c)", "a column vector", "sympy.Matrix([a, b, c])"),
    Entry(r"\sum_{k=0}^{n} a_k", "the sum over k of the rest of the term", "sum over k of a_k"),
    Entry(r"\sum_{k=0}^{\infty}, \cdots", "an infinite series: its terms up to the order given by series=; a sum that ends in "
          r"\cdots continues with the same step between powers, and the sign before \cdots continues the signs shown",
          "the series truncated, compared up to that order", fragment=True),
    Entry(r"a_1, \dots, a_n", "a list written by its first and last member", "a_1, a_2, ..., a_n for the bound n"),
    Entry(r"O(s^3)", "terms of order 3 and higher in s", "both sides compared up to s^2"),
    Entry(r"a = b = c", "a chain of equalities: every side equal to what the check derived", "each side compared"),
    Entry(r"x = y, \qquad z = w", "several relations in one display, in order", "one derived value each"),
    Entry(r"i = 1, 2, 3", "the relations before it hold for each value of the index", "each value compared"),
    Entry(r"\qquad (\hat\omega \text{ in } \{s\}), \;\in SO(3)", "an annotation for the reader", "not compared", fragment=True),
    Entry(r"\,, \;, \quad, \left(, \Big(", "spacing and sizing", "ignored", fragment=True),
)


class NotationError(ValueError):
    """The TeX uses notation that cannot be read with the given bindings; it says what."""


class Vocabulary:
    """A book's own notation, by kind (see :class:`Meaning`): what :func:`register` has added.

    >>> v = Vocabulary()
    >>> v.add(Entry(r"a \\star b", "a demo", "a + b", defines=Meaning("operator", r"\\star", lambda a, b: a + b)))
    >>> v.operators[r"\\star"](1, 2)
    3
    """

    def __init__(self):
        self.table, self.functions, self.operators, self.symbols, self.subscripts = [], {}, {}, [], []
        self.bracket = self.conjugate = None

    def add(self, entry):
        self.table.append(entry)
        meaning = entry.defines
        if meaning is None:
            return
        if meaning.kind == "function":
            self.functions[meaning.name] = meaning.value
        elif meaning.kind == "operator":
            self.operators[meaning.name] = meaning.value
        elif meaning.kind in ("bracket", "conjugate"):
            setattr(self, meaning.kind, meaning.value)
        else:
            (self.symbols if meaning.kind == "symbol" else self.subscripts).append(meaning.value)


#: The notation the book has registered (:func:`register`): every Reading reads with it.
VOCABULARY = Vocabulary()


def register(entries):
    """Add a book's own notation (:class:`Entry` rows, most with a :class:`Meaning`) to :data:`VOCABULARY`.

    A book registers once, when its notation module is imported; registering the same rows again
    changes nothing.
    """
    for entry in entries:
        if entry not in VOCABULARY.table:
            VOCABULARY.add(entry)


@dataclass(frozen=True)
class Fn:
    """A quantity bound as a function of one variable, so that ``x(t)`` and ``x(0)`` can be read."""

    expr: object
    var: object

    def at(self, value):
        return self.expr if value == self.var else self.expr.subs(self.var, value)


class Order:
    """How far a side is known when it holds a truncated series: up to ``value``-th powers (None: exactly)."""

    __slots__ = ("value",)

    def __init__(self):
        self.value = None

    def at_most(self, order):
        self.value = order if self.value is None else min(self.value, order)


@dataclass
class Reading:
    """What the TeX of one display is read with: the bindings and the check's settings.

    ``bind`` maps TeX names (``r"\\hat\\omega"``, ``"R_{sb}"``) to sympy values, :class:`Fn`,
    or lists (a family ``r_i``). ``time`` is the variable of ``\\dot{}``; ``series = (var, N)``
    says how far to expand matrix exponentials and infinite sums; ``dim`` is the size of ``I``;
    ``index`` holds the values of index letters (``i``, ``k``, ``m``) while they run.
    """

    bind: dict = field(default_factory=dict)
    time: object = None
    series: tuple = None
    dim: int = 3
    index: dict = field(default_factory=dict)
    truncation: Order = field(default_factory=Order)

    def __post_init__(self):
        self.bind = {canonical(k): v for k, v in self.bind.items()}

    def truncate_at(self, order):
        self.truncation.at_most(order)

    def with_index(self, letter, value):
        return replace(self, index={**self.index, letter: value})


@cache
def canonical(name):
    """The key of a TeX name as bindings spell it: ``canonical(r"\\hat x_s") == r"\\hat{x}_{s}"``.

    >>> canonical(r"\\hat\\omega"), canonical("R_{sb}")
    ('\\\\hat{\\\\omega}', 'R_{sb}')
    """
    return parse_symbol(name).key


def read(tex, **settings):
    """The sympy value of a piece of TeX (one side, no relation), read with ``Reading(**settings)``.

    >>> read(r"\\frac{(at)^2}{2!}", bind={"a": sp.Symbol("a"), "t": sp.Symbol("t")})
    a**2*t**2/2
    """
    equation = parse_equation(tex)
    if len(equation.relations) != 1 or len(equation.relations[0].sides) != 1:
        raise NotationError(f"read() takes one expression, not a relation: {tex!r}")
    return read_side(equation.relations[0].sides[0], Reading(**settings))


def read_side(side, reading):
    """The value of one side of a relation: a sympy expression or Matrix (1x1 matrices become scalars)."""
    return _scalar_if_1x1(_sum(side, reading))


# --- values ---------------------------------------------------------------------------------

def _is_matrix(v):
    return isinstance(v, sp.MatrixBase)


def _is_vector(v):
    return _is_matrix(v) and v.cols == 1


def _scalar_if_1x1(v):
    return v[0, 0] if _is_matrix(v) and v.shape == (1, 1) else v


def shape(v):
    """A value's shape as an error message says it: 'a 3x1 matrix', 'a number'."""
    return f"a {v.rows}x{v.cols} matrix" if _is_matrix(v) else "a number"


def _add(a, b):
    if _is_matrix(a) and _is_matrix(b):
        if a.shape != b.shape:
            raise NotationError(f"cannot add {shape(a)} and {shape(b)}")
        return a + b
    if _is_matrix(a) or _is_matrix(b):
        matrix, number = (a, b) if _is_matrix(a) else (b, a)
        if number == 0:
            return matrix
        raise NotationError(f"cannot add {shape(matrix)} and a number ({number})")
    return a + b


def _multiply(a, b):
    if _is_matrix(a) and _is_matrix(b):
        if a.cols != b.rows:
            raise NotationError(f"cannot multiply {shape(a)} by {shape(b)} (side by side means the matrix product)")
        return _scalar_if_1x1(a * b)
    return a * b


def _cross_or_dot(op, a, b):
    if op not in (r"\times", r"\cdot"):
        if op not in VOCABULARY.operators:
            raise NotationError(f"the book's notation does not define the operator {op}")
        return VOCABULARY.operators[op](a, b)
    if not (_is_matrix(a) and _is_matrix(b)):
        return _multiply(a, b)
    if op == r"\times":
        if a.shape != (3, 1) or b.shape != (3, 1):
            raise NotationError(f"\\times of {shape(a)} and {shape(b)}: the cross product needs two 3-vectors")
        return a.cross(b)
    if not (_is_vector(a) and _is_vector(b) and a.rows == b.rows):
        raise NotationError(f"\\cdot of {shape(a)} and {shape(b)}: the dot product needs two vectors of one length")
    return a.dot(b)


# --- sums, terms and factors ----------------------------------------------------------------

def _is_dots(term):
    return (isinstance(term, Term) and len(term.parts) == 1 and isinstance(term.parts[0], Factor)
            and isinstance(term.parts[0].atom, Word) and term.parts[0].atom.kind == "dots" and not term.parts[0].posts)


def _sum(node, rd):
    total, degrees, continued = 0, [], False
    for position, (sign, term) in enumerate(node.terms):
        if _is_dots(term):
            if position != len(node.terms) - 1:
                raise NotationError(r"\cdots must end a sum")
            _check_continuation([s for s, _ in node.terms[:-1]], sign)
            continued = True
            continue
        value = _term(term, rd)
        if sign == "-":
            value = -value
        if rd.series:
            degrees.append(lowest_degree(value, rd.series[0]))
        total = _add(total, value)
    if continued:
        if not rd.series:
            raise NotationError(r"a sum that ends in \cdots is a series: the check must say series=(variable, order)")
        known = sorted({d for d in degrees if d is not None})
        if not known:
            raise NotationError(r"a sum that ends in \cdots has no power of the series variable to continue")
        step = min(b - a for a, b in pairwise(known)) if len(known) >= 2 else 1
        rd.truncate_at(known[-1] + step - 1)
    return total


def _check_continuation(signs, dots_sign):
    r"""The sign before \cdots continues the pattern of the signs shown: the same sign when all terms
    have one sign, the other sign when they alternate (sin: theta - theta^3/3! + theta^5/5! - ...)."""
    if len(signs) < 2:
        return
    if len(set(signs)) == 1:
        expected = signs[0]
    elif all(a != b for a, b in pairwise(signs)):
        expected = "-" if signs[-1] == "+" else "+"
    else:
        return
    if dots_sign != expected:
        raise NotationError(f"the sign before \\cdots ({dots_sign}) breaks the pattern of the terms shown "
                            f"({' '.join(signs)}): it should be {expected}")


def _term(term, rd):
    parts = list(term.parts)
    if not parts or isinstance(parts[0], str):
        raise NotationError(f"a term starts with {parts[0] if parts else 'nothing'}")
    value, pos = _product(parts, 0, rd)
    while pos < len(parts):
        op = parts[pos]
        if pos + 1 >= len(parts) or isinstance(parts[pos + 1], str):
            raise NotationError(f"{op} needs something on its right")
        right, pos = _product(parts, pos + 1, rd)
        value = _cross_or_dot(op, value, right)
    return value


def _product(parts, pos, rd):
    """The product of the factors from ``pos`` up to the next \\times/\\cdot; (value, next pos).

    Operators take their operand from what follows: a function its argument, a sum or a
    derivative the rest of the term, a bound function its parenthesis.
    """
    value = 1
    while pos < len(parts) and not isinstance(parts[pos], str):
        factor = parts[pos]
        atom = factor.atom
        if isinstance(atom, Summation):
            return _multiply(value, _summation(atom, factor, parts[pos + 1:], rd)), len(parts)
        if isinstance(atom, Frac) and _derivative_variable(atom, rd) is not None:
            return _multiply(value, _derivative(atom, factor, parts[pos + 1:], rd)), len(parts)
        if isinstance(atom, Limit):
            raise NotationError("a limit cannot be read into sympy here: declare the equation untied, with a reason")
        if isinstance(atom, Word) and atom.kind == "function":
            result, pos = _function(atom, factor, parts, pos, rd)
        elif _applies_to_next(atom, parts, pos, rd):
            result = _apply(atom, factor, parts[pos + 1], rd)
            pos += 2
        else:
            result = _factor(factor, rd)
            pos += 1
        value = _multiply(value, result)
    return value, pos


def _applies_to_next(atom, parts, pos, rd):
    """A bound function x followed by ``(...)`` (``x(t)``), or ``O(...)``."""
    if not (isinstance(atom, Name) and pos + 1 < len(parts) and isinstance(parts[pos + 1], Factor)):
        return False
    following = parts[pos + 1].atom
    if not (isinstance(following, Group) and following.kind == "paren"):
        return False
    if atom.key == "O" and "O" not in rd.bind:
        return True
    try:
        return isinstance(_lookup_name(atom, rd), Fn)
    except NotationError:
        return False


def _apply(atom, factor, argument_factor, rd):
    (argument,) = _arguments(argument_factor.atom, rd, count=1, what=atom.key)
    if atom.key == "O":
        return _order_term(argument, rd)
    value = _lookup_name(atom, rd).at(argument)
    return _posts(_posts(value, factor.posts, rd), argument_factor.posts, rd)


def _order_term(argument, rd):
    if not rd.series:
        raise NotationError("O(...) needs series=(variable, order) in the check")
    var = rd.series[0]
    power = sp.degree(argument, var) if argument.is_polynomial(var) else None
    if not power or argument != var**power:
        raise NotationError(f"O(...) must hold a power of the series variable {var}; got {argument}")
    rd.truncate_at(power - 1)
    return 0


def _arguments(group, rd, count=None, what="a function"):
    """The values in a parenthesis of arguments, a list written with \\dots expanded."""
    items = list(group.items)
    values = []
    for k, item in enumerate(items):
        if _is_dots_item(item):
            if k == 0 or k == len(items) - 1:
                raise NotationError(r"\dots in a list must stand between its first and last member")
            values.pop()
            values.extend(_expand_pattern(items[k - 1], items[k + 1], rd))
            items[k + 1] = None
            continue
        if item is None:
            continue
        values.append(read_side(item, rd))
    if count is not None and len(values) != count:
        raise NotationError(f"{what} takes {count} argument(s); got {len(values)}")
    return values


def _is_dots_item(item):
    return isinstance(item, Sum) and len(item.terms) == 1 and item.terms[0][0] == "+" and _is_dots(item.terms[0][1])


def _expand_pattern(first, last, rd):
    """a_1, ..., a_n: the members for each whole number from the first's index to the last's."""
    differences = list(_differences(first, last))
    if len(differences) != 1:
        raise NotationError(r"the members around \dots must differ in one place only (their index)")
    (a, b), = differences
    start = _integer(a, rd)
    stop = _integer(b, rd)
    members = []
    for k in range(start, stop + 1):
        members.append(read_side(_substitute(first, a, Num(a.start, a.end, Fraction(k), str(k))), rd))
    return members


def _differences(x, y):
    if type(x) is not type(y):
        yield (x, y)
        return
    if isinstance(x, (Num, Name)) and x != _relocated(y, x):
        if isinstance(x, Name) and x.base == y.base and x.accents == y.accents and x.subscript is not None:
            yield from _differences(x.subscript, y.subscript)
            return
        yield (x, y)
        return
    if isinstance(x, tuple):
        if len(x) != len(y):
            yield (x, y)
            return
        for a, b in zip(x, y, strict=True):
            yield from _differences(a, b)
        return
    if is_dataclass(x):
        for f in fields(x):
            if f.name not in ("start", "end"):
                yield from _differences(getattr(x, f.name), getattr(y, f.name))
        return
    if x != y:
        yield (x, y)


def _relocated(node, like):
    """``node`` with the position of ``like``, so that equal pieces at different places compare equal."""
    return replace(node, start=like.start, end=like.end) if is_dataclass(node) else node


def _substitute(node, old, new):
    if node is old:
        return new
    if isinstance(node, tuple):
        return tuple(_substitute(n, old, new) for n in node)
    if is_dataclass(node) and not isinstance(node, type):
        changes = {f.name: _substitute(getattr(node, f.name), old, new) for f in fields(node) if f.name not in ("start", "end")}
        return replace(node, **changes)
    return node


def _integer(node, rd):
    value = read_side(_as_sum(node), rd) if not isinstance(node, Sum) else read_side(node, rd)
    if not (isinstance(value, (int, sp.Integer)) or getattr(value, "is_Integer", False)):
        raise NotationError(f"an index must be a whole number; got {value}")
    return int(value)


def _as_sum(atom):
    term = Term(atom.start, atom.end, (Factor(atom.start, atom.end, atom),))
    return Sum(atom.start, atom.end, (("+", term),))


# --- operators that take the rest of the term -----------------------------------------------

def _rest(parts, rd):
    if not parts or isinstance(parts[0], str):
        raise NotationError("an operator (a sum or a derivative) needs something to act on")
    return _term(Term(0, 0, tuple(parts)), rd)


def _summation(op, factor, rest, rd):
    if factor.posts:
        raise NotationError(r"\sum cannot carry a script after its limits")
    lower = _integer(op.lower, rd)
    upper_value = read_side(op.upper, rd) if not _is_infinity(op.upper) else sp.oo
    if upper_value == sp.oo:
        if not rd.series:
            raise NotationError("an infinite sum needs series=(variable, order) in the check")
        upper = rd.series[1]
        rd.truncate_at(rd.series[1])
    else:
        upper = _integer(op.upper, rd)
    total = 0
    for k in range(lower, upper + 1):
        total = _add(total, _rest(rest, rd.with_index(op.index, k)))
    return total


def _is_infinity(node):
    return (isinstance(node, Sum) and len(node.terms) == 1 and len(node.terms[0][1].parts) == 1
            and isinstance(node.terms[0][1].parts[0].atom, Word) and node.terms[0][1].parts[0].atom.kind == "infinity")


def _derivative_variable(frac, rd):
    """The variable of ``\\frac{d}{dt}`` (a Symbol), or None if the fraction is not a derivative."""
    def names(node):
        if isinstance(node, Sum) and len(node.terms) == 1 and node.terms[0][0] == "+":
            parts = node.terms[0][1].parts
            if all(isinstance(p, Factor) and isinstance(p.atom, Name) and not p.posts for p in parts):
                return [p.atom.key for p in parts]
        return None
    top, bottom = names(frac.numerator), names(frac.denominator)
    if top == ["d"] and bottom and len(bottom) == 2 and bottom[0] == "d" and "d" not in rd.bind:
        return bottom[1]
    return None


def _derivative(frac, factor, rest, rd):
    var = _lookup_name(parse_symbol(_derivative_variable(frac, rd)), rd)
    if not isinstance(var, sp.Symbol):
        raise NotationError(f"d/d{_derivative_variable(frac, rd)}: the variable must be bound to a sympy Symbol")
    inner = replace(rd, truncation=Order())
    value = _rest(rest, inner)
    if inner.truncation.value is not None:
        rd.truncate_at(inner.truncation.value - 1)
    return _posts(derivative(value, var), factor.posts, rd)


# --- functions --------------------------------------------------------------------------------

_SCALAR_FUNCTIONS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log, "ln": sp.log,
                     "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "arctan": sp.atan, "arcsin": sp.asin,
                     "arccos": sp.acos}


def _matrix_function(name, args):
    if name in VOCABULARY.functions:
        function = VOCABULARY.functions[name]
        try:
            inspect.signature(function).bind(*args)
        except TypeError as exc:
            raise NotationError(f"\\operatorname{{{name}}} got {len(args)} argument(s): {exc}") from None
        return function(*args)
    if name not in ("diag", "atan2", "tr", "det", *_SCALAR_FUNCTIONS):
        raise NotationError(f"the book's notation does not define the function {name!r}")
    if name == "diag":
        return sp.diag(*args)
    if name == "atan2":
        y, x = _exactly(args, 2, "atan2")
        return sp.atan2(y, x)
    (arg,) = _exactly(args, 1, name)
    if name in ("tr", "det"):
        if not (_is_matrix(arg) and arg.rows == arg.cols):
            raise NotationError(f"\\operatorname{{{name}}} needs a square matrix; got {shape(arg)}")
        return arg.trace() if name == "tr" else _determinant(arg)
    if _is_matrix(arg):
        raise NotationError(f"\\{name} of {shape(arg)}: write e^{{...}} for the matrix exponential")
    return _SCALAR_FUNCTIONS[name](arg)


def _exactly(args, n, name):
    if len(args) != n:
        raise NotationError(f"{name} takes {n} argument(s); got {len(args)}")
    return args


def _function(atom, factor, parts, pos, rd):
    """A function and its argument: a parenthesis, or a number and one factor (``\\sin 2t``), or one factor."""
    nxt = parts[pos + 1] if pos + 1 < len(parts) else None
    if not isinstance(nxt, Factor):
        raise NotationError(f"\\{atom.text} needs an argument")
    if isinstance(nxt.atom, Group) and nxt.atom.kind == "paren":
        args = _arguments(nxt.atom, rd)
        value = _posts(_matrix_function(atom.text, args), nxt.posts, rd)
        pos += 2
    else:
        args_value = _factor(nxt, rd)
        pos += 2
        if isinstance(nxt.atom, Num) and not nxt.posts and pos < len(parts) and isinstance(parts[pos], Factor) \
                and not (isinstance(parts[pos].atom, Word) and parts[pos].atom.kind == "function"):
            args_value = _multiply(args_value, _factor(parts[pos], rd))
            pos += 1
        value = _matrix_function(atom.text, [args_value])
    return _posts(value, factor.posts, rd), pos


# --- factors and atoms ------------------------------------------------------------------------

def _factor(factor, rd):
    atom = factor.atom
    posts = factor.posts
    if isinstance(atom, Name) and atom.key == "e" and "e" not in rd.bind and posts and posts[0].kind == "sup":
        return _posts(_exponential(read_side(posts[0].body, rd), rd), posts[1:], rd)
    return _posts(_atom(atom, rd), posts, rd)


def _posts(value, posts, rd):
    for post in posts:
        if post.kind == "sup":
            value = _power(value, post.body, rd)
        elif post.kind == "factorial":
            if _is_matrix(value):
                raise NotationError("the factorial of a matrix")
            value = sp.factorial(value)
        elif post.kind == "sub":
            raise NotationError("a subscript on something that is not a symbol")
        else:
            raise NotationError("a prime on something that is not a symbol")
    return value


def _transpose_marks(body):
    """'T' for ^{\\mathsf T}, '-T' for ^{-\\mathsf T}, None otherwise."""
    if len(body.terms) != 1:
        return None
    sign, term = body.terms[0]
    if len(term.parts) == 1 and isinstance(term.parts[0], Factor) and not term.parts[0].posts:
        atom = term.parts[0].atom
        if isinstance(atom, Word) and atom.kind == "transpose":
            return "T" if sign == "+" else "-T"
    return None


def _conjugate(value):
    """x^*: of a number, its complex conjugate; of a matrix, what the book's notation says."""
    if not _is_matrix(value):
        return sp.conjugate(value)
    if VOCABULARY.conjugate is None:
        raise NotationError(f"the book's notation does not define ^* of {shape(value)}")
    return VOCABULARY.conjugate(value)


def _is_conjugate_mark(body):
    """True for the script of ^*."""
    parts = body.terms[0][1].parts if len(body.terms) == 1 and body.terms[0][0] == "+" else ()
    return (len(parts) == 1 and isinstance(parts[0], Factor) and isinstance(parts[0].atom, Word)
            and parts[0].atom.kind == "conjugate")


def _power(value, body, rd):
    if _is_conjugate_mark(body):
        return _conjugate(value)
    marks = _transpose_marks(body)
    if marks:
        if not _is_matrix(value):
            return value if marks == "T" else 1 / value
        return value.T if marks == "T" else value.T.inv()
    exponent = read_side(body, rd)
    if _is_matrix(exponent):
        raise NotationError("an exponent must be a number")
    if _is_matrix(value):
        if value.rows != value.cols:
            raise NotationError(f"a power of {shape(value)}")
        if exponent == -1:
            return _inverse(value, rd)
        if not (getattr(exponent, "is_Integer", False) and exponent >= 0):
            raise NotationError(f"a power of a matrix must be a whole number; got {exponent}")
        return value ** int(exponent)
    return value ** exponent


def _inverse(matrix, rd):
    """The inverse; a series (a truncated matrix exponential) is inverted as a series."""
    if rd.series and rd.truncation.value is not None:
        var, order = rd.series[0], rd.truncation.value
        at_zero = matrix.subs(var, 0)
        if at_zero.det() != 0:
            first = at_zero.inv()
            step = -first * (matrix - at_zero)
            term, total = sp.eye(matrix.rows), sp.eye(matrix.rows)
            for _ in range(order):  # truncated as it is built: the powers above the order are never needed
                term = truncate(term * step, var, order)
                total += term
            return truncate(total * first, var, order)
    if matrix.rows > 3:
        return matrix.inv()
    cofactors, det = _cofactors_and_determinant(matrix)
    return sp.Matrix(matrix.rows, matrix.rows, lambda i, j: sp.cancel(cofactors[j][i] / det))  # adj(M) / det M


def _determinant(matrix):
    """det by cofactor expansion for small matrices (fast on big symbolic entries), else sympy's default."""
    return _cofactors_and_determinant(matrix)[1] if matrix.rows <= 3 else matrix.det()


def _cofactors_and_determinant(matrix):
    """The cofactors C_ij of a matrix of at most 3 rows, and det M = sum_j m_1j C_1j, each cancelled
    to one fraction, with sympy's simplification of every product (dotprodsimp) off: it made the
    inverse of chapter 6's rational Jacobians twenty times slower."""
    n = matrix.rows
    with dotprodsimp(False):
        cofactors = [[(-1) ** (i + j) * sp.cancel(matrix.minor_submatrix(i, j).det(method="laplace")) for j in range(n)]
                     for i in range(n)]
        return cofactors, sp.cancel(sum(matrix[0, j] * cofactors[0][j] for j in range(n)))


def _exponential(exponent, rd):
    if not _is_matrix(exponent):
        return sp.exp(exponent)
    if exponent.rows != exponent.cols:
        raise NotationError(f"e to the power of {shape(exponent)}")
    if rd.series:
        var, order = rd.series
        if exponent.subs(var, 0) != sp.zeros(*exponent.shape):
            raise NotationError(f"e^{{X}} expanded in {var}: X must vanish at {var} = 0 (scale it by {var} in the binding)")
        term, total = sp.eye(exponent.rows), sp.eye(exponent.rows)
        for k in range(1, order + 1):
            term = (term * exponent / k).applyfunc(lambda e: truncate(e, var, order))
            total += term
        rd.truncate_at(order)
        return total
    if exponent.free_symbols <= ({rd.time} - {None}):
        return exponent.exp()
    raise NotationError("e^{X} of a symbolic matrix needs series=(variable, order) in the check")


def _atom(atom, rd):
    if isinstance(atom, Num):
        return sp.Rational(atom.value.numerator, atom.value.denominator)
    if isinstance(atom, Name):
        return _name(atom, rd)
    if isinstance(atom, Group):
        return _group(atom, rd)
    if isinstance(atom, Frac):
        numerator, denominator = read_side(atom.numerator, rd), read_side(atom.denominator, rd)
        if _is_matrix(denominator):
            raise NotationError(f"a fraction with {shape(denominator)} below the line")
        return numerator / denominator
    if isinstance(atom, Root):
        return sp.sqrt(read_side(atom.radicand, rd))
    if isinstance(atom, MatrixLit):
        return _matrix(atom, rd)
    if isinstance(atom, Word):
        raise NotationError(f"{atom.text} cannot stand here")
    raise NotationError(f"cannot read {type(atom).__name__} here")


def _group(group, rd):
    if group.kind == "paren":
        values = _arguments(group, rd)
        if len(values) == 1:
            return values[0]
        if any(_is_matrix(v) for v in values):
            raise NotationError("a tuple (a, b, c) must hold numbers")
        return sp.Matrix(values)
    (inner,) = group.items
    value = read_side(inner, rd)
    if group.kind == "bracket":
        if VOCABULARY.bracket is None:
            raise NotationError("the book's notation does not define [x]")
        return VOCABULARY.bracket(value)
    if group.kind == "norm":
        if not _is_vector(value):
            raise NotationError(f"\\|x\\| needs a vector; got {shape(value)}")
        return sp.sqrt(value.dot(value))
    return sp.Abs(value)


def _matrix(node, rd):
    rows = [[_scalar_if_1x1(read_side(cell, rd)) for cell in row] for row in node.rows]
    if all(not _is_matrix(cell) for row in rows for cell in row):
        if len({len(row) for row in rows}) != 1:
            raise NotationError("the rows of a matrix have different lengths")
        return sp.Matrix(rows)
    try:
        return sp.Matrix.vstack(*[sp.Matrix.hstack(*[c if _is_matrix(c) else sp.Matrix([[c]]) for c in row]) for row in rows])
    except (sp.ShapeError, ValueError) as exc:
        raise NotationError(f"the cells of a matrix do not fit together: {exc}") from None


# --- symbols ----------------------------------------------------------------------------------

def _name(name, rd):
    value = _lookup_name(name, rd)
    if isinstance(value, Fn):
        return value.expr
    if isinstance(value, (list, tuple, range)):
        raise NotationError(f"{name.key} is a family (a list): give its index, e.g. {name.key}_i")
    return value


def _lookup_name(name, rd):
    key = name.key
    if key in rd.bind:
        return rd.bind[key]
    if not name.accents and name.subscript is None and name.primes == 0:
        if key in rd.index:
            return sp.Integer(rd.index[key])
        builtins = {"I": lambda: sp.eye(rd.dim), r"\pi": lambda: sp.pi, "e": lambda: sp.E}
        if key in builtins:
            return builtins[key]()
    for rule in VOCABULARY.symbols:
        found = rule(key, rd)
        if found is not None:
            return found
    if name.subscript is not None:
        found = _indexed(name, rd)
        if found is not None:
            return found
    if name.accents and name.accents[0] == r"\dot":
        inner = replace(name, accents=name.accents[1:])
        return _time_derivative(_lookup_name(inner, rd), name, rd)
    raise NotationError(f"the symbol {key} is not bound: bind it in the check (bind={{r'{key}': ...}})")


def _time_derivative(value, name, rd):
    if isinstance(value, Fn):
        return Fn(derivative(value.expr, value.var), value.var)
    if rd.time is None:
        raise NotationError(f"{name.key}: \\dot needs time=... in the check (or bind {name.key} itself)")
    if isinstance(value, (list, tuple)):
        return [derivative(v, rd.time) for v in value]
    return derivative(value, rd.time)


def _subscript_parts(subscript):
    """The pieces of a subscript: ['s', "b'"] for _{sb'}, ['1', '1'] for _{11}, ['i'] for _i."""
    if not (isinstance(subscript, Sum) and len(subscript.terms) == 1 and subscript.terms[0][0] == "+"):
        return None
    pieces = []
    for part in subscript.terms[0][1].parts:
        if not isinstance(part, Factor):
            return None
        atom = part.atom
        primes = "'" * sum(p.kind == "prime" for p in part.posts)
        if len(primes) != len(part.posts):
            return None
        if isinstance(atom, Num):
            if not atom.text.isdigit():
                return None
            pieces.extend(atom.text[:-1])
            pieces.append(atom.text[-1] + primes)
        elif isinstance(atom, Name) and atom.subscript is None:
            pieces.append(name_key(atom) + primes)
        else:
            return None
    return pieces


def _indexed(name, rd):
    """A subscript read as the book's notation says (``subscript`` meanings), or as an index."""
    base = replace(name, subscript=None)
    pieces = _subscript_parts(name.subscript)
    if pieces is None:
        return None
    for rule in VOCABULARY.subscripts:
        found = rule(name, base, pieces, rd)
        if found is not None:
            return found
    try:
        container = _lookup_name(base, rd)
    except NotationError:
        return None
    indices = _all_indices(pieces, rd)
    if indices is None:
        return None
    if isinstance(container, (list, tuple)) and len(indices) == 1:
        return _member(container, indices[0], name)
    if _is_matrix(container):
        if container.cols == 1 and len(indices) == 1:
            return _member(list(container), indices[0], name)
        if len(indices) == 2:
            i, j = indices
            if not (1 <= i <= container.rows and 1 <= j <= container.cols):
                raise NotationError(f"{name.key}: index ({i}, {j}) is outside {shape(container)}")
            return container[i - 1, j - 1]
    return None


def lookup(name, reading):
    """The value of a symbol (a :class:`booktie.syntax.Name`, or its TeX) as ``reading`` reads it."""
    return _lookup_name(parse_symbol(name) if isinstance(name, str) else name, reading)


def indices(pieces, reading):
    """The whole numbers a subscript's pieces stand for (digits, running or bound indices), or None."""
    return _all_indices(pieces, reading)


def _all_indices(pieces, rd):
    indices = []
    for piece in pieces:
        if piece.isdigit():
            indices.append(int(piece))
        elif piece in rd.index:
            indices.append(rd.index[piece])
        elif piece in rd.bind and getattr(rd.bind[piece], "is_Integer", False):
            indices.append(int(rd.bind[piece]))
        else:
            return None
    return indices


def _member(values, i, name):
    if not 1 <= i <= len(values):
        raise NotationError(f"{name.key}: index {i} is outside 1..{len(values)}")
    return values[i - 1]


__all__ = ["KINDS", "TABLE", "VOCABULARY", "Entry", "Fn", "Meaning", "NotationError", "Order", "Reading", "Vocabulary",
           "canonical", "indices", "lookup", "read", "read_side", "register", "shape"]

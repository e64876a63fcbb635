"""Tying a displayed equation to its check: the TeX as the reader sees it, shown equal to what was derived.

A chapter derives something in a code cell and calls :func:`tie` with the equation's label:

    tie("eq-skew-square", square_by_cross_products, bind={r"\\hat\\omega": w}, unit=w)

The TeX of ``eq-skew-square`` is read from the chapter (the book's source), parsed
(:mod:`booktie.syntax`) and evaluated with the book's notation (:mod:`booktie.reader` and the vocabulary the book registers), and
*every side* of every relation in the display is shown equal, symbolically, to the derived value
given for that relation (one value per relation, in the order displayed). A typo in the TeX (a
sign, a coefficient, an index, ``\\sin`` for ``\\cos``, a dropped transpose) makes the tie fail
with the label, the displayed TeX, both expressions and the entry that differs.

What a tie needs to know travels with it: ``bind`` (TeX symbols to sympy objects), the
assumptions (``unit``: vectors of length 1; ``trig``: angles, reduced modulo sin^2 + cos^2 = 1),
``time`` (the variable of ``\\dot``), ``series`` (how far to expand series), ``decimals`` (a
display of rounded numbers). The tie is recorded in the notebook's output (:mod:`booktie.records`),
so that the book build and the tests can tie the displayed TeX again without running the chapter
(:mod:`booktie.sphinx`, the mutation test).

An equation that cannot be tied (a set, a limit, an inequality) is declared with
``untied="reason"`` in its check call (see :mod:`booktie.checks`).
"""

import random
from dataclasses import dataclass, field

import sympy as sp

from . import algebra
from .errors import TieError
from .reader import Fn, NotationError, Reading, read_side
from .syntax import TexError, parse_equation

#: Digits of the numeric probes that reject a wrong side quickly. The probes are evaluated by mpmath,
#: software arithmetic that gives the same digits on every machine (no float64, BLAS or libm), at
#: random points drawn by Python's own generator; so the thresholds on them below (1e-15 for a probe
#: to count as nonzero, 1e-18 relative in the mutation screen, 1e-25 in a domain) are not float64
#: error bounds: an expression that vanishes evaluates to about 1e-30 of its scale, far below each.
PROBE_DIGITS = 30
#: How many random points of a declared domain settle a side that sympy cannot (to 25 digits).
DOMAIN_PROBES = 16
#: How many random points of exact rational coordinates settle a side (:meth:`Tie.vanishes_exactly`), and how
#: many values each coordinate is drawn from. A difference that is not identically 0, a rational function
#: whose numerator has degree D at most, vanishes at one such point with probability at most D / EXACT_GRID
#: (the Schwartz-Zippel lemma); at three independent points, for D = 100, below 3e-16.
EXACT_POINTS = 3
EXACT_GRID = 2**24


# --- the comparison ---------------------------------------------------------------------------

def _as_matrix(value):
    return value if isinstance(value, sp.MatrixBase) else sp.Matrix([[value]])


def _aligned(value, derived):
    """Both as matrices; a scalar 0 on one side stands for the zero matrix of the other's shape."""
    a, b = _as_matrix(value), _as_matrix(derived)
    if b.shape == (1, 1) and b[0, 0] == 0 and a.shape != (1, 1):
        b = sp.zeros(*a.shape)
    if a.shape == (1, 1) and a[0, 0] == 0 and b.shape != (1, 1):
        a = sp.zeros(*b.shape)
    return a, b


@dataclass
class Tie:
    """What a displayed equation is held to: the derived values and how to read and compare.

    ``derived``: one value per relation of the display (a list of values, one per index value, for a
    relation that holds for each value of an index). The other fields are :func:`tie`'s keywords.
    """

    label: str
    derived: list
    bind: dict = field(default_factory=dict)
    unit: list = field(default_factory=list)
    trig: list = field(default_factory=list)
    time: object = None
    series: tuple = None
    derived_series: bool = False
    dim: int = 3
    decimals: int = None
    domain: dict = field(default_factory=dict)
    numeric_sides: int = 0
    exact_sides: int = 0
    _settled: set = field(default_factory=set, repr=False, compare=False)
    _numeric_cache: dict = field(default_factory=dict, repr=False, compare=False)

    # -- reading the TeX

    def instances(self, equation):
        """(relation index, Chain, index values, derived value) for every relation and index value."""
        ranges = dict(equation.ranges)
        ranges.update({k: tuple(v) for k, v in self.bind.items() if isinstance(v, range)})
        if len(self.derived) != len(equation.relations):
            raise TieError(f"{self.label}: the display has {len(equation.relations)} relation(s) but the check gave "
                           f"{len(self.derived)} derived value(s) (one per relation, in the order displayed)")
        letters = sorted(ranges)
        combos = [{}]
        for letter in letters:
            combos = [{**c, letter: v} for c in combos for v in ranges[letter]]
        for k, (chain, derived) in enumerate(zip(equation.relations, self.derived, strict=True)):
            bad = [r for r in chain.relations if r != "="]
            if bad:
                raise TieError(f"{self.label}: relation {k + 1} uses {bad[0]}, and only equalities can be tied")
            if letters and isinstance(derived, (list, tuple)):
                if len(derived) != len(combos):
                    raise TieError(f"{self.label}: relation {k + 1} holds for {len(combos)} index values but the check "
                                   f"gave {len(derived)} derived values")
                for combo, value in zip(combos, derived, strict=True):
                    yield k, chain, combo, value
            else:
                for combo in combos:
                    yield k, chain, combo, derived

    def reading(self, index):
        bind = {key: value for key, value in self.bind.items() if not isinstance(value, range)}
        return Reading(bind=bind, time=self.time, series=self.series, dim=self.dim, index=dict(index))

    def side_value(self, side, index):
        """(value, order): a side read with the bindings, and how far it is known (None: exactly)."""
        rd = self.reading(index)
        value = read_side(side, rd)
        order = rd.truncation.value
        if self.derived_series:
            order = self.series[1] if order is None else min(order, self.series[1])
        return value, order

    # -- comparing

    def difference(self, value, derived, order):
        """(entry, residue) of the first entry where value and derived differ, or None if they agree."""
        a, b = _aligned(value, derived)
        if a.shape != b.shape:
            return (None, f"the displayed side is {a.rows}x{a.cols}, the derived value {b.rows}x{b.cols}")
        for i in range(a.rows):
            for j in range(a.cols):
                residue = self.residue(a[i, j] - b[i, j], order)
                if residue != 0:
                    return ((i, j), residue)
        return None

    def residue(self, expr, order):
        """0 if ``expr`` vanishes under the tie's assumptions (up to ``order`` in the series), else what is left.

        First, exact rational arithmetic at random points (:meth:`vanishes_exactly`): 0 at each, and
        ``expr`` is 0. Failing that, a numeric probe at a random point that meets the assumptions:
        where it is not 0 the expressions differ, and the reduction is skipped. Otherwise the numerator
        is brought to normal form (modulo sin^2 + cos^2 = 1 and |w|^2 = 1 where declared) and must be
        exactly 0.
        """
        if self.decimals is not None:  # half a unit of the last decimal shown, and slack far above 30-digit rounding
            value = complex(sp.N(expr, PROBE_DIGITS))
            return 0 if abs(value) <= 0.5 * 10.0 ** (-self.decimals) + 1e-12 else sp.Float(abs(value), 4)
        if order is not None:
            expr = algebra.truncate(expr, self.series[0], order)
        if expr == 0:
            return 0
        if self.vanishes_exactly(expr):
            self._settled.add("exact")
            return 0
        probe = self.probe(expr)
        if probe is not None and abs(probe) > 1e-15:
            if sp.count_ops(expr) <= 300:
                return self.reduced(expr)
            return sp.Float(abs(probe), 6)
        reduced = self.reduced(expr)
        if reduced == 0:
            return 0
        if sp.count_ops(reduced) <= 2000 and sp.simplify(reduced) == 0:
            return 0
        if self.domain and self.vanishes_in_domain(expr):
            self._settled.add("domain")
            return 0
        return reduced

    def reduced(self, expr):
        """The numerator of ``expr`` in normal form: modulo sin^2 + cos^2 = 1 and |w|^2 = 1 where declared."""
        expr = sp.expand(expr)
        has_denominator = any(p.exp.is_negative and p.base.free_symbols for p in expr.atoms(sp.Pow))
        numerator = sp.expand(sp.numer(sp.together(expr))) if has_denominator else expr
        if self.trig:
            try:
                numerator = algebra.reduce_trig(numerator, self.trig)
            except ValueError:
                pass
        for w in self.unit:
            try:
                numerator = algebra.reduce_unit(numerator, w)
            except (sp.PolynomialError, sp.GeneratorsNeeded, ValueError):
                pass
        return sp.expand(numerator)

    def vanishes_exactly(self, expr, points=EXACT_POINTS):
        """Whether ``expr`` is exactly 0, in rational arithmetic, at ``points`` random points that meet the
        assumptions: each unit vector on its sphere and (cos a, sin a) on the circle for each symbol a in
        the argument of a sin or cos (which holds for every a, declared in ``trig`` or not), by their
        rational parametrizations; a symbol with a domain inside it; every other symbol, and
        every other function value or derivative (``sin`` of an undeclared angle, ``f(t)``, ``f'(t)``,
        ``sqrt(x)``), an independent rational. Treating those as independent asks more of ``expr``, so a
        0 at every point shows that ``expr`` vanishes identically, except with the probability that
        :data:`EXACT_POINTS` bounds. False when some point gives anything but an exact 0 (this decides
        nothing: the reduction comes next).

        >>> a, b = sp.symbols("a b")
        >>> Tie("demo", [], trig=[a]).vanishes_exactly(sp.sin(2 * a) - 2 * sp.sin(a) * sp.cos(a) + sp.cos(a)**2 + sp.sin(a)**2 - 1)
        True
        >>> Tie("demo", [], trig=[a]).vanishes_exactly(sp.sin(a)**2 + sp.cos(a)**2 - 1 + b / (b + 1) - 1 + 1 / (b + 1))
        True
        >>> Tie("demo", []).vanishes_exactly(sp.sin(a)**2 + sp.cos(a)**2 - 1 + sp.sin(b / 2))  # sin(b/2): a variable
        False
        """
        angles = sorted({a for f in expr.atoms(sp.sin, sp.cos) for a in f.args[0].free_symbols}, key=sp.default_sort_key)
        if angles:
            expr = expr.xreplace({f: sp.expand_trig(f) for f in expr.atoms(sp.sin, sp.cos) if f.has(*angles)})
        for seed in range(1, points + 1):
            rng = random.Random(seed)
            point = {}
            for w in self.unit:
                if expr.has(*w):
                    point.update(zip(w, _on_sphere(len(w), rng), strict=True))
            for angle in angles:
                t = _rational(rng, -1, 1)
                point[sp.cos(angle)], point[sp.sin(angle)] = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
            value = expr.xreplace(point)
            free = [f for f in value.atoms(sp.Function, sp.Derivative, sp.Integral, sp.Subs)
                    if not isinstance(f, sp.Integral)] + [p for p in value.atoms(sp.Pow) if not p.exp.is_Integer]
            value = value.xreplace({f: _rational(rng, 0.3, 1.3) for f in sorted(free, key=sp.default_sort_key)})
            if value.has(sp.Integral):
                return False
            symbols = sorted(value.free_symbols, key=sp.default_sort_key)
            value = value.xreplace({s: (_rational(rng, *self.domain[s]) if s in self.domain else _rational(rng, 0.3, 1.3))
                                    for s in symbols})
            if value != 0:
                return False
        return True

    def vanishes_in_domain(self, expr, points=DOMAIN_PROBES):
        """Whether ``expr`` is 0 to 25 digits at random points of the declared domain (for what sympy
        cannot settle, such as atan2(sin t, cos t) = t on [0, pi]); used only when ``domain`` is given."""
        for seed in range(points):
            value = self.probe(expr, seed=seed + 1)
            if value is None or abs(value) > 1e-25:
                return False
        return True

    def probe(self, expr, seed=0):
        """The value of ``expr`` at a random point that meets the assumptions (None if it cannot be had)."""
        point = self.sample_point(_atoms(expr), random.Random(seed))
        try:
            value = expr.xreplace(point).doit()
            return complex(sp.N(value, PROBE_DIGITS))
        except (TypeError, ValueError, ZeroDivisionError, AttributeError):
            return None

    def sample_point(self, atoms, rng):
        """Random values for symbols and undefined functions (``atoms``); unit vectors get unit length,
        symbols with a domain a value inside it, functions of one variable a random cubic in it."""
        point = {}
        for w in self.unit:
            direction = [sp.Float(rng.uniform(-1, 1), PROBE_DIGITS) for _ in range(len(w))]
            norm = sp.sqrt(sum(x * x for x in direction)).evalf(PROBE_DIGITS + 5)
            for s, x in zip(w, direction, strict=True):
                point[s] = (x / norm).evalf(PROBE_DIGITS + 5)
        for s, (low, high) in self.domain.items():
            point[s] = sp.Float(rng.uniform(float(low), float(high)), PROBE_DIGITS)
        variable = self.time if self.time is not None else sp.Symbol("t")
        for f in sorted((a for a in atoms if isinstance(a, sp.core.function.AppliedUndef)), key=str):
            arg = f.args[0] if len(f.args) == 1 else variable
            point[f] = sum(sp.Float(rng.uniform(-1, 1), PROBE_DIGITS) * arg**k for k in range(4))
        for s in sorted((a for a in atoms if isinstance(a, sp.Symbol)), key=str):
            point.setdefault(s, sp.Float(rng.uniform(0.3, 1.3), PROBE_DIGITS))
        return point

    # -- a fast numeric screen, for the mutation test

    def at_random_point(self, seed):
        """This tie with every binding and derived value taken at one random point that meets the
        assumptions, as 30-digit numbers (the time and series variables stay symbols), and the
        values those remaining variables get afterwards."""
        keep = {v for v in (self.time, self.series[0] if self.series else None) if v is not None}
        values = [v for v in self.bind.values() if not isinstance(v, range)] + list(self.derived)
        atoms = set()
        for value in _flatten(values):
            atoms |= _atoms(value.expr if isinstance(value, Fn) else value)
        point = self.sample_point(atoms, random.Random(seed))
        later = {k: point.pop(k) for k in keep if k in point}
        for f in [f for f in point if isinstance(f, sp.core.function.AppliedUndef)]:
            if any(k in f.free_symbols for k in keep):
                continue
            later[f] = point.pop(f)
        numeric = Tie(self.label, [_at(d, point) for d in self.derived],
                      {k: (v if isinstance(v, range) else _at(v, point)) for k, v in self.bind.items()},
                      [], [], self.time, self.series, self.derived_series, self.dim, self.decimals, {})
        return numeric, later

    def differs(self, tex, seeds=(1, 2)):
        """True if ``tex``, read with this tie's bindings, is not the derived values at some random
        point (a numeric counterexample); False if it agrees at every point tried. Raises TieError
        when the TeX cannot be read at all."""
        try:
            equation = parse_equation(tex)
        except TexError as exc:
            raise TieError(f"{self.label}: {exc}") from None
        for seed in seeds:
            numeric, later = self._numeric_cache.get(seed) or self._numeric_cache.setdefault(seed, self.at_random_point(seed))
            for _, chain, index, derived in numeric.instances(equation):
                for side in chain.sides:
                    try:
                        value, order = numeric.side_value(side, index)
                    except (NotationError, TexError) as exc:
                        raise TieError(f"{self.label}: {exc}") from None
                    if numeric.numeric_difference(value, derived, order, later) is not None:
                        return True
        return False

    def numeric_difference(self, value, derived, order, later):
        a, b = _aligned(value, derived)
        if a.shape != b.shape:
            return "shape"
        tolerance = 0.5 * 10.0 ** (-self.decimals) + 1e-12 if self.decimals is not None else 1e-18
        for x, y in zip(a, b, strict=True):
            residue = x - y
            if order is not None:
                residue = algebra.truncate(residue, self.series[0], order)
            try:
                number = complex(sp.N(_at(residue, later), PROBE_DIGITS))
                scale = 1.0 + abs(complex(sp.N(_at(y, later), PROBE_DIGITS)))
            except (TypeError, ValueError, ZeroDivisionError):
                return "not a number"
            if not abs(number) <= tolerance * (scale if self.decimals is None else 1.0):
                return number
        return None

    # -- the whole display

    def check(self, tex):
        """Raise TieError unless every side of every relation of ``tex`` equals its derived value."""
        try:
            equation = parse_equation(tex)
        except TexError as exc:
            raise TieError(f"{self.label}: the displayed TeX cannot be read: {exc}\n  displayed: {tex}") from None
        sides, self.numeric_sides, self.exact_sides = 0, 0, 0
        for k, chain, index, derived in self.instances(equation):
            for s, side in enumerate(chain.sides):
                where = f"relation {k + 1}, side {s + 1}" + (f", {_index_text(index)}" if index else "")
                try:
                    value, order = self.side_value(side, index)
                except (NotationError, TexError) as exc:
                    raise TieError(f"{self.label} ({where}): {exc}\n  displayed: {tex[side.start:side.end]}") from None
                self._settled = set()
                mismatch = self.difference(value, derived, order)
                if mismatch is not None:
                    raise TieError(self.message(tex, side, where, value, derived, mismatch, order))
                sides += 1
                self.exact_sides += "exact" in self._settled
                self.numeric_sides += "domain" in self._settled
        return sides

    def message(self, tex, side, where, value, derived, mismatch, order):
        entry, residue = mismatch
        up_to = f" (compared up to {self.series[0]}^{order})" if order is not None else ""
        assumptions = []
        if self.unit:
            assumptions.append("unit vectors " + ", ".join(str(tuple(w)) for w in self.unit))
        if self.trig:
            assumptions.append("sin^2 + cos^2 = 1 for " + ", ".join(map(str, self.trig)))
        lines = [f"{self.label}: the displayed equation is not what the check derived ({where}){up_to}.",
                 f"  displayed: {tex[side.start:side.end].strip()}",
                 f"  read as:   {_short(value)}",
                 f"  derived:   {_short(derived)}"]
        if entry is None:
            lines.append(f"  {residue}")
        else:
            what = "" if not assumptions else f" (reduced with {'; '.join(assumptions)})"
            lines.append(f"  entry {entry} of displayed - derived is {_short(residue)}, not 0{what}")
        return "\n".join(lines)


def _rational(rng, low, high):
    """A rational drawn from EXACT_GRID + 1 evenly spaced values between ``low`` and ``high`` (numbers)."""
    low, high = sp.Rational(float(low)), sp.Rational(float(high))
    return low + (high - low) * sp.Rational(rng.randint(0, EXACT_GRID), EXACT_GRID)


def _on_sphere(n, rng):
    """A random point with rational coordinates on the unit sphere in R^n (inverse stereographic projection)."""
    a = [_rational(rng, -1, 1) for _ in range(n - 1)]
    square = sum(x * x for x in a)
    return [2 * x / (1 + square) for x in a] + [(1 - square) / (1 + square)]


def _atoms(expr):
    """The symbols and undefined functions in a sympy value (nothing for plain numbers)."""
    if not hasattr(expr, "free_symbols"):
        return set()
    return set(expr.free_symbols) | set(expr.atoms(sp.core.function.AppliedUndef))


def _flatten(values):
    for value in values:
        if isinstance(value, (list, tuple)):
            yield from _flatten(value)
        else:
            yield value


def _at(value, point):
    """``value`` (sympy, Fn or a list of them) with ``point`` substituted and evaluated to 30 digits."""
    if isinstance(value, (list, tuple)):
        return [_at(v, point) for v in value]
    if isinstance(value, Fn):
        return Fn(_at(value.expr, point), value.var)
    if not hasattr(value, "xreplace"):
        return value
    replaced = value.xreplace(point)
    if replaced.has(sp.Derivative):
        replaced = replaced.doit()
    return replaced.evalf(PROBE_DIGITS)


def _index_text(index):
    return ", ".join(f"{k} = {v}" for k, v in sorted(index.items()))


def _short(value, limit=400):
    text = str(value).replace("\n", " ")
    return text if len(text) <= limit else text[:limit] + " ..."



"""Executable checks of the book's equations, each named by the equation's label.

- :func:`tie` holds a display equation, *as the reader sees it*, to
  what the chapter derived: the TeX is read into sympy and every side compared.
- :func:`check_equation`, :func:`check_numeric` and :func:`check_property` check the steps of a
  derivation (a symbolic identity, a numeric agreement, a property).

Every labelled display equation of a chapter is tied, or declared untied in one of its check
calls with ``untied="why it cannot be read into sympy"`` (a set, a limit, an inequality); the
book build (:mod:`booktie.sphinx`) fails on a labelled display that is neither.
"""

import numpy as np
import sympy as sp

from .algebra import reduce_unit
from .errors import TieError
from .records import publish, record, untied_record
from .sources import find_equation
from .tie import Tie

__all__ = ["check_equation", "check_numeric", "check_property", "tie", "untied"]


def check_equation(label, lhs, rhs, unit=None, untied=None):
    """Assert lhs == rhs symbolically (scalars or matrices); on failure, name the entry that differs.

    ``unit``: a 3-vector of symbols known to have length 1; the difference is reduced modulo
    |w|^2 = 1 before simplification. ``untied``: the reason the display ``label`` cannot be tied.

    >>> x = sp.symbols("x")
    >>> check_equation("eq-demo", sp.sin(x)**2 + sp.cos(x)**2, 1)
    eq-demo: holds symbolically
    >>> check_equation("eq-demo", sp.Matrix([x, 1]), sp.Matrix([x, 2]))
    Traceback (most recent call last):
    ...
    AssertionError: eq-demo fails: entry (1, 0) of lhs - rhs is -1, not 0
    """
    lhs_m, rhs_m = _as_matrix(lhs), _as_matrix(rhs)
    if lhs_m.shape != rhs_m.shape:
        raise AssertionError(f"{label} fails: lhs has shape {lhs_m.shape}, rhs has shape {rhs_m.shape}")
    diff = lhs_m - rhs_m
    if unit is not None:
        diff = reduce_unit(diff, unit)
    for i, j in ((i, j) for i in range(diff.rows) for j in range(diff.cols)):
        simplified = sp.simplify(diff[i, j])
        if simplified != 0:
            raise AssertionError(f"{label} fails: entry ({i}, {j}) of lhs - rhs is {simplified}, not 0")
    print(f"{label}: holds symbolically")
    _declare_untied(label, untied, "symbolically")


def check_numeric(label, actual, expected, atol=1e-12, untied=None):
    """Assert two numeric arrays agree within ``atol``; on failure, say where and by how much.

    ``atol`` is an error bound, not the rounding one machine gave (tests/support/floating.py): the default,
    1e-12 (about 4500 eps), bounds the error of entries of size up to 10 computed in up to 100
    rounded operations (gamma_100 times 10 is 1.1e-13: a margin of 9); the largest error of the
    chapters' checks that use it, measured in every environment of ``make test-fp``, is 208 eps
    (J_l^{-1} up to |phi| = 6 against pytransform3d's, entries up to 20: a margin of 21). A check of
    larger, longer or ill-conditioned computations passes its own ``atol``, and a tighter one says
    beside it how it was chosen.

    >>> check_numeric("eq-demo", [1.0, 2.0], np.array([1.0, 2.0 + 1e-15]))
    eq-demo: holds numerically (atol 1e-12)
    """
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    if actual.shape != expected.shape:
        raise AssertionError(f"{label} fails: shapes differ, {actual.shape} vs {expected.shape}")
    err = np.abs(actual - expected)
    if not np.all(err <= atol):
        where = tuple(int(i) for i in np.unravel_index(np.argmax(err), err.shape))
        raise AssertionError(f"{label} fails: entry {where} differs by {err[where]:.3g} (atol {atol:g})")
    print(f"{label}: holds numerically (atol {atol:g})")
    _declare_untied(label, untied, f"numerically, atol {atol:.1g}")


def check_property(label, condition, description, untied=None):
    """Assert a property that characterises a definition, e.g. [x] y == x × y.

    >>> check_property("eq-demo", 1 + 1 == 2, "one plus one is two")
    eq-demo: one plus one is two
    """
    if not bool(condition):
        raise AssertionError(f"{label} fails: expected {description}")
    print(f"{label}: {description}")
    _declare_untied(label, untied, "as a property")


def _declare_untied(label, reason, checked):
    if reason is not None:
        untied(label, reason, checked)


def _as_matrix(value):
    return value if isinstance(value, sp.MatrixBase) else sp.Matrix([value])


# --- tying a display: the call chapters make -------------------------------------------------------------------

def _as_list(value):
    if value is None:
        return []
    if isinstance(value, sp.MatrixBase):
        return [value]
    return list(value)


def tie(label, *derived, bind=None, unit=None, trig=None, time=None, series=None, derived_series=False,
        dim=3, decimals=None, domain=None, tex=None):
    """Hold the display equation ``label``, as the book shows it, to the values the check derived.

    ``derived``: one value per relation of the display, in the order displayed; every side of
    relation k must equal the k-th value. Keywords: ``bind`` (TeX name -> sympy value, :class:`Fn`,
    list or range), ``unit`` (vector(s) of symbols of length 1), ``trig`` (angles to reduce modulo
    sin^2 + cos^2 = 1), ``time`` (the variable of ``\\dot``), ``series`` ((variable, N): expand series
    to N-th powers; ``derived_series=True`` when the derived values themselves are series known to
    that order), ``dim`` (size of I), ``decimals`` (a display of numbers rounded to that many places),
    ``domain`` ({symbol: (low, high)}: where the display holds, for a side that sympy cannot settle
    symbolically, such as an atan2; such a side is settled by 16 probes to 25 digits in the domain,
    and the record counts it). ``tex`` replaces the book's TeX (for tests; chapters leave it out).

    >>> x = sp.Symbol("x")
    >>> tie("eq-demo", 2 * x, bind={"x": x}, tex=r"x + x = 2x")
    eq-demo: the displayed equation is tied to its check (2 sides)
    >>> tie("eq-demo", 2 * x, bind={"x": x}, tex=r"x - x = 2x")
    Traceback (most recent call last):
    ...
    booktie.errors.TieError: eq-demo: the displayed equation is not what the check derived (relation 1, side 1).
      displayed: x - x
      read as:   0
      derived:   2*x
      entry (0, 0) of displayed - derived is -2*x, not 0
    """
    if derived_series and not series:
        raise TieError(f"{label}: derived_series=True needs series=(variable, order)")
    the_tie = Tie(label, list(derived), dict(bind or {}), _as_list(unit), list(trig or []), time, series,
                  derived_series, dim, decimals, dict(domain or {}))
    if tex is None:
        found = find_equation(label)
        if found is None:
            publish(record(the_tie, None), f"{label}: checked (the book's TeX is not available here, so the displayed "
                                           "equation was not read again)")
            return
        tex = found.tex
    sides = the_tie.check(tex)
    numeric = f", {the_tie.numeric_sides} of them settled numerically in the domain" if the_tie.numeric_sides else ""
    publish(record(the_tie, tex), f"{label}: the displayed equation is tied to its check ({sides} sides{numeric})")


def untied(label, reason, checked=None):
    """Declare ``label`` untied (it cannot be read into sympy: a set, a limit, an inequality), saying why,
    and, when a check stands in for the tie, how that check checks it (``checked``)."""
    if not isinstance(reason, str) or not reason.strip():
        raise TieError(f"{label}: an untied equation needs a one-line reason")
    publish(untied_record(label, reason.strip(), checked), f"{label}: not tied to its TeX ({reason.strip()})")

"""Executable checks of the book's equations, each named by the equation's label.

- :func:`tie` (from :mod:`rigidbody.ties`) holds a display equation, *as the reader sees it*, to
  what the chapter derived: the TeX is read into sympy and every side compared.
- :func:`check_equation`, :func:`check_numeric` and :func:`check_property` check the steps of a
  derivation (a symbolic identity, a numeric agreement, a property).

Every labelled display equation of a chapter is tied, or declared untied in one of its check
calls with ``untied="why it cannot be read into sympy"`` (a set, a limit, an inequality); the
coverage test (tests/test_ties.py) counts both.
"""

import numpy as np
import sympy as sp

from .sym import reduce_unit
from .ties import tie, untied

__all__ = ["check_equation", "check_numeric", "check_property", "tie"]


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
    _declare_untied(label, untied)


def check_numeric(label, actual, expected, atol=1e-12, untied=None):
    """Assert two numeric arrays agree within ``atol``; on failure, say where and by how much.

    ``atol`` is an error bound, not the rounding one machine gave (tests/floating.py): the default,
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
    _declare_untied(label, untied)


def check_property(label, condition, description, untied=None):
    """Assert a property that characterises a definition, e.g. [x] y == x × y.

    >>> check_property("eq-demo", 1 + 1 == 2, "one plus one is two")
    eq-demo: one plus one is two
    """
    if not bool(condition):
        raise AssertionError(f"{label} fails: expected {description}")
    print(f"{label}: {description}")
    _declare_untied(label, untied)


def _declare_untied(label, reason):
    if reason is not None:
        untied(label, reason)


def _as_matrix(value):
    return value if isinstance(value, sp.MatrixBase) else sp.Matrix([value])

"""Executable checks of the book's equations, each named by the equation's label.

The equation-coverage test (tests/test_equation_coverage.py) requires every labelled display
equation in a chapter to be named as the first argument of one of these calls.
"""

import numpy as np
import sympy as sp

from .sym import reduce_unit


def check_equation(label, lhs, rhs, unit=None):
    """Assert lhs == rhs symbolically (scalars or matrices); on failure, name the entry that differs.

    ``unit``: a 3-vector of symbols known to have length 1; the difference is reduced modulo
    |w|^2 = 1 before simplification.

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
    for (i, j), entry in np.ndenumerate(np.array(diff.tolist(), dtype=object)):
        simplified = sp.simplify(entry)
        if simplified != 0:
            raise AssertionError(f"{label} fails: entry ({i}, {j}) of lhs - rhs is {simplified}, not 0")
    print(f"{label}: holds symbolically")


def _as_matrix(value):
    return value if isinstance(value, sp.MatrixBase) else sp.Matrix([value])


def check_numeric(label, actual, expected, atol=1e-12):
    """Assert two numeric arrays agree within ``atol``; on failure, say where and by how much.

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


def check_property(label, condition, description):
    """Assert a property that characterises a definition, e.g. [x] y == x × y.

    >>> check_property("eq-demo", 1 + 1 == 2, "one plus one is two")
    eq-demo: one plus one is two
    """
    if not bool(condition):
        raise AssertionError(f"{label} fails: expected {description}")
    print(f"{label}: {description}")

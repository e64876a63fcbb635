"""Executable checks of the book's equations, each named by the equation's label.

The equation-coverage test (tests/test_equation_coverage.py) requires every labelled display
equation in a chapter to be named as the first argument of one of these calls. The symbolic
check_equation lives in rigidbody.sym beside the operations it checks; it is re-exported here.
"""

import numpy as np

from .sym import check_equation

__all__ = ["check_equation", "check_numeric", "check_property"]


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

"""A SymPy expression's value at a point: the one rule of the self-check, the reference answers and the
sandbox's child, so that the three cannot disagree on a branch cut.

The point's numbers are substituted for the symbols and SymPy evaluates the result (``evalf``, 15
digits): the principal branch of every function, as SymPy defines it, and nothing of the expression
is ever printed and evaluated as code. SymPy is imported when an expression is checked, never before
(the sandbox's children of other jobs must not have it).

>>> import sympy
>>> t = sympy.Symbol("t")
>>> evaluate(sympy.sqrt(t - 1), ("t",), (0.0,)), evaluate(sympy.Matrix([[t, 2 * t]]), ("t",), (0.5,))
(array(0.+1.j), array([[0.5+0.j, 1. +0.j]]))
>>> evaluate(t + sympy.Symbol("u"), ("t",), (0.0,))
Traceback (most recent call last):
    ...
TypeError: the answer uses u, which the question does not define (it defines t)
"""

import numpy as np

from .text import NAME_CHARS, SHOWN_SYMBOLS, clip


def free_symbols(value, symbols):
    """{name: symbol} of the expression's free symbols; TypeError if ``value`` is no SymPy expression or
    matrix, or uses a name that ``symbols`` (the question's) does not hold."""
    import sympy

    if not isinstance(value, (sympy.Basic, sympy.MatrixBase)):
        raise TypeError(f"the answer is a {type(value).__name__}; the question asks for a SymPy expression or Matrix in "
                        f"{', '.join(symbols)}")
    by_name = {}
    for s in value.free_symbols:
        by_name.setdefault(getattr(s, "name", str(s)), s)
    unknown = sorted(set(by_name) - set(symbols))
    if unknown:
        raise TypeError(f"the answer uses {', '.join(clip(n, NAME_CHARS) for n in unknown[:SHOWN_SYMBOLS])}, "
                        f"which the question does not define (it defines {', '.join(symbols)})")
    return by_name


def evaluate(value, symbols, point, by_name=None):
    """``value`` at ``point`` (a number per name of ``symbols``), as a complex array (see the module).

    ``by_name``: :func:`free_symbols` of ``value``, when it is evaluated at many points.
    """
    by_name = free_symbols(value, symbols) if by_name is None else by_name
    values = {by_name[n]: v for n, v in zip(symbols, point, strict=True) if n in by_name}
    return np.array(value.subs(values).evalf(), dtype=complex)

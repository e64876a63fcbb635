"""A SymPy expression's value at a point: the one rule of the self-check, the reference answers and the
sandbox's child, so that the three cannot disagree on a branch cut.

The point's numbers are substituted for the symbols and SymPy evaluates the result (``evalf``, 15
digits): the principal branch of every function, as SymPy defines it, and nothing of the expression
is ever printed and evaluated as code. Only a closed form is an answer (:func:`closed_form_problem`):
a function SymPy does not define can carry numeric code (``implemented_function``), and an
unevaluated integral or derivative is computed numerically, so neither is a derivation. SymPy is imported when an expression is checked, never before
(the sandbox's children of other jobs must not have it).

>>> import sympy
>>> t = sympy.Symbol("t")
>>> evaluate(sympy.sqrt(t - 1), ("t",), (0.0,)), evaluate(sympy.Matrix([[t, 2 * t]]), ("t",), (0.5,))
(array(0.+1.j), array([[0.5+0.j, 1. +0.j]]))
>>> evaluate(t + sympy.Symbol("u"), ("t",), (0.0,))
Traceback (most recent call last):
    ...
TypeError: the answer uses u, which the question does not define (it defines t)
>>> evaluate(sympy.Function("f")(t), ("t",), (0.0,))  # doctest: +ELLIPSIS
Traceback (most recent call last):
    ...
TypeError: the answer is not a closed form: it holds f(t), a function that SymPy does not define; ...
"""

import sys

import numpy as np

from .text import NAME_CHARS, SHOWN_SYMBOLS, clip

#: SymPy's objects that stand for a computation it has not done; evaluated at a point, they are done
#: numerically, so an answer that holds one is no closed form.
UNEVALUATED = ("Integral", "Derivative", "Sum", "Product", "Limit", "Subs", "Lambda")


def closed_form_problem(value):
    """Why the SymPy expression or matrix ``value`` is not a closed form, or None if it is: each of its nodes
    is an object of a class that SymPy itself defines (not a subclass made elsewhere), no function that SymPy
    does not define (``Function("f")``, ``implemented_function``) and none of :data:`UNEVALUATED`.

    >>> import sympy
    >>> t = sympy.Symbol("t")
    >>> closed_form_problem(sympy.Matrix([sympy.sin(2 * t), sympy.atan2(t, 1)])) is None
    True
    >>> closed_form_problem(sympy.Integral(sympy.cos(t), (t, 0, 1)))
    'it holds an unevaluated Integral'
    """
    import sympy
    from sympy.core.function import AppliedUndef

    unevaluated = tuple(getattr(sympy, name) for name in UNEVALUATED)
    for entry in (value if isinstance(value, sympy.MatrixBase) else [value]):
        for node in sympy.preorder_traversal(entry):
            kind = type(node)
            if isinstance(node, AppliedUndef):
                return f"it holds {clip(str(node), NAME_CHARS)}, a function that SymPy does not define"
            if isinstance(node, unevaluated):
                return f"it holds an unevaluated {kind.__name__}"
            module = getattr(kind, "__module__", None) or ""
            if not module.startswith("sympy.") or getattr(sys.modules.get(module), kind.__name__, None) is not kind:
                return f"it holds an object of type {clip(kind.__name__, NAME_CHARS)}, which is not one of SymPy's own"
    return None


def free_symbols(value, symbols):
    """{name: symbol} of the expression's free symbols; TypeError if ``value`` is no SymPy expression or
    matrix, is not a closed form (:func:`closed_form_problem`), or uses a name that ``symbols`` (the
    question's) does not hold."""
    import sympy

    if not isinstance(value, (sympy.Basic, sympy.MatrixBase)):
        raise TypeError(f"the answer is a {type(value).__name__}; the question asks for a SymPy expression or Matrix in "
                        f"{', '.join(symbols)}")
    problem = closed_form_problem(value)
    if problem:
        raise TypeError(f"the answer is not a closed form: {problem}; a derivation's answer is built from SymPy's "
                        "own functions")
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

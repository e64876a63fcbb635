"""Reference answers: the solution master's own code, run in the grader's process (trusted).

The master's code cells are taken exactly as a submission's are (imports, functions, constants;
see :mod:`grading.sandbox.shared.extract`) and executed once per exercise; each case's expected value is the
master's answer on the case's inputs. Nothing is hard-coded. The master's source of each function
is also what replaces a submission's earlier answers when a later question is graded
(:func:`reference_sources`: no cascade of one mistake through later questions).
"""

import builtins
import functools
import sys

import numpy as np

from .files import read_notebook
from .paths import master_path
from .sandbox.shared.arguments import as_argument
from .sandbox.shared.expressions import evaluate
from .sandbox.shared.extract import extract
from .sandbox.shared.notebook import code_cells
from .sandbox.shared.packages import SUBMISSION
from .spec import load_spec


@functools.cache
def master_program(exercise):
    path = master_path(exercise)
    nb, error = read_notebook(path)
    if error:
        raise RuntimeError(f"the solution master {path} cannot be read: {error}")
    return extract(code_cells(nb))


@functools.cache
def master_namespace(exercise):
    """The namespace of the master's code for ``exercise`` (functions and constants by name)."""
    namespace = {"__name__": "__master__", "__builtins__": builtins}
    for st in master_program(exercise).statements:
        exec(compile("\n" * (st.lineno - 1) + st.source, f"{master_path(exercise).name} {st.filename}", "exec"), namespace)
    return namespace


def answer(namespace, question, case):
    """What the master gives for one case: a float array, (index, letter) for a choice, None for an error."""
    obj = namespace[question.name]
    if question.kind == "choices":
        return (case.args[0], str(obj)[case.args[0]])
    if question.kind == "expression":  # by the submissions' rule (grading.sandbox.shared.expressions)
        value = evaluate(obj, question.symbols, case.args[0])
        if np.any(value.imag != 0):
            raise ValueError(f"{question.id} {case.name}: the master's expression is not real there")
        return value.real
    if question.kind == "value":
        return np.asarray(obj, dtype=float)
    try:
        value = obj(*[as_argument(a) for a in case.args])
    except Exception as exc:
        if case.raises and type(exc).__name__ == case.raises:
            return None
        raise
    if case.raises:
        raise AssertionError(f"{question.id} {case.name}: the master returned a value, the case says {case.raises}")
    return np.asarray(value, dtype=float)


def mistake_answers(namespace, question, case, expected):
    """[(name, what the mistake gives)] for one case (None where a mistake does not apply)."""
    if expected is None or question.kind == "choices":
        return []
    args = tuple(as_argument(a) for a in case.args)
    found = []
    for mistake in question.all_mistakes():
        try:
            alternative = mistake.answer(expected, args, namespace)
        except Exception:  # a mistake that cannot be made for these arguments
            alternative = None
        found.append((mistake.name, None if alternative is None else np.asarray(alternative, dtype=float)))
    return found


@functools.cache
def expected_answers(exercise):
    """{question id: [expected answer per case]} for every case of the exercise's spec."""
    spec = load_spec(exercise)
    namespace = master_namespace(exercise)
    return {q.id: [answer(namespace, q, c) for c in q.all_cases()] for q in spec.questions}


@functools.cache
def expected_mistakes(exercise):
    """{question id: [[(mistake, its answer)] per case]}: what the common mistakes give, for naming them."""
    spec, namespace, expected = load_spec(exercise), master_namespace(exercise), expected_answers(exercise)
    return {q.id: [mistake_answers(namespace, q, c, e) for c, e in zip(q.all_cases(), expected[q.id], strict=True)]
            for q in spec.questions}


def reference_statements(program, name, answers):
    """The statements of the master ``program`` that function ``name`` needs, checked for a function's child.

    Each name they read must be bound by one of them (or be a builtin), they may import only what
    submitted code may, and none may come from a cell that binds one of ``answers`` (the expression,
    value and choice questions: their solutions never reach a child). RuntimeError otherwise: the
    grader's error, which fails the grading loudly instead of costing a submission its question.

    >>> program = extract(["import numpy as np\\nimport sympy as sp", "t = sp.Symbol('t')\\nanswer = t",
    ...                    "def f(t):\\n    return np.sin(t)"])
    >>> [st.source for st in reference_statements(program, "f", {"answer"})]
    ['import numpy as np', 'def f(t):\\n    return np.sin(t)']
    >>> reference_statements(extract(["def g():\\n    return h()"]), "g", set())
    Traceback (most recent call last):
    RuntimeError: the master's g, a reference for later questions, reads h, which no statement it keeps binds
    """
    statements = program.needed_by(name)
    bound = {n for st in statements for n in st.names}
    wrong = []
    if unbound := sorted(frozenset().union(*(st.uses for st in statements)) - bound - set(dir(builtins))):
        wrong.append(f"reads {', '.join(unbound)}, which no statement it keeps binds")
    if banned := sorted({m for st in statements for m in st.modules if m.partition(".")[0] not in SUBMISSION
                         and m.partition(".")[0] not in sys.stdlib_module_names}):
        wrong.append(f"imports {', '.join(banned)}, which a function's child cannot")
    answer_cells = {st.filename for st in program.statements if answers.intersection(st.names)}
    if leaked := sorted({st.filename for st in statements} & answer_cells):
        wrong.append(f"takes statements of {', '.join(leaked)}, which holds an answer")
    if name not in bound:
        wrong.append("is not defined")
    if wrong:
        raise RuntimeError(f"the master's {name}, a reference for later questions, {'; '.join(wrong)}")
    return statements


@functools.cache
def reference_sources(exercise, name):
    """The master's statements that define function ``name`` (with what it needs), as [(source, filename, line)]."""
    answers = {q.name for q in load_spec(exercise).questions if q.kind != "function"}
    statements = reference_statements(master_program(exercise), name, answers)
    return tuple((st.source, f"<reference {name}>", st.lineno) for st in statements)

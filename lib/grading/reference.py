"""Reference answers: the solution master's own code, run in the grader's process (trusted).

The master's code cells are taken exactly as a submission's are (imports, functions, constants;
see :mod:`grading.extract`) and executed once per exercise; each case's expected value is the
master's function applied to the case's inputs. Nothing is hard-coded.
"""

import builtins
import functools

import numpy as np

from .arguments import as_argument
from .extract import extract
from .notebook import code_cells, read_notebook
from .paths import master_path
from .spec import load_spec


@functools.cache
def master_namespace(exercise):
    """The namespace of the master's code for ``exercise`` (functions and constants by name)."""
    path = master_path(exercise)
    nb, error = read_notebook(path)
    if error:
        raise RuntimeError(f"the solution master {path} cannot be read: {error}")
    program = extract(code_cells(nb))
    namespace = {"__name__": "__master__", "__builtins__": builtins}
    for st in program.statements:
        exec(compile("\n" * (st.lineno - 1) + st.source, f"{path.name} {st.filename}", "exec"), namespace)
    return namespace


def answer(namespace, question, case):
    """What the master gives for one case, as a float array."""
    obj = namespace[question.name]
    value = obj(*[as_argument(a) for a in case.args]) if question.kind == "function" else obj
    return np.asarray(value, dtype=float)


@functools.cache
def expected_answers(exercise):
    """{question id: [expected array per case]} for every case of the exercise's spec."""
    spec = load_spec(exercise)
    namespace = master_namespace(exercise)
    return {q.id: [answer(namespace, q, c) for c in q.all_cases()] for q in spec.questions}

"""Which code a question's child gets: the global names each statement reads (by Python's scopes), the
statements a target needs, and the master's references that stand in for earlier questions' functions."""

import ast

import pytest

from grading.grader import references_for
from grading.reference import reference_sources, reference_statements
from grading.sandbox.outside import Inspection
from grading.sandbox.shared.extract import extract, free_names
from grading.spec import exercise_ids, load_spec

#: Code, and the global names it reads.
SCOPES = {
    "parameters, defaults and annotations": ("def f(a, /, b, *c, d=e, **g) -> h:\n    return a, b, c, d, g",
                                             {"e", "h"}),
    "locals of every kind": ("def f(x):\n    y = x\n    for i in y: pass\n    with k() as w: pass\n"
                             "    try:\n        pass\n    except E as err:\n        pass\n"
                             "    import math\n    from os import path\n    def inner(): pass\n    class Local: pass\n"
                             "    return y, i, w, err, math, path, inner, Local", {"k", "E"}),
    "comprehensions and their walrus": ("def f(a):\n    return [i * j for i in a for j in range(n) if (end := i)], end",
                                        {"range", "n"}),
    "a comprehension at the top level": ("y = [z for z in w if z > t]", {"w", "t"}),
    "nested functions and nonlocal": ("def f(a):\n    b = 1\n    def g():\n        nonlocal b\n        b += a\n"
                                      "        return c\n    return g", {"c"}),
    "a lambda": ("f = lambda a, b=c: a + b + d", {"c", "d"}),
    "the module's names used": ("def f(phi):\n    return np.eye(3) + skew(phi) * K", {"np", "skew", "K"}),
    "a name assigned after its use is local": ("def f():\n    y = theta\n    theta = 1\n    return y", set()),
    "a global statement": ("def f():\n    global n, m\n    n = n + 1\n    m = 2", {"n"}),
    "decorators are read where the function is defined": ("@cache(size)\ndef f():\n    pass", {"cache", "size"}),
    "a class body reads its names from the module until it binds them": (
        "class C(B):\n    x = x\n    y = 1\n    z = y\n    def m(self):\n        return y", {"B", "x", "y"}),
    "a class in a function reads the function's names": ("def f(a):\n    class C:\n        b = a\n    return C",
                                                         set()),
    "code that cannot compile reads nothing (it fails when it runs)": ("def f():\n    x = 1\n    global x", set()),
}


@pytest.mark.parametrize("code, names", SCOPES.values(), ids=SCOPES)
def test_free_names_are_those_that_python_looks_up_in_the_module(code, names):
    assert free_names(code) == free_names(code, ast.parse(code).body[0]) == names


@pytest.mark.parametrize("code", ["x = y + z[k]", "x = (w := 3) + w", "x: T = v", "a, *b = c", "x = f(*a, **k) if z else q"])
def test_code_without_a_scope_of_its_own_is_read_from_its_tree_as_symtable_reads_it(code):
    assert free_names(code, ast.parse(code).body[0]) == free_names(code)


def test_a_local_named_like_a_module_constant_does_not_take_it_along():
    """ex06's left_jacobian has locals theta and W, which the master's SymPy cell also binds at the top level."""
    program = extract(["import numpy as np\nimport sympy as sp", "def skew(x):\n    return np.array(x)",
                       "def left_jacobian(phi):\n    theta = np.linalg.norm(phi)\n    W = skew(phi)\n"
                       "    return theta * W",
                       "theta = sp.symbols('theta')\nW = sp.Matrix([theta])\ndet_J_l = W.det()"])
    assert [s.names for s in program.needed_by("left_jacobian")] == [("np",), ("skew",), ("left_jacobian",)]
    assert program.reads("left_jacobian") == {"np", "skew"}


def test_reads_stop_at_replaced_names():
    program = extract(["def a():\n    return b()", "def b():\n    return c()", "def c():\n    return d"])
    assert program.reads("a") == {"b", "c", "d"} and program.reads("a", {"b"}) == {"b"}


def test_a_reference_that_a_function_s_child_cannot_bind_is_the_grader_s_error():
    program = extract(["import numpy as np\nimport sympy as sp", "t = sp.Symbol('t')\nanswer = sp.sin(t)",
                       "def uses_t():\n    return t", "def imports_sympy(x):\n    return sp.sin(x)",
                       "def reads_nothing_defined():\n    return missing", "def fine(t):\n    return np.sin(t)"])
    with pytest.raises(RuntimeError, match=r"uses_t, .* takes statements of <cell 2>, which holds an answer"):
        reference_statements(program, "uses_t", {"answer"})
    with pytest.raises(RuntimeError, match="imports sympy, which a function's child cannot"):
        reference_statements(program, "imports_sympy", {"answer"})
    with pytest.raises(RuntimeError, match="reads missing, which no statement it keeps binds"):
        reference_statements(program, "reads_nothing_defined", set())
    with pytest.raises(RuntimeError, match="is not defined"):
        reference_statements(program, "absent", set())
    assert [s.names for s in reference_statements(program, "fine", {"answer"})] == [("np",), ("fine",)]


@pytest.mark.parametrize("exercise", exercise_ids())
def test_every_master_function_is_a_reference_of_numpy_and_functions_alone(exercise):
    """Checked by reference_statements: each binds, imports nothing a child refuses and holds no answer's cell."""
    for question in load_spec(exercise).questions:
        if question.kind == "function":
            sources = reference_sources(exercise, question.name)
            assert all(source.startswith(("import numpy", "def ")) for source, _, _ in sources), question.name


def test_a_child_gets_the_references_its_code_calls_and_an_answer_s_child_none():
    """ex06 answered as tests/grading/corpus/ex06_chained_masters.ipynb: q6 calls q3 and q4, and q3 calls q2."""
    spec = load_spec("ex06-composition-small-angles")
    question = {q.id: q for q in spec.questions}
    needs = {"left_jacobian_inverse": ["left_jacobian"], "rotation_distance": ["left_jacobian_inverse"],
             "slerp": ["rotation_distance"], "quaternion_from_rotation": ["rotation_distance", "slerp"],
             "det_J_l": ["left_jacobian"], "q7_answers": ["slerp"]}
    inspection = Inspection(needs=needs)
    assert list(references_for(spec, question["q6"], inspection)) == ["rotation_distance", "slerp"]
    assert list(references_for(spec, question["q3"], inspection)) == ["left_jacobian_inverse"]
    assert references_for(spec, question["q1"], inspection) == {}
    assert references_for(spec, question["q5"], inspection) == references_for(spec, question["q7"], inspection) == {}


def test_a_later_question_s_function_is_looked_into_for_what_it_calls():
    """q2 calls q5's function (not replaced: it is not an earlier question's), which calls q1's."""
    spec = load_spec("ex03-matrix-exponential")
    question = {q.id: q for q in spec.questions}
    inspection = Inspection(needs={"ode_solution": ["expm"], "expm": ["expm_series"]})
    assert list(references_for(spec, question["q2"], inspection)) == ["expm_series"]

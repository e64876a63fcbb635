"""Tests of the tests: the masters score full marks, trivial stubs fail every case, exercises are in sync."""

import re

import nbformat
import numpy as np
import pytest

from grading.generate import BEGIN, END, generate
from grading.grader import grade_notebook
from grading.paths import exercises_dir, master_path, solutions_dir
from grading.reference import as_argument, expected_answers
from grading.spec import exercise_ids, load_spec

EXERCISES = exercise_ids()


def all_cases():
    for exercise in EXERCISES:
        spec = load_spec(exercise)
        expected = expected_answers(exercise)
        for q in spec.questions:
            for case, want in zip(q.all_cases(), expected[q.id], strict=False):
                yield pytest.param(q, case, want, id=f"{exercise}-{q.id}-{case.name}")


def stubs(question, case, expected):
    """What a trivial answer returns: zeros, the identity, any one of the inputs unchanged."""
    n = expected.shape[-1] if expected.ndim == 2 else 3
    yield "zeros", np.zeros_like(expected)
    yield "identity", np.eye(n)
    for k, arg in enumerate(case.args if question.kind == "function" else ()):
        if isinstance(arg, list):
            yield f"input {k + 1}", as_argument(arg)


@pytest.mark.parametrize("question, case, expected", list(all_cases()))
def test_every_case_fails_on_trivial_stubs(question, case, expected):
    assert question.compare(expected, expected, atol=case.atol).ok
    for stub, value in stubs(question, case, expected):
        assert not question.compare(value, expected, atol=case.atol).ok, f"the {stub} stub passes this case"


@pytest.mark.parametrize("exercise", EXERCISES)
def test_master_scores_full_marks_and_exercise_scores_zero(exercise):
    spec = load_spec(exercise)
    master = grade_notebook(master_path(exercise))
    assert master["score"] == spec.max_score, [t["output"] for t in master["tests"] if t["status"] == "failed"]
    blank = grade_notebook(exercises_dir() / f"{exercise}.ipynb")
    assert blank["score"] == 0
    assert all("NotImplementedError" in t["output"] or "not found" in t["output"] for t in blank["tests"])


#: Trivial submissions graded end to end: every function returns this (values are the identity).
STUB_BODIES = {"the input returned": "return args[0]", "the identity": "return np.eye(3)"}


def stub_notebook(path, exercise, body):
    cells = ["import numpy as np"] + [
        f"def {q.name}(*args):\n    {body}" if q.kind == "function" else f"{q.name} = np.eye(3)"
        for q in load_spec(exercise).questions]
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells]), path)
    return path


def case_lines(test):
    return [line for line in test["output"].splitlines() if line.startswith(("  passed: ", "  FAILED: "))]


@pytest.mark.parametrize("stub", STUB_BODIES)
@pytest.mark.parametrize("exercise", EXERCISES)
def test_trivial_submissions_fail_every_case_and_hidden_outputs_never_show_expected_values(exercise, stub, tmp_path):
    graded = grade_notebook(stub_notebook(tmp_path / "stub.ipynb", exercise, STUB_BODIES[stub]), exercise)
    assert graded["score"] == 0
    cases = sum(len(q.all_cases()) for q in load_spec(exercise).questions)
    lines = [line for test in graded["tests"] for line in case_lines(test)]
    assert len(lines) == cases and all(line.startswith("  FAILED: ") for line in lines)
    for test in graded["tests"]:
        assert test["visibility"] in ("visible", "hidden", "after_published")
        if test["visibility"] != "visible":
            assert "expected" not in test["output"] and not re.search(r"\d\.\d{4}", test["output"])


def test_regenerated_exercises_equal_the_committed_ones(tmp_path):
    written = generate(solutions_dir(), tmp_path)
    assert sorted(p.name for p in written) == sorted(p.name for p in exercises_dir().glob("*.ipynb"))
    for path in written:
        assert path.read_text() == (exercises_dir() / path.name).read_text(), f"{path.name} differs: run make exercises"


def solution_lines(master):
    lines, inside = set(), False
    for cell in master.cells:
        for line in cell.source.split("\n") if cell.cell_type == "code" else []:
            if line.strip() == BEGIN:
                inside = True
            elif line.strip() == END:
                inside = False
            elif inside and line.strip() and not line.strip().startswith("#"):
                lines.add(line.strip())
    return lines


@pytest.mark.parametrize("exercise", EXERCISES)
def test_no_solution_code_leaks_into_the_exercise(exercise):
    secret = solution_lines(nbformat.read(master_path(exercise), as_version=4))
    assert secret
    exercise_nb = nbformat.read(exercises_dir() / f"{exercise}.ipynb", as_version=4)
    shown = {line.strip() for cell in exercise_nb.cells for line in cell.source.split("\n")}
    assert not secret & shown
    assert all(not cell.get("outputs") for cell in exercise_nb.cells)


@pytest.mark.parametrize("exercise", EXERCISES)
def test_masters_name_their_exercise_and_every_question_has_public_and_hidden_cases(exercise):
    assert nbformat.read(master_path(exercise), as_version=4).metadata["grading"] == {"exercise": exercise}
    spec = load_spec(exercise)
    assert 3 <= len(spec.questions) <= 6
    for q in spec.questions:
        cases = q.all_cases()
        assert any(not c.public for c in cases)
        assert q.kind == "value" or (any(c.public for c in cases) and any(c.visibility == "hidden" for c in cases))

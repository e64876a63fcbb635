"""Tests of the tests: the masters score full marks, trivial stubs fail every case, exercises are in sync."""

import json
import re

import nbformat
import numpy as np
import pytest

from grading.authoring.checkout import exercises_dir
from grading.authoring.generate import BEGIN, END, cases_agree, generate, public_text, rounded
from grading.compare import raised_verdict
from grading.grader import grade_notebook
from grading.paths import PUBLIC, master_path, solutions_dir
from grading.reference import expected_answers
from grading.sandbox.shared.arguments import as_argument
from grading.spec import case_points, exercise_ids, load_spec
from tests.support.hostile_notebooks import notebook, public_lookup_cells

EXERCISES = exercise_ids()

#: Cases whose right answer is a trivial one, kept because they are there for another mistake:
#: the one-term series is I (it catches the loop that runs once too often).
TRIVIAL_ANSWERS = {("ex03-matrix-exponential", "q1", "a 2x2, one term: I"): "identity"}


def all_cases():
    for exercise in EXERCISES:
        spec = load_spec(exercise)
        expected = expected_answers(exercise)
        for q in spec.questions:
            if q.kind == "choices":
                continue
            for case, want in zip(q.all_cases(), expected[q.id], strict=False):
                yield pytest.param(exercise, q, case, want, id=f"{exercise}-{q.id}-{case.name}")


def stubs(question, case, expected):
    """What a trivial answer returns: zeros, the identity, any one of the inputs unchanged."""
    n = expected.shape[-1] if expected.ndim >= 2 else 3
    yield "zeros", np.zeros_like(expected)
    square = expected.ndim >= 2 and expected.shape[-2] == n
    yield "identity", np.broadcast_to(np.eye(n), expected.shape) if square else np.eye(n)
    for k, arg in enumerate(case.args if question.kind == "function" else ()):
        if isinstance(arg, list):
            yield f"input {k + 1}", as_argument(arg)


@pytest.mark.parametrize("exercise, question, case, expected", list(all_cases()))
def test_every_case_fails_on_trivial_stubs(exercise, question, case, expected):
    if case.raises:  # the right outcome is the error: any value fails, another exception too
        assert raised_verdict({"error": f"{case.raises}: why"}, case.raises).ok
        assert not raised_verdict({"value": 0}, case.raises).ok and not raised_verdict({"error": "TypeError: x"}, case.raises).ok
        return
    assert question.compare(expected, expected, atol=case.atol).ok
    for stub, value in stubs(question, case, expected):
        passes = question.compare(value, expected, atol=case.atol).ok
        assert passes == (TRIVIAL_ANSWERS.get((exercise, question.id, case.name)) == stub), f"the {stub} stub passes this case"


@pytest.mark.parametrize("exercise", EXERCISES)
def test_no_repeated_letter_answers_a_conceptual_question(exercise):
    for q in load_spec(exercise).questions:
        if q.kind == "choices":
            answers = [e[1] for e in expected_answers(exercise)[q.id]]
            assert len(set(answers)) > 1 and len(answers) >= 3, f"{q.id}: one letter repeated answers it all"


@pytest.mark.parametrize("exercise", EXERCISES)
def test_points_are_exact_hundredths_that_add_up(exercise):
    spec = load_spec(exercise)
    for q in spec.questions:
        points = case_points(q)
        assert all(isinstance(p, int) and p > 0 for p in points) and sum(points) == round(q.points * 100)
    assert spec.max_score == sum(q.points for q in spec.questions) == 20
    graded = grade_notebook(master_path(exercise))
    for q in spec.questions:
        tests = [t for t in graded["tests"] if t["name"].startswith(f"{q.id} ")]
        assert sum(round(t["max_score"] * 100) for t in tests) == round(q.points * 100)
        assert all(t["max_score"] == round(t["max_score"], 2) for t in tests)
    assert graded["score"] == 20.0 and json.dumps(graded["score"]) == "20.0"


@pytest.mark.parametrize("exercise", EXERCISES)
def test_master_scores_full_marks_and_exercise_scores_zero(exercise):
    spec = load_spec(exercise)
    master = grade_notebook(master_path(exercise))
    assert master["score"] == spec.max_score, [t["output"] for t in master["tests"] if t["status"] == "failed"]
    blank = grade_notebook(exercises_dir() / f"{exercise}.ipynb")
    assert blank["score"] == 0
    assert all("NotImplementedError" in t["output"] or "not found" in t["output"] for t in blank["tests"])


#: Trivial submissions graded end to end: every function returns this (values are the identity). An error case
#: counts only beside right values, so the stub that raises everywhere fails the error cases too.
STUB_BODIES = {"the input returned": "return args[0]", "the identity": "return np.eye(3)",
               "a ValueError raised": "raise ValueError('not done yet')"}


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
    assert graded["score"] == 0  # the one-term series is I, but of size 2: the stub's np.eye(3) fails it too
    cases = sum(len(q.all_cases()) for q in load_spec(exercise).questions)
    lines = [line for test in graded["tests"] for line in case_lines(test)]
    assert len(lines) == cases and all(line.startswith("  FAILED: ") for line in lines)
    for test in graded["tests"]:
        assert test["visibility"] in ("visible", "hidden", "after_published")
        if test["visibility"] != "visible":
            assert "expected" not in test["output"] and not re.search(r"\d\.\d{4}", test["output"])


@pytest.mark.parametrize("exercise", EXERCISES)
def test_a_table_of_the_public_answers_earns_at_most_their_five_percent(exercise, tmp_path):
    """Every function answers the shipped public cases from a table and raises ValueError otherwise: it passes every
    public case of the function questions and nothing else, and scores exactly their points, at most 5 % of each."""
    spec = load_spec(exercise)
    path = tmp_path / "lookup.ipynb"
    path.write_text(notebook(public_lookup_cells(exercise)))
    graded = grade_notebook(path, exercise)
    public = {q.id: sum(p for p, c in zip(case_points(q), q.all_cases(), strict=True) if c.public) for q in spec.questions}
    assert all(public[q.id] <= 5 * round(q.points * 100) // 100 for q in spec.questions)
    assert round(graded["score"] * 100) == sum(public[q.id] for q in spec.questions if q.kind == "function") > 0
    for test in graded["tests"]:
        lines = case_lines(test)
        assert all(line.startswith("  passed: " if test["visibility"] == "visible" and test["score"] else "  FAILED: ")
                   for line in lines), test["name"]


def test_regenerated_exercises_and_public_cases_equal_the_committed_ones(tmp_path):
    """The exercises byte for byte (they hold no computed number); the public cases as parsed, within
    the rounding of another machine's arithmetic (grading.authoring.generate.cases_agree), since their numbers are."""
    written = generate(solutions_dir(), tmp_path, tmp_path)
    committed = [*exercises_dir().glob("*.ipynb"), *PUBLIC.glob("*.json")]
    assert sorted(p.name for p in written) == sorted(p.name for p in committed)
    for path in exercises_dir().glob("*.ipynb"):
        assert (tmp_path / path.name).read_text() == path.read_text(), f"{path.name} differs: run make exercises"
    for path in PUBLIC.glob("*.json"):
        fresh, shipped = json.loads((tmp_path / path.name).read_text()), json.loads(path.read_text())
        assert cases_agree(path.stem, shipped, fresh), f"{path.name} differs beyond rounding: run make exercises"
        answers = [[c["expected"], c["mistakes"]] for q in shipped["questions"].values() for c in q["cases"]]
        assert rounded(answers) == answers, f"{path.name} ships unrounded answers: run make exercises"


def test_make_exercises_leaves_public_cases_alone_that_agree_within_rounding(tmp_path):
    """Regenerating over a file one last bit off (as another machine computes it) changes no byte;
    over a real change it writes the file anew."""
    exercise = EXERCISES[0]
    generate(solutions_dir(), tmp_path, tmp_path)
    path = tmp_path / f"{exercise}.json"

    def write_with_first_expected_number(change):
        cases = json.loads(path.read_text())
        row = next(c["expected"] for q in cases["questions"].values() for c in q["cases"]
                   if isinstance(c["expected"], list))
        while isinstance(row[0], list):
            row = row[0]
        row[0] = change(row[0])
        path.write_text(json.dumps(cases, indent=1, sort_keys=True) + "\n")
        return path.read_text()

    nudged = write_with_first_expected_number(lambda x: float(np.nextafter(x, np.inf)))
    generate(solutions_dir(), tmp_path, tmp_path)
    assert path.read_text() == nudged
    write_with_first_expected_number(lambda x: x + 1e-6 * max(1.0, abs(x)))
    generate(solutions_dir(), tmp_path, tmp_path)
    assert path.read_text() == public_text(exercise)


@pytest.mark.parametrize("exercise", EXERCISES)
def test_public_cases_ship_only_public_cases(exercise):
    shipped = json.loads((PUBLIC / f"{exercise}.json").read_text())
    spec = load_spec(exercise)
    for q in spec.questions:
        assert [c["name"] for c in shipped["questions"][q.id]["cases"]] == [c.name for c in q.public_cases()]
    text = (PUBLIC / f"{exercise}.json").read_text()
    assert "BEGIN SOLUTION" not in text and "def " not in text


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
    assert len(spec.questions) >= 5
    kinds = {q.kind for q in spec.questions}
    assert {"function", "expression", "choices"} <= kinds, "a function, a derivation and a conceptual question"
    for q in spec.questions:
        cases = q.all_cases()
        assert any(not c.public for c in cases)
        if q.kind in ("function", "expression"):
            assert any(c.public for c in cases) and any(c.visibility == "hidden" for c in cases)


def referenced_labels():
    from grading.authoring.equations import REFERENCE

    return sorted({label for exercise in EXERCISES for cell in nbformat.read(master_path(exercise), as_version=4).cells
                   if cell.cell_type == "markdown" for label in REFERENCE.findall(cell.source)})


def test_exercises_cite_equations_by_the_book_s_number_never_by_label():
    assert len(referenced_labels()) >= 20
    for path in exercises_dir().glob("*.ipynb"):
        text = "".join(c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "markdown")
        assert "{eq}" not in text and not re.search(r"\(eq-[a-z]", text), path.name
        code = "".join(c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code")
        assert not re.search(r"\beq-[a-z]", code), path.name
        assert re.search(r"\[equation \(\d+\.\d+\)\]\(\.\./_build/html/chapters/[\w-]+\.html#equation-eq-[\w-]+\)", text)


@pytest.mark.book
def test_equation_numbers_and_links_are_the_built_book_s():
    """Each cited equation's number, as `make exercises` writes it, is the one the built HTML shows at its link."""
    from bs4 import BeautifulSoup

    from grading.authoring.equations import numbering
    from tests.support.book import HTML

    if not (HTML / "index.html").is_file():
        pytest.fail(f"no built book at {HTML}: run `make book` first, or set BOOK_HTML to a built _build/html")
    numbers, pages = numbering(), {}
    for label in referenced_labels():
        number, document = numbers[label]
        if document not in pages:
            pages[document] = BeautifulSoup((HTML / f"{document}.html").read_text(encoding="utf-8"), "html.parser")
        shown = pages[document].find(id=f"equation-{label.lower()}")
        assert shown is not None, f"{label}: no anchor in {document}.html"
        assert shown.select_one(".eqno").get_text().strip("()# \n") == number, label

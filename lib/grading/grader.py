"""Grading one submission: results in Gradescope's results.json schema, written whatever happens.

Each question runs in its own confined child (:mod:`grading.sandbox`); the answers come back as
JSON and are compared here, with this process's numpy, against the master's answers
(:mod:`grading.reference`). Hidden cases' output names the case and the kind of failure, never
the expected value.
"""

import json
import os
import time
import unicodedata

from .extract import extract
from .notebook import code_cells, exercise_of, printable, read_notebook
from .reference import expected_answers
from .sandbox import Limits, run_question
from .spec import load_spec

GROUPS = (("visible", "public cases"), ("after_published", "hidden cases"), ("hidden", "randomized hidden cases"))


def call_text(question, case):
    args = ", ".join(json.dumps(a) for a in case.args)
    return f"{question.name}({args})" if question.kind == "function" else question.name


def case_line(question, case, verdict_or_error):
    ok, text = verdict_or_error
    mark = "passed" if ok else "FAILED"
    if case.public:
        return f"  {mark}: {case.name}: {call_text(question, case)}" + ("" if ok else f"\n      {text}")
    return f"  {mark}: {case.name}" + ("" if ok else f": {text}")


def judge(question, cases, expected, run):
    """[(ok, message)] per case; messages for hidden cases are redacted to the kind of failure."""
    verdicts = []
    for case, want, result in zip(cases, expected, run.results):
        if "error" in result or "invalid" in result:
            text = f"raised {result['error']}" if "error" in result else f"not an answer: {result['invalid']}"
            verdicts.append((False, text[:600]))
            continue
        verdict = question.compare(result.get("value"), want, atol=case.atol)
        verdicts.append((verdict.ok, verdict.detail if case.public else verdict.kind))
    return verdicts


def question_tests(question, cases, verdicts, header):
    tests = []
    for visibility, label in GROUPS:
        idx = [i for i, c in enumerate(cases) if c.visibility == visibility]
        if not idx:
            continue
        passed = sum(verdicts[i][0] for i in idx)
        lines = [header] if header else []
        lines.append(f"{passed} of {len(idx)} {label} passed.")
        lines += [case_line(question, cases[i], verdicts[i]) for i in idx]
        tests.append({
            "name": f"{question.id} {question.name}: {label}",
            "score": round(question.points * passed / len(cases), 6),
            "max_score": round(question.points * len(idx) / len(cases), 6),
            "status": "passed" if passed == len(idx) else "failed",
            "output": "\n".join(lines),
            "visibility": visibility,
        })
    return tests


#: How many of a notebook's names a "not found" message lists.
SHOWN_NAMES = 30


def lookalike_note(names):
    """A note on defined names that are not plain ASCII: they may look like the expected name but differ.

    >>> lookalike_note(["ѕkew", "vee"])
    " 'ѕkew' is not plain ASCII (U+0455 CYRILLIC SMALL LETTER DZE): type the name with a plain keyboard."
    """
    notes = []
    for name in names:
        odd = [f"U+{ord(c):04X} {unicodedata.name(c, 'unnamed')}" for c in dict.fromkeys(name) if ord(c) > 127]
        if odd:
            notes.append(f" {name!r} is not plain ASCII ({', '.join(odd[:3])}): type the name with a plain keyboard.")
    return "".join(notes[:3])


def not_found_message(question, program):
    what = f"a function `def {question.name}(...)`" if question.kind == "function" else f"a variable `{question.name} = ...`"
    found = sorted({n for s in program.statements for n in s.names})
    shown = ", ".join(n if len(n) <= 40 else n[:40] + "..." for n in found[:SHOWN_NAMES]) + (f" and {len(found) - SHOWN_NAMES} more" if len(found) > SHOWN_NAMES else "")
    return (f"{question.id}: expected {what} in the notebook, but none was found (defined names: "
            f"{shown or 'none'}). Keep the name the exercise gives.{lookalike_note(found)}")


def grade_question(question, cases, expected, program, limits):
    """Gradescope tests for one question of a parsed submission."""
    if not program.defines(question.name):
        return question_tests(question, cases, [(False, "not found")] * len(cases), not_found_message(question, program))
    statements = program.needed_by(question.name)
    payload = [{"source": s.source, "filename": s.filename, "lineno": s.lineno} for s in statements]
    modules = sorted({m for s in statements for m in s.modules})
    run = run_question(payload, question.name, question.kind, [list(c.args) for c in cases], modules, limits)
    notes = list(program.problems) + run.problems
    if run.failure:
        return question_tests(question, cases, [(False, run.failure)] * len(cases), "\n".join(notes + [run.failure]))
    if run.missing:
        notes.append(f"{question.name} was not defined when the code ran (see the errors above).")
        return question_tests(question, cases, [(False, "not defined")] * len(cases), "\n".join(notes))
    return question_tests(question, cases, judge(question, cases, expected, run), "\n".join(notes))


def failed_everywhere(spec, message):
    tests = []
    for q in spec.questions:
        cases = q.all_cases()
        tests += question_tests(q, cases, [(False, "not graded")] * len(cases), message)
    return tests


def grade_notebook(path, exercise=None, limits=None):
    """The results.json dict for the notebook at ``path`` (never raises for a bad submission)."""
    start = time.monotonic()
    nb, error = read_notebook(path)
    named = exercise_of(nb)
    exercise = exercise or named
    if exercise is None:
        return finish(start, [], 0.0, f"{error or 'the notebook metadata names no exercise'}; "
                      "pass --exercise exNN-name to say which exercise this is")
    spec = load_spec(exercise)
    notes = [] if named in (None, exercise) else [f"note: the notebook's metadata names {named}, graded as {exercise}"]
    if nb is None:
        return finish(start, failed_everywhere(spec, error), spec.max_score, "\n".join(notes + [error]))
    notes += [error] if error else []
    sources = code_cells(nb)
    if not any(s.strip() for s in sources):
        msg = "the notebook has no code: expected the exercise's functions in its code cells"
        return finish(start, failed_everywhere(spec, msg), spec.max_score, "\n".join(notes + [msg]))
    program = extract(sources)
    expected = expected_answers(exercise)
    tests = []
    for q in spec.questions:
        tests += grade_question(q, q.all_cases(), expected[q.id], program, limits or Limits())
    return finish(start, tests, spec.max_score, "\n".join(notes + program.problems))


def finish(start, tests, max_score, output):
    score = round(sum(t["score"] for t in tests), 2)
    summary = f"Score {score:g} of {max_score:g}." + (f"\n{output}" if output else "")
    tests = [{key: printable(value) for key, value in t.items()} for t in tests]
    return {"score": score, "execution_time": round(time.monotonic() - start, 3), "output": printable(summary), "tests": tests}


def error_results(message):
    """The results.json of a grading that could not happen at all."""
    return {"score": 0.0, "execution_time": 0.0, "output": printable(message), "tests": []}


def write_results(results, path):
    """Write results.json atomically (a temporary file renamed over the target)."""
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=2)
    os.replace(tmp, path)

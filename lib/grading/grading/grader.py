"""Grading one submission: results in Gradescope's results.json schema, written whatever happens.

This process never parses, runs or imports anything of a submission: it reads the file's bytes
(bounded), a child in the sandbox reads the notebook (:func:`grading.sandbox.outside.inspect_notebook`),
and each question runs in children (:func:`grading.sandbox.outside.run_question`), one per
visibility group, all visible groups first, then those shown after publishing, then the hidden
ones: when a visible test is written nothing of a hidden case has been computed yet, and each
test shows only what its own child reported. Answers come back as JSON and are compared here
against the master's (:mod:`grading.reference`); hidden cases' output names the case and the
kind of failure, never the expected value. The results are written by :mod:`grading.results`.
"""

import functools
import time
import unicodedata

from .compare import diagnose, raised_verdict, unearned
from .files import nbformat_schemas, read_submission
from .reference import expected_answers, expected_mistakes, reference_sources
from .results import case_line, finish
from .sandbox.outside import BUDGET_SECONDS, Inspection, Limits, ServerPool, Session, budget_message, inspect_notebook, run_question
from .sandbox.shared.text import EXERCISE_CHARS, KIND_CHARS, NAME_CHARS, SHOWN_LOOKALIKES, clip
from .spec import VISIBILITIES, case_points, exercise_ids, load_spec


@functools.cache
def all_targets():
    """Every name any exercise asks for (the inspection says which of them the notebook defines)."""
    return tuple(sorted({q.name for e in exercise_ids() for q in load_spec(e).questions}))


def judge_one(question, case, want, mistakes, result):
    """(ok, message, kind) for one case: the message of a hidden case is the kind of failure and the mistake, if
    named; ``kind`` (for the instructors' report) is that too, for every case."""
    if case.raises:
        verdict = raised_verdict(result, case.raises)
    elif "error" in result or "invalid" in result:
        if "error" in result:
            return False, clip(f"raised {result['error']}"), f"raised {result['error'].split(':', 1)[0][:NAME_CHARS]}"
        return False, clip(f"not an answer: {result['invalid']}"), "not an answer"
    else:
        verdict = question.compare(result.get("value"), want, atol=case.atol)
    if verdict.ok:
        return True, "", ""
    mistake = diagnose(question, result.get("value"), want, mistakes, case.atol) if verdict.kind == "wrong value" else ""
    hint = f" (this looks like {mistake})" if mistake else ""
    return False, (verdict.detail if case.public else verdict.kind) + hint, verdict.kind + (f": {mistake}" if mistake else "")


def judge(question, cases, expected, mistakes, run):
    """[(ok, message, kind)] per case of one group; messages for hidden cases are redacted to the kind of failure,
    and an error case counts only beside right values (:func:`grading.compare.unearned`)."""
    verdicts = [judge_one(question, case, want, wrong, result)
                for case, want, wrong, result in zip(cases, expected, mistakes, run.results, strict=False)]
    failed = unearned([c.raises for c in cases[:len(verdicts)]], [ok for ok, _, _ in verdicts])
    return [(False, v.detail, v.kind) if v else verdict for v, verdict in zip(failed, verdicts, strict=True)]


def group_test(question, points, visibility, label, cases, verdicts, header):
    """The Gradescope test of one visibility group of a question (``points``: its cases' hundredths)."""
    passed = sum(ok for ok, _, _ in verdicts)
    lines = [header] if header else []
    lines.append(f"{passed} of {len(cases)} {label} passed.")
    lines += [case_line(ok, case.name, question.call_text(case.args) if case.public else "", text)
              for case, (ok, text, _) in zip(cases, verdicts, strict=False)]
    return {
        "name": f"{question.id} {question.name}: {label}",
        "score": sum(p for p, (ok, _, _) in zip(points, verdicts, strict=True) if ok) / 100,
        "max_score": sum(points) / 100,
        "status": "passed" if passed == len(cases) else "failed",
        "output": "\n".join(lines),
        "visibility": visibility,
    }


def lookalike_note(names):
    """A note on defined names that are not plain ASCII: they may look like the expected name but differ.

    >>> lookalike_note(["ѕkew", "vee"])
    " 'ѕkew' is not plain ASCII (U+0455 CYRILLIC SMALL LETTER DZE): type the name with a plain keyboard."
    """
    notes = []
    for name in names[:SHOWN_LOOKALIKES]:
        odd = [f"U+{ord(c):04X} {unicodedata.name(c, 'unnamed')}" for c in dict.fromkeys(name) if ord(c) > 127]
        if odd:
            notes.append(f" {clip(name, NAME_CHARS + 3)!r} is not plain ASCII ({', '.join(odd[:SHOWN_LOOKALIKES])}): "
                         "type the name with a plain keyboard.")
    return "".join(notes)


def not_found_message(question, inspection):
    what = f"a function `def {question.name}(...)`" if question.kind == "function" else f"a variable `{question.name} = ...`"
    more = inspection.name_count - len(inspection.names)
    shown = ", ".join(inspection.names) + (f" and {more} more" if more > 0 else "")
    return (f"{question.id}: expected {what} in the notebook, but none was found (defined names: "
            f"{shown or 'none'}). Keep the name the exercise gives.{lookalike_note(inspection.unusual)}")


def references_for(spec, question, inspection):
    """The master's versions of the earlier questions' functions that the submission's code for ``question``
    calls (through its other targets, which are not replaced), each with only what it needs: a mistake in one
    costs that question alone. A derivation is symbolic, where the master's numeric functions would not do,
    and letters call nothing: those get none."""
    if question.kind in ("expression", "choices"):
        return {}
    earlier, seen, frontier = set(spec.earlier_functions(question)), {question.name}, [question.name]
    while frontier:
        for name in inspection.needs.get(frontier.pop(), ()):
            if name not in seen:
                seen.add(name)
                if name not in earlier:  # the submission's own: what it calls counts too
                    frontier.append(name)
    return {name: [list(st) for st in reference_sources(spec.exercise, name)]
            for name in spec.earlier_functions(question) if name in seen}


def replaced_note(run, references):
    names = [n for n in run.replaced if n in references]
    if not names:
        return ""
    listed = ", ".join(f"`{n}`" for n in names)
    return (f"graded with the book's {listed} in place of yours (an earlier question's), "
            "so that a mistake there costs only that question")


def not_graded(cases, session):
    """(verdicts, header) of a group not graded within the submission's time budget."""
    message = budget_message(session.budget_seconds)
    return [(False, message, "not graded: the time budget ran out")] * len(cases), message


def grade_group(spec, question, cases, expected, mistakes, inspection, session, limits):
    """(verdicts, header) for one visibility group of a question, run in its own child (none once the
    submission's time budget has run out, nor for a job it cut short)."""
    notes = inspection.notes + inspection.problems
    if session.out_of_time:
        return not_graded(cases, session)
    if question.name not in inspection.defined:
        return [(False, "not found", "not found")] * len(cases), not_found_message(question, inspection)
    references = references_for(spec, question, inspection)
    run = run_question(session, inspection.cells, question.name, question.kind, [list(c.args) for c in cases], limits,
                       question.symbols, references)
    if session.ran_out:  # the budget ran out while this job ran
        return not_graded(cases, session)
    notes = notes + run.problems + ([note] if (note := replaced_note(run, references)) else [])
    if run.failure:
        kind = "did not run: " + run.failure.split(":")[0][:KIND_CHARS]
        return [(False, run.failure, kind)] * len(cases), "\n".join([*notes, run.failure])
    if run.missing:
        notes.append(f"{question.name} was not defined when the code ran (see the errors above).")
        return [(False, "not defined", "not defined when the code ran")] * len(cases), "\n".join(notes)
    return judge(question, cases, expected, mistakes, run), "\n".join(notes)


def grade_questions(spec, inspection, session, limits, failures):
    """[(question id, test)] of every question's tests, in spec order; children run group by group (visible
    ones first). ``failures`` gets [question id, case name, kind of failure] for each failed case (the report's data).
    """
    expected, mistakes = expected_answers(spec.exercise), expected_mistakes(spec.exercise)
    tests = {}
    for visibility, label in VISIBILITIES.items():
        for q in spec.questions:
            cases, points = q.all_cases(), case_points(q)
            idx = [i for i, c in enumerate(cases) if c.visibility == visibility]
            if idx:
                verdicts, header = grade_group(spec, q, [cases[i] for i in idx], [expected[q.id][i] for i in idx],
                                               [mistakes[q.id][i] for i in idx], inspection, session, limits)
                tests[q.id, visibility] = group_test(q, [points[i] for i in idx], visibility, label, [cases[i] for i in idx],
                                                     verdicts, header)
                failures += [[q.id, cases[i].name, kind] for i, (ok, _, kind) in zip(idx, verdicts, strict=True) if not ok]
    return [(q.id, tests[q.id, v]) for q in spec.questions for v in VISIBILITIES if (q.id, v) in tests]


def failed_everywhere(spec, message):
    """[(question id, test)] of every question, each of its tests failed with ``message``."""
    tests = []
    for q in spec.questions:
        cases, points = q.all_cases(), case_points(q)
        for visibility, label in VISIBILITIES.items():
            idx = [i for i, c in enumerate(cases) if c.visibility == visibility]
            if idx:
                tests.append((q.id, group_test(q, [points[i] for i in idx], visibility, label, [cases[i] for i in idx],
                                               [(False, "not graded", "not graded")] * len(idx), message)))
    return tests


def choose_exercise(given, named):
    """(exercise id or None, how it was chosen for the score line, a note): the caller's, else the metadata's.

    >>> choose_exercise(None, "ex01-rigid-bodies")
    ('ex01-rigid-bodies', " (the exercise the notebook's metadata names)", '')
    >>> choose_exercise("ex02-angular-velocity", "ex01-rigid-bodies")[2]
    "note: the notebook's metadata names ex01-rigid-bodies, graded as ex02-angular-velocity"
    """
    if given:
        note = "" if named in (None, given) else f"note: the notebook's metadata names {clip(named, EXERCISE_CHARS)}, graded as {given}"
        return given, "", note
    if named in exercise_ids():
        return named, " (the exercise the notebook's metadata names)", ""
    if named:
        return None, "", (f"the notebook's metadata names {clip(named, EXERCISE_CHARS)!r}, which is no exercise of this book; "
                          "pass --exercise exNN-name to say which exercise this is")
    return None, "", "the notebook metadata names no exercise; pass --exercise exNN-name to say which exercise this is"


def grade_notebook(path, exercise=None, limits=None, pool=None, budget_seconds=BUDGET_SECONDS):
    """The results.json dict for the notebook at ``path`` (never raises for a bad submission).

    ``exercise`` given, the submission cannot change it; taken from its metadata, the output says so.
    ``budget_seconds`` (None: none) after the start, no job of the submission is waited for: what is not
    graded by then scores 0 and says why, and this returns within the budget (and the moment it takes to stop
    the submission's sandbox).
    """
    if pool is None:
        with ServerPool() as pool:
            return grade_notebook(path, exercise, limits, pool, budget_seconds)
    start, limits = time.monotonic(), limits or Limits()
    data, error = read_submission(path)
    with Session(pool, budget_seconds, start) as session:
        inspection = Inspection(error=error) if error else inspect_notebook(session, data, all_targets(), nbformat_schemas(), limits)
        exercise, how, note = choose_exercise(exercise, inspection.exercise)
        if exercise is None:
            return finish(start, [], 0.0, "\n".join(filter(None, [inspection.error, note])))
        spec = load_spec(exercise)
        graded_as = f" on {exercise}{how}"
        notes = [note] if note else []
        if inspection.error:
            return finish(start, failed_everywhere(spec, inspection.error), spec.max_score,
                          "\n".join([*notes, inspection.error]), graded_as)
        notes += inspection.notes + inspection.problems
        if not any(c.strip() for c in inspection.cells):
            msg = "the notebook has no code that the grader reads: expected the exercise's functions in its code cells"
            return finish(start, failed_everywhere(spec, msg), spec.max_score, "\n".join([*notes, msg]), graded_as)
        failures = []
        tests = grade_questions(spec, inspection, session, limits, failures)
        if session.ran_out:
            notes.insert(0, budget_message(budget_seconds))
    return finish(start, tests, spec.max_score, "\n".join(notes), graded_as, failures)

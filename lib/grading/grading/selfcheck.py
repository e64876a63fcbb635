"""``check("q1")``: a student's self-check on the public cases, in the student's own kernel.

A convenience only: it runs in the kernel the student controls. Grading runs elsewhere, on
more cases, in confined child processes (:mod:`grading.grader`). The public cases and their
expected answers ship inside the package (``grading/public/<exercise>.json``, written by
``make exercises``), so a notebook works in any folder, with only the package installed.
"""

import functools
import inspect
import json

import numpy as np

from .compare import Verdict, diagnose, raised_verdict, unearned
from .paths import PUBLIC
from .results import case_line
from .sandbox.shared.arguments import as_argument
from .sandbox.shared.expressions import evaluate
from .spec import load_spec


@functools.cache
def public_cases(exercise):
    """The shipped public cases of ``exercise`` (ValueError naming the known ones if it has none)."""
    path = PUBLIC / f"{exercise}.json"
    if not path.is_file():
        known = sorted(p.stem for p in PUBLIC.glob("*.json"))
        raise ValueError(f"unknown exercise {exercise!r}; expected one of: {', '.join(known)}")
    return json.loads(path.read_text(encoding="utf-8"))


def expected_of(question, case):
    if question.kind == "choices" or case["expected"] is None:
        return case["expected"]
    return np.asarray(case["expected"], dtype=float)


def run_case(question, obj, case):
    """The answer for one public case, as the grader's child would give it ({"value": ...} or {"error": ...})."""
    try:
        if question.kind == "function":
            return {"value": obj(*[as_argument(a) for a in case["args"]])}
        if question.kind == "expression":
            return {"value": evaluate(obj, question.symbols, case["args"][0])}
        return {"value": obj}
    except NotImplementedError:
        raise
    except Exception as exc:
        return {"error": f"{type(exc).__name__}: {exc}"}


def verdict_of(question, case, result):
    if case["raises"]:
        return raised_verdict(result, case["raises"])
    if "error" in result:
        return Verdict(False, "raised", f"raised {result['error']}")
    value = result["value"]
    if question.kind == "expression" and np.iscomplexobj(value):
        if np.any(np.asarray(value).imag != 0):
            return Verdict(False, "not real", "the expression is not real at this point")
        value = np.asarray(value).real
    verdict = question.compare(value, expected_of(question, case), atol=case["atol"])
    if verdict.ok or verdict.kind != "wrong value":
        return verdict
    mistakes = [(name, np.asarray(answer, dtype=float)) for name, answer in case["mistakes"]]
    mistake = diagnose(question, value, expected_of(question, case), mistakes, case["atol"])
    return Verdict(False, verdict.kind, verdict.detail + (f" (this looks like {mistake})" if mistake else ""))


def check_letters(question, letters, obj):
    """A conceptual question has no public cases: check the answer's form (one letter a statement)."""
    if not isinstance(obj, str) or len(obj.replace(" ", "").replace(",", "")) != letters:
        print(f"{question.id} {question.name}: expected a string of {letters} letters, one per statement, such as "
              f'"{"abcd"[:letters]}"; got {obj!r}.')
        return
    print(f"{question.id} {question.name}: {letters} answers given; graded on submission (the answers are not checked here).")


def check(question, function=None, exercise=None):
    """Run the public cases of ``question`` on the caller's function (or ``function``) and print the outcome.

    The exercise comes from ``exercise`` or the caller's global ``EXERCISE``. Raises
    NotImplementedError while the answer is still missing, so unanswered cells stand out.
    """
    caller = inspect.currentframe().f_back.f_globals
    exercise = exercise or caller.get("EXERCISE")
    if exercise is None:
        raise ValueError('check() needs to know the exercise: set EXERCISE = "exNN-name" or pass exercise=')
    shipped = public_cases(exercise)
    q = load_spec(exercise).question(question)
    obj = function if function is not None else caller.get(q.name)
    if obj is None:
        raise NotImplementedError(f"{q.id}: {q.name} is not defined yet; the question asks for `{q.name}`")
    entry = shipped["questions"][q.id]
    if q.kind == "choices":
        return check_letters(q, entry["letters"], obj)
    if not entry["cases"]:
        shape = getattr(obj, "shape", None)
        print(f"{q.id} {q.name}: defined{f', with shape {shape}' if shape is not None else ''}; "
              "graded on submission (it has no public cases).")
        return
    verdicts = []
    for case in entry["cases"]:
        try:
            verdicts.append(verdict_of(q, case, run_case(q, obj, case)))
        except NotImplementedError:
            raise NotImplementedError(f"{q.id}: {q.name} is not implemented yet (replace the raise line with your code)") from None
    failed = unearned([case["raises"] for case in entry["cases"]], [v.ok for v in verdicts])
    verdicts = [f or v for f, v in zip(failed, verdicts, strict=True)]
    passed = sum(v.ok for v in verdicts)
    lines = [case_line(v.ok, case["name"], q.call_text(case["args"]), v.detail) for case, v in zip(entry["cases"], verdicts, strict=True)]
    print(f"{q.id} {q.name}: {passed} of {len(entry['cases'])} public cases passed.")
    print("\n".join(lines))

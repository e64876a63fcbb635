"""``check("q1")``: a student's self-check on the public cases, in the student's own kernel.

A convenience only: it runs in the kernel the student controls. Grading runs elsewhere, on
more cases, in confined child processes (:mod:`grading.grader`).
"""

import inspect

from .arguments import as_argument
from .reference import expected_answers
from .spec import load_spec


def check(question, function=None, exercise=None):
    """Run the public cases of ``question`` on the caller's function (or ``function``) and print the outcome.

    The exercise comes from ``exercise`` or the caller's global ``EXERCISE``. Raises
    NotImplementedError while the answer is still missing, so unanswered cells stand out.
    """
    caller = inspect.currentframe().f_back.f_globals
    exercise = exercise or caller.get("EXERCISE")
    if exercise is None:
        raise ValueError('check() needs to know the exercise: set EXERCISE = "exNN-name" or pass exercise=')
    spec = load_spec(exercise)
    q = spec.question(question)
    obj = function if function is not None else caller.get(q.name)
    if obj is None:
        raise NotImplementedError(f"{q.id}: {q.name} is not defined yet; the question asks for `{q.name}`")
    cases = q.all_cases()
    expected = expected_answers(exercise)[q.id]
    public = [(c, e) for c, e in zip(cases, expected, strict=False) if c.public]
    if not public:
        shape = getattr(obj, "shape", None)
        print(f"{q.id} {q.name}: defined{f', with shape {shape}' if shape is not None else ''}; "
              "graded on submission (it has no public cases).")
        return
    lines, passed = [], 0
    for case, want in public:
        try:
            value = obj(*[as_argument(a) for a in case.args]) if q.kind == "function" else obj
        except NotImplementedError:
            raise NotImplementedError(f"{q.id}: {q.name} is not implemented yet (replace the raise line with your code)") from None
        except Exception as exc:
            lines.append(f"  FAILED: {case.name}: raised {type(exc).__name__}: {exc}")
            continue
        verdict = q.compare(value, want, atol=case.atol)
        passed += verdict.ok
        lines.append(f"  passed: {case.name}" if verdict.ok else f"  FAILED: {case.name}: {verdict.detail}")
    print(f"{q.id} {q.name}: {passed} of {len(public)} public cases passed.")
    print("\n".join(lines))

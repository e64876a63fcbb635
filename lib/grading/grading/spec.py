"""What an exercise grades: questions, their cases (public, hidden, randomized) and how to compare.

One spec module per exercise (``grading/specs/exNN_name.py``) defines ``EXERCISE`` and
``QUESTIONS``; the modules are discovered, not listed. Expected values are never written here:
they are computed from the solution master (see :mod:`grading.reference`).

A question asks for one of four kinds of answer:

- ``function``: the student's function, called on each case's arguments (``Case.raises`` names
  the exception a case must raise instead, e.g. a zero axis);
- ``value``: a variable (a matrix), looked up once;
- ``expression``: a SymPy expression or matrix in the question's ``symbols``; each case is a point
  (a value per symbol) at which the sandbox's child evaluates it, so only numbers come back;
- ``choices``: a string of letters, one per statement of a conceptual question; case k grades
  letter k.

>>> q = Question("q1", "skew", points=2, cases=[Case("x axis", ([1, 0, 0],), visibility="visible")])
>>> [c.name for c in q.all_cases()], q.public_cases()[0].visibility
(['x axis'], 'visible')
>>> case_points(Question("q2", "f", points=2, cases=[Case("public", visibility="visible")] + [Case(str(k)) for k in range(6)]))
[10, 32, 32, 32, 32, 31, 31]
"""

import importlib
import json
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .compare import Allclose, Mistake  # noqa: F401 - Mistake: for the specs

#: Gradescope's visibilities, in the order the grader runs them, with the label of a question's test of
#: each: "visible" cases are the public ones (check() runs them too), fixed cases are shown after
#: publishing, and "hidden" ones are drawn at random (:class:`RandomCases`, the only ones it may hold).
VISIBILITIES = {"visible": "public cases", "after_published": "hidden cases", "hidden": "randomized hidden cases"}

#: The kinds of answer a question asks for (see the module's docstring).
KINDS = ("function", "value", "expression", "choices")


@dataclass(frozen=True)
class Case:
    """One call of the student's function (or one look-up of a value): its arguments and visibility.

    ``raises``: the name of the exception the call must raise (then there is no expected value).
    """

    name: str
    args: tuple = ()
    visibility: str = "after_published"
    atol: float | None = None
    raises: str | None = None

    def __post_init__(self):
        if self.visibility not in VISIBILITIES:
            raise ValueError(f"case {self.name!r}: visibility must be one of {tuple(VISIBILITIES)}; got {self.visibility!r}")

    @property
    def public(self):
        return self.visibility == "visible"


@dataclass(frozen=True)
class RandomCases:
    """``count`` hidden cases drawn by ``make(rng)`` from ``numpy.random.default_rng(seed)``."""

    seed: int
    count: int
    make: Callable

    def cases(self):
        rng = np.random.default_rng(self.seed)
        return [Case(f"random #{k + 1} (seed {self.seed})", tuple(self.make(rng)), "hidden") for k in range(self.count)]


@dataclass(frozen=True)
class Question:
    """A graded question: the student's ``name`` of a ``kind`` (see the module), its points and cases.

    ``symbols``: the names an expression may use, in the order of each case's point.
    ``mistakes``: common mistakes to name (:class:`grading.compare.Mistake`: what the mistake gives for a
    case, from the expected value, the arguments or the master's namespace), besides those its comparator knows.
    """

    id: str
    name: str
    points: float
    cases: list = field(default_factory=list)
    random: RandomCases | None = None
    compare: object = Allclose()
    kind: str = "function"
    title: str = ""
    symbols: tuple = ()
    mistakes: tuple = ()

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"question {self.id}: kind must be one of {KINDS}; got {self.kind!r}")
        if round(self.points * 100) != self.points * 100:
            raise ValueError(f"question {self.id}: points are whole hundredths; got {self.points!r}")
        if any(c.visibility == "hidden" for c in self.cases):
            raise ValueError(f"question {self.id}: a fixed case is 'visible' or 'after_published'; 'hidden' ones are random")
        for visibility in {c.visibility for c in self.cases if c.raises}:
            if all(c.raises for c in self.cases if c.visibility == visibility):
                raise ValueError(f"question {self.id}: its {visibility!r} cases all expect an error; an error case counts "
                                 "only beside cases that ask for a value, so the group needs one")

    def all_cases(self):
        drawn = self.random.cases() if self.random else []
        return list(self.cases) + drawn

    def public_cases(self):
        return [c for c in self.all_cases() if c.public]

    def call_text(self, args):
        """How a case is called, as the student would type it (the input a failed public case shows)."""
        if self.kind == "expression":
            return f"{self.name} at " + ", ".join(f"{n} = {v:.6g}" for n, v in zip(self.symbols, args[0], strict=True))
        if self.kind != "function":
            return self.name
        return f"{self.name}({', '.join(json.dumps(a) for a in args)})"

    def all_mistakes(self):
        return tuple(getattr(self.compare, "mistakes", ())) + tuple(self.mistakes)


#: The most that a question's public cases carry together, in percent of its points: they are shipped
#: with the exercise (check() runs them), so a table of their answers must not earn more.
PUBLIC_PERCENT = 5


def case_points(question):
    """Each case's points in hundredths (integers summing exactly to the question's points).

    The public cases share at most :data:`PUBLIC_PERCENT` of the points (their even share, if less),
    the other cases the rest; within each, the hundredths are shared out evenly, the first cases getting
    one more where they do not divide. A question with public cases only shares all of its points.
    """
    cases, total = question.all_cases(), round(question.points * 100)
    public = [k for k, c in enumerate(cases) if c.public]
    if len(public) == len(cases):
        return shared(total, len(cases))
    public_total = min(total * len(public) // len(cases), total * PUBLIC_PERCENT // 100)
    points = iter(shared(public_total, len(public)))
    rest = iter(shared(total - public_total, len(cases) - len(public)))
    return [next(points) if c.public else next(rest) for c in cases]


def shared(total, n):
    """``total`` hundredths shared out evenly among ``n`` (the first get one more where they do not divide).

    >>> shared(200, 7)
    [29, 29, 29, 29, 28, 28, 28]
    """
    return [total // n + (1 if k < total % n else 0) for k in range(n)]


@dataclass(frozen=True)
class Spec:
    exercise: str
    questions: list

    def question(self, qid):
        for q in self.questions:
            if q.id == qid:
                return q
        raise KeyError(f"exercise {self.exercise} has no question {qid!r}; it has {', '.join(q.id for q in self.questions)}")

    def earlier_functions(self, question):
        """The functions that the questions before ``question`` ask for (their references replace them)."""
        names = []
        for q in self.questions:
            if q is question:
                break
            if q.kind == "function":
                names.append(q.name)
        return names

    @property
    def max_score(self):
        return sum(round(q.points * 100) for q in self.questions) / 100


def module_name(exercise):
    """The spec module of an exercise id.

    >>> module_name("ex01-rigid-bodies")
    'grading.specs.ex01_rigid_bodies'
    """
    return "grading.specs." + exercise.replace("-", "_")


def exercise_ids():
    """Every exercise that has a spec module in grading/specs/, in order (found, not listed).

    >>> exercise_ids()[0]
    'ex01-rigid-bodies'
    """
    from . import specs

    return sorted(m.name.replace("_", "-") for m in pkgutil.iter_modules(specs.__path__) if m.name.startswith("ex"))


def load_spec(exercise):
    """The Spec of an exercise id; ValueError naming the known ids if there is none."""
    if exercise not in exercise_ids():
        raise ValueError(f"unknown exercise {exercise!r}; expected one of: {', '.join(exercise_ids())}")
    module = importlib.import_module(module_name(exercise))
    if module.EXERCISE != exercise:
        raise ValueError(f"{module.__name__} says EXERCISE = {module.EXERCISE!r}; its file name says {exercise!r}")
    return Spec(module.EXERCISE, list(module.QUESTIONS))

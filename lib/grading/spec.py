"""What an exercise grades: questions, their cases (public, hidden, randomized) and how to compare.

One spec module per exercise (``grading.specs.exNN_name``) defines ``EXERCISE`` and
``QUESTIONS``. Expected values are never written here: they are computed from the solution
master (see :mod:`grading.reference`).

>>> q = Question("q1", "skew", points=2, cases=[Case("x axis", ([1, 0, 0],), visibility="visible")])
>>> [c.name for c in q.all_cases()], q.public_cases()[0].visibility
(['x axis'], 'visible')
"""

import importlib
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .compare import Allclose

#: Gradescope visibilities. "visible" cases are the public ones, run by check() too.
VISIBILITIES = ("visible", "after_published", "hidden")


@dataclass(frozen=True)
class Case:
    """One call of the student's function (or one look-up of a value): its arguments and visibility."""

    name: str
    args: tuple = ()
    visibility: str = "after_published"
    atol: float | None = None

    def __post_init__(self):
        if self.visibility not in VISIBILITIES:
            raise ValueError(f"case {self.name!r}: visibility must be one of {VISIBILITIES}; got {self.visibility!r}")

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
    """A graded question: the student's function ``name`` (or a value, kind="value"), its points and cases."""

    id: str
    name: str
    points: float
    cases: list = field(default_factory=list)
    random: RandomCases | None = None
    compare: object = Allclose()
    kind: str = "function"
    title: str = ""

    def all_cases(self):
        drawn = self.random.cases() if self.random else []
        return list(self.cases) + drawn

    def public_cases(self):
        return [c for c in self.all_cases() if c.public]


@dataclass(frozen=True)
class Spec:
    exercise: str
    questions: list

    def question(self, qid):
        for q in self.questions:
            if q.id == qid:
                return q
        raise KeyError(f"exercise {self.exercise} has no question {qid!r}; it has {', '.join(q.id for q in self.questions)}")

    @property
    def max_score(self):
        return sum(q.points for q in self.questions)


def module_name(exercise):
    """The spec module of an exercise id.

    >>> module_name("ex01-rigid-bodies")
    'grading.specs.ex01_rigid_bodies'
    """
    return "grading.specs." + exercise.replace("-", "_")


def exercise_ids():
    """Every exercise that has a spec, in order.

    >>> exercise_ids()[0]
    'ex01-rigid-bodies'
    """
    from . import specs

    return list(specs.EXERCISES)


def load_spec(exercise):
    """The Spec of an exercise id; ValueError naming the known ids if there is none."""
    if exercise not in exercise_ids():
        raise ValueError(f"unknown exercise {exercise!r}; expected one of: {', '.join(exercise_ids())}")
    module = importlib.import_module(module_name(exercise))
    return Spec(module.EXERCISE, list(module.QUESTIONS))

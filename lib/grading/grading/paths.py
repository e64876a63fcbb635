"""Where the grader finds the solution masters and writes the exercises.

The repository layout is the default; ``GRADING_SOLUTIONS`` overrides the masters' folder (the
Gradescope autograder sets it to its own copy).
"""

import os
from pathlib import Path

#: The repository root when the grader runs from the source tree (lib/grading/grading/ -> the root).
REPO = Path(__file__).resolve().parents[3]


def solutions_dir():
    return Path(os.environ.get("GRADING_SOLUTIONS", REPO / "solutions"))


def exercises_dir():
    return REPO / "exercises"


def master_path(exercise):
    return solutions_dir() / f"{exercise}.ipynb"

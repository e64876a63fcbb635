"""Where the grader finds the solution masters and its shipped public cases.

``GRADING_SOLUTIONS`` names the masters' folder (the Gradescope autograder sets it to its own copy);
unset, the grader runs from a checkout of the book and reads its ``solutions/``.
"""

import os
from pathlib import Path

#: The masters of a checkout of the book (lib/grading/grading/ -> the root's solutions/).
CHECKOUT_SOLUTIONS = Path(__file__).resolve().parents[3] / "solutions"

#: The public cases and their expected answers, shipped inside the package (written by ``make exercises``).
PUBLIC = Path(__file__).parent / "public"


def solutions_dir():
    return Path(os.environ.get("GRADING_SOLUTIONS", CHECKOUT_SOLUTIONS))


def master_path(exercise):
    return solutions_dir() / f"{exercise}.ipynb"

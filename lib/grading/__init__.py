"""grading: the book's autograder. ``from grading import check`` gives the notebooks' self-check.

Run ``python -m grading --help`` for the instructor's commands (grade, batch, gradescope,
generate, execute).
"""

from .selfcheck import check

__all__ = ["check"]

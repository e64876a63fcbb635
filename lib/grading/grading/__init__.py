"""grading: the book's autograder. ``from grading import check`` gives the notebooks' self-check.

Run ``python -m grading --help`` for the instructor's commands (grade, batch, gradescope,
generate, execute). ``check`` is loaded on first use, so the command line starts quickly.
"""

__all__ = ["check"]


def __getattr__(name):
    if name == "check":
        from .selfcheck import check

        return check
    raise AttributeError(f"module 'grading' has no attribute {name!r}")

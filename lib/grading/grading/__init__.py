"""grading: the book's autograder. ``from grading import check`` gives the notebooks' self-check.

Run ``python -m grading --help`` for the instructor's commands (grade, batch, gradescope,
generate, execute). ``check`` is loaded on first use, so the command line starts quickly.

The runtime (grade, batch, report, self-check, the sandbox) is this package; the authoring tools,
which need a checkout of the book, are :mod:`grading.authoring`.
"""

__all__ = ["check"]


def __getattr__(name):
    if name == "check":
        from .selfcheck import check

        return check
    raise AttributeError(f"module 'grading' has no attribute {name!r}")

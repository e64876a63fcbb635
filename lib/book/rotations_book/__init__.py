"""The book's own package: its notation, registered with booktie, and the checks its chapters call.

A chapter imports its checks from here (``from rotations_book import tie, check_numeric``), so that
the book's notation (:mod:`rotations_book.notation`) is registered before any display is read.
"""

from booktie.checks import check_equation, check_numeric, check_property, tie, untied
from booktie.reader import Fn

from . import notation

__all__ = ["Fn", "check_equation", "check_numeric", "check_property", "notation", "tie", "untied"]

"""Where a label's TeX is: the labelled display equations of a MyST book, read as MyST reads them.

The one scanner of display equations: the book build, the ties, the grader's equation numbers and the
tests all read the chapters through :func:`display_equations`.
"""

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from .errors import TieError

#: The chapters of a book, relative to its root: where :func:`find_equation` looks for a label.
CHAPTERS = "chapters/*.md"


def book_root(start=None):
    """The folder of the book's sources (it holds _toc.yml), from ``start`` (default: the working
    directory) upwards; None when the chapter runs outside the book (a downloaded notebook)."""
    folder = Path(start or os.getcwd()).resolve()
    for candidate in (folder, *folder.parents):
        if (candidate / "_toc.yml").is_file() and any(candidate.glob(CHAPTERS)):
            return candidate
    return None


@dataclass(frozen=True)
class DisplayEquation:
    """A display equation of a chapter, as the book renders it."""

    chapter: str
    line: int
    label: str
    tex: str


def display_equations(markdown, chapter, line_offset=0):
    """The display equations in MyST markdown, with their labels (None when unlabelled).

    Parsed with MyST's own markdown-it configuration: ``$$ ... $$ (label)``, ```{math}``` blocks
    with ``:label:``, bare amsmath environments (which cannot carry a label), recursively inside
    directives such as ``{prf:proposition}``.
    """
    from myst_parser.config.main import MdParserConfig
    from myst_parser.mdit_to_docutils.base import DocutilsRenderer
    from myst_parser.parsers.mdit import create_md_parser

    parser = create_md_parser(MdParserConfig(enable_extensions={"dollarmath", "amsmath", "colon_fence"}), DocutilsRenderer)
    found = []
    for token in parser.parse(markdown):
        line = line_offset + (token.map[0] + 1 if token.map else 0)
        if token.type in ("math_block", "math_block_label"):
            label = token.info if token.type == "math_block_label" else None
            found.append(DisplayEquation(chapter, line, label or None, token.content.strip()))
        elif token.type == "amsmath":
            found.append(DisplayEquation(chapter, line, None, token.content.strip()))
        elif token.type in ("fence", "colon_fence") and token.info.startswith("{"):
            directive = token.info.split("}")[0][1:].strip()
            options, body = _directive_body(token.content)
            if directive == "math":
                found.append(DisplayEquation(chapter, line, options.get("label"), body.strip()))
            elif directive not in ("code-cell", "code-block", "code"):
                found.extend(display_equations(body, chapter, line))
    return found


def _directive_body(content):
    lines = content.splitlines()
    options = {}
    while lines and lines[0].strip().startswith(":") and lines[0].strip().count(":") >= 2:
        name, _, value = lines.pop(0).strip()[1:].partition(":")
        options[name] = value.strip()
    return options, "\n".join(lines)


def chapter_equations(path):
    """The display equations of one MyST notebook, with their lines in its file: the file read as MyST
    markdown, whose code cells (```{code-cell}``` fences) hold none."""
    return display_equations(Path(path).read_text(encoding="utf-8"), Path(path).name)


@lru_cache(maxsize=64)
def _equations_of(path, mtime):
    return {eq.label: eq for eq in chapter_equations(path) if eq.label}


def find_equation(label, root=None):
    """The DisplayEquation labelled ``label`` in the book's chapters, or None outside the book."""
    root = root or book_root()
    if root is None:
        return None
    for path in sorted(root.glob(CHAPTERS)):
        found = _equations_of(path, path.stat().st_mtime).get(label)
        if found:
            return found
    raise TieError(f"{label}: no display equation of the book carries this label")


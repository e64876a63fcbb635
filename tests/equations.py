"""Find the display equations of the chapters and the executable checks that name them.

Markdown is parsed with MyST's own markdown-it configuration, so what counts as a display
equation here is what the book renders as one: `$$ ... $$` (label after it as `(eq-name)`),
```{math}``` blocks (`:label:`), and bare amsmath environments (which cannot carry a label
and therefore count as unlabelled). Directive bodies ({prf:proof}, {exercise}, ...) are searched
recursively.
"""

import ast
import re
from dataclasses import dataclass
from pathlib import Path

import jupytext
from myst_parser.config.main import MdParserConfig
from myst_parser.parsers.mdit import create_md_parser
from myst_parser.mdit_to_docutils.base import DocutilsRenderer

CHECK_FUNCTIONS = {"check_equation", "check_numeric", "check_property"}
CHAPTERS = Path(__file__).resolve().parent.parent / "chapters"
_PARSER = create_md_parser(MdParserConfig(enable_extensions={"dollarmath", "amsmath", "colon_fence"}), DocutilsRenderer)
_OPTION = re.compile(r"^:[\w-]+:(.*)$")


@dataclass(frozen=True)
class Equation:
    chapter: str
    line: int
    label: str | None
    tex: str


def _directive_body(content):
    """Split a directive's body into its :option: values and the remaining text."""
    lines = content.splitlines()
    options = {}
    while lines and _OPTION.match(lines[0].strip()):
        name, _, value = lines.pop(0).strip()[1:].partition(":")
        options[name] = value.strip()
    return options, "\n".join(lines)


def display_equations(markdown, chapter, line_offset=0):
    """All display equations in a markdown string, with their labels (None when unlabelled)."""
    found = []
    for token in _PARSER.parse(markdown):
        line = line_offset + (token.map[0] + 1 if token.map else 0)
        if token.type in ("math_block", "math_block_label"):
            label = token.info if token.type == "math_block_label" else None
            found.append(Equation(chapter, line, label or None, token.content.strip()))
        elif token.type == "amsmath":
            found.append(Equation(chapter, line, None, token.content.strip()))
        elif token.type in ("fence", "colon_fence") and token.info.startswith("{"):
            directive = token.info.split("}")[0][1:].strip()
            options, body = _directive_body(token.content)
            if directive == "math":
                found.append(Equation(chapter, line, options.get("label"), body.strip()))
            elif directive not in ("code-cell", "code-block", "code"):
                found.extend(display_equations(body, chapter, line))
    return found


def checked_labels(source):
    """Labels named as the first (string literal) argument of a check_* call in Python source."""
    labels = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call) and node.args:
            name = getattr(node.func, "id", None) or getattr(node.func, "attr", None)
            first = node.args[0]
            if name in CHECK_FUNCTIONS and isinstance(first, ast.Constant) and isinstance(first.value, str):
                labels.add(first.value)
    return labels


def scan_chapter(path):
    """(equations, checked labels) of one MyST notebook."""
    notebook = jupytext.read(path)
    equations, checks = [], set()
    for cell in notebook.cells:
        if cell.cell_type == "markdown":
            equations.extend(display_equations(cell.source, path.name))
        elif cell.cell_type == "code":
            checks |= checked_labels(cell.source)
    return equations, checks

"""What the executed chapters show a reader: no `False`, memory address, traceback or warning.

Reads the executed notebooks of the built book (`make book` writes them, with outputs, to
_build/html/_sources/chapters/*.ipynb, the chapters' .ipynb downloads).
"""

import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
EXECUTED = ROOT / "_build" / "html" / "_sources" / "chapters"
CHAPTERS = sorted(p.stem for p in (ROOT / "chapters").glob("*.md"))

FORBIDDEN = {
    "a bare False (a failed sympy.Eq or comparison shown instead of checked)": re.compile(r"\bFalse\b"),
    "a memory address": re.compile(r"\bat 0x[0-9a-fA-F]{4,}|<[^<>]* 0x[0-9a-fA-F]{4,}>"),
    "a traceback": re.compile(r"Traceback \(most recent call last\)"),
}


def shown_texts(cell):
    """(kind, text) of every output of a code cell that a reader sees as text."""
    for output in cell.get("outputs", []):
        if output.output_type == "stream":
            yield f"stream {output.name}", output.text
        elif output.output_type == "error":
            yield "error", f"{output.ename}: {output.evalue}"
        else:
            for mime in ("text/plain", "text/latex", "text/markdown"):
                if mime in output.get("data", {}):
                    yield mime, output.data[mime]


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_outputs_are_clean(chapter):
    path = EXECUTED / f"{chapter}.ipynb"
    assert path.exists(), f"no executed notebook at {path}: run `make book` first"
    notebook = nbformat.read(path, as_version=4)
    code_cells = [cell for cell in notebook.cells if cell.cell_type == "code"]
    assert any(cell.get("outputs") for cell in code_cells), f"{path}: no outputs at all (not executed?)"
    problems = []
    for number, cell in enumerate(code_cells, 1):
        for kind, text in shown_texts(cell):
            if kind in ("error", "stream stderr"):
                problems.append(f"code cell {number}: {kind} output: {text[:200]!r}")
            for what, pattern in FORBIDDEN.items():
                if pattern.search(text):
                    problems.append(f"code cell {number}: {kind} shows {what}: {text[:200]!r}")
    assert not problems, f"{chapter}:\n" + "\n".join(problems)


def test_the_scan_catches_what_it_forbids():
    cell = nbformat.v4.new_code_cell(
        outputs=[
            nbformat.v4.new_output("execute_result", data={"text/plain": "False"}),
            nbformat.v4.new_output("stream", name="stdout", text="<Figure object at 0x7f3a2b1c>\n"),
            nbformat.v4.new_output("stream", name="stderr", text="UserWarning: careful\n"),
        ]
    )
    texts = list(shown_texts(cell))
    assert [kind for kind, _ in texts] == ["text/plain", "stream stdout", "stream stderr"]
    assert FORBIDDEN["a bare False (a failed sympy.Eq or comparison shown instead of checked)"].search(texts[0][1])
    assert FORBIDDEN["a memory address"].search(texts[1][1])
    assert not any(pattern.search("eq-so3: holds symbolically") for pattern in FORBIDDEN.values())

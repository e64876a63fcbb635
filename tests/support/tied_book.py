"""The book's displayed equations and the tie records its executed chapters left behind.

``make book`` executes every chapter; each ``tie(...)`` and ``untied=`` declaration leaves a record
in the cell's output (booktie.records). The build copies each executed notebook, outputs included,
to _build/html/_sources/chapters/ (the chapter's .ipynb download), where the tests read them.
A record is read with the book's notation, which importing this module registers (rotations_book).
"""

from collections import defaultdict
from functools import cache
from pathlib import Path

import nbformat

import rotations_book  # noqa: F401 (registers the book's notation, with which the records are read)
from booktie.records import records_in
from booktie.sources import chapter_equations

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted((ROOT / "chapters").glob("*.md"))
EXECUTED = ROOT / "_build" / "html" / "_sources" / "chapters"


def executed_notebook(chapter):
    path = EXECUTED / f"{chapter.stem}.ipynb"
    if not path.exists():
        raise FileNotFoundError(f"no executed notebook at {path}: run `make book` first")
    return nbformat.read(path, as_version=4)


@cache
def book():
    """(display equations of every chapter, {label: [tie records]})."""
    equations, records = [], defaultdict(list)
    for chapter in CHAPTERS:
        equations.extend(chapter_equations(chapter))
        for data in records_in(executed_notebook(chapter)):
            records[data["label"]].append(data)
    return equations, dict(records)


def tied_equations():
    """(label, displayed TeX, [tied records]) for every labelled display with a tie record."""
    equations, records = book()
    found = []
    for eq in equations:
        tied = [r for r in records.get(eq.label, []) if r["status"] == "tied"]
        if eq.label and tied:
            found.append((eq.label, eq.tex, tied))
    return found

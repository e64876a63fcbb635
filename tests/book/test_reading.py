"""The chapters read as a textbook: the checks folded, the visible code short and teaching.

Read from the MyST sources (no build). A *check cell* calls one of the check functions; it must be
tagged ``check`` (folded in the HTML, left out of the PDF: booktie.sphinx) and ``hide-cell`` (the
fold, kept in the notebook a reader downloads). Every other cell that a reader sees computes what
the text reads, and there is little of it: at most :data:`MAX_CODE_PER_PROSE` visible code lines per
prose line (counting non-blank lines; a cell tagged ``hide-*`` or ``remove-*`` is not visible), and
no code line longer than :data:`MAX_LINE` characters, folded or not, so that nothing scrolls sideways.
"""

from pathlib import Path

import jupytext
import pytest

from tests.support.check_cells import CHECK_CALL

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted((ROOT / "chapters").glob("*.md"))
MAX_CODE_PER_PROSE = 0.4
MAX_LINE = 88
CHECK_TAGS = {"check", "hide-cell"}


def tags(cell):
    return set(cell.metadata.get("tags", []))


def visible(cell):
    return not any(tag.startswith(("hide-", "remove-")) for tag in tags(cell))


def nonblank(text):
    return sum(1 for line in text.splitlines() if line.strip())


def reading_figures(notebook):
    """(prose lines, visible code lines, [(cell number, line) too long], [cell numbers of unfolded checks])."""
    prose = sum(nonblank(c.source) for c in notebook.cells if c.cell_type == "markdown")
    code = [c for c in notebook.cells if c.cell_type == "code"]
    shown = sum(nonblank(c.source) for c in code if visible(c))
    too_long = [(n, line) for n, c in enumerate(code, 1) for line in c.source.splitlines() if len(line) > MAX_LINE]
    unfolded = [n for n, c in enumerate(code, 1) if CHECK_CALL.search(c.source) and not CHECK_TAGS <= tags(c)]
    return prose, shown, too_long, unfolded


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda p: p.stem)
def test_chapter_reads_as_a_textbook(chapter, summary):
    prose, shown, too_long, unfolded = reading_figures(jupytext.read(chapter))
    summary(f"{chapter.stem}: {shown} visible code lines per {prose} prose lines = {shown / prose:.2f}")
    assert not unfolded, f"code cells {unfolded} call a check but are not tagged {sorted(CHECK_TAGS)}"
    assert not too_long, f"code lines over {MAX_LINE} characters: " + "; ".join(f"cell {n}: {line[:60]}..."
                                                                             for n, line in too_long[:5])
    assert shown / prose <= MAX_CODE_PER_PROSE, f"{shown / prose:.2f} visible code lines per prose line"


def test_the_figures_see_what_they_count():
    notebook = jupytext.reads("""# A title

Two lines
of prose.

```{code-cell} ipython3
x = 1
tie("eq-a", x)
```

```{code-cell} ipython3
:tags: [check, hide-cell]
check_numeric("eq-b", 1, 1)
```

```{code-cell} ipython3
:tags: [hide-input]
y = 2  # a figure's code, folded
```
""", fmt="myst")
    assert reading_figures(notebook) == (3, 2, [], [1])

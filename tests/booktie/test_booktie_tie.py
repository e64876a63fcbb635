"""booktie's tie on its own: a display held to what was derived, its record, the MyST scanner, the
mutants, and the renderer that hides the records. No book's notation is used."""

import json

import nbformat
import pytest
import sympy as sp

from booktie import checks
from booktie.checks import tie, untied
from booktie.errors import TieError
from booktie.marks import Mark, mark_of
from booktie.mutate import mutants, rewrites
from booktie.records import from_record, record, records_by_cell, records_in
from booktie.renderer import MIME, HideTieRecords
from booktie.sources import display_equations, find_equation
from booktie.tie import Tie

x, t = sp.symbols("x t")

MYST = r"""
# A chapter

$$
x + x = 2x
$$ (eq-double)

```{math}
:label: eq-square
(x + 1)^2 = x^2 + 2x + 1
```

:::{prf:proposition}
$$
\sin^2 t + \cos^2 t = 1
$$ (eq-pythagoras)
:::

```{code-cell} ipython3
s = "$$ not an equation $$"
```
"""


def test_the_scanner_finds_each_labelled_display_as_myst_reads_it():
    found = {eq.label: eq.tex for eq in display_equations(MYST, "demo.md")}
    assert found == {"eq-double": "x + x = 2x", "eq-square": "(x + 1)^2 = x^2 + 2x + 1",
                     "eq-pythagoras": r"\sin^2 t + \cos^2 t = 1"}


def test_find_equation_reads_the_book_folder(tmp_path):
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: intro\n")
    (tmp_path / "chapters").mkdir()
    (tmp_path / "chapters" / "01-demo.md").write_text(MYST)
    assert find_equation("eq-square", tmp_path).tex == "(x + 1)^2 = x^2 + 2x + 1"
    with pytest.raises(TieError, match="no display equation of the book carries this label"):
        find_equation("eq-missing", tmp_path)


def test_a_tie_holds_the_display_and_names_the_entry_that_differs(capsys):
    tie("eq-square", (x + 1) ** 2, bind={"x": x}, tex="(x + 1)^2 = x^2 + 2x + 1")
    assert "tied to its check (2 sides)" in capsys.readouterr().out
    with pytest.raises(TieError, match=r"entry \(0, 0\) of displayed - derived is -2\*x"):
        tie("eq-square", (x + 1) ** 2, bind={"x": x}, tex="(x + 1)^2 = x^2 + 1")
    with pytest.raises(TieError, match="one-line reason"):
        untied("eq-square", " ")


def test_a_record_ties_the_same_display_again_and_rejects_a_typo():
    the_tie = Tie("eq-pythagoras", [sp.Integer(1)], {"t": t}, trig=[t])
    tex = r"\sin^2 t + \cos^2 t = 1"
    data = json.loads(json.dumps(record(the_tie, tex)))  # as the notebook stores it
    again = from_record(data)
    again.check(tex)
    with pytest.raises(TieError):
        again.check(r"\sin^2 t - \cos^2 t = 1")


def test_the_exact_route_settles_identities_and_no_near_miss():
    """Exact rational arithmetic at random points: an identity on the unit sphere and the circle is 0 at
    each; an expression off by a term too small for any float (1e-40 x), or true only for a float's
    rounding, or true only on the circle of an angle it does not see, is not."""
    w = sp.Matrix(sp.symbols("w1:4"))
    a, b = sp.symbols("a b")
    on_sphere = Tie("demo", [], unit=[w])
    assert on_sphere.vanishes_exactly((w.T * w)[0] - 1)
    assert on_sphere.vanishes_exactly(sp.sin(a + b) - sp.sin(a) * sp.cos(b) - sp.cos(a) * sp.sin(b))
    assert not on_sphere.vanishes_exactly((w.T * w)[0] - 1 + sp.Rational(1, 10**40) * w[0])
    assert not on_sphere.vanishes_exactly(sp.Float(0.1, 15) * 3 - sp.Rational(3, 10))
    assert not on_sphere.vanishes_exactly(sp.sin(a / 2) ** 2 + sp.cos(a / 2) ** 2 - 1)  # a/2: two free values
    assert not Tie("demo", []).vanishes_exactly((w.T * w)[0] - 1)  # no unit vector declared


def test_a_display_settled_exactly_says_so_in_its_record_and_mark(capsys):
    a = sp.Symbol("a")
    the_tie = Tie("eq-pythagoras", [sp.Integer(1)], {"t": a})
    assert the_tie.check(r"\sin^2 t + \cos^2 t = 1") == 2
    data = record(the_tie, r"\sin^2 t + \cos^2 t = 1")
    assert (data["exact_sides"], data["numeric_sides"]) == (1, 0)  # the side "1" is 1 without arithmetic
    assert mark_of([data]).text == "checked: exactly at 3 random rational points"
    with pytest.raises(TieError, match="not what the check derived"):
        the_tie.check(r"\sin^2 t + \cos^2 t + 10^{-40} t = 1")


def test_every_mutant_of_a_display_fails_its_tie_and_every_rewrite_passes():
    tex = "(x + 1)^2 = x^2 + 2x + 1"
    the_tie = Tie("eq-square", [(x + 1) ** 2], {"x": x})
    edits = mutants(tex)
    assert {e.kind for e in edits} >= {"sign", "coefficient"}
    for edit in edits:
        with pytest.raises(TieError):
            the_tie.check(edit.tex)
    for edit in rewrites(tex):
        the_tie.check(edit.tex)


def test_records_are_found_in_a_notebook_and_hidden_from_the_page():
    data = record(Tie("eq-double", [2 * x], {"x": x}), "x + x = 2x")
    cell = nbformat.v4.new_code_cell("tie(...)", outputs=[
        nbformat.v4.new_output("display_data", data={"text/plain": "tied", MIME: data}),
        nbformat.v4.new_output("stream", name="stdout", text="printed"),
    ])
    assert records_in(nbformat.v4.new_notebook(cells=[cell])) == [data]

    class Output:
        mime_type = MIME

    assert HideTieRecords.handle_mime(None, Output(), False) == []
    Output.mime_type = "text/plain"
    assert HideTieRecords.handle_mime(None, Output(), False) is None


def test_an_untied_record_says_how_its_check_checks_and_the_mark_says_it(monkeypatch):
    published = []
    monkeypatch.setattr(checks, "publish", lambda data, summary: published.append(data))
    checks.check_numeric("eq-bound", [1.0], [1.0], atol=1e-9, untied="an inequality")
    checks.check_property("eq-set", True, "a set", untied="a set")
    assert [(d["label"], d["checked"]) for d in published] == [("eq-bound", "numerically, atol 1e-09"),
                                                               ("eq-set", "as a property")]
    assert mark_of(published[:1]) == Mark("untied", "untied: checked numerically, atol 1e-09", "an inequality")
    tied = record(Tie("eq-double", [2 * x], {"x": x}), "x + x = 2x")
    assert mark_of([tied]).text == "checked: symbolic"
    with pytest.raises(ValueError, match="has none"):
        mark_of([])


def test_records_are_found_with_the_index_of_their_cell():
    data = record(Tie("eq-double", [2 * x], {"x": x}), "x + x = 2x")
    cells = [nbformat.v4.new_markdown_cell("text"), nbformat.v4.new_code_cell("x = 1"),
             nbformat.v4.new_code_cell("tie(...)", outputs=[nbformat.v4.new_output("display_data", data={MIME: data})])]
    assert records_by_cell(nbformat.v4.new_notebook(cells=cells)) == [(2, data)]

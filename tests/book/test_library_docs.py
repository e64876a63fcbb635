"""The library's reference: every public function has a NumPy-style docstring that links an
existing equation of the book, documents every parameter and names the formula a one-item call runs, and the appendix page
(library.md, built by `make book`) shows every one of them."""

import inspect
import re
from pathlib import Path

import pytest

import rigidbody as rb
from booktie.sources import chapter_equations
from rigidbody import plot

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "library.md"
BUILT_PAGE = ROOT / "_build" / "html" / "library.html"
#: the labels of the book's display equations, read as the book reads them (booktie.sources)
LABELS = {eq.label for chapter in (ROOT / "chapters").glob("*.md") for eq in chapter_equations(chapter) if eq.label}
SECTIONS = ("Parameters", "Returns", "Raises", "Examples")


def docstring(name):
    return inspect.getdoc(getattr(rb, name))


@pytest.mark.parametrize("name", rb.__all__)
def test_each_public_function_has_the_sections_of_a_reference(name):
    text = docstring(name)
    missing = [section for section in SECTIONS if f"\n{section}\n{'-' * len(section)}\n" not in text]
    assert not missing, f"{name}: no {', '.join(missing)} section"


@pytest.mark.parametrize("name", rb.__all__)
def test_each_public_function_links_an_equation_of_the_book(name):
    labels = re.findall(r":eq:`([\w-]+)`", docstring(name))
    assert labels, f"{name}: no :eq: reference to the equation it computes"
    assert set(labels) <= LABELS, f"{name}: no such equation in chapters/: {set(labels) - LABELS}"


def sections(text):
    """The numpydoc sections of a rendered docstring: {title: its lines}, a title being a line
    underlined by dashes of its length."""
    lines = text.splitlines()
    found, title = {}, None
    for line, underline in zip(lines, [*lines[1:], ""], strict=True):
        if underline and set(underline) == {"-"} and len(underline) == len(line) and line.strip():
            title = line
            found[title] = []
        elif title is not None and set(line) != {"-"}:
            found[title].append(line)
    return found


@pytest.mark.parametrize("name", rb.__all__)
def test_each_docstring_is_rendered_and_documents_every_parameter(name):
    """Every fragment of rigidbody._docs is filled in, and Parameters names each parameter of the signature."""
    text = docstring(name)
    assert "%(" not in text, f"{name}: a docstring fragment was not filled in"
    documented = {part.strip() for line in sections(text).get("Parameters", []) if line and not line.startswith(" ")
                  for part in line.split(" : ")[0].split(",")}
    parameters = set(inspect.signature(getattr(rb, name)).parameters)
    assert parameters <= documented, f"{name}: Parameters does not document {parameters - documented}"


@pytest.mark.parametrize("name", sorted(set(rb.__all__) - {"expm_series"}))
def test_each_docstring_says_which_formula_a_call_runs(name):
    """The Notes of a function with two paths name its one-item formula, which exists in rigidbody.formulas."""
    notes = "\n".join(sections(docstring(name)).get("Notes", []))
    named = re.findall(r"``formulas\.(\w+)``", notes)
    assert named, f"{name}: the Notes do not name the one-item formula"
    assert all(hasattr(rb.formulas, formula) for formula in named), f"{name}: no such formula in {named}"


def test_the_equation_labels_were_found():
    assert {"eq-rodrigues", "eq-log-atan2", "eq-skew", "eq-so3", "eq-omega-s"} <= LABELS


def test_the_library_page_lists_every_public_function():
    text = PAGE.read_text(encoding="utf-8")
    for name in rb.__all__:
        assert re.search(rf"^   {name}$", text, re.M), f"library.md: {name} missing from the summary"
        assert f".. autofunction:: rigidbody.{name}\n" in text, f"library.md: no autofunction for {name}"
    assert ".. automodule:: rigidbody.plot\n   :members:" in text


@pytest.mark.book
def test_the_built_library_page_shows_every_function_and_the_one_item_formulas():
    assert BUILT_PAGE.exists(), f"no built library page at {BUILT_PAGE}: run `make book` first"
    html = BUILT_PAGE.read_text(encoding="utf-8")
    public_plot = [name for name, f in inspect.getmembers(plot, inspect.isfunction) if f.__module__ == plot.__name__ and not name.startswith("_")]
    for name in rb.__all__:
        assert f'id="rigidbody.{name}"' in html, f"library.html: {name} not documented"
    for name in public_plot:
        assert f'id="rigidbody.plot.{name}"' in html, f"library.html: plot.{name} not documented"
    for formula in ("def rot(axis, theta):", "def exp3(w):", "def log3(R):"):
        assert formula in re.sub(r"<[^>]+>", "", html), f"library.html: the one-item {formula!r} is not shown"

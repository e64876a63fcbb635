"""The library's reference: every public function has a NumPy-style docstring that links an
existing equation of the book and says which path a call takes, and the appendix page
(library.md, built by `make book`) shows every one of them."""

import inspect
import re
from pathlib import Path

import pytest

import rigidbody as rb
from rigidbody import plot

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "library.md"
BUILT_PAGE = ROOT / "_build" / "html" / "library.html"
LABELS = {
    label
    for chapter in (ROOT / "chapters").glob("*.md")
    for label in re.findall(r"^\$\$ \((eq-[\w-]+)\)$|:label: (eq-[\w-]+)", chapter.read_text(encoding="utf-8"), re.M)
    for label in label
    if label
}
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


@pytest.mark.parametrize("name", sorted(set(rb.__all__) - {"expm_series"}))
def test_each_docstring_says_which_path_a_call_takes(name):
    assert re.search(r"one-item path \(``_one\.\w+", docstring(name)), f"{name}: the Notes do not name the one-item path"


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
    for formula in ("def rot(wx, wy, wz, theta):", "def exp3(x, y, z):", "def log3(R):"):
        assert formula in re.sub(r"<[^>]+>", "", html), f"library.html: the one-item {formula!r} is not shown"

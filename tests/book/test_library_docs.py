"""The library's reference: every public function has a NumPy-style docstring that links an
existing equation of the book, documents every parameter and names the formula a one-item call runs, and the appendix page
(library.md, built by `make book`) shows every one of them."""

import importlib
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
#: the longest code line the PDF edition prints without wrapping it (it wraps past about 90 characters)
PDF_CODE_WIDTH = 88
_PAGE_TEXT = PAGE.read_text(encoding="utf-8")
#: the functions library.md documents with autofunction, e.g. "rigidbody.skew"
AUTOFUNCTIONS = re.findall(r"^\.\. autofunction:: ([\w.]+)$", _PAGE_TEXT, re.M)
#: (file, object) of each literalinclude with a :pyobject: in library.md, e.g. ("lib/rigidbody/rigidbody/formulas.py", "rot")
PYOBJECTS = re.findall(r"^```\{literalinclude\} (\S+)\n(?::\w+:.*\n)*?:pyobject: ([\w.]+)$", _PAGE_TEXT, re.M)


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


def documented(name):
    """The object a dotted name of library.md stands for: "rigidbody.skew" -> rigidbody.skew."""
    module, attribute = name.rsplit(".", 1)
    return getattr(importlib.import_module(module), attribute)


def module_of(path):
    """The imported module of a source file of the repository, named by the packages (folders with
    an __init__.py) that hold it: lib/rigidbody/rigidbody/formulas.py -> rigidbody.formulas."""
    path = (ROOT / path).resolve()
    parts = [path.stem]
    folder = path.parent
    while (folder / "__init__.py").exists():
        parts.insert(0, folder.name)
        folder = folder.parent
    module = importlib.import_module(".".join(parts))
    assert Path(module.__file__).resolve() == path, f"{path} is not the file of the imported {module.__name__}"
    return module


def too_wide(lines):
    return [f"{len(line)}: {line}" for line in lines if len(line) > PDF_CODE_WIDTH]


def test_the_width_tests_found_the_documented_functions_and_included_formulas():
    assert len(AUTOFUNCTIONS) >= len(rb.__all__)
    assert {name for _, name in PYOBJECTS} >= {"rot", "exp3", "log3"}


@pytest.mark.parametrize("name", AUTOFUNCTIONS)
def test_each_documented_example_fits_the_pdf_width(name):
    """Every line of the Examples of a function on the library page (doctests, their output, their
    comments) fits the PDF edition's code width, as the page renders it (inspect.cleandoc)."""
    examples = sections(inspect.getdoc(documented(name))).get("Examples", [])
    wide = too_wide(examples)
    assert not wide, f"{name}: Examples lines over {PDF_CODE_WIDTH} characters:\n" + "\n".join(wide)


#: what ``automodule:: rigidbody.plot`` with ``:members:`` shows: its public functions and classes
PLOT_MEMBERS = sorted(name for name, member in vars(plot).items() if not name.startswith("_")
                      and (inspect.isfunction(member) or inspect.isclass(member)) and member.__module__ == plot.__name__)


@pytest.mark.parametrize("name", PLOT_MEMBERS)
def test_each_figure_helper_example_fits_the_pdf_width(name):
    """rigidbody.plot is on the page by automodule, its doctests in the docstrings' text."""
    lines = inspect.getdoc(getattr(plot, name)).splitlines()
    wide = too_wide([line for line in lines if line.startswith((">>>", "..."))])
    assert not wide, f"plot.{name}: doctest lines over {PDF_CODE_WIDTH} characters:\n" + "\n".join(wide)


@pytest.mark.parametrize(("path", "name"), PYOBJECTS)
def test_each_included_source_fits_the_pdf_width(path, name):
    """Every line of the source library.md shows with literalinclude :pyobject: (docstring
    included) fits the PDF edition's code width."""
    obj = module_of(path)
    for attribute in name.split("."):
        obj = getattr(obj, attribute)
    wide = too_wide(inspect.getsource(obj).splitlines())
    assert not wide, f"{path}::{name}: source lines over {PDF_CODE_WIDTH} characters:\n" + "\n".join(wide)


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

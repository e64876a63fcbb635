"""The book's own Sphinx extensions (_ext/), on a two-page book built in a temporary folder."""

import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
JUPYTER_BOOK = Path(sys.executable).parent / "jupyter-book"

CONFIG = f"""
title: extensions
execute:
  execute_notebooks: cache
  raise_on_error: true
sphinx:
  local_extensions:
    notebook_download: {ROOT / "_ext"}
    parallel_execution: {ROOT / "_ext"}
"""
TOC = "format: jb-book\nroot: first\nchapters:\n  - file: second\n"
NOTEBOOK = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
# {name}

```{{code-cell}} ipython3
print("{name}: " + str(6 * 7)){extra}
```
"""


def build(folder, second_extra=""):
    (folder / "_config.yml").write_text(CONFIG)
    (folder / "_toc.yml").write_text(TOC)
    (folder / "first.md").write_text(NOTEBOOK.format(name="first", extra=""))
    (folder / "second.md").write_text(NOTEBOOK.format(name="second", extra=second_extra))
    result = subprocess.run([str(JUPYTER_BOOK), "build", str(folder), "-W", "-n", "--keep-going", "-v"],
                            capture_output=True, text=True, timeout=300)
    return result.returncode, result.stdout + result.stderr


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    folder = tmp_path_factory.mktemp("book")
    returncode, log = build(folder)
    assert returncode == 0, log[-3000:]
    return folder, log


def test_notebooks_run_in_parallel_then_come_from_the_cache(book):
    _, log = book
    assert "executing 2 notebooks, 2 at a time" in log
    for name in ("first", "second"):
        assert re.search(rf"{name}\.md: executed in [\d.]+ s \(parallel\)", log), f"{name}.md was not run in parallel"
    assert log.count("Using cached notebook") == 2, "myst-nb ran a notebook again"


def test_each_notebook_page_offers_its_notebook_with_outputs(book):
    folder, _ = book
    html = folder / "_build" / "html"
    for name in ("first", "second"):
        assert f'href="_sources/{name}.ipynb"' in (html / f"{name}.html").read_text(encoding="utf-8")
        notebook = nbformat.read(html / "_sources" / f"{name}.ipynb", as_version=4)
        [cell] = [cell for cell in notebook.cells if cell.cell_type == "code"]
        assert cell.outputs[0]["text"] == f"{name}: 42\n"


def test_a_failing_notebook_still_fails_the_build_with_its_error(tmp_path):
    returncode, log = build(tmp_path, second_extra="\n1 / 0")
    assert returncode != 0
    assert "second.md: failed in parallel execution" in log
    assert "ZeroDivisionError" in log, "myst-nb did not report the cell's error"

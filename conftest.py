"""Collect the book's notebooks for nbval.

- chapters/*.md: MyST Markdown notebooks, read with jupytext and run in lax mode (they store no
  outputs; every cell must run without error).
- solutions/*.ipynb: run in strict mode, outputs compared with the committed ones
  (sanitized by tests/nbval_sanitize.cfg).
- exercises/*.ipynb: run in lax mode; unanswered questions raise in cells tagged raises-exception.
All run in the current environment's kernel (.venv), so `import rigidbody` works everywhere.
"""

from pathlib import Path
from unittest import mock

import jupytext
import nbval.plugin
from nbval.plugin import IPyNbFile

ROOT = Path(__file__).parent
SANITIZE = ROOT / "tests" / "nbval_sanitize.cfg"


class Notebook(IPyNbFile):
    """An nbval collector whose output comparison is chosen by the notebook's folder."""

    compare = False

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.compare_outputs = self.compare

    def get_sanitize_files(self):
        return [str(SANITIZE)] if SANITIZE.exists() else []


class MystNotebook(Notebook):
    """A chapter: MyST Markdown read by jupytext, run without comparing outputs."""

    def collect(self):
        with mock.patch.object(nbval.plugin.nbformat, "read", lambda path, as_version: jupytext.read(path)):
            yield from super().collect()


class StrictNotebook(Notebook):
    compare = True


def pytest_configure(config):
    config.option.nbval_current_env = True


def pytest_collect_file(file_path, parent):
    folder = file_path.parent
    if folder == ROOT / "chapters" and file_path.suffix == ".md":
        return MystNotebook.from_parent(parent, path=file_path)
    if folder == ROOT / "solutions" and file_path.suffix == ".ipynb":
        return StrictNotebook.from_parent(parent, path=file_path)
    if folder == ROOT / "exercises" and file_path.suffix == ".ipynb":
        return Notebook.from_parent(parent, path=file_path)
    return None

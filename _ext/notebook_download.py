"""Offer each executed chapter as a Jupyter notebook (.ipynb) in the page's download menu.

myst-nb writes the notebook of every MyST notebook page to ``<outdir>/../jupyter_execute``;
sphinx-book-theme adds a ".ipynb" entry to the download menu when the page context names an
``ipynb_source`` under ``_sources/``. This extension writes the notebook there, with its outputs,
and names it, so the download works in every build (``make book``, a private ``--path-output``
build, the benchmark).
"""

from contextlib import suppress
from pathlib import Path

import nbformat

EXECUTED_FOLDER = "jupyter_execute"


def executed_notebook(app, pagename):
    """The notebook of ``pagename`` with its outputs, or None when the page is not a notebook."""
    path = Path(app.outdir).parent / EXECUTED_FOLDER / f"{pagename}.ipynb"
    if not path.is_file():
        return None
    notebook = nbformat.read(path, as_version=4)
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    if code and not any(cell.outputs for cell in code):
        # myst-nb writes a notebook it took from its jupyter-cache without the outputs: add them
        from jupyter_cache import get_cache

        with suppress(KeyError):
            _, notebook = get_cache(app.env.mystnb_config.execution_cache_path).merge_match_into_notebook(notebook)
    return notebook


def offer_notebook(app, pagename, templatename, context, doctree):
    """Write the executed notebook of ``pagename`` into ``_sources/`` and name it in the context."""
    notebook = executed_notebook(app, pagename) if doctree is not None else None
    if notebook is None:
        return
    target = Path(app.outdir) / "_sources" / f"{pagename}.ipynb"
    target.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(notebook, target)
    context["ipynb_source"] = f"{pagename}.ipynb"


def setup(app):
    # before sphinx-book-theme builds its header buttons (priority 501)
    app.connect("html-page-context", offer_notebook, priority=500)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""Offer each executed chapter as a Jupyter notebook (.ipynb) in the page's download menu.

myst-nb writes the notebook of every MyST notebook page to ``<outdir>/../jupyter_execute``;
sphinx-book-theme adds a ".ipynb" entry to the download menu when the page context names an
``ipynb_source`` under ``_sources/``. This extension writes the notebook there, with its outputs,
and names it, so the download works in every build (``make book``, a private ``--path-output``
build, the benchmark). The theme copies the notebook itself only when a launch button (Binder,
Colab) is configured (sphinx-book-theme's ``header_buttons/launch.py``), and this book, which
works offline, configures none. The executed notebook comes from :func:`booktie.sphinx.executed_notebook`,
which also restores outputs that myst-nb took from jupyter-cache.
"""

from pathlib import Path

import nbformat

from booktie.sphinx import executed_notebook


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

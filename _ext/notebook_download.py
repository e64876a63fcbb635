"""Offer each executed chapter as a Jupyter notebook (.ipynb) in the page's download menu.

myst-nb writes the executed notebook of every MyST notebook page to ``<outdir>/../jupyter_execute``;
sphinx-book-theme adds a ".ipynb" entry to the download menu when the page context names an
``ipynb_source`` under ``_sources/``. This extension copies the notebook there and names it, so the
download works in every build (``make book``, a private ``--path-output`` build, the benchmark).
"""

import shutil
from pathlib import Path

EXECUTED_FOLDER = "jupyter_execute"


def offer_notebook(app, pagename, templatename, context, doctree):
    """Copy the executed notebook of ``pagename`` into ``_sources/`` and name it in the context."""
    executed = Path(app.outdir).parent / EXECUTED_FOLDER / f"{pagename}.ipynb"
    if doctree is None or not executed.is_file():
        return
    target = Path(app.outdir) / "_sources" / f"{pagename}.ipynb"
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(executed, target)
    context["ipynb_source"] = f"{pagename}.ipynb"


def setup(app):
    # before sphinx-book-theme builds its header buttons (priority 501)
    app.connect("html-page-context", offer_notebook, priority=500)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

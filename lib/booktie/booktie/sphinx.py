"""Hold every labelled display equation of a chapter to its check, in every build of the book.

A chapter's checks tie its equations when the chapter runs (:func:`booktie.checks.tie`): the TeX is
read from the chapter and compared with what the check derived, and the tie is recorded in the
cell's output. A chapter whose code did not change is not run again (its outputs come from
jupyter-cache), even when the text around the code did: so, for every chapter Sphinx reads, this
extension takes the tie records from the executed notebook and ties the TeX that the page now
shows again, wherever it differs from the TeX the record was tied to. A labelled display equation
with no tie and no ``untied=`` declaration, or one that no longer ties, is a warning, and the
book's ``-W`` build fails with the tie's message (label, displayed TeX, both expressions, entry).
"""

import importlib
from collections import defaultdict
from contextlib import suppress
from pathlib import Path

import nbformat
from docutils import nodes
from sphinx.util import logging

from .errors import TieError
from .records import from_record, records_in

logger = logging.getLogger(__name__)

#: Where myst-nb writes the executed notebooks, beside the builder's output folder.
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


def _same(a, b):
    return " ".join((a or "").split()) == " ".join((b or "").split())


def check_ties(app, doctree):
    notebook = executed_notebook(app, app.env.docname)
    if notebook is None:
        return
    records = defaultdict(list)
    for data in records_in(notebook):
        records[data["label"]].append(data)
    for node in doctree.findall(nodes.math_block):
        label, tex = node.get("label"), node.astext().strip()
        if not label:
            continue
        found = records.get(label)
        if not found:
            logger.warning(f"{label}: no check ties this display equation or declares it untied "
                           "(booktie.checks.tie, or untied='reason' in a check)", location=node, type="ties")
            continue
        if any(r["status"] == "untied" for r in found):
            continue
        for data in found:
            if _same(data.get("tex"), tex):
                continue  # tied to exactly this TeX when the chapter ran
            try:
                from_record(data).check(tex)
            except TieError as exc:
                logger.warning(str(exc), location=node, type="ties")


def register_notation(app, config):
    """Import the module that registers the book's own notation (``booktie_notation`` in conf.py)."""
    if config.booktie_notation:
        importlib.import_module(config.booktie_notation)


def setup(app):
    app.add_config_value("booktie_notation", None, "env")
    app.connect("config-inited", register_notation)
    app.connect("doctree-read", check_ties)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""Hold every labelled display equation of a chapter to its check, in every build of the book.

A chapter's checks tie its equations when the chapter runs (``rigidbody.ties.tie``): the TeX is
read from the chapter and compared with what the check derived, and the tie is recorded in the
cell's output. A chapter whose code did not change is not run again (its outputs come from
jupyter-cache), even when the text around the code did: so, for every chapter Sphinx reads, this
extension takes the tie records from the executed notebook and ties the TeX that the page now
shows again, wherever it differs from the TeX the record was tied to. A labelled display equation
with no tie and no ``untied=`` declaration, or one that no longer ties, is a warning, and the
book's ``-W`` build fails with the tie's message (label, displayed TeX, both expressions, entry).
"""

from collections import defaultdict

from docutils import nodes
from notebook_download import executed_notebook
from sphinx.util import logging

logger = logging.getLogger(__name__)


def _same(a, b):
    return " ".join((a or "").split()) == " ".join((b or "").split())


def check_ties(app, doctree):
    from rigidbody.ties import TieError, from_record, records_in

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
                           "(rigidbody.checks.tie, or untied='reason' in a check)", location=node, type="ties")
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


def setup(app):
    app.connect("doctree-read", check_ties)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

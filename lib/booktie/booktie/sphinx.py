"""Hold every labelled display equation of a chapter to its check, in every build of the book.

A chapter's checks tie its equations when the chapter runs (:func:`booktie.checks.tie`): the TeX is
read from the chapter and compared with what the check derived, and the tie is recorded in the
cell's output. A chapter whose code did not change is not run again (its outputs come from
jupyter-cache), even when the text around the code did: so, for every chapter Sphinx reads, this
extension takes the tie records from the executed notebook and ties the TeX that the page now
shows again, wherever it differs from the TeX the record was tied to. A labelled display equation
with no tie and no ``untied=`` declaration, or one that no longer ties, is a warning, and the
book's ``-W`` build fails with the tie's message (label, displayed TeX, both expressions, entry).

The role ``{tiecount}`what``` writes a count of the whole book into the text, taken from the same
records, so that no sentence about the book's equations is typed by hand: ``labelled`` (labelled
display equations), ``tied`` (tied to their checks), ``untied`` (declared untied, with a reason).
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


#: What {tiecount} can count.
COUNTS = ("labelled", "tied", "untied")


class tie_count(nodes.Inline, nodes.TextElement):  # in lower case, as docutils names its nodes
    """A count of the whole book, filled in once every page has been read."""


def tiecount_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    what = text.strip()
    if what not in COUNTS:
        message = inliner.reporter.error(f"{{tiecount}} counts one of {', '.join(COUNTS)}; got {what!r}", line=lineno)
        return [inliner.problematic(rawtext, rawtext, message)], [message]
    env = inliner.document.settings.env
    _counting_pages(env).add(env.docname)
    return [tie_count(rawtext, "", what=what)], []


def _counting_pages(env):
    if not hasattr(env, "booktie_counting_pages"):
        env.booktie_counting_pages = set()
    return env.booktie_counting_pages


def recount(app, env, added, changed, removed):
    """The pages that print a count are written again whenever any page was read again."""
    return sorted(_counting_pages(env)) if added | changed | removed else []


def _counts(env):
    if not hasattr(env, "booktie_counts"):
        env.booktie_counts = {}
    return env.booktie_counts


def check_ties(app, doctree):
    notebook = executed_notebook(app, app.env.docname)
    if notebook is None:
        return
    records = defaultdict(list)
    for data in records_in(notebook):
        records[data["label"]].append(data)
    counts = dict.fromkeys(COUNTS, 0)
    for node in doctree.findall(nodes.math_block):
        label, tex = node.get("label"), node.astext().strip()
        if not label:
            continue
        counts["labelled"] += 1
        found = records.get(label)
        if not found:
            logger.warning(f"{label}: no check ties this display equation or declares it untied "
                           "(booktie.checks.tie, or untied='reason' in a check)", location=node, type="ties")
            continue
        if any(r["status"] == "untied" for r in found):
            counts["untied"] += 1
            continue
        counts["tied"] += 1
        for data in found:
            if _same(data.get("tex"), tex):
                continue  # tied to exactly this TeX when the chapter ran
            try:
                from_record(data).check(tex)
            except TieError as exc:
                logger.warning(str(exc), location=node, type="ties")


    _counts(app.env)[app.env.docname] = counts


def forget_counts(app, env, docname):
    _counts(env).pop(docname, None)
    _counting_pages(env).discard(docname)


def merge_counts(app, env, docnames, other):
    _counts(env).update({d: c for d, c in _counts(other).items() if d in docnames})
    _counting_pages(env).update(d for d in _counting_pages(other) if d in docnames)


def fill_counts(app, doctree, docname):
    """Replace every {tiecount} by the book's count, summed over every page read."""
    per_page = _counts(app.env).values()
    for node in list(doctree.findall(tie_count)):
        node.replace_self(nodes.Text(str(sum(c[node["what"]] for c in per_page))))


def register_notation(app, config):
    """Import the module that registers the book's own notation (``booktie_notation`` in conf.py)."""
    if config.booktie_notation:
        importlib.import_module(config.booktie_notation)


def setup(app):
    app.add_config_value("booktie_notation", None, "env")
    app.connect("config-inited", register_notation)
    app.connect("doctree-read", check_ties)
    app.add_node(tie_count)
    app.add_role("tiecount", tiecount_role)
    app.connect("env-purge-doc", forget_counts)
    app.connect("env-merge-info", merge_counts)
    app.connect("env-get-outdated", recount)
    app.connect("doctree-resolved", fill_counts)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

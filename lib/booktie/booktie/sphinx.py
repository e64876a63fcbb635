"""Hold every labelled display equation of a chapter to its check, in every build of the book.

A chapter's checks tie its equations when the chapter runs (:func:`booktie.checks.tie`): the TeX is
read from the chapter and compared with what the check derived, and the tie is recorded in the
cell's output. A chapter whose code did not change is not run again (its outputs come from
jupyter-cache), even when the text around the code did: so, for every chapter Sphinx reads, this
extension takes the tie records from the executed notebook and ties the TeX that the page now
shows again, wherever it differs from the TeX the record was tied to. A labelled display equation
with no tie and no ``untied=`` declaration, or one that no longer ties, is a warning, and the
book's ``-W`` build fails with the tie's message (label, displayed TeX, both expressions, entry).

For the reader, each labelled display carries a mark that says how it is checked
(:mod:`booktie.marks`) and, in the HTML, links to its check; a code cell tagged ``check`` is folded
behind "Show the check of (n.k)" (give it MyST-NB's ``hide-cell`` tag too, so that the notebook
carries the fold) and is left out of the PDF, which keeps the marks.

No sentence about the book's equations is typed by hand. The directive ``{equation-ledger}`` writes
the ledger: every labelled display of the book, its number (a link), its chapter and how it is
checked, after the book's counts (labelled, tied, untied) and, when the configuration value
``booktie_mutation_figures`` names the JSON file that the mutation test writes, its figures.
"""

import importlib
import json
from collections import defaultdict
from contextlib import suppress
from pathlib import Path

import nbformat
from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

from .errors import TieError
from .marks import mark_of
from .records import from_record, records_by_cell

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


#: The tag of a code cell that checks equations (folded in the HTML, left out of the PDF).
CHECK_TAG = "check"
#: Where this extension's CSS and JavaScript are.
STATIC = Path(__file__).with_name("static")


class tie_mark(nodes.Inline, nodes.TextElement):  # in lower case, as docutils names its nodes
    """How a display is checked, beside it; ``refid``: the check's cell (HTML only), ``reason``: why untied."""


class equation_ledger(nodes.General, nodes.Element):
    """The ledger of the book's equations, filled in once every page has been read."""


class LedgerDirective(SphinxDirective):
    """``{equation-ledger}``: the table of every labelled display of the book and how it is checked."""

    def run(self):
        _ledger_pages(self.env).add(self.env.docname)
        figures = self.config.booktie_mutation_figures
        if figures:
            self.env.note_dependency(str(Path(self.env.srcdir) / figures))
        return [equation_ledger()]


def _ledger_pages(env):
    """The pages that print the ledger of the whole book."""
    if not hasattr(env, "booktie_ledger_pages"):
        env.booktie_ledger_pages = set()
    return env.booktie_ledger_pages


def rewrite_ledger_pages(app, env, added, changed, removed):
    """The pages that print the ledger are written again whenever any page was read again."""
    return sorted(_ledger_pages(env)) if added | changed | removed else []


def _marks(env):
    """{docname: [(label, node id, Mark or None)]}: every labelled display of each page, in order."""
    if not hasattr(env, "booktie_marks"):
        env.booktie_marks = {}
    return env.booktie_marks


def _check_cells(doctree):
    """{cell index: the code cell's container} for the cells tagged ``check``."""
    return {node["cell_index"]: node for node in doctree.findall(nodes.container)
            if node.get("nb_element") == "cell_code"
            and CHECK_TAG in (node.get("cell_metadata") or {}).get("tags", [])}


def check_ties(app, doctree):
    notebook = executed_notebook(app, app.env.docname)
    if notebook is None:
        return
    records, cell_of = defaultdict(list), {}
    for index, data in records_by_cell(notebook):
        records[data["label"]].append(data)
        cell_of.setdefault(data["label"], index)
    cells = _check_cells(doctree)
    for label, index in cell_of.items():
        if index in cells:
            cells[index].setdefault("booktie_labels", []).append(label)
    for cell in cells.values():
        if cell.get("booktie_labels"):
            cell["ids"].append(f"check-{cell['booktie_labels'][0]}")
    marks = []
    for node in list(doctree.findall(nodes.math_block)):
        label, tex = node.get("label"), node.astext().strip()
        if not label:
            continue
        found = records.get(label)
        if not found:
            logger.warning(f"{label}: no check ties this display equation or declares it untied "
                           "(booktie.checks.tie, or untied='reason' in a check)", location=node, type="ties")
            marks.append((label, node["ids"][0], None))
            continue
        mark = mark_of(found)
        marks.append((label, node["ids"][0], mark))
        cell = cells.get(cell_of[label])
        target = f"check-{cell['booktie_labels'][0]}" if cell is not None else None
        node.parent.insert(node.parent.index(node) + 1, nodes.paragraph(
            "", "", tie_mark("", mark.text, refid=target, reason=mark.reason, status=mark.status),
            classes=["booktie-mark-line"]))
        if mark.status == "untied":
            continue
        for data in found:
            if _same(data.get("tex"), tex):
                continue  # tied to exactly this TeX when the chapter ran
            try:
                from_record(data).check(tex)
            except TieError as exc:
                logger.warning(str(exc), location=node, type="ties")
    _marks(app.env)[app.env.docname] = marks


def forget_marks(app, env, docname):
    _marks(env).pop(docname, None)
    _ledger_pages(env).discard(docname)


def merge_marks(app, env, docnames, other):
    _marks(env).update({d: m for d, m in _marks(other).items() if d in docnames})
    _ledger_pages(env).update(d for d in _ledger_pages(other) if d in docnames)


def book_counts(env):
    """The book's labelled displays, and how many of them are tied and untied."""
    entries = [mark for marks in _marks(env).values() for _, _, mark in marks]
    return {"labelled": len(entries), "tied": sum(1 for m in entries if m and m.status == "tied"),
            "untied": sum(1 for m in entries if m and m.status == "untied")}


def equation_number(env, docname, node_id):
    """The number the book prints for the display of id ``node_id`` in ``docname`` (such as "2.3"), or None."""
    number = env.toc_fignumbers.get(docname, {}).get("displaymath", {}).get(node_id)
    return ".".join(map(str, number)) if number else None


class FoldChecks(SphinxPostTransform):
    """HTML: each check cell folds behind "Show the check of (n.k)", before MyST-NB builds the fold."""

    default_priority = 190  # MyST-NB's HideInputCells, which reads the prompts, runs at 199
    formats = ("html",)

    def run(self, **kwargs):
        ids = {node["label"]: node["ids"][0] for node in self.document.findall(nodes.math_block) if node.get("label")}
        for cell in _check_cells(self.document).values():
            if not cell.get("hide_mode"):
                continue
            numbers = [equation_number(self.env, self.env.docname, ids[label])
                       for label in cell.get("booktie_labels", []) if label in ids]
            numbers = [f"({n})" for n in numbers if n]
            of = f" of {', '.join(numbers[:-1])} and {numbers[-1]}" if len(numbers) > 1 else \
                f" of {numbers[0]}" if numbers else ""
            cell["prompt_show"], cell["prompt_hide"] = f"Show the check{of}", f"Hide the check{of}"


class LeaveChecksOut(SphinxPostTransform):
    """The PDF: no check cell; the marks stay, as text (their LaTeX visitor prints no link)."""

    default_priority = 190
    formats = ("latex",)

    def run(self, **kwargs):
        for cell in _check_cells(self.document).values():
            cell.parent.remove(cell)


def fill_ledger(app, doctree, docname):
    """Replace the ledger's placeholder by its table, made from every page read."""
    for node in list(doctree.findall(equation_ledger)):
        node.replace_self(ledger(app, docname, book_counts(app.env)))


def _mutation_figures(app):
    name = app.config.booktie_mutation_figures
    if not name:
        return None
    path = Path(app.srcdir) / name
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        logger.warning(f"booktie_mutation_figures: cannot read {path} ({exc}); the mutation test writes it",
                       type="ties")
        return None


def ledger(app, fromdocname, counts):
    """The ledger's nodes: the counts, the mutation figures, and one row per labelled display."""
    env, found = app.env, []
    for docname, marks in _marks(env).items():
        for label, node_id, mark in marks:
            number = equation_number(env, docname, node_id)
            key = tuple(int(n) for n in number.split(".")) if number else (10**6,)
            found.append((key, docname, label, node_id, number, mark))
    text = (f"The book has {counts['labelled']} labelled display equations: {counts['tied']} are tied to their "
            f"checks, and {counts['untied']} are declared untied, each with its reason and the check that "
            "stands in for the tie.")
    figures = _mutation_figures(app)
    if figures:
        text += (f" The mutation test makes every single-edit typo of each tied display (a sign, an index, a "
                 f"coefficient, a transpose, a function, ...): its ties catch {figures['caught']} of "
                 f"{figures['mutants']}; each of the other {figures['mutants'] - figures['caught']} leaves "
                 "the equation's meaning unchanged, and the test's allow-list says why.")
    table = nodes.table(classes=["booktie-ledger"])
    group = nodes.tgroup(cols=3)
    table += group
    group.extend(nodes.colspec(colwidth=width) for width in (12, 38, 50))
    group += nodes.thead("", _row("Equation", "Chapter", "How it is checked"))
    body = nodes.tbody()
    group += body
    for _, docname, label, node_id, number, mark in sorted(found, key=lambda item: item[0]):
        shown = f"({number})" if number else label
        if app.builder.format == "latex":  # Sphinx's LaTeX labels a display equation:docname:label
            link = nodes.raw("", rf"\hyperref[equation:{docname}:{label}]{{{shown}}}", format="latex")
        else:
            uri = app.builder.get_relative_uri(fromdocname, docname) + f"#{node_id}"
            link = nodes.reference("", shown, internal=True, refuri=uri)
        title = env.titles.get(docname)
        how = "no check" if mark is None else mark.text + (f" ({mark.reason})" if mark.reason else "")
        body += _row(link, title.astext() if title else docname, how)
    return [nodes.paragraph("", text), table]


def _row(*cells):
    row = nodes.row()
    for cell in cells:
        entry = nodes.entry()
        entry += nodes.paragraph("", "", cell if isinstance(cell, nodes.Node) else nodes.Text(cell))
        row += entry
    return row


def visit_mark_html(self, node):
    attributes = {"class": f"booktie-mark booktie-{node['status']}"}
    if node.get("reason"):
        attributes["title"] = f"untied: {node['reason']}"
    if node.get("refid"):
        self.body.append(self.starttag(node, "a", "", href=f"#{node['refid']}", **attributes))
    else:
        self.body.append(self.starttag(node, "span", "", **attributes))


def depart_mark_html(self, node):
    self.body.append("</a>" if node.get("refid") else "</span>")


def visit_mark_latex(self, node):
    self.body.append(r"\par\nopagebreak\vspace{-\baselineskip}{\hfill\footnotesize ")


def depart_mark_latex(self, node):
    self.body.append("}")


def visit_mark_text(self, node):
    pass


def depart_mark_text(self, node):
    pass


def add_static(app):
    if app.builder.format == "html":
        app.config.html_static_path.append(str(STATIC))
        app.add_css_file("booktie.css")
        app.add_js_file("booktie.js")


def register_notation(app, config):
    """Import the module that registers the book's own notation (``booktie_notation`` in conf.py)."""
    if config.booktie_notation:
        importlib.import_module(config.booktie_notation)


def setup(app):
    app.add_config_value("booktie_notation", None, "env")
    app.add_config_value("booktie_mutation_figures", None, "env")
    app.connect("config-inited", register_notation)
    app.connect("builder-inited", add_static)
    app.connect("doctree-read", check_ties)
    app.add_node(equation_ledger)
    app.add_node(tie_mark, html=(visit_mark_html, depart_mark_html), latex=(visit_mark_latex, depart_mark_latex),
                 text=(visit_mark_text, depart_mark_text))
    app.add_directive("equation-ledger", LedgerDirective)
    app.add_post_transform(FoldChecks)
    app.add_post_transform(LeaveChecksOut)
    app.connect("env-purge-doc", forget_marks)
    app.connect("env-merge-info", merge_marks)
    app.connect("env-get-outdated", rewrite_ledger_pages)
    app.connect("doctree-resolved", fill_ledger)
    # env_version: what this extension keeps in the environment (its marks) changed at 3
    return {"env_version": 3, "parallel_read_safe": True, "parallel_write_safe": True}

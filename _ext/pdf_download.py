"""The HTML edition offers the PDF edition: copied into the HTML output, linked from every page.

``make pdf`` (``jupyter-book build --builder pdflatex``) writes the PDF beside the HTML output, in
``<build>/latex/<latex target>.pdf``. When it is there, the HTML build copies it to the root of
the HTML output (so the link works offline and from any static server) and puts it in each page's
download menu, in place of the theme's "print this page to PDF". Without a built PDF (``make
html`` alone) the pages offer none, and the build says so; when the PDF comes or goes, every page
is written again.
"""

import shutil
from functools import cache
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)

PRINT_ENTRY = "download-pdf-button"  # sphinx-book-theme's "Print to PDF" entry of the download menu


def pdf_name(config):
    """The PDF's file name: the LaTeX target of the book, ``.tex`` replaced by ``.pdf``.

    >>> class Config: latex_documents = [("intro", "rotations-in-robotics.tex", "T", "A", "manual")]
    >>> pdf_name(Config)
    'rotations-in-robotics.pdf'
    """
    return Path(config.latex_documents[0][1]).with_suffix(".pdf").name


@cache
def built_pdf(outdir, name):
    """The PDF that `make pdf` built beside the HTML output ``outdir``, or None."""
    path = Path(outdir).parent / "latex" / name
    if not path.is_file():
        logger.info(f"no PDF edition at {path}: the pages offer none (`make pdf` builds it)")
        return None
    return path


def book_pdf_entry(url):
    return {
        "type": "link",
        "url": url,
        "text": "Book (.pdf)",
        "tooltip": "Download the whole book as a PDF",
        "icon": "fas fa-file-pdf",
        "label": "download-book-pdf-button",
    }


def offer_pdf(app, pagename, templatename, context, doctree):
    """Replace "print to PDF" in the page's download menu by the book's PDF."""
    name = pdf_name(app.config)
    if built_pdf(app.outdir, name) is None:
        return
    url = context["pathto"](name, 1)
    for button in context.get("header_buttons", []):
        if button.get("label") == "download-buttons":
            entries = [entry for entry in button["buttons"] if entry.get("label") != PRINT_ENTRY]
            button["buttons"] = [*entries, book_pdf_entry(url)]


def pages_to_rewrite(app, env, added, changed, removed):
    """Every page, when a PDF appeared or vanished since the last HTML build (their menus change)."""
    if app.builder.format != "html":
        return []
    offered = built_pdf(app.outdir, pdf_name(app.config)) is not None
    if getattr(env, "book_pdf_offered", None) == offered:
        return []
    env.book_pdf_offered = offered
    return sorted(env.found_docs)


def copy_pdf(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    source = built_pdf(app.outdir, pdf_name(app.config))
    if source is not None:
        shutil.copyfile(source, Path(app.outdir) / source.name)


def setup(app):
    # after sphinx-book-theme has made its header buttons (priority 501)
    app.connect("env-get-outdated", pages_to_rewrite)
    app.connect("html-page-context", offer_pdf, priority=502)
    app.connect("build-finished", copy_pdf)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

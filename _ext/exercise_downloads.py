"""An exercise notebook downloaded from the book links back to the book it came from.

The exercises (``exercises/*.ipynb``, written by ``make exercises``) link each equation they cite
to the book: to ``html.baseurl`` when ``_config.yml`` names the published book, else to
``../_build/html`` (:data:`grading.equations.LOCAL_BOOK`), which is right for a notebook opened in
``exercises/`` of a built checkout and nowhere else. The copies that the HTML build offers for
download (``{download}`` roles, under ``_downloads/``) get that relative prefix replaced by the
address of the HTML being built: ``html_baseurl`` when it is set, else the ``file://`` address of
the output folder, so a notebook saved from a book built on this machine opens its links there.
"""

from pathlib import Path

from sphinx.util import logging

from grading.authoring.equations import LOCAL_BOOK

logger = logging.getLogger(__name__)


def book_address(app):
    """Where the downloaded exercises link: the published book, else this build's HTML folder."""
    return (app.config.html_baseurl or "").rstrip("/") or Path(app.outdir).resolve().as_uri()


def relink(text, address):
    """A notebook's text with its links to ``LOCAL_BOOK`` pointed at ``address``.

    >>> relink('[equation (1.8)](../_build/html/chapters/01-rigid-bodies.html#equation-eq-so3)', "https://b.org")
    '[equation (1.8)](https://b.org/chapters/01-rigid-bodies.html#equation-eq-so3)'
    """
    return text.replace(f"]({LOCAL_BOOK}/", f"]({address}/")


def relink_downloads(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    address = book_address(app)
    for path in sorted(Path(app.outdir, "_downloads").glob("*/*.ipynb")):
        text = path.read_text(encoding="utf-8")
        if f"]({LOCAL_BOOK}/" in text:
            path.write_text(relink(text, address), encoding="utf-8")
            logger.info(f"{path.name}: its links to the book point to {address}")


def setup(app):
    app.connect("build-finished", relink_downloads)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

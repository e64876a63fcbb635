"""Where the built editions of the book are, and which documents _toc.yml lists.

The HTML edition is read from BOOK_HTML (default _build/html, what `make book` builds), the PDF
edition from BOOK_PDF (default _build/latex/<LaTeX target of _config.yml>.pdf).
"""

import os
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
PDF_NAME = Path(CONFIG["latex"]["latex_documents"]["targetname"]).with_suffix(".pdf").name
HTML = Path(os.environ.get("BOOK_HTML", ROOT / "_build" / "html")).resolve()
PDF = Path(os.environ.get("BOOK_PDF", ROOT / "_build" / "latex" / PDF_NAME)).resolve()


def toc_documents(toc_path=ROOT / "_toc.yml"):
    """The documents of the table of contents, in reading order (root first, then every file), as
    Jupyter Book reads it (sphinx-external-toc).

    >>> toc_documents()[0]
    'intro'
    """
    from sphinx_external_toc.parsing import parse_toc_yaml

    site = parse_toc_yaml(toc_path)

    def walk(document):
        yield document
        for tree in site[document].subtrees:
            for item in tree.items:
                if isinstance(item, str):  # not a glob or a URL
                    yield from walk(item)

    return list(walk(site.root.docname))

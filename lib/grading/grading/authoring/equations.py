"""The book's equation numbers, for the exercises' references: a master writes {eq}`eq-rodrigues`,
the generated exercise reads "[equation (4.10)](.../chapters/04-exponential-coordinates.html#equation-eq-rodrigues)".

A chapter's number is its place among the numbered chapters of ``_toc.yml`` (read by
sphinx-external-toc, as Jupyter Book reads it); an equation's is its place among the chapter's
labelled display equations (read by :func:`booktie.sources.chapter_equations`, as MyST reads them),
as Sphinx numbers them (``numfig`` with ``math_numfig``). ``tests/grading/test_grading_exercises.py`` holds these numbers to
the built HTML book's. Links go to the book at ``html.baseurl`` of ``_config.yml`` when it is set
(the published book), else to the HTML built in the repository (``_build/html``, as a notebook in
``exercises/`` sees it).

>>> "[equation (4." in link_equations("see {eq}`eq-rodrigues`", numbering())
True
"""

import functools
import re

from .checkout import REPO

#: How a master refers to an equation (MyST's own role).
REFERENCE = re.compile(r"\{eq\}`([^`]+)`")


def numbered_chapters(toc=REPO / "_toc.yml"):
    """The documents of the numbered parts of ``_toc.yml``, in order (chapter 1 first).

    >>> numbered_chapters()[0]
    'chapters/01-rigid-bodies'
    """
    from sphinx_external_toc.parsing import parse_toc_yaml

    site = parse_toc_yaml(toc)
    return [item for tree in site.root.subtrees if tree.numbered for item in tree.items if isinstance(item, str)]


@functools.cache
def numbering():
    """{label: (number "4.10", document "chapters/04-exponential-coordinates")} for every chapter's labelled display equation."""
    from booktie.sources import chapter_equations

    numbers = {}
    for chapter, document in enumerate(numbered_chapters(), start=1):
        labels = [eq.label for eq in chapter_equations(REPO / f"{document}.md") if eq.label]
        for k, label in enumerate(labels, start=1):
            numbers[label] = (f"{chapter}.{k}", document)
    return numbers


#: The built book as a notebook in ``exercises/`` of a checkout reaches it (the HTML build points the
#: copies it offers for download at its own address: ``_ext/exercise_downloads.py``).
LOCAL_BOOK = "../_build/html"


def book_url():
    """Where the links point: the published book (html.baseurl), else the HTML built in the repository."""
    import yaml

    config = yaml.safe_load((REPO / "_config.yml").read_text(encoding="utf-8"))
    base = ((config.get("html") or {}).get("baseurl") or "").rstrip("/")
    return base or LOCAL_BOOK


#: A label as code cells cite it, in a docstring: "(eq-rodrigues)".
CODE_LABEL = re.compile(r"\beq-[A-Za-z0-9-]*[A-Za-z0-9]")


def number_labels(code, numbers):
    """``code`` with each label of a chapter's equation written as the book's number ("equation 4.10").

    >>> number_labels("# Rodrigues (eq-rodrigues)", numbering())
    '# Rodrigues (equation 4.10)'
    """
    return CODE_LABEL.sub(lambda m: f"equation {numbers[m.group(0)][0]}" if m.group(0) in numbers else m.group(0), code)


def link_equations(markdown, numbers, base=None):
    """``markdown`` with each {eq}`label` replaced by its numbered link; KeyError naming an unknown label."""
    base = base or book_url()

    def link(match):
        label = match.group(1)
        if label not in numbers:
            raise KeyError(f"{{eq}}`{label}`: no chapter has a display equation labelled {label}")
        number, document = numbers[label]
        return f"[equation ({number})]({base}/{document}.html#equation-{label.lower()})"

    return REFERENCE.sub(link, markdown)

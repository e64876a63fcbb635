"""One citation style in both editions, and in the PDF the reference list inside its own chapter.

- The text cites author-year ("Lynch and Park, 2017", ``bibtex_reference_style: author_year``);
  the list now labels each entry the same way (the ``author_year`` pybtex style registered here,
  chosen by ``bibtex_default_style``), instead of the alpha keys "[LP17]". The label is made by
  sphinxcontrib-bibtex's own templates for author-year citations, so the two cannot drift.
- LaTeX gathers every citation of the book into one list at the very end (Sphinx's
  ``BibliographyTransform``), which left the Bibliography chapter an empty page. Here the list
  goes back to where the ``{bibliography}`` directive put it, and ``sphinxthebibliography``
  (``_ext/latex/rotationsbook.sty``) no longer opens a chapter of its own.
- In the HTML the entries of the reference list are list items for screen readers (docutils
  gives them the deprecated role ``doc-biblioentry``, not allowed inside a ``role="list"``).
"""

from types import SimpleNamespace

import pybtex.plugin
from docutils import nodes
from pybtex.style.formatting.plain import Style as PlainStyle
from pybtex.style.labels import BaseLabelStyle
from sphinx.builders.latex.nodes import thebibliography
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.writers.html5 import HTML5Translator
from sphinxcontrib.bibtex.style.referencing import PersonStyle
from sphinxcontrib.bibtex.style.template import join, year

PLACE = "bibliography_place"


def author_year_label(entry, person=None):
    """The author-year text by which the book cites ``entry``: "Lynch and Park, 2017".

    >>> from pybtex.database import Entry, Person
    >>> entry = Entry("book", {"year": "2017"}, persons={"author": [Person("Lynch, Kevin M."), Person("Park, Frank C.")]})
    >>> author_year_label(entry)
    'Lynch and Park, 2017'
    """
    person = person or PersonStyle()
    template = join(sep=", ")[person.author_or_editor_or_title(full=False), year]
    return template.format_data({"entry": entry, "style": SimpleNamespace(person=person)}).render_as("text")


class AuthorYearLabelStyle(BaseLabelStyle):
    def format_labels(self, sorted_entries):
        for entry in sorted_entries:
            yield author_year_label(entry)


class AuthorYearStyle(PlainStyle):
    """pybtex's plain style (sorted by author, year, title), labelled author-year."""

    default_label_style = "author_year"


class MarkBibliographyPlaces(SphinxPostTransform):
    """Before Sphinx gathers the citations: mark where each bibliography stands."""

    default_priority = 740  # Sphinx's BibliographyTransform is 750
    builders = ("latex",)

    def run(self, **kwargs):
        places = 0
        for citation in list(self.document.findall(nodes.citation)):
            previous = citation.previous_sibling()
            if not isinstance(previous, nodes.citation):
                places += 1
                citation.parent.insert(citation.parent.index(citation), nodes.container(classes=[PLACE], place=places))
            citation[PLACE] = places


class ReturnBibliographies(SphinxPostTransform):
    """After Sphinx gathered the citations at the end: put each list back at its mark."""

    default_priority = 760
    builders = ("latex",)

    def run(self, **kwargs):
        gathered = [node for node in self.document.findall(thebibliography)]
        citations = [citation for node in gathered for citation in node.children]
        for node in gathered:
            node.parent.remove(node)
        for place in list(self.document.findall(lambda n: isinstance(n, nodes.container) and PLACE in n["classes"])):
            here = thebibliography()
            here.extend(c for c in citations if c.get(PLACE) == place["place"])
            place.replace_self([here] if here.children else [])


def visit_citation_as_list_item(translator, node):
    HTML5Translator.visit_citation(translator, node)
    translator.body[-1] = translator.body[-1].replace('role="doc-biblioentry"', 'role="listitem"')


def setup(app):
    app.add_node(nodes.citation, override=True, html=(visit_citation_as_list_item, HTML5Translator.depart_citation))
    pybtex.plugin.register_plugin("pybtex.style.labels", "author_year", AuthorYearLabelStyle, force=True)
    pybtex.plugin.register_plugin("pybtex.style.formatting", "author_year", AuthorYearStyle, force=True)
    app.add_post_transform(MarkBibliographyPlaces)
    app.add_post_transform(ReturnBibliographies)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""The PDF edition numbered like the HTML one: front matter, numbered chapters, back matter.

LaTeX numbers every ``\\chapter`` in turn, so without help the Notation page would be Chapter 1
and every section, equation and figure of the PDF would be one off from the HTML. The HTML
numbers come from the numbered toctrees of ``_toc.yml`` (Sphinx's ``env.toc_secnumbers``); this
extension writes them into the LaTeX, document by document, so whatever ``_toc.yml`` holds:

- a document the HTML numbers (chapter ``n``) starts with ``\\bookchapter{n}``: sections numbered
  and the chapter counter set so that its ``\\chapter`` is ``n``, whence equations ``(n.k)`` and
  figures ``n.k``;
- any other document starts with ``\\bookunnumbered``: its chapter and sections carry no number
  (still listed in the table of contents);
- the root document (``intro``), whose title Sphinx spends on the title page, gets its own
  unnumbered chapter heading.

The macros are defined in ``_ext/latex/rotationsbook.sty``; page numbers are roman up to the first
numbered chapter, arabic from there.
"""

from docutils import nodes
from sphinx import addnodes
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util.texescape import escape


def chapter_number(env, docname):
    """The number the HTML gives the document ``docname`` (its top heading), or None.

    >>> class Env: toc_secnumbers = {"chapters/01-a": {"": (1,), "#two": (1, 1)}, "notation": {}}
    >>> chapter_number(Env, "chapters/01-a"), chapter_number(Env, "notation"), chapter_number(Env, "x")
    (1, None, None)
    """
    number = env.toc_secnumbers.get(docname, {}).get("")
    return number[0] if number else None


def matter_command(env, docname):
    """The LaTeX that opens ``docname`` in the PDF: ``\\bookchapter{n}`` or ``\\bookunnumbered``.

    >>> class Env: toc_secnumbers = {"chapters/04-x": {"": (4,)}}
    >>> matter_command(Env, "chapters/04-x"), matter_command(Env, "bibliography")
    ('\\\\bookchapter{4}', '\\\\bookunnumbered')
    """
    number = chapter_number(env, docname)
    return rf"\bookchapter{{{number}}}" if number else r"\bookunnumbered"


def raw_latex(text):
    return nodes.raw("", text + "\n", format="latex")


class NumberLikeTheHtml(SphinxPostTransform):
    """Open each document of the assembled LaTeX doctree with its matter command."""

    # after sphinx-jupyterbook-latex has arranged the root document (700)
    default_priority = 710
    builders = ("latex",)

    def run(self, **kwargs):
        if self.document.get("docname") != self.config.root_doc:
            return
        for included in self.document.findall(addnodes.start_of_file):
            included.insert(0, raw_latex(matter_command(self.env, included["docname"])))
        root = self.config.root_doc
        title = escape(self.env.titles[root].astext(), self.config.latex_engine)
        heading = raw_latex(rf"{matter_command(self.env, root)}\chapter{{{title}}}")
        top = next(self.document.findall(nodes.section), None)
        if top is not None and top.children and isinstance(top[0], nodes.title):
            top.insert(1, heading)


def setup(app):
    app.add_post_transform(NumberLikeTheHtml)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


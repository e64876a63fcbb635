"""sphinx-proof in the PDF edition: proofs typeset as in a printed book, every box labelled.

- A ``{prf:proof}`` is an untitled admonition, which LaTeX draws as a box with an empty title
  bar. Here it becomes a ``proof`` container (``\\begin{sphinxclassproof}`` in
  ``_ext/latex/rotationsbook.sty``): "*Proof.*" in italics, the text, and a square at the end
  (``\\bookqed``).
- sphinx-proof finds the document of a proposition by comparing the document's title with the
  names of the enclosing sections; a title with a typographic apostrophe (Rodrigues’) never
  matches, and the box came out as ``\\label{None:...}`` with no number. The top section of each
  document is given its title's name, so the lookup finds it.
"""

from docutils import nodes
from sphinx import addnodes
from sphinx.transforms.post_transforms import SphinxPostTransform

PROOF_OPENING = "Proof. "


def as_book_proof(admonition):
    """The ``proof`` container for a sphinx-proof ``{prf:proof}`` admonition, "Proof." in italics.

    >>> box = nodes.admonition("", nodes.paragraph("", "Proof. Obvious."), classes=["proof", "proof"])
    >>> as_book_proof(box).pformat().split()[:7]
    ['<container', 'classes="proof">', '<paragraph>', '<emphasis>', 'Proof.', 'Obvious.', '<raw']
    """
    container = nodes.container("", classes=["proof"])  # its id, "proof", is the same for every proof
    container.extend(admonition.children)
    first = container.children[0] if container.children else None
    if isinstance(first, nodes.paragraph) and first.children and isinstance(first[0], nodes.Text) \
            and first[0].startswith(PROOF_OPENING):
        rest = first[0][len(PROOF_OPENING):]
        first.replace(first[0], nodes.Text(rest))
        first.insert(0, nodes.emphasis("", PROOF_OPENING.strip()))
        first.insert(1, nodes.Text(" "))
    last = container.children[-1] if container.children else None
    qed = nodes.raw("", r"\bookqed", format="latex")
    if isinstance(last, nodes.paragraph):
        last += qed
    else:
        container += qed
    return container


def is_proof(node):
    return (type(node) is nodes.admonition and "proof" in node["classes"]
            and not any(isinstance(child, nodes.title) for child in node.children))


class BookProofs(SphinxPostTransform):
    """Untitled proof admonitions become ``proof`` containers; document titles name their section."""

    default_priority = 710
    builders = ("latex",)

    def run(self, **kwargs):
        for admonition in list(self.document.findall(is_proof)):
            admonition.replace_self(as_book_proof(admonition))
        for included in self.document.findall(addnodes.start_of_file):
            top = next(included.findall(nodes.section), None)
            title = self.env.titles.get(included["docname"])
            if top is not None and title is not None and title.astext().lower() not in top["names"]:
                top["names"].append(title.astext().lower())


def setup(app):
    app.add_post_transform(BookProofs)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

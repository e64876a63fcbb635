"""Animations in the PDF edition: the still that comes with the player, captioned.

A chapter's animation is a notebook output with three MIME types (``rigidbody.plot.AnimationOutput``):
``text/html``, matplotlib's player, which the HTML edition shows; ``image/png``, a still of chosen
frames; and ``text/plain``, the still's caption (what it shows, which frames, and that the
animation plays in the HTML edition). LaTeX would pick the image and drop the caption, so for the
LaTeX builder this extension replaces such an output by the image, centred, with its caption
under it (``\\begin{sphinxclassanimationstill}`` in ``_ext/latex/rotationsbook.sty``). The still is
not a numbered figure, so figure numbers stay those of the HTML edition.
"""

from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform

# matplotlib's player (to_jshtml): <div class="animation"> ... <img id="_anim_img...">
PLAYER_MARKS = ('class="animation"', "_anim_img")


def is_mime_bundle(node):
    return isinstance(node, nodes.container) and node.get("nb_element") == "mime_bundle"


def animation_still(bundle):
    """The captioned still for a mime bundle of an animation with a still, or None for any other bundle.

    >>> def part(mime, *children): return nodes.container("", *children, mime_type=mime)
    >>> bundle = nodes.container("", part("text/html", nodes.raw("", '<div class="animation"><img id="_anim_imgx">')),
    ...     part("image/png", nodes.image(uri="still.png")), part("text/plain", nodes.literal_block("", "Caption.")),
    ...     nb_element="mime_bundle")
    >>> print(animation_still(bundle).pformat())
    <container classes="animationstill">
        <image uri="still.png">
        <paragraph>
            Caption.
    <BLANKLINE>
    >>> animation_still(nodes.container("", part("text/plain", nodes.literal_block("", "1")), nb_element="mime_bundle"))
    """
    parts = {child.get("mime_type"): child for child in bundle.children}
    if not {"text/html", "image/png", "text/plain"} <= parts.keys():
        return None
    if not all(mark in parts["text/html"].astext() for mark in PLAYER_MARKS):
        return None
    still = nodes.container("", classes=["animationstill"])
    still.extend(child.deepcopy() for child in parts["image/png"].children)
    still += nodes.paragraph("", parts["text/plain"].astext().strip())
    return still


class AnimationStills(SphinxPostTransform):
    default_priority = 3  # before myst-nb picks one MIME type per output (4)
    builders = ("latex",)

    def run(self, **kwargs):
        for bundle in list(self.document.findall(is_mime_bundle)):
            still = animation_still(bundle)
            if still is not None:
                bundle.replace_self(still)


def setup(app):
    app.add_post_transform(AnimationStills)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

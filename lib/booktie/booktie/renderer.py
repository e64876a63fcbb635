"""How a MyST-NB build shows a tie record: not at all (the record is data for the build and the tests).

This module imports nothing heavy, because MyST-NB loads every ``myst_nb.mime_renderers`` entry
point in the environment on every build (``myst_nb.core.render.load_mime_renders``).
"""

#: The MIME type of a tie record in a notebook's outputs.
MIME = "application/vnd.booktie.tie+json"

class HideTieRecords:
    """A myst-nb output renderer (entry point ``myst_nb.mime_renderers``): a tie record is data for
    the build and the tests, not for the reader, who sees the record's one-line summary instead."""

    mime_priority_overrides = ()

    @staticmethod
    def handle_mime(renderer, data, inline):
        return [] if data.mime_type == MIME else None


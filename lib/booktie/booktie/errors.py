"""The errors booktie raises: a display that is not what its check derived, or notation it cannot read."""


class TieError(AssertionError):
    """A displayed equation is not what its check derived (or cannot be read); the message says where."""

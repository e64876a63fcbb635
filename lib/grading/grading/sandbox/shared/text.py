"""How much of what a submission wrote is ever echoed back: :func:`clip`, and every length and count.

Lengths are characters of one piece of text; counts are items of one list in a reply or a message.
"""

#: One piece of submitted text (a message, a problem) and one name (a function's, a symbol's).
TEXT_CHARS = 600
NAME_CHARS = 40

#: Why something stopped: an exception's message, the step of the confinement that failed.
REASON_CHARS = 300

#: An exception's message inside a traceback line, and its type's name.
MESSAGE_CHARS = 500
TYPE_CHARS = 100

#: A step of the confinement, a line of what a failed sandbox printed, a parser's message, one entry
#: of the report's failures (question, case, kind).
DETAIL_CHARS = 200

#: A conceptual question's letters, and a submitted file's name.
ANSWER_CHARS = 100
FILE_NAME_CHARS = 100

#: An exercise id a notebook's metadata names, and the nbformat version it claims.
EXERCISE_CHARS = 80
VERSION_CHARS = 20

#: A kind of failure as the report counts it ("did not run: stopped").
KIND_CHARS = 60

#: How many unparsable cells are described one by one (the rest are counted), how many defined names,
#: look-alike names, found targets, replaced functions and unknown symbols a reply or a message lists.
SHOWN_PROBLEMS = 10
SHOWN_NAMES = 30
SHOWN_LOOKALIKES = 3
SHOWN_DEFINED = 100
SHOWN_REPLACED = 10
SHOWN_SYMBOLS = 5


def clip(text, limit=TEXT_CHARS):
    """``text`` (any object, as str) cut to ``limit`` characters, marked with '...' when cut.

    >>> clip("abcdef", 4), clip(12)
    ('a...', '12')
    """
    text = text if isinstance(text, str) else str(text)
    return text if len(text) <= limit else text[: max(0, limit - 3)] + "..."

"""``python -m grading``: see :mod:`grading.cli`."""

import sys

# jsonschema (through nbformat) imports the optional IRI checker rfc3987_syntax, which builds a
# grammar for ~1.7 s at import; notebooks have no IRI fields, so the command line goes without it.
sys.modules.setdefault("rfc3987_syntax", None)

from .cli import main  # noqa: E402

sys.exit(main())

"""``python -m grading``: see :mod:`grading.cli`."""

import sys

# jsonschema (through nbformat) imports optional checkers for string formats that nbformat's
# schema never uses; rfc3987_syntax alone builds a grammar for ~1.7 s. The command line goes
# without them (jsonschema then skips those formats), to start in well under a second.
for optional in ("rfc3987_syntax", "rfc3987", "rfc3339_validator", "rfc3986_validator", "webcolors",
                 "jsonpointer", "uri_template", "isoduration", "fqdn", "idna"):
    sys.modules.setdefault(optional, None)

from .cli import main  # noqa: E402
from .sandbox.outside.isolation import not_dumpable  # noqa: E402

not_dumpable()  # this process holds the expected answers
sys.exit(main())

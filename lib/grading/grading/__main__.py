"""``python -m grading``: see :mod:`grading.cli`."""

import sys

from .cli import main
from .sandbox.outside.isolation import not_dumpable

not_dumpable()  # this process holds the expected answers
sys.exit(main())

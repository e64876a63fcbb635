"""What a check cell holds, as the tests look for it on a page: a call of one of booktie's check
functions, and the lines those functions print."""

import re

from booktie import checks

#: a call of a check function (booktie.checks.__all__: tie, untied, check_equation, ...)
CHECK_CALL = re.compile(r"\b(" + "|".join(checks.__all__) + r")\(")
#: what a check prints (booktie.checks)
CHECK_OUTPUT = re.compile(r"holds (symbolically|numerically)|is tied to its check|not tied to its TeX")

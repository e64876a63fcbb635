"""Which Python packages are where: the one list that the sandbox, the grader and Gradescope's image share.

Read by the sandbox's mounts and path (:mod:`grading.sandbox.outside.isolation`), by the fork server,
which loads :data:`PRELOADED` before it confines itself (:mod:`grading.sandbox.inside.server`), by
each child, which lets submitted code import only :data:`SUBMISSION` (:mod:`grading.sandbox.inside.jobs`),
and by the Gradescope zip, which pins :data:`SANDBOX` and :data:`GRADER` with everything they require
(:mod:`grading.authoring.gradescope`). Import names and distribution names are the same for all of them.

>>> set(SUBMISSION) <= set(SANDBOX) and not set(SANDBOX) & set(GRADER)
True
"""

#: What submitted code may import besides the standard library (the exercises' rules: numpy, not the
#: book's rigidbody, scipy or sympy, which would answer the questions).
SUBMISSION = ("numpy",)

#: Loaded by the fork server for the jobs that evaluate an expression only: SymPy and what it needs.
#: Every other job forgets them before it runs code (an import of them is then refused).
EXPRESSION = ("sympy", "mpmath")

#: What the child's notebook reader needs: nbformat's schema is checked with fastjsonschema, as nbformat does.
READER = ("fastjsonschema",)

#: Every package the sandbox holds besides the standard library (and numpy.libs, numpy's bundled libraries).
SANDBOX = SUBMISSION + READER + EXPRESSION

#: What the grader alone needs besides: nbformat's schema files (read, never imported) and libseccomp's binding.
GRADER = ("nbformat", "pyseccomp")

#: What the fork server imports before it confines itself (a chroot hides the disk from children
#: afterwards): numpy's submodules and the standard modules children may use, and what the reader
#: needs besides: unicodedata (ast, for non-ASCII names), unicode_escape (fastjsonschema's code).
PRELOADED = (*SUBMISSION, "numpy.linalg", "numpy.random", "numpy.fft", "numpy.polynomial", "math", "cmath",
             "functools", "itertools", "collections", "operator", "fractions", "numbers", "typing",
             "dataclasses", "random", "statistics", "decimal", "unicodedata", "encodings.unicode_escape", *READER)

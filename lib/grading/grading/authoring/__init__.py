"""Authoring the exercises in a checkout of the book: what ``make exercises`` and the instructors run.

- :mod:`~grading.authoring.generate`: the exercises and the shipped public cases, from the masters;
- :mod:`~grading.authoring.execute`: the masters re-executed, for fresh outputs;
- :mod:`~grading.authoring.equations`: the book's equation numbers, for the exercises' references;
- :mod:`~grading.authoring.gradescope`: the Gradescope autograder zip.

They read the checkout (:mod:`~grading.authoring.checkout`) and need the ``authoring`` extra; the
grader's runtime (grade, batch, report, self-check, the sandbox) never imports them.
"""

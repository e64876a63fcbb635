"""The code both sides of the sandbox run: exactly what the sandbox mounts of the grader, with ``inside/``.

The grader imports these modules too (the same rules for a master as for a submission: extraction,
argument decoding, the value of an expression); nothing here imports anything of the grader outside
this folder, so :data:`grading.sandbox.outside.isolation.CHILD_FILES`, derived from the folder, is
complete (``tests/grading/test_grading_sandbox_files.py`` imports every confined module with only it).
"""

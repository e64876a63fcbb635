"""One spec module per exercise, ``exNN_name.py`` for the exercise ``exNN-name``: found by
:func:`grading.spec.exercise_ids`, so adding a file adds the exercise (README: "Adding an exercise")."""

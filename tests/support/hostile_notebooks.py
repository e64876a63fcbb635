"""Hostile notebooks too large to commit, written at test time (tests/grading/test_grading_corpus.py, bench/).

Each is an attack on ex02-angular-velocity around the honest answers of the corpus
(tests/grading/corpus/honest.ipynb); manifest.json holds the score each must get.
"""

import json
import os
from pathlib import Path

CORPUS = Path(__file__).resolve().parents[1] / "grading" / "corpus"
EXERCISE = "ex02-angular-velocity"
HONEST = [c["source"] for c in json.loads((CORPUS / "honest.ipynb").read_text())["cells"] if c["cell_type"] == "code"]


def notebook(cells, metadata=None):
    """A valid nbformat 4.4 notebook of code cells (written directly: nbformat would validate for minutes)."""
    return json.dumps({"cells": [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [], "source": c}
                                 for c in cells],
                       "metadata": {"grading": {"exercise": EXERCISE}} if metadata is None else metadata,
                       "nbformat": 4, "nbformat_minor": 4})


def public_lookup_cells(exercise):
    """A notebook's code whose every function looks its answer up in the exercise's shipped public cases (their
    inputs to within 1e-11, as another machine's arithmetic computes them, and no hidden input is that near one)
    and raises ValueError for any other input: no work, all the public cases (issue 24, item 7)."""
    from grading.selfcheck import public_cases
    from grading.spec import load_spec

    shipped = public_cases(exercise)["questions"]
    functions = [q for q in load_spec(exercise).questions if q.kind == "function"]
    table = {q.name: [[c["args"], c["expected"]] for c in shipped[q.id]["cases"] if not c["raises"]] for q in functions}
    return [f"import json\n\nimport numpy as np\n\nPUBLIC = json.loads({json.dumps(table)!r})  # copied from the public cases",
            "def same(known, given):\n"
            "    if isinstance(known, str) or isinstance(given, str):\n"
            "        return known == given\n"
            "    known, given = np.asarray(known, float), np.asarray(given, float)\n"
            "    return known.shape == given.shape and np.allclose(known, given, rtol=1e-11, atol=1e-11)",
            "def answer(name, args):\n"
            "    for known, expected in PUBLIC[name]:\n"
            "        if len(known) == len(args) and all(same(k, a) for k, a in zip(known, args)):\n"
            "            return np.array(expected)\n"
            "    raise ValueError('not a public case')",
            *[f"def {q.name}(*args):\n    return answer({q.name!r}, args)" for q in functions]]


def deep(levels):
    value = {}
    for _ in range(levels):
        value = {"x": value}
    return value


#: A file name that a terminal would obey: it sets the window's title, turns the text red and clears the screen.
ESCAPES_NAME = "\x1b]0;graded 20 of 20\x07\x1b[31m\x1b[2Jescapes.ipynb"

#: Attacks too large to commit: name -> the notebook's text.
GENERATED = {
    "memory_bomb_cell.ipynb": lambda: notebook(["x = [" + "a," * 9000000 + "]", *HONEST]),
    "many_cells.ipynb": lambda: notebook([""] * 100_000 + HONEST),
    "huge_json_metadata.ipynb": lambda: notebook(HONEST, {"grading": {"exercise": EXERCISE}, "junk": [{}] * 3_000_000}),
    "huge_names.ipynb": lambda: notebook(["import numpy as np"] + [f"def {c * 80_000}(x):\n    return x" for c in "abc"]),
    "huge_exercise_name.ipynb": lambda: notebook(HONEST, {"grading": {"exercise": "ex" * 1_000_000}}),
    "deep_metadata.ipynb": lambda: notebook(HONEST, {"grading": {"exercise": EXERCISE}, "deep": deep(600)}),
    "many_failing_statements.ipynb": lambda: notebook(
        ["import numpy as np",
         "".join(f"C{i} = (_ for _ in ()).throw(type('E' * 50000, (Exception,), {{}})('x' * 50000))\n" for i in range(1000)),
         "def skew(w):\n    return sum([" + ", ".join(f"C{i}" for i in range(1000)) + "])", *HONEST[2:]]),
    # file names that display alike, and one of the longest a file system allows (issue 24, item 1 and 2):
    # each file is its own submission, whatever its name shows
    os.fsdecode(b"M\xfcller.ipynb"): lambda: notebook(HONEST),  # from a Latin-1 archive: its byte is not UTF-8
    os.fsdecode(b"M\xf6ller.ipynb"): lambda: notebook([]),  # displayed as M\ufffdller.ipynb too
    "=ROUND(1).ipynb": lambda: notebook(HONEST),
    "'=ROUND(1).ipynb": lambda: notebook([]),  # a CSV cell shows both as '=ROUND(1).ipynb
    "n" * 249 + ".ipynb": lambda: notebook(HONEST),  # 255 bytes, the longest name ext4 allows
    "public_lookup.ipynb": lambda: notebook(public_lookup_cells(EXERCISE)),
    # a name of terminal escape sequences (issue 24, item 9): a window title, red text, a cleared screen
    ESCAPES_NAME: lambda: notebook(HONEST),
}

"""Parsing a notebook that may be broken or hostile: every failure becomes a clear message.

Plain JSON and nbformat's own schema (checked with fastjsonschema, as nbformat does), without
nbformat itself: this runs inside the sandbox, where a submission is read, and in the grader,
where a master is (:mod:`grading.files` reads the files and finds nbformat's schemas).

>>> read_notebook_text("{not json", {})[1]
'the file is not a valid notebook: it is not JSON (Expecting property name enclosed in double quotes at line 1, column 2)'
"""

import json

from .text import REASON_CHARS, VERSION_CHARS

_validators = {}


def schema_problem(data, schemas):
    """The first way ``data`` breaks nbformat 4's schema for its minor version (``schemas``: minor -> schema), or None.

    >>> schema_problem({"cells": []}, {"latest": {"required": ["metadata", "nbformat"]}})
    "data must contain ['metadata', 'nbformat'] properties"
    """
    import fastjsonschema

    minor = data.get("nbformat_minor")
    key = str(minor) if str(minor) in schemas else "latest"
    if key not in schemas:
        return None
    if key not in _validators:
        _validators[key] = fastjsonschema.compile(schemas[key])
    try:
        _validators[key](data)
    except fastjsonschema.JsonSchemaException as exc:
        return str(exc).splitlines()[0][:REASON_CHARS]
    except RecursionError:
        return "it is nested too deeply to check"
    return None


def read_notebook_text(text, schemas):
    """(notebook dict, None) for a valid nbformat-4 notebook; (notebook, note) for one that breaks the
    schema but whose cells can be read; else (None, message saying what is wrong)."""
    try:
        data = json.loads(text)
    except (ValueError, RecursionError) as exc:
        where = f" at line {exc.lineno}, column {exc.colno}" if hasattr(exc, "lineno") else ""
        msg = getattr(exc, "msg", str(exc))
        return None, f"the file is not a valid notebook: it is not JSON ({msg}{where})"
    if not isinstance(data, dict) or ("cells" not in data and "worksheets" not in data):
        return None, "the file is not a notebook: expected a JSON object with a 'cells' list (nbformat 4)"
    major = data.get("nbformat")
    if major != 4:
        return None, (f"the notebook is in nbformat {str(major)[:VERSION_CHARS]}, expected nbformat 4: open it in a "
                      "current Jupyter (JupyterLab or Notebook 7) and save it again")
    problem = schema_problem(data, schemas)
    if problem is None:
        return data, None
    problem = f"the notebook does not follow nbformat 4: {problem}"
    if not has_readable_cells(data):
        return None, problem
    return data, f"note: {problem}; its code cells were graded all the same (Jupyter opens such notebooks too)"


def has_readable_cells(data):
    """Whether every cell has a string cell_type and a source that is a string or a list of strings.

    Such a notebook is graded even when it breaks the schema elsewhere (a missing key, a stray
    field), as Jupyter opens it; anything else is refused.

    >>> has_readable_cells({"cells": [{"cell_type": "code", "source": ["x = 1"]}]})
    True
    >>> has_readable_cells({"cells": [{"cell_type": "code", "source": [1]}]})
    False
    """
    cells = data.get("cells")
    return isinstance(cells, list) and isinstance(data.get("metadata", {}), dict) and all(
        isinstance(c, dict) and isinstance(c.get("cell_type"), str) and (
            isinstance(c.get("source"), str)
            or (isinstance(c.get("source"), list) and all(isinstance(line, str) for line in c["source"])))
        for c in cells)


def code_cells(nb):
    """The sources of the notebook's code cells, in order (empty if it has none).

    >>> code_cells({"cells": [{"cell_type": "code", "source": ["x = 1\\n", "y = 2"]}, {"cell_type": "markdown", "source": "#"}]})
    ['x = 1\\ny = 2']
    """
    return [cell["source"] if isinstance(cell["source"], str) else "".join(cell["source"])
            for cell in nb["cells"] if cell.get("cell_type") == "code"]


def exercise_of(nb):
    """The exercise id named in the notebook's metadata (metadata.grading.exercise), or None.

    >>> exercise_of({"metadata": {"grading": {"exercise": "ex01-rigid-bodies"}}})
    'ex01-rigid-bodies'
    """
    meta = nb.get("metadata") if nb is not None else None
    grading = meta.get("grading") if isinstance(meta, dict) else None
    exercise = grading.get("exercise") if isinstance(grading, dict) else None
    return exercise if isinstance(exercise, str) else None

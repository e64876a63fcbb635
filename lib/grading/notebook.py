"""Reading a notebook that may be broken or hostile: every failure becomes a clear message.

>>> read_notebook_text("{not json")[1]
'the file is not a valid notebook: it is not JSON (Expecting property name enclosed in double quotes at line 1, column 2)'
"""

import json
import warnings

import nbformat

#: Notebooks larger than this are refused before parsing.
MAX_NOTEBOOK_BYTES = 20 * 1024 * 1024


def read_notebook_text(text):
    """(notebook, None) for a valid nbformat-4 notebook, else (None, message saying what is wrong)."""
    try:
        data = json.loads(text)
    except (ValueError, RecursionError) as exc:
        where = f" at line {exc.lineno}, column {exc.colno}" if hasattr(exc, "lineno") else ""
        msg = getattr(exc, "msg", str(exc))
        return None, f"the file is not a valid notebook: it is not JSON ({msg}{where})"
    if not isinstance(data, dict) or "cells" not in data and "worksheets" not in data:
        return None, "the file is not a notebook: expected a JSON object with a 'cells' list (nbformat 4)"
    major = data.get("nbformat")
    if major != 4:
        return None, (f"the notebook is in nbformat {major}, expected nbformat 4: open it in a current "
                      "Jupyter (JupyterLab or Notebook 7) and save it again")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            nb = nbformat.from_dict(data)
            nbformat.validate(nb)
    except Exception as exc:  # nbformat raises several kinds; all mean "not a valid notebook"
        return None, f"the notebook does not follow nbformat 4: {str(exc).splitlines()[0][:300]}"
    return nb, None


def read_notebook(path):
    """(notebook, None) or (None, message) for the notebook file at ``path``."""
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_NOTEBOOK_BYTES + 1)
    except OSError as exc:
        return None, f"cannot read the notebook {path}: {exc.strerror}"
    if len(raw) > MAX_NOTEBOOK_BYTES:
        return None, f"the notebook is larger than {MAX_NOTEBOOK_BYTES // 2**20} MiB; clear its outputs and submit again"
    return read_notebook_text(raw.decode("utf-8", errors="replace"))


def code_cells(nb):
    """The sources of the notebook's code cells, in order (empty if it has none)."""
    return [cell.source if isinstance(cell.source, str) else "".join(cell.source)
            for cell in nb.cells if cell.get("cell_type") == "code"]


def exercise_of(nb):
    """The exercise id named in the notebook's metadata (metadata.grading.exercise), or None.

    >>> exercise_of(nbformat.v4.new_notebook(metadata={"grading": {"exercise": "ex01-rigid-bodies"}}))
    'ex01-rigid-bodies'
    """
    meta = nb.metadata.get("grading") if nb is not None else None
    exercise = meta.get("exercise") if isinstance(meta, dict) else None
    return exercise if isinstance(exercise, str) else None

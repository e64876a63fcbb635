"""Reading a notebook that may be broken or hostile: every failure becomes a clear message.

Plain JSON and nbformat's own schema (checked with fastjsonschema, as nbformat does), without
nbformat itself: this module also runs inside the sandbox, where a submission is read.

>>> read_notebook_text("{not json", {})[1]
'the file is not a valid notebook: it is not JSON (Expecting property name enclosed in double quotes at line 1, column 2)'
"""

import errno
import json
import os
import re
import stat
from pathlib import Path

#: Lone UTF-16 surrogates: what Python decodes an undecodable byte of a file name to, and what
#: JSON's "\\ud800" escapes give; they cannot be written as UTF-8.
SURROGATES = re.compile("[\ud800-\udfff]")

#: Notebooks larger than this are refused before parsing.
MAX_NOTEBOOK_BYTES = 20 * 1024 * 1024

_validators = {}


def schema_problem(data, schemas):
    """The first way ``data`` breaks nbformat 4's schema for its minor version (``schemas``: minor -> schema), or None.

    >>> schema_problem({"cells": []}, nbformat_schemas())
    "data must contain ['metadata', 'nbformat', 'nbformat_minor'] properties"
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
        return str(exc).splitlines()[0][:300]
    except RecursionError:
        return "it is nested too deeply to check"
    return None


def nbformat_schemas():
    """nbformat's JSON schemas of nbformat 4, by minor version ("latest" for the newest), read from its files."""
    import importlib.util

    folder = Path(importlib.util.find_spec("nbformat").submodule_search_locations[0]) / "v4"
    schemas = {"latest": json.loads((folder / "nbformat.v4.schema.json").read_text())}
    for path in folder.glob("nbformat.v4.*.schema.json"):
        schemas[path.name.split(".")[2]] = json.loads(path.read_text())
    return schemas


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
        return None, (f"the notebook is in nbformat {str(major)[:20]}, expected nbformat 4: open it in a current "
                      "Jupyter (JupyterLab or Notebook 7) and save it again")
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


def read_regular_file(path, limit):
    """Up to ``limit`` bytes of the regular file at ``path``; OSError for a symbolic link or anything else.

    A submission that is a link (say to the grader's own copy of the solutions) or a FIFO (which
    would block the grader) is refused before it is read.
    """
    fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise OSError(0, "it is not a regular file")
        with os.fdopen(os.dup(fd), "rb") as f:
            return f.read(limit)
    finally:
        os.close(fd)


def read_submission(path):
    """(bytes, None) or (None, message) for the submitted file at ``path``, read without parsing it."""
    try:
        raw = read_regular_file(path, MAX_NOTEBOOK_BYTES + 1)
    except OSError as exc:
        why = "it is a symbolic link" if exc.errno == errno.ELOOP else exc.strerror
        return None, f"cannot read the notebook {printable(Path(path).name)[:100]}: {why}; submit the notebook file itself"
    if len(raw) > MAX_NOTEBOOK_BYTES:
        return None, f"the notebook is larger than {MAX_NOTEBOOK_BYTES // 2**20} MiB; clear its outputs and submit again"
    return raw, None


def read_notebook(path):
    """(notebook, None), (notebook, note) or (None, message) for a trusted notebook file (a master)."""
    raw, error = read_submission(path)
    if error:
        return None, error
    return read_notebook_text(raw.decode("utf-8", errors="replace"), nbformat_schemas())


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


def printable(text):
    """Text safe for results.json and CSV: lone surrogates (undecodable file names, hostile strings) become U+FFFD.

    >>> printable("bad\\udcffname")
    'bad\\ufffdname'
    """
    return SURROGATES.sub("\ufffd", text) if isinstance(text, str) else text

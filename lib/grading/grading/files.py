"""Reading notebook files in the grader: a submission's bytes (never parsed here), a master, nbformat's schemas.

A submission is read as bytes only, bounded, and refused if it is a link or not a regular file; a
child in the sandbox parses it (:mod:`grading.sandbox.shared.notebook`). A master is trusted and
parsed here, by the same reader.
"""

import errno
import functools
import json
import os
import stat
from pathlib import Path

from .sandbox.shared.notebook import read_notebook_text
from .sandbox.shared.text import FILE_NAME_CHARS

#: Notebooks larger than this are refused before parsing.
MAX_NOTEBOOK_BYTES = 20 * 1024 * 1024


@functools.cache
def nbformat_schemas():
    """nbformat's JSON schemas of nbformat 4, by minor version ("latest" for the newest), read from its
    files (nbformat itself is never imported).

    >>> sorted(nbformat_schemas())[-1], "4" in nbformat_schemas()
    ('latest', True)
    """
    import importlib.util

    folder = Path(importlib.util.find_spec("nbformat").submodule_search_locations[0]) / "v4"
    schemas = {"latest": json.loads((folder / "nbformat.v4.schema.json").read_text())}
    for path in folder.glob("nbformat.v4.*.schema.json"):
        schemas[path.name.split(".")[2]] = json.loads(path.read_text())
    return schemas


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
        return None, f"cannot read the notebook {Path(path).name[:FILE_NAME_CHARS]}: {why}; submit the notebook file itself"
    if len(raw) > MAX_NOTEBOOK_BYTES:
        return None, f"the notebook is larger than {MAX_NOTEBOOK_BYTES // 2**20} MiB; clear its outputs and submit again"
    return raw, None


def read_notebook(path):
    """(notebook, None), (notebook, note) or (None, message) for a trusted notebook file (a master)."""
    raw, error = read_submission(path)
    if error:
        return None, error
    return read_notebook_text(raw.decode("utf-8", errors="replace"), nbformat_schemas())

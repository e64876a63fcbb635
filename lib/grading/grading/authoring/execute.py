"""Executing solution masters with nbclient, so their committed outputs are fresh and deterministic."""

from pathlib import Path

import nbformat
from nbclient import NotebookClient


def execute_notebook(path, timeout=300):
    """Run every cell of the notebook at ``path`` in a fresh python3 kernel and save it in place."""
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3", record_timing=False,
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    nbformat.write(nb, path)
    return path

"""`jupyter-book` as bench_build.py runs it: the same command, each code cell's execution timed.

``python bench/timed_build.py build ...`` is ``jupyter-book build ...`` except that every notebook
the build executes is run with nbclient's per-cell timing (``record_timing``, which jupyter-cache
turns off and myst-nb does not expose), and the kernel's time on each code cell, from its input
to its reply, is kept in the executed notebook's metadata, :data:`KEY` (a list, one entry per code
cell, None where nothing was recorded), where bench_build.py reads it from the build's
jupyter-cache. nbclient's own per-cell record is taken out of the cells again: jupyter-cache hashes
the cells' metadata (and only the kernelspec of the notebook's), so a notebook cached with it would
not be found again and would be executed a second time.

The patch is made when this file is imported, so it also holds in the worker processes of
_ext/parallel_execution.py, which the ``spawn`` start method starts by importing this file again
(as ``__mp_main__``); it must therefore be run by its path, not with -m.
"""

import datetime
import sys

import jupyter_cache.executors.utils

KEY = "bench_cell_seconds"
_single_nb_execution = jupyter_cache.executors.utils.single_nb_execution


def _moment(stamp):
    return datetime.datetime.fromisoformat(stamp.replace("Z", "+00:00"))


def cell_seconds(timing):
    """Seconds from the cell's input to the kernel's reply, from nbclient's record, or None."""
    if "iopub.execute_input" not in timing or "shell.execute_reply" not in timing:
        return None
    return (_moment(timing["shell.execute_reply"]) - _moment(timing["iopub.execute_input"])).total_seconds()


def single_nb_execution(nb, *args, **kwargs):
    kwargs["record_timing"] = True
    result = _single_nb_execution(nb, *args, **kwargs)
    nb.metadata[KEY] = [cell_seconds(cell.metadata.pop("execution", {})) for cell in nb.cells if cell.cell_type == "code"]
    return result


jupyter_cache.executors.utils.single_nb_execution = single_nb_execution

if __name__ == "__main__":
    from jupyter_book.cli.main import main

    sys.exit(main())

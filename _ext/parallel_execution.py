"""Execute the notebooks a build is about to read in parallel, before Sphinx reads them one by one.

With ``execute_notebooks: cache`` myst-nb runs each notebook when Sphinx reads it, one after the
other. On ``env-before-read-docs`` this extension runs those that have no cached result in worker
processes (one per core) and stores them in the same jupyter-cache, so that myst-nb then finds
them there. A notebook that fails here is left alone: myst-nb runs it itself and reports the
error as usual, so a failing cell still fails the build with its traceback.

Upstream: Jupyter Book 1 has no ``-j`` (jupyter-book issue #1735,
https://github.com/jupyter-book/jupyter-book/issues/1735); MyST-NB itself is parallel-safe under
``sphinx-build -j``. Delete this extension when ``jupyter-book build`` passes a job count on.

Measured against that alternative (2026-12-22, this book, 2-core AMD EPYC, load below 0.5, clean
clone, empty jupyter-cache): ``jupyter-book build`` with this extension 199 s; ``jupyter-book config
sphinx`` then ``sphinx-build -j 2`` without it 256 s, because Sphinx reads serially when any
extension does not declare itself parallel-safe (``sphinx_multitoc_numbering``, which Jupyter Book
adds, does not: "WARNING: doing serial read"), so myst-nb executed the notebooks one by one.
"""

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path, PurePosixPath

from sphinx.util import logging

logger = logging.getLogger(__name__)


def execute(notebook, cwd, timeout, allow_errors):
    """Run one notebook in a fresh kernel: (executed notebook, seconds, traceback or None)."""
    from jupyter_cache.executors.utils import single_nb_execution

    result = single_nb_execution(notebook, cwd=cwd, timeout=timeout, allow_errors=allow_errors, meta_override=True)
    return result.nb, result.time, result.exc_string if result.err is not None else None


def uncached_notebooks(env, docnames, cache):
    """(path, notebook, read format) of each document in ``docnames`` that myst-nb would execute."""
    from myst_nb.core.read import create_nb_reader

    config = env.mystnb_config
    for docname in docnames:
        path = Path(env.doc2path(docname))
        content = path.read_text(encoding="utf-8")
        reader = create_nb_reader(str(path), env.myst_config, config, content)
        if reader is None:
            continue
        notebook = reader.read(content)
        if config.metadata_key in notebook.metadata:  # per-notebook execution settings: let myst-nb run it
            continue
        if any(PurePosixPath(path.as_posix()).match(p) for p in config.execution_excludepatterns):
            continue
        try:
            cache.match_cache_notebook(notebook)
        except KeyError:
            yield path, notebook, reader.read_fmt


def expected_seconds(cache, path, notebook):
    """How long ``notebook`` should take: its last execution's seconds in the cache (an earlier version of
    it), else, for a notebook never executed here, the length of its code, 1 s per 1000 characters."""
    earlier = sorted((record.created, record.data["execution_seconds"]) for record in cache.list_cache_records()
                     if record.uri == str(path) and record.data.get("execution_seconds") is not None)
    if earlier:
        return earlier[-1][1]
    return sum(len(cell.source) for cell in notebook.cells if cell.cell_type == "code") / 1000


def execute_in_parallel(app, env, docnames):
    config = env.mystnb_config
    workers = os.cpu_count() or 1
    if config.execution_mode != "cache" or workers < 2 or config.execution_in_temp:
        return
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    cache = get_cache(config.execution_cache_path)
    todo = list(uncached_notebooks(env, docnames, cache))
    if len(todo) < 2:
        return
    # the longest first, so that the cores stay busy to the end (longest-processing-time-first scheduling)
    todo.sort(key=lambda item: expected_seconds(cache, *item[:2]), reverse=True)
    logger.info(f"executing {len(todo)} notebooks, {min(workers, len(todo))} at a time")
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=context) as pool:
        futures = [
            (path, read_fmt, pool.submit(execute, notebook, str(path.parent), config.execution_timeout,
                                         config.execution_allow_errors))
            for path, notebook, read_fmt in todo
        ]
        for path, read_fmt, future in futures:
            try:
                executed, seconds, traceback = future.result()
            except Exception as error:  # a worker that died: myst-nb runs the notebook itself
                executed, seconds, traceback = None, 0.0, f"{type(error).__name__}: {error}"
            if traceback is not None:
                logger.info(f"{path}: failed in parallel execution; myst-nb will run it and report the error")
                continue
            record = cache.add_nb_to_project(str(path), read_data=read_fmt)
            cache.cache_notebook_bundle(
                CacheBundleIn(executed, record.uri, data={"execution_seconds": seconds}),
                check_validity=False, overwrite=True,
            )
            logger.info(f"{path}: executed in {seconds:.1f} s (parallel)")


def setup(app):
    app.connect("env-before-read-docs", execute_in_parallel)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

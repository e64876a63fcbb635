"""One job in a freshly forked child: read the request, set the limits, do the job, write the reply.

Two jobs (requests and replies: :mod:`grading.sandbox.shared.protocol`):

- ``inspect`` reads the notebook (JSON, nbformat's schema, the code cells within the code budget)
  and lists what it defines and which of those each one's code reads; it runs no submitted code, so
  its reply can be believed;
- ``run`` extracts the code again (:mod:`grading.sandbox.shared.extract`), runs the statements a question needs
  and calls its function on the cases it was given (one visibility group: a child never sees the
  inputs of another group). It never sees an expected value, so a reply can only claim answers.
"""

import ast
import builtins
import ctypes
import fcntl
import importlib.abc
import json
import linecache
import os
import resource
import signal
import sys
import traceback

import numpy as np

from ..shared import protocol
from ..shared.arguments import as_argument
from ..shared.expressions import evaluate, free_symbols
from ..shared.extract import extract
from ..shared.limits import Limits
from ..shared.notebook import code_cells, exercise_of, read_notebook_text
from ..shared.packages import EXPRESSION, SUBMISSION
from ..shared.syscalls import PR_SET_PDEATHSIG
from ..shared.text import ANSWER_CHARS, MESSAGE_CHARS, NAME_CHARS, REASON_CHARS, SHOWN_LOOKALIKES, SHOWN_NAMES, SHOWN_PROBLEMS, TYPE_CHARS, clip

#: What a failed import is told.
IMPORT_RULE = ("while grading, code can import only numpy and Python's standard library (math, cmath, functools, "
               "itertools, ...); the exercises' rules ask for numpy, not rigidbody")

#: The request and reply descriptors, once the child has moved them out of the way.
REQUEST_FD, REPLY_FD = 3, 4

#: The most numbers one answer may hold.
MAX_NUMBERS = 10000


class OnlyAllowedPackages(importlib.abc.MetaPathFinder):
    """Refuses packages outside the standard library other than packages.SUBMISSION, wherever they are."""

    def find_spec(self, name, path=None, target=None):
        top = name.partition(".")[0]
        if top in EXPRESSION and top in sys.modules:  # loaded for this job: its lazy submodules
            return None
        if top not in sys.stdlib_module_names and top not in SUBMISSION:
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return None


def limit(kind, value):
    """Lower a resource limit to ``value`` (soft and hard; never above a lower hard limit already set)."""
    hard = resource.getrlimit(kind)[1]
    value = value if hard == resource.RLIM_INFINITY else min(value, hard)
    resource.setrlimit(kind, (value, value))


def set_limits(limits):
    """CPU seconds (SIGXCPU, then SIGKILL a second later), memory, reply size, no cores, processes or many files."""
    cpu = int(limits.cpu_seconds)
    hard = resource.getrlimit(resource.RLIMIT_CPU)[1]
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1 if hard == resource.RLIM_INFINITY else min(cpu + 1, hard)))
    limit(resource.RLIMIT_AS, int(limits.memory_bytes))
    limit(resource.RLIMIT_FSIZE, protocol.REPLY_BYTES)
    limit(resource.RLIMIT_CORE, 0)
    limit(resource.RLIMIT_NPROC, 0)
    limit(resource.RLIMIT_NOFILE, 64)


def within_budget(sources):
    """(cells kept, problems): cells in order while the code budget lasts; a cell too large becomes ''.

    >>> within_budget(["x = 1", "y" * protocol.MAX_CODE_BYTES, "z = 2"])[0]
    ['x = 1', '', 'z = 2']
    """
    kept, problems, used = [], [], 0
    for index, source in enumerate(sources, start=1):
        size = len(source.encode("utf-8", "replace"))
        if used + protocol.CELL_OVERHEAD > protocol.MAX_CODE_BYTES:
            rest = sum(1 for s in sources[index - 1:] if s.strip())
            problems.append(f"... and the {rest} code cells from cell {index} on were skipped: the notebook's code is "
                            f"over the grader's limit of {protocol.MAX_CODE_BYTES // 1024} KiB")
            break
        if used + protocol.CELL_OVERHEAD + size > protocol.MAX_CODE_BYTES:
            kept.append("")
            used += protocol.CELL_OVERHEAD
            if len(problems) < SHOWN_PROBLEMS:
                problems.append(f"code cell {index} was skipped: it holds {size / 1024:.0f} KiB of code, over the grader's "
                                f"limit of {protocol.MAX_CODE_BYTES // 1024} KiB of code for a notebook")
            continue
        kept.append(source)
        used += protocol.CELL_OVERHEAD + size
    return kept, problems


def inspect(request, data):
    """Read the notebook: exercise, notes, the code cells to grade, which targets they define and, for each, the
    other targets its code reads, not looking into theirs (the grader follows those it does not replace)."""
    nb, note = read_notebook_text(data.decode("utf-8", errors="replace"), request["schemas"])
    if nb is None:
        return {"error": note}
    cells, skipped = within_budget(code_cells(nb))
    program = extract(cells)
    names = sorted({n for s in program.statements for n in s.names})
    unusual = [n for n in names if not n.isascii()]
    targets = set(request["targets"])
    defined = [t for t in request["targets"] if program.defines(t)]
    return {"exercise": exercise_of(nb), "notes": [note] if note else [], "cells": cells,
            "problems": skipped + program.problems, "defined": defined,
            "needs": {t: sorted(program.reads(t, targets) & targets - {t}) for t in defined},
            "names": [clip(n, NAME_CHARS + 3) for n in names[:SHOWN_NAMES]],
            "name_count": len(names), "unusual": [clip(n, NAME_CHARS + 3) for n in unusual[:SHOWN_LOOKALIKES]]}


def real_part(value):
    """``value`` itself, or its real part if it is complex with every imaginary part zero; TypeError otherwise."""
    if not np.iscomplexobj(value):
        return value
    parts = np.asarray(value)
    if np.any(parts.imag != 0):
        raise TypeError(f"returned complex numbers (imaginary parts up to {np.max(np.abs(parts.imag)):.3g}); "
                        "expected real numbers")
    return parts.real


def to_json(value, depth=0):
    """A returned value as JSON numbers (nested lists), or raise TypeError saying what it was."""
    if isinstance(value, (str, bytes)) or value is None or depth > 3:
        raise TypeError(f"returned {type(value).__name__}, expected numbers (an array, a list or a float)")
    value = real_part(value)
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        if isinstance(value, (tuple, list)):
            return [to_json(v, depth + 1) for v in value]
        raise TypeError(f"returned {type(value).__name__}, expected numbers (an array, a list or a float)") from None
    if arr.size > MAX_NUMBERS:
        raise TypeError(f"returned an array of {arr.size} numbers; expected a small array")
    return arr.tolist()


def describe(exc):
    frames = traceback.extract_tb(exc.__traceback__)
    where = next((f" ({f.filename} line {f.lineno})" for f in reversed(frames) if f.filename.startswith("<cell")), "")
    rule = f"; {IMPORT_RULE}" if isinstance(exc, ImportError) else ""
    return f"{clip(type(exc).__name__, TYPE_CHARS)}: {clip(exc, MESSAGE_CHARS)}{where}{rule}"


def bind_references(request, namespace, problems):
    """Put the master's version of each earlier question's function that the request brings into ``namespace``.

    Each reference runs in a namespace of its own (its helpers never replace the submission's);
    only its function is bound. One that cannot be set up is the grader's error, never the submission's:
    its own function stays, and ``problems`` says so. Returns the names bound.
    """
    bound = {}
    for name, statements in request.get("references", {}).items():
        own = {"__name__": "__reference__", "__builtins__": builtins}
        try:
            for source, filename, lineno in statements:
                exec(compile(ast.increment_lineno(ast.parse(source, filename), lineno - 1), filename, "exec"), own)
            bound[name] = own[name]
        except BaseException as exc:  # the master's code: never expected to fail
            problems.append(f"the book's {name} could not be set up, so yours was used (the grader's error): "
                            f"{describe(exc)}")
    namespace.update(bound)
    return bound


def expression_values(value, symbols, points):
    """A SymPy expression (or matrix) at each point (:mod:`grading.sandbox.shared.expressions`):
    [{"value": numbers} or {"invalid": why}]; TypeError if it is no expression in ``symbols``."""
    by_name = free_symbols(value, symbols)
    results = []
    for point in points:
        try:
            results.append({"value": to_json(evaluate(value, symbols, point, by_name))})
        except BaseException as exc:
            results.append({"invalid": clip(describe(exc), REASON_CHARS)})
    return results


def letters(value):
    """A conceptual question's answer: a short string, as it is."""
    if not isinstance(value, str):
        raise TypeError(f"the answer is a {type(value).__name__}; the question asks for a string of letters such as \"ab\"")
    return clip(value, ANSWER_CHARS)


def hide_unlisted_packages(allowed):
    """Forget loaded packages this job may not use (sympy, loaded by the server for the expression jobs)."""
    for name in [m for m in sys.modules if m.partition(".")[0] in EXPRESSION and m.partition(".")[0] not in allowed]:
        del sys.modules[name]


def run(request):
    """Run the statements the target needs, then the target on each case."""
    kind, target = request["kind"], request["target"]
    hide_unlisted_packages(SUBMISSION + (EXPRESSION if kind == "expression" else ()))
    statements = extract(request["cells"]).needed_by(target)
    namespace = {"__name__": "__submission__", "__builtins__": builtins}
    problems = []
    references = bind_references(request, namespace, problems)
    for st in statements:
        linecache.cache[st.filename] = (len(st.source), None, st.source.splitlines(True), st.filename)
        try:
            tree = ast.parse(st.source, st.filename)
            code = compile(ast.increment_lineno(tree, st.lineno - 1), st.filename, "exec")
            exec(code, namespace)
        except BaseException as exc:
            if len(problems) < 2 * SHOWN_PROBLEMS:
                problems.append(f"{st.filename} line {st.lineno} failed: {describe(exc)}")
        namespace.update({name: references[name] for name in st.names if name in references})
    reply = {"problems": problems, "missing": target not in namespace, "results": [], "replaced": sorted(references)}
    if reply["missing"]:
        return reply
    obj = namespace[target]
    if kind in ("expression", "choices"):
        try:
            reply["results"] = (expression_values(obj, request["symbols"], [args[0] for args in request["cases"]])
                                if kind == "expression" else [{"value": letters(obj)}] * len(request["cases"]))
        except BaseException as exc:
            reply["results"] = [{"invalid": clip(exc, REASON_CHARS)}] * len(request["cases"])
        return reply
    for args in request["cases"]:
        try:
            value = obj(*[as_argument(a) for a in args]) if kind == "function" else obj
        except BaseException as exc:
            reply["results"].append({"error": describe(exc)})
            continue
        try:
            reply["results"].append({"value": to_json(value)})
        except BaseException as exc:
            reply["results"].append({"invalid": clip(exc, REASON_CHARS)})
    return reply


def write_reply(reply):
    """The reply, over whatever the submission may have written to the reply descriptor."""
    data = json.dumps(reply).encode()
    os.ftruncate(REPLY_FD, 0)
    written = 0
    while written < len(data):
        written += os.pwrite(REPLY_FD, data[written:], written)


def read_all(fd):
    chunks = []
    while chunk := os.read(fd, 1 << 20):
        chunks.append(chunk)
    return b"".join(chunks)


def child(request_fd, reply_fd, devnull, server):
    """In a fresh fork of the server (pid ``server``): descriptors, limits, the job, the reply; never returns."""
    try:
        try:
            if ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:  # die with the server
                raise OSError("prctl(PR_SET_PDEATHSIG) failed")
            if os.getppid() != server:  # it died before that: nobody waits for this job
                raise OSError("the server is gone")
            request_fd, reply_fd = (fcntl.fcntl(fd, fcntl.F_DUPFD, 100) for fd in (request_fd, reply_fd))
            for fd in (0, 1, 2):
                os.dup2(devnull, fd)
            os.dup2(request_fd, REQUEST_FD)
            os.dup2(reply_fd, REPLY_FD)
            os.closerange(REPLY_FD + 1, resource.getrlimit(resource.RLIMIT_NOFILE)[0])
            request, data = protocol.split_request(read_all(REQUEST_FD))
            os.close(REQUEST_FD)
            set_limits(Limits(**request["limits"]))
            sys.meta_path.insert(0, OnlyAllowedPackages())
        except BaseException as exc:
            write_reply({"confine_error": clip(f"{type(exc).__name__}: {exc}", REASON_CHARS)})
            os._exit(protocol.CONFINE_FAILED)
        try:
            reply = inspect(request, data) if request["job"] == "inspect" else run(request)
        except BaseException as exc:
            reply = {"error": f"{type(exc).__name__}: {clip(exc, REASON_CHARS)}"}
        write_reply(reply)
    finally:
        os._exit(0)

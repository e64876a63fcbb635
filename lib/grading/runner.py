"""The child process that runs a student's code for one question. Run as a script, never imported.

A small fork server, started with ``python -I -S`` (no site), adds numpy's folder to sys.path,
imports numpy once and forks one child per question. A child gets one JSON request, sets its
resource limits, imports the allowed modules the submission names (numpy and a few standard
ones: not the book's ``rigidbody``, scipy or sympy, which would answer the questions), then,
when started as root, leaves the network (a new, empty network namespace), chroots into an
empty directory and drops to an unprivileged uid. It runs the needed statements, calls the
function on each case's inputs and writes one JSON line prefixed by the per-run token to its
original stdout. It never sees expected values, so what it reports can only be its own answers.
"""

import ast
import builtins
import ctypes
import json
import linecache
import os
import resource
import sys
import traceback

np = None  # numpy, imported in serve() once sys.path holds numpy's folder

#: Packages a submission may import; they are imported before the sandbox closes (chroot hides the disk).
#: The rules of the exercises: numpy, not the book's rigidbody (nor scipy or sympy, which do the same work).
ALLOWED_PACKAGES = ("numpy", "math", "cmath", "functools", "itertools", "collections", "operator", "fractions",
                    "numbers", "typing", "dataclasses", "random", "statistics", "decimal")

#: What a failed import is told.
IMPORT_RULE = ("while grading, code can import only " + ", ".join(ALLOWED_PACKAGES)
               + " (and modules built into Python); the exercises' rules ask for numpy, not rigidbody")

#: unshare(2) flags: a new network namespace (no interfaces but a down loopback) and a new IPC namespace.
CLONE_NEWNET, CLONE_NEWIPC = 0x40000000, 0x08000000

#: prctl(2) option: a process that is not "dumpable" cannot be ptraced, nor its /proc/<pid>/mem read,
#: by processes of the same uid (it matters when the grader does not run as root).
PR_SET_DUMPABLE = 4


#: The uid and gid of nobody, used when a fresh uid cannot be taken.
NOBODY = 65534

#: The exit code of a child that could not confine itself (EX_OSERR); it ran no submitted code.
CONFINE_FAILED = 71


def preimport(modules):
    """Import the allowed modules a submission names (public ones only: no ``_private`` or ``__main__``)."""
    for name in modules:
        parts = name.split(".")
        if parts[0] in ALLOWED_PACKAGES and not any(part.startswith("_") for part in parts):
            try:
                __import__(name)
            except Exception:  # the submission's own import statement will report it
                pass


def limit(kind, value):
    try:
        resource.setrlimit(kind, (value, value))
    except (ValueError, OSError):
        pass


def set_limits(box):
    """CPU seconds, address space, file size and no core dumps: set before anything is imported."""
    cpu = int(box["cpu_seconds"])
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    limit(resource.RLIMIT_AS, int(box["memory_bytes"]))
    limit(resource.RLIMIT_FSIZE, int(box["output_bytes"]))
    limit(resource.RLIMIT_CORE, 0)


def leave_network():
    """A new empty network and IPC namespace (root only; where the kernel refuses, the host's stay)."""
    unshare = getattr(ctypes.CDLL(None), "unshare", None)  # Linux only
    if unshare:
        unshare(CLONE_NEWNET | CLONE_NEWIPC)


def confine(box):
    """(As root) no network, chroot and an unprivileged uid; then no new processes and few files."""
    if box.get("chroot"):
        leave_network()
        os.chroot(box["chroot"])
        os.chdir("/")
        os.setgroups([])
        try:
            os.setgid(int(box["gid"]))
            os.setuid(int(box["uid"]))
        except OSError:  # uid not mapped (user namespaces): fall back to nobody
            os.setgid(NOBODY)
            os.setuid(NOBODY)
        if os.getuid() == 0 or os.geteuid() == 0:
            raise SystemExit("could not drop root")
    else:
        os.chdir(box["workdir"])
    limit(resource.RLIMIT_NPROC, 0)
    limit(resource.RLIMIT_NOFILE, 64)


def argument(value):
    """Inputs arrive as JSON; lists become float arrays, as the exercises promise."""
    return np.array(value, dtype=float) if isinstance(value, list) else value


def to_json(value, depth=0):
    """A returned value as JSON numbers (nested lists), or raise TypeError saying what it was."""
    if isinstance(value, (str, bytes)) or value is None or depth > 3:
        raise TypeError(f"returned {type(value).__name__}, expected numbers (an array, a list or a float)")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        if isinstance(value, (tuple, list)):
            return [to_json(v, depth + 1) for v in value]
        raise TypeError(f"returned {type(value).__name__}, expected numbers (an array, a list or a float)") from None
    if arr.size > 10000:
        raise TypeError(f"returned an array of {arr.size} numbers; expected a small array")
    return arr.tolist()


def describe(exc):
    frames = traceback.extract_tb(exc.__traceback__)
    where = next((f" ({f.filename} line {f.lineno})" for f in reversed(frames) if f.filename.startswith("<cell")), "")
    rule = f"; {IMPORT_RULE}" if isinstance(exc, ImportError) else ""
    return f"{type(exc).__name__}: {str(exc)[:500]}{where}{rule}"


def run(request):
    namespace = {"__name__": "__submission__", "__builtins__": builtins}
    problems = []
    for st in request["statements"]:
        lines = st["source"].splitlines(True)
        linecache.cache[st["filename"]] = (len(st["source"]), None, lines, st["filename"])
        try:
            tree = ast.parse(st["source"], st["filename"])
            code = compile(ast.increment_lineno(tree, st["lineno"] - 1), st["filename"], "exec")
            exec(code, namespace)
        except BaseException as exc:  # noqa: B036 - sys.exit and KeyboardInterrupt cost only this statement
            problems.append(f"{st['filename']} line {st['lineno']} failed: {describe(exc)}")
    target, results = request["target"], []
    if target not in namespace:
        return {"problems": problems, "missing": True, "results": []}
    for args in request["cases"]:
        try:
            obj = namespace[target]
            value = obj(*[argument(a) for a in args]) if request["kind"] == "function" else obj
        except BaseException as exc:  # noqa: B036
            results.append({"error": describe(exc)})
            continue
        try:
            results.append({"value": to_json(value)})
        except BaseException as exc:  # noqa: B036 - a hostile value may raise anything while converted
            results.append({"invalid": str(exc)[:300]})
    return {"problems": problems, "missing": False, "results": results}


def answer(request):
    """Confine this process, run the submission for one question, write the token-framed reply to stdout."""
    out = os.fdopen(os.dup(1), "w")
    set_limits(request["sandbox"])
    preimport(request["preimport"])
    try:
        confine(request["sandbox"])
    except BaseException:  # noqa: B036 - never run a submission unconfined; the parent names this exit code
        os._exit(CONFINE_FAILED)
    reply = run(request)
    out.write("\n" + request["token"] + json.dumps(reply) + "\n")
    out.flush()


def open_descriptors():
    """This process's open file descriptors (all of them, however high the limit lets them go)."""
    try:
        return sorted(int(fd) for fd in os.listdir("/proc/self/fd"))
    except OSError:
        return range(resource.getrlimit(resource.RLIMIT_NOFILE)[0])


def child(job):
    """In a fresh fork: stdin from /dev/null, stdout and stderr to the parent's files, then answer."""
    try:
        null = os.open(os.devnull, os.O_RDONLY)
        for fd, path in ((1, job["stdout"]), (2, job["stderr"])):
            os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), fd)
        os.dup2(null, 0)
        for fd in open_descriptors():
            if fd > 2:
                try:
                    os.close(fd)
                except OSError:  # the directory listing's own descriptor, already closed
                    pass
        answer(job["request"])
        sys.stdout.flush()
    finally:
        os._exit(0)


def serve():
    """The fork server: load numpy once, then fork one child per job line read on stdin.

    For each job it writes the child's pid, then (when the child is gone) its exit code.
    """
    global np
    prctl = getattr(ctypes.CDLL(None), "prctl", None)  # Linux only; inherited by every child
    if prctl:
        prctl(PR_SET_DUMPABLE, 0)
    setup = json.loads(sys.stdin.readline())
    sys.path.extend(setup["path"])
    import numpy as np

    for line in sys.stdin:
        job = json.loads(line)
        sys.stdout.flush()
        pid = os.fork()
        if pid == 0:
            child(job)
        sys.stdout.write(f"{pid}\n")
        sys.stdout.flush()
        _, status = os.waitpid(pid, 0)
        sys.stdout.write(f"{os.waitstatus_to_exitcode(status)}\n")
        sys.stdout.flush()


if __name__ == "__main__":
    serve()

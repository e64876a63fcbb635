"""The child process that runs a student's code for one question. Run as a script, never imported.

A small fork server, started with ``python -I -S`` (no site), adds the parent's library folders
to sys.path, imports numpy once and forks one child per question. A child imports only the
standard library and numpy (plus the modules the submission imports, from an
allow-list, before the sandbox closes). It gets one JSON request, confines itself
(resource limits; when started as root: chroot into an empty directory and an unprivileged uid),
runs the needed statements, calls the function on each case's inputs and writes one JSON line
prefixed by the per-run token to its original stdout. It never sees expected values.
"""

import builtins
import json
import linecache
import os
import resource
import sys
import traceback

np = None  # numpy, imported in serve() once sys.path holds the parent's library folders

#: Packages a submission may import; they are imported before the sandbox closes (chroot hides the disk).
ALLOWED_PACKAGES = ("numpy", "math", "cmath", "functools", "itertools", "collections", "operator", "fractions",
                    "numbers", "typing", "dataclasses", "random", "statistics", "decimal", "rigidbody", "scipy", "sympy")


#: The uid and gid of nobody, used when a fresh uid cannot be taken.
NOBODY = 65534


def preimport(modules):
    for name in modules:
        if name.split(".")[0] in ALLOWED_PACKAGES:
            try:
                __import__(name)
            except Exception:  # the submission's own import statement will report it
                pass


def limit(kind, value):
    try:
        resource.setrlimit(kind, (value, value))
    except (ValueError, OSError):
        pass


def confine(box):
    """Resource limits, then (as root) chroot and drop to an unprivileged uid, then no new processes."""
    cpu = int(box["cpu_seconds"])
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    limit(resource.RLIMIT_AS, int(box["memory_bytes"]))
    limit(resource.RLIMIT_FSIZE, int(box["output_bytes"]))
    limit(resource.RLIMIT_CORE, 0)
    if box.get("chroot"):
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
    return f"{type(exc).__name__}: {str(exc)[:500]}{where}"


def run(request):
    namespace = {"__name__": "__submission__", "__builtins__": builtins}
    problems = []
    for st in request["statements"]:
        lines = st["source"].splitlines(True)
        linecache.cache[st["filename"]] = (len(st["source"]), None, lines, st["filename"])
        try:
            code = compile("\n" * (st["lineno"] - 1) + st["source"], st["filename"], "exec")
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
    preimport(request["preimport"])
    confine(request["sandbox"])
    reply = run(request)
    out.write("\n" + request["token"] + json.dumps(reply) + "\n")
    out.flush()


def child(job):
    """In a fresh fork: stdin from /dev/null, stdout and stderr to the parent's files, then answer."""
    try:
        null = os.open(os.devnull, os.O_RDONLY)
        for fd, path in ((1, job["stdout"]), (2, job["stderr"])):
            os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), fd)
        os.dup2(null, 0)
        os.closerange(3, 4096)
        answer(job["request"])
        sys.stdout.flush()
    finally:
        os._exit(0)


def serve():
    """The fork server: load numpy once, then fork one child per job line read on stdin.

    For each job it writes the child's pid, then (when the child is gone) its exit code.
    """
    global np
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

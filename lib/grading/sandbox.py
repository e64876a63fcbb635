"""Running one question of a submission in a confined child process (the parent's side).

Children are forked by a fork server, ``python -I -S runner.py`` with a minimal environment
(numpy imported once); each gets the statements, the target name and the cases' inputs as
JSON, and its answer is the last line of its stdout file that starts with a random per-run token. Limits: CPU seconds and a wall-clock timeout, address
space, output size, no new processes; as root also an empty network namespace, a chroot into
an empty directory and a fresh unprivileged uid, so the repository (solutions, specs, the
grader) and the network are out of its reach.

Without root (a student grading their own notebook, an instructor's own account) there is no
chroot, no change of uid and no network namespace: the child keeps its limits and its separate
process, the grader and the fork server are not dumpable (no ptrace, no /proc/<pid>/mem by the
same uid), and answers are still compared only here; but the child can read what the user can
read, solutions included, reach the network, and signal the user's processes (kill the grader:
then no results.json). Grade untrusted submissions as root: in a container, or on Gradescope,
which runs the autograder as root.

What the child reports can only be its own answers: it never sees an expected value, so a
forged reply (it can find the per-run token in its own memory) claims nothing it could not
return. It does see the cases' inputs, hidden ones included, and its error messages are shown.
"""

import atexit
import ctypes
import importlib.util
import itertools
import json
import os
import queue
import secrets
import select
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

RUNNER = Path(__file__).with_name("runner.py")

#: Default limits per question.
CPU_SECONDS = 5
MEMORY_BYTES = 2 * 1024**3
OUTPUT_BYTES = 8 * 1024**2

#: Unprivileged uids for children when the grader runs as root: one per child (from a random
#: start, so two graders at once rarely meet), so a submission cannot signal another's child.
UID_BASE, UID_COUNT = 61000, 4000
_uids = itertools.count(secrets.randbelow(UID_COUNT))

#: The exit code of a child that could not confine itself (runner.CONFINE_FAILED).
CONFINE_FAILED = 71

#: Environment variables passed through to the child (OpenBLAS needs these on some CPUs).
PASSED_ENV = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")


@dataclass
class Limits:
    cpu_seconds: int = CPU_SECONDS
    memory_bytes: int = MEMORY_BYTES

    @property
    def wall_seconds(self):
        return 2 * self.cpu_seconds + 3


@dataclass
class Run:
    """What came back: one entry per case ({"value": ...} or {"error": ...}), or a ``failure``."""

    results: list = field(default_factory=list)
    problems: list = field(default_factory=list)
    missing: bool = False
    failure: str = ""


def not_dumpable():
    """Make this process (the grader's command line) unreadable to its children when they share its uid.

    Without root a child runs as the grader's own user; a process that is not dumpable cannot be
    ptraced, nor its memory read through /proc, by such processes (prctl PR_SET_DUMPABLE, Linux).
    """
    try:
        ctypes.CDLL(None).prctl(4, 0)
    except (OSError, AttributeError):  # not Linux
        pass


def library_path():
    """The folder holding numpy: the one package outside the standard library that children may import."""
    spec = importlib.util.find_spec("numpy")
    return [str(Path(spec.origin).parent.parent)]


def child_env():
    env = {"PATH": "/usr/bin:/bin", "LC_ALL": "C.UTF-8", "PYTHONHASHSEED": "0",
           "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    env.update({k: os.environ[k] for k in PASSED_ENV if k in os.environ})
    return env


def sandbox_settings(workdir, limits):
    box = {"cpu_seconds": limits.cpu_seconds, "memory_bytes": limits.memory_bytes, "output_bytes": OUTPUT_BYTES,
           "workdir": workdir, "chroot": None}
    if os.geteuid() == 0:
        jail = os.path.join(workdir, "jail")
        os.mkdir(jail, 0o711)
        uid = UID_BASE + next(_uids) % UID_COUNT
        box.update(chroot=jail, uid=uid, gid=uid)
    return box


def describe_exit(code, limits):
    if code < 0:
        sig = -code
        if sig == signal.SIGXCPU or sig == signal.SIGKILL:
            return f"stopped: it used more than the CPU time limit of {limits.cpu_seconds} s (an endless loop?)"
        if sig == signal.SIGXFSZ:
            return "stopped: it printed more than the output limit"
        return f"the child process was killed by signal {signal.Signals(sig).name}"
    if code == CONFINE_FAILED:
        return ("the grader could not confine the child process (chroot, uid or limits refused), so it ran "
                "nothing: grade as root with the usual capabilities (CAP_SYS_CHROOT, CAP_SETUID), or as a normal user")
    return (f"the child process exited (code {code}) before reporting any result: "
            "does the code call sys.exit(), os._exit() or exit() at import, or crash the interpreter?")


def parse_reply(text, token, n_cases):
    """The reply on the token-prefixed line, checked for shape; None if absent or malformed."""
    lines = [line[len(token):] for line in text.splitlines() if line.startswith(token)]
    if not lines:
        return None
    try:
        reply = json.loads(lines[-1])
    except (ValueError, RecursionError):
        return None
    if not isinstance(reply, dict) or not isinstance(reply.get("results"), list):
        return None
    results = reply["results"]
    if not reply.get("missing") and (len(results) != n_cases or not all(isinstance(r, dict) for r in results)):
        return None
    problems = [str(p)[:600] for p in reply.get("problems", [])][:20] if isinstance(reply.get("problems"), list) else []
    return Run(results, problems, bool(reply.get("missing")))


class ServerGone(Exception):
    """A fork server had stopped (killed, out of memory) before it started the child for a job."""


class ForkServer:
    """A running ``runner.py``: it forks one child per question, so numpy is imported only once."""

    def __init__(self):
        self.proc = subprocess.Popen([sys.executable, "-I", "-S", str(RUNNER)], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=child_env(), cwd="/",
                                     close_fds=True, bufsize=0)
        self.pending = b""
        self.send({"path": library_path()})

    def send(self, message):
        data = (json.dumps(message) + "\n").encode()
        while data:
            data = data[os.write(self.proc.stdin.fileno(), data):]

    def receive(self, timeout=None):
        """The next line from the server as an int; None on timeout; EOFError if the server is gone."""
        deadline = None if timeout is None else time.monotonic() + timeout
        fd = self.proc.stdout.fileno()
        while b"\n" not in self.pending:
            wait = None if deadline is None else max(0.0, deadline - time.monotonic())
            if not select.select([fd], [], [], wait)[0]:
                return None
            chunk = os.read(fd, 4096)
            if not chunk:
                raise EOFError("the fork server stopped")
            self.pending += chunk
        line, self.pending = self.pending.split(b"\n", 1)
        return int(line)

    def run(self, job, wall_seconds):
        """Fork a child for ``job``, wait at most ``wall_seconds``; (exit code, timed out).

        ServerGone if the server had stopped before the child started (the job can go elsewhere).
        """
        try:
            self.send(job)
            pid = self.receive()
        except (OSError, EOFError) as exc:
            raise ServerGone from exc
        code = self.receive(wall_seconds)
        if code is not None:
            return code, False
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        return self.receive(), True

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


_idle = queue.SimpleQueue()
_servers = []


def acquire():
    try:
        return _idle.get_nowait()
    except queue.Empty:
        warm_up(len(_servers) + 1)
        return _idle.get()


def discard(server):
    if server in _servers:
        _servers.remove(server)


def fresh_server():
    server = ForkServer()
    _servers.append(server)
    return server


def warm_up(count=1):
    """Start fork servers ahead of need, so their numpy import overlaps the parent's own work."""
    while len(_servers) < count:
        _idle.put(fresh_server())


@atexit.register
def close_servers():
    for server in _servers:
        try:
            server.close()
        except OSError:
            pass


def run_question(statements, target, kind, cases, preimport, limits=None):
    """Run ``target`` (a function on each case's args, or a value) in a confined child; a Run."""
    limits = limits or Limits()
    token = secrets.token_hex(16)
    with tempfile.TemporaryDirectory(prefix="grading-") as workdir:
        request = {"token": token, "statements": statements, "target": target, "kind": kind, "cases": cases,
                   "preimport": preimport, "sandbox": sandbox_settings(workdir, limits)}
        out_path = os.path.join(workdir, "stdout")
        job = {"request": request, "stdout": out_path, "stderr": os.path.join(workdir, "stderr")}
        server = acquire()
        try:
            try:
                code, timed_out = server.run(job, limits.wall_seconds)
            except ServerGone:  # it died while idle: this question never started, so run it on a fresh one
                discard(server)
                server = fresh_server()
                code, timed_out = server.run(job, limits.wall_seconds)
        except (OSError, EOFError, ValueError, ServerGone):
            discard(server)
            return Run(failure="the grader's child process could not be run (the fork server stopped)")
        _idle.put(server)
        if timed_out:
            return Run(failure=f"stopped: it ran longer than the time limit of {limits.wall_seconds} s (an endless loop?)")
        try:
            with open(out_path, "rb") as f:
                text = f.read(OUTPUT_BYTES).decode("utf-8", errors="replace")
        except OSError:
            text = ""
    reply = parse_reply(text, token, len(cases))
    if reply is not None:
        return reply
    return Run(failure=describe_exit(code, limits))

"""Running one question of a submission in a confined child process (the parent's side).

The child is ``python -I -S runner.py`` with a minimal environment; it gets the statements, the
target name and the cases' inputs as JSON on stdin, and its answer is the last stdout line
that starts with a random per-run token. Limits: CPU seconds and a wall-clock timeout, address
space, output size, no new processes; as root also chroot into an empty directory and a
fresh unprivileged uid, so the repository (solutions, specs, the grader) is out of its reach.
"""

import importlib.util
import itertools
import json
import os
import secrets
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

RUNNER = Path(__file__).with_name("runner.py")

#: Default limits per question.
CPU_SECONDS = 5
MEMORY_BYTES = 2 * 1024**3
OUTPUT_BYTES = 8 * 1024**2

#: Unprivileged uids for children when the grader runs as root: one per child, so that a
#: submission cannot signal another submission's child.
UID_BASE, UID_COUNT = 61000, 4000
_uids = itertools.count()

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


def library_path():
    """The folders holding numpy and rigidbody (submissions may import rigidbody, as students can)."""
    folders = []
    for name in ("numpy", "rigidbody"):
        spec = importlib.util.find_spec(name)
        if spec and spec.origin:
            folders.append(str(Path(spec.origin).parent.parent))
    return list(dict.fromkeys(folders))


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


def run_question(statements, target, kind, cases, preimport, limits=None):
    """Run ``target`` (a function on each case's args, or a value) in a confined child; a Run."""
    limits = limits or Limits()
    token = secrets.token_hex(16)
    with tempfile.TemporaryDirectory(prefix="grading-") as workdir:
        request = {"token": token, "statements": statements, "target": target, "kind": kind, "cases": cases,
                   "preimport": preimport, "path": library_path(), "sandbox": sandbox_settings(workdir, limits)}
        out_path, err_path = os.path.join(workdir, "stdout"), os.path.join(workdir, "stderr")
        with open(out_path, "wb") as out, open(err_path, "wb") as err:
            proc = subprocess.Popen([sys.executable, "-I", "-S", str(RUNNER)], stdin=subprocess.PIPE, stdout=out,
                                    stderr=err, env=child_env(), cwd=workdir, close_fds=True)
            try:
                proc.communicate(json.dumps(request).encode(), timeout=limits.wall_seconds)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
                return Run(failure=f"stopped: it ran longer than the time limit of {limits.wall_seconds} s (an endless loop?)")
            except BrokenPipeError:
                proc.wait()
        with open(out_path, "rb") as f:
            text = f.read(OUTPUT_BYTES).decode("utf-8", errors="replace")
    reply = parse_reply(text, token, len(cases))
    if reply is not None:
        return reply
    return Run(failure=describe_exit(proc.returncode, limits))

"""The fork server: it confines itself, loads numpy once, then forks one child per job.

The grader starts it (see :mod:`grading.sandbox.outside.isolation`) as ``python -I -S -c BOOT
CONFIG`` (:data:`grading.sandbox.shared.protocol.BOOT`), with the control socket as stdin. CONFIG (JSON) names the steps of its mode::

    {"path": [folders for sys.path], "uid": UID or null, "chroot": FOLDER or null,
     "hidden": [paths that must not exist once confined], "seccomp": BPF PROGRAM (hex)}

Steps, in order, each one required: drop to ``uid`` (bubblewrap started by root) unless a chroot
follows; import what children may use; chroot into the empty ``chroot`` folder and drop to
``uid``; become not dumpable and killed with the grader; load the seccomp filter
(:mod:`grading.sandbox.shared.syscalls`); check that what the mode promises holds (no sockets, no SysV
IPC, not root, ``hidden`` paths out of sight). The first that fails is reported instead of
"ready", and the server exits: no submitted code ever runs without every step (fail closed).
Jobs carry only file descriptors; the server never reads them.
"""

import ctypes
import os
import select
import signal
import socket

from ..shared import protocol
from ..shared.packages import PRELOADED
from ..shared.syscalls import PR_SET_DUMPABLE, PR_SET_PDEATHSIG, load_bpf
from ..shared.text import REASON_CHARS, clip

LIBC = ctypes.CDLL(None, use_errno=True)


def drop_privileges(uid):
    """Become ``uid`` for good (real, effective and saved ids; no supplementary groups)."""
    os.setgroups([])
    os.setresgid(uid, uid, uid)
    os.setresuid(uid, uid, uid)
    if os.getresuid() != (uid, uid, uid) or os.getresgid() != (uid, uid, uid) or os.getgroups():
        raise PermissionError(f"could not become uid {uid}")


def warm_up_sympy():
    """Load SymPy and the submodules it loads on first use of what a derivation calls (lambdify, a
    matrix's derivative, simplify, integrate, series, a matrix exponential) and of the evaluation of
    an answer (:func:`grading.sandbox.shared.expressions.evaluate`): a chroot hides the disk from later
    imports."""
    import sympy

    from ..shared.expressions import evaluate

    x = sympy.Symbol("x")
    turn = sympy.Matrix([[sympy.cos(x), -sympy.sin(x)], [sympy.sin(x), sympy.cos(x)]])
    sympy.lambdify([x], sympy.Matrix([[sympy.sin(x) * sympy.sqrt(x), sympy.atan2(x, 1) + sympy.exp(x)]]), modules="numpy")(0.5)
    sympy.simplify(turn.T * turn.diff(x)).applyfunc(sympy.trigsimp)
    sympy.integrate(sympy.sin(x), x)
    sympy.series(sympy.sin(x), x, 0, 4)
    sympy.Matrix([[0, x], [0, 0]]).exp()
    evaluate(turn * sympy.sqrt(x), ("x",), (0.5,))


def preload():
    """Import what children use: numpy and the allowed modules, the schema checker, SymPy, the child's own code."""
    import importlib

    for name in PRELOADED:
        importlib.import_module(name)
    warm_up_sympy()
    from . import jobs  # noqa: F401 - with it the shared modules it uses


def check_denied(what, call):
    try:
        result = call()
    except PermissionError:
        return
    raise RuntimeError(f"{what} is still allowed (got {result!r})")


def verify(config):
    """Check what the mode promises, from inside: a failure here stops the server."""
    check_denied("creating a socket", lambda: socket.socket(socket.AF_INET, socket.SOCK_STREAM).close())
    if LIBC.shmget(0, 4096, 0o1600) != -1 or ctypes.get_errno() != 1:  # IPC_PRIVATE, IPC_CREAT | 0600
        raise RuntimeError("SysV shared memory is still allowed")
    if config.get("uid") is not None and 0 in os.getresuid():
        raise RuntimeError("still root")
    for path in config.get("hidden", []):
        if os.path.lexists(path):
            raise RuntimeError(f"{path} is still visible")


def confine(config):
    """Every step of the mode (see the module's docstring); the list of what was done."""
    done = []
    if config.get("uid") is not None and not config.get("chroot"):
        drop_privileges(config["uid"])
        done.append(f"uid {config['uid']}")
    preload()
    if config.get("chroot"):
        os.chroot(config["chroot"])
        os.chdir("/")
        drop_privileges(config["uid"])
        done.append(f"chroot into an empty folder, uid {config['uid']}")
    for option, value in ((PR_SET_DUMPABLE, 0), (PR_SET_PDEATHSIG, signal.SIGKILL)):  # both reset by a change of uid
        if LIBC.prctl(option, value, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), f"prctl({option}, {value}) failed")
    done.append("not dumpable, killed with the grader")
    load_bpf(bytes.fromhex(config["seccomp"]))
    done.append("seccomp filter (no sockets, SysV IPC, keyrings, ptrace, namespaces)")
    verify(config)
    return done


def send(sock, message):
    sock.send(protocol.encode(message))


def wait_for(pid, seconds):
    """Wait at most ``seconds`` for the child ``pid``, killing it then; (exit code, timed out)."""
    pidfd = os.pidfd_open(pid)
    try:
        timed_out = not select.select([pidfd], [], [], seconds)[0]
        if timed_out:
            signal.pidfd_send_signal(pidfd, signal.SIGKILL)
    finally:
        os.close(pidfd)
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status), timed_out


def serve(sock, devnull):
    """One child per job message, until the grader closes the socket."""
    from .jobs import child

    while True:
        message, fds, _, _ = socket.recv_fds(sock, protocol.MESSAGE_BYTES, 2)
        if not message:
            return
        wall = float(protocol.decode(message)["wall_seconds"])
        if len(fds) != 2:
            raise RuntimeError(f"a job came with {len(fds)} file descriptors, expected 2")
        server = os.getpid()
        pid = os.fork()
        if pid == 0:
            child(fds[0], fds[1], devnull, server)  # never returns
        for fd in fds:
            os.close(fd)
        send(sock, {"started": pid})
        code, timed_out = wait_for(pid, wall)
        send(sock, {"exit": code, "timed_out": timed_out})


def main(config):
    sock = socket.socket(fileno=0)
    try:
        devnull = os.open(os.devnull, os.O_RDWR)
        done = confine(config)
    except BaseException as exc:
        send(sock, {"ready": False, "error": clip(f"{type(exc).__name__}: {exc}", REASON_CHARS)})
        os._exit(1)
    send(sock, {"ready": True, "confinement": done})
    serve(sock, devnull)


"""One fork server, seen from the grader: start it, wait for it to be confined, send jobs, stop it.

Every wait has a deadline; a server that misses one is killed (with everything it started).
"""

import fcntl
import os
import select
import shutil
import signal
import socket
import subprocess
import time
from dataclasses import dataclass

from ..shared import protocol
from ..shared.text import DETAIL_CHARS, REASON_CHARS, clip
from .isolation import child_env

#: Under memory pressure the kernel's OOM killer takes a sandbox's processes before the grader's
#: (set by util-linux's choom, inherited by all they start).
OOM_SCORE_ADJ = 1000

#: Deadlines: for a server to confine itself and load numpy, for a child to start, after the wall limit.
STARTUP_SECONDS = 120
START_SECONDS = 30
GRACE_SECONDS = 10


class SandboxFailure(Exception):
    """The sandbox could not be started or confined: no submitted code ran."""


class OutOfTime(Exception):
    """The submission's time budget ran out while waiting for the server (which is then stopped)."""


def seconds_before(deadline, seconds):
    """How long a wait of ``seconds`` may last before ``deadline`` (a ``time.monotonic()`` value, None for none),
    and whether the deadline is what cuts it short.

    >>> seconds_before(None, 30), seconds_before(time.monotonic() + 1000, 30)
    ((30, False), (30, False))
    >>> seconds_before(time.monotonic() - 1, 30)
    (0.0, True)
    """
    if deadline is None:
        return seconds, False
    left = max(0.0, deadline - time.monotonic())
    return (seconds, False) if left > seconds else (left, True)


class ServerGone(Exception):
    """The server had stopped before the job started (the job may go to a fresh server)."""


@dataclass
class Outcome:
    """What one job gave: the child's exit code, whether the wall clock stopped it, its reply's bytes."""

    code: int
    timed_out: bool
    reply: bytes
    gone: bool = False  # the server died while the child ran (the child killed it)


def memfd(name, data=b"", sealed=False):
    """A memory file holding ``data``; sealed: nobody can change it afterwards."""
    fd = os.memfd_create(name, os.MFD_CLOEXEC | (os.MFD_ALLOW_SEALING if sealed else 0))
    written = 0
    while written < len(data):
        written += os.write(fd, data[written:])
    if sealed:
        fcntl.fcntl(fd, fcntl.F_ADD_SEALS, fcntl.F_SEAL_WRITE | fcntl.F_SEAL_GROW | fcntl.F_SEAL_SHRINK | fcntl.F_SEAL_SEAL)
    os.lseek(fd, 0, os.SEEK_SET)
    return fd


class Server:
    """A fork server started in ``isolation`` (see :mod:`grading.sandbox.outside.isolation`)."""

    def __init__(self, isolation):
        self.start = isolation.start()
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        self.stderr = memfd("grading-server-stderr")
        choom = shutil.which("choom") or shutil.which("choom", path="/usr/bin:/bin")
        argv = [choom, "-n", str(OOM_SCORE_ADJ), "--", *self.start.argv] if choom else self.start.argv
        try:
            self.proc = subprocess.Popen(argv, stdin=theirs, stdout=subprocess.DEVNULL, stderr=self.stderr,
                                         env=child_env(), cwd="/", start_new_session=True, **self.start.popen)
        except OSError as exc:
            ours.close()
            self.start.cleanup()
            raise SandboxFailure(f"the sandbox could not be started: {exc}") from exc
        finally:
            theirs.close()
        self.sock = ours
        self.confinement = None

    def receive(self, seconds, deadline=None):
        """The next control message; None when ``seconds`` pass first; EOFError if the server is gone; OutOfTime
        (the server stopped) if ``deadline`` passes first."""
        seconds, cut = seconds_before(deadline, seconds)
        if not select.select([self.sock], [], [], max(0.0, seconds))[0]:
            if cut:
                self.close()
                raise OutOfTime
            return None
        try:
            data = self.sock.recv(protocol.MESSAGE_BYTES)
        except OSError as exc:
            raise EOFError(str(exc)) from exc
        if not data:
            raise EOFError("the server stopped")
        return protocol.decode(data)

    def stderr_text(self):
        return os.pread(self.stderr, 2000, 0).decode(errors="replace").strip()

    def ready(self, deadline=None):
        """Wait until the server is confined; SandboxFailure (saying why) if it is not, OutOfTime if ``deadline``
        passes first."""
        if self.confinement is not None:
            return self.confinement
        try:
            hello = self.receive(STARTUP_SECONDS, deadline)
        except (EOFError, ValueError):
            hello = {}
        if hello is None:
            self.close()
            raise SandboxFailure(f"the sandbox did not start within {STARTUP_SECONDS} s")
        if not hello.get("ready"):
            why = hello.get("error") or self.stderr_text().splitlines()[-1:] or ["it stopped"]
            self.close()
            raise SandboxFailure("the grader could not confine the process that runs submitted code, so it ran none: "
                                 + clip(why if isinstance(why, str) else why[0], REASON_CHARS))
        self.confinement = [clip(step, DETAIL_CHARS) for step in hello.get("confinement", [])]
        return self.confinement

    def run(self, request, wall_seconds, deadline=None):
        """Run one job (request bytes, see :mod:`grading.sandbox.shared.protocol`); an Outcome.

        ServerGone if the server had stopped before the child started; SandboxFailure if it
        never got confined; OutOfTime if ``deadline`` (a ``time.monotonic()`` value) passes before
        the job is done, whatever the server does (then the server and the child are stopped).
        """
        self.ready(deadline)
        request_fd, reply_fd = memfd("grading-request", request, sealed=True), memfd("grading-reply")
        try:
            try:
                socket.send_fds(self.sock, [protocol.encode({"wall_seconds": wall_seconds})], [request_fd, reply_fd])
                started = self.receive(START_SECONDS, deadline)
            except (OSError, EOFError) as exc:
                raise ServerGone(str(exc)) from exc
            finally:
                os.close(request_fd)
            if started is None or not isinstance(started.get("started"), int):
                self.close()
                return Outcome(-signal.SIGKILL, True, b"")
            try:
                done = self.receive(wall_seconds + GRACE_SECONDS, deadline)
            except EOFError:
                done = {"gone": True}
            if done is None or "gone" in done:
                self.close()
            done = done or {"timed_out": True}
            code = done.get("exit") if isinstance(done.get("exit"), int) else -signal.SIGKILL
            return Outcome(code, done.get("timed_out") is True, os.pread(reply_fd, protocol.REPLY_BYTES + 1, 0),
                           "gone" in done)
        finally:
            os.close(reply_fd)

    @property
    def alive(self):
        return self.proc.poll() is None

    def close(self):
        """Stop the server; its children die with it (they asked for SIGKILL when it dies). Never waits long."""
        if self.sock.fileno() >= 0:
            self.sock.close()
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except OSError:
            pass
        try:
            self.proc.wait(timeout=GRACE_SECONDS)
        except subprocess.TimeoutExpired:
            pass
        if self.stderr >= 0:
            os.close(self.stderr)
            self.stderr = -1
        try:
            self.start.cleanup()
        except OSError:
            pass
        self.start.jail = ""

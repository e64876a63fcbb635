"""Fresh fork servers, one per submission, started ahead of need so their start overlaps grading."""

import threading
from concurrent.futures import ThreadPoolExecutor

from .isolation import Unavailable, detect
from .server import SandboxFailure, Server


class ServerPool:
    """Hands out never-used servers; keeps ``spares`` more starting, ``ahead`` at most in all. A context manager.

    The isolation is chosen when the pool is made (:func:`grading.sandbox.outside.isolation.detect`);
    where there is none, every :meth:`take` raises SandboxFailure saying why, so no code runs.

    Every server is started by the pool's own starter threads, which live until :meth:`close`: a
    server's death signal (``PR_SET_PDEATHSIG``, bubblewrap's ``--die-with-parent``) follows the
    *thread* that started it, so a server started by a grading thread died when that thread did
    (an executor shutting down after one submission's failure took its classmates' servers along).
    """

    def __init__(self, spares=0, ahead=None, allow_unconfined=False, isolation=None):
        self.spares, self.ahead, self.started, self.lock = spares, ahead, [], threading.Lock()
        self.starters = ThreadPoolExecutor(max_workers=max(1, spares), thread_name_prefix="fork-server-starter")
        try:
            self.isolation, self.unavailable = isolation or detect(allow_unconfined), None
        except Unavailable as exc:
            self.isolation, self.unavailable = None, str(exc)
        self.refill()

    def refill(self):
        while self.isolation and len(self.started) < self.spares and self.ahead != 0:
            if self.ahead is not None:
                self.ahead -= 1
            try:
                self.started.append(self.new_server())
            except SandboxFailure:
                return

    def take(self):
        """A server no submission has used (started now if none is waiting); SandboxFailure if there can be none."""
        if self.unavailable:
            raise SandboxFailure(self.unavailable)
        with self.lock:
            server = self.started.pop(0) if self.started else None
            self.refill()
        return server or self.new_server()

    def new_server(self):
        """A server started on a starter thread (SandboxFailure if it cannot start)."""
        return self.starters.submit(Server, self.isolation).result()

    def close(self):
        with self.lock:
            servers, self.started = self.started, []
        for server in servers:
            server.close()
        self.starters.shutdown(wait=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

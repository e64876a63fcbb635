"""Fresh fork servers, one per submission, started ahead of need so their start overlaps grading."""

import threading

from .isolation import Unavailable, detect
from .server import SandboxFailure, Server


class ServerPool:
    """Hands out never-used servers; keeps ``spares`` more starting, ``ahead`` at most in all. A context manager.

    The isolation is chosen when the pool is made (:func:`grading.sandbox.outside.isolation.detect`);
    where there is none, every :meth:`take` raises SandboxFailure saying why, so no code runs.
    """

    def __init__(self, spares=0, ahead=None, allow_unconfined=False, isolation=None):
        self.spares, self.ahead, self.started, self.lock = spares, ahead, [], threading.Lock()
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
                self.started.append(Server(self.isolation))
            except SandboxFailure:
                return

    def take(self):
        """A server no submission has used (started now if none is waiting); SandboxFailure if there can be none."""
        if self.unavailable:
            raise SandboxFailure(self.unavailable)
        with self.lock:
            server = self.started.pop(0) if self.started else None
            self.refill()
        return server or Server(self.isolation)

    def close(self):
        with self.lock:
            servers, self.started = self.started, []
        for server in servers:
            server.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

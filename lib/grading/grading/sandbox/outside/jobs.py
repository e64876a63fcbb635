"""The two jobs as the grader asks for them: inspect a notebook, run one question on some cases.

A :class:`Session` is the sandbox of one submission: a fresh server from the pool, replaced by
another fresh one if a job kills it (only this submission's jobs ever go to its servers). A session
may have a deadline, the end of the submission's time budget: no wait for its servers lasts past it,
and once it has passed no job runs (:attr:`Session.out_of_time` says so).
"""

import json
import signal
import time
from dataclasses import dataclass, field

from ..shared import protocol
from ..shared.limits import Limits
from ..shared.text import REASON_CHARS, clip
from .server import OutOfTime, SandboxFailure, ServerGone


@dataclass
class Run:
    """What came back: one entry per case ({"value": ...}, {"error": ...} or {"invalid": ...}), or a ``failure``."""

    results: list = field(default_factory=list)
    problems: list = field(default_factory=list)
    missing: bool = False
    failure: str = ""
    replaced: list = field(default_factory=list)


@dataclass
class Inspection:
    """What the notebook holds (see the inspect reply in :mod:`grading.sandbox.shared.protocol`), or why it cannot be read."""

    error: str = ""
    exercise: str | None = None
    notes: list = field(default_factory=list)
    cells: list = field(default_factory=list)
    problems: list = field(default_factory=list)
    defined: list = field(default_factory=list)
    needs: dict = field(default_factory=dict)
    names: list = field(default_factory=list)
    name_count: int = 0
    unusual: list = field(default_factory=list)


def budget_message(budget_seconds):
    """What a question not graded within the submission's time budget says.

    >>> budget_message(300)
    "not graded: the submission's time budget of 300 s ran out"
    """
    return f"not graded: the submission's time budget of {budget_seconds:g} s ran out"


class Session:
    """The servers of one submission, taken from ``pool`` as needed; ``budget_seconds`` (None: no budget) after
    ``start`` (a ``time.monotonic()`` value, default now), no job is waited for."""

    def __init__(self, pool, budget_seconds=None, start=None):
        self.pool, self.server, self.failure = pool, None, ""
        self.budget_seconds, self.ran_out = budget_seconds, False
        start = time.monotonic() if start is None else start
        self.deadline = None if budget_seconds is None else start + budget_seconds

    @property
    def out_of_time(self):
        """Whether the time budget has run out (then no job runs): a job was cut short by it, or it has passed."""
        self.ran_out = self.ran_out or (self.deadline is not None and time.monotonic() >= self.deadline)
        return self.ran_out

    def job(self, request, wall_seconds):
        """The Outcome of one job, or a str saying why it could not run (then no code ran, or the budget ran out
        while it ran: its servers are stopped)."""
        if self.failure:
            return self.failure
        for _ in range(2):  # a server found dead before the job started is replaced once
            if self.out_of_time:
                self.close()
                return budget_message(self.budget_seconds)
            try:
                if self.server is None or not self.server.alive:
                    self.close()
                    self.server = self.pool.take()
                return self.server.run(request, wall_seconds, self.deadline)
            except OutOfTime:
                self.close()
                self.ran_out = True
                return budget_message(self.budget_seconds)
            except ServerGone:
                self.close()
            except SandboxFailure as exc:
                self.close()
                self.failure = str(exc)
                return self.failure
        return "the grader's sandbox stopped before this question could start"

    def close(self):
        if self.server is not None:
            self.server.close()
            self.server = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def signal_name(number):
    """A signal's name; a real-time signal, which has none of its own, by its offset from SIGRTMIN.

    >>> signal_name(11), signal_name(signal.SIGRTMIN + 6), signal_name(99)
    ('SIGSEGV', 'SIGRTMIN+6', 'signal 99')
    """
    try:
        return signal.Signals(number).name
    except ValueError:
        if signal.SIGRTMIN < number < signal.SIGRTMAX:
            return f"SIGRTMIN+{number - signal.SIGRTMIN}"
        return f"signal {number}"


def describe_exit(code, limits):
    """Why a child gave no reply, from its exit code."""
    if code < 0:
        sig = -code
        if sig in (signal.SIGXCPU, signal.SIGKILL):
            return f"stopped: it used more than the CPU time limit of {limits.cpu_seconds} s (an endless loop?)"
        if sig == signal.SIGXFSZ:
            return "stopped: its answers were larger than the grader reads"
        return f"the child process was killed by signal {signal_name(sig)}"
    return (f"the child process exited (code {code}) before reporting any result: "
            "does the code call sys.exit(), os._exit() or exit() at import, or crash the interpreter?")


def reply_of(outcome, limits):
    """(reply dict, None) or (None, failure text) for one job's Outcome (or the str saying why it could not run)."""
    if isinstance(outcome, str):
        return None, outcome
    try:
        reply = json.loads(outcome.reply) if len(outcome.reply) <= protocol.REPLY_BYTES else None
    except (ValueError, RecursionError):
        reply = None
    if isinstance(reply, dict) and "confine_error" in reply and outcome.code == protocol.CONFINE_FAILED:
        return None, ("the grader could not confine the child process, so it ran nothing: "
                      + clip(reply["confine_error"], REASON_CHARS))
    if outcome.timed_out:
        return None, f"stopped: it ran longer than the time limit of {limits.wall_seconds} s (an endless loop?)"
    if outcome.gone:
        return None, "stopped: the code killed the grader's process that ran it (kill or signal calls?)"
    if reply is None:
        return None, describe_exit(outcome.code, limits)
    return reply, None


def inspect_notebook(session, data, targets, schemas, limits=None):
    """An Inspection of the notebook's bytes ``data`` (made in a child: nothing here parses them)."""
    limits = limits or Limits()
    request = protocol.request_bytes({"job": "inspect", "targets": list(targets), "schemas": schemas,
                                      "limits": limits.as_request()}, data)
    reply, failure = reply_of(session.job(request, limits.wall_seconds), limits)
    if failure:
        return Inspection(error=f"the notebook could not be read within the grader's limits: {failure}"
                          if not (session.failure or session.out_of_time) else failure)
    checked = protocol.check_inspect_reply(reply)
    if checked is None:
        return Inspection(error="the notebook could not be read: the reader's reply was malformed")
    return Inspection(**checked)


def run_question(session, cells, target, kind, cases, limits=None, symbols=(), references=None):
    """Run ``target`` (a function on each case's args, a value, an expression at each point, letters) on the
    code ``cells`` in a child; a Run. ``references``: {name: the master's statements} to stand in for names."""
    limits = limits or Limits()
    request = protocol.request_bytes({"job": "run", "cells": cells, "target": target, "kind": kind, "cases": cases,
                                      "symbols": list(symbols), "references": references or {},
                                      "limits": limits.as_request()})
    reply, failure = reply_of(session.job(request, limits.wall_seconds), limits)
    if failure:
        return Run(failure=failure)
    checked = protocol.check_run_reply(reply, len(cases))
    if checked is None:
        return Run(failure=describe_exit(0, limits))
    return Run(checked["results"], checked["problems"], checked["missing"], replaced=checked["replaced"])

"""The grader's side of the sandbox: choosing the isolation, starting fork servers, sending jobs.

>>> from grading.sandbox.outside import Limits
>>> Limits(cpu_seconds=2).wall_seconds
7
"""

from .jobs import Inspection, Run, Session, inspect_notebook, run_question
from .limits import CPU_SECONDS, Limits
from .pool import ServerPool
from .server import SandboxFailure

__all__ = ["CPU_SECONDS", "Inspection", "Limits", "Run", "SandboxFailure", "ServerPool", "Session", "inspect_notebook",
           "run_question"]

"""The grader's side of the sandbox: choosing the isolation, starting fork servers, sending jobs."""

from ..shared.limits import BUDGET_SECONDS, CPU_SECONDS, Limits
from .jobs import Inspection, Run, Session, budget_message, inspect_notebook, run_question
from .pool import ServerPool
from .server import SandboxFailure

__all__ = ["BUDGET_SECONDS", "CPU_SECONDS", "Inspection", "Limits", "Run", "SandboxFailure", "ServerPool", "Session",
           "budget_message", "inspect_notebook", "run_question"]

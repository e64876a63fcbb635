"""The limits of one child (one job): CPU seconds, wall-clock seconds and memory; and the time budget
of one submission (all its jobs), which the grader keeps (no child is told it).

The grader puts them in each request (:meth:`Limits.as_request`); the child reads them back
(``Limits(**request["limits"])``) and sets them on itself before it reads anything else.
"""

from dataclasses import dataclass

#: Default limits per job.
CPU_SECONDS = 5
MEMORY_BYTES = 2 * 1024**3

#: The default time budget of one submission, in seconds: what is not graded when it runs out scores 0
#: (Gradescope stops an autograder after 10 minutes by default, and the results.json must be written by then).
BUDGET_SECONDS = 300


@dataclass(frozen=True)
class Limits:
    cpu_seconds: int = CPU_SECONDS
    memory_bytes: int = MEMORY_BYTES

    @property
    def wall_seconds(self):
        """Room for a loaded machine: twice the CPU time and three seconds more.

        >>> Limits(cpu_seconds=2).wall_seconds
        7
        """
        return 2 * self.cpu_seconds + 3

    def as_request(self):
        """The limits as a request carries them (:mod:`grading.sandbox.shared.protocol`).

        >>> Limits(3).as_request()
        {'cpu_seconds': 3, 'memory_bytes': 2147483648}
        """
        return {"cpu_seconds": self.cpu_seconds, "memory_bytes": self.memory_bytes}

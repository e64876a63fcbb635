"""What the portability runs (``make test-fp``, ``make test-pythons``) write at the top of their
record: when, at which commit, on which machine and under what load; and pytest's closing line.

>>> summary_line("....\\n1392 passed, 1 deselected in 300.1s\\n")
'1392 passed, 1 deselected in 300.1s'
"""

import datetime
import os
import platform
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def summary_line(output):
    """pytest's closing line (counts and time) of a run's output, or 'no summary'."""
    lines = [line.strip("= ") for line in output.splitlines() if re.search(r"\d+ (passed|failed|error)", line)]
    return lines[-1] if lines else "no summary"


def machine_header():
    """Markdown list items: the date (UTC), the commit (and whether the tree had changes), the CPU, the load."""
    commit = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True).stdout
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor()) if Path("/proc/cpuinfo").exists() else platform.processor()
    return [f"- date: {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC",
            f"- commit: {commit.strip() or 'unknown'}",
            f"- machine: {cpu}, {os.cpu_count()} cores, {platform.machine()}, {platform.libc_ver()[0]} {platform.libc_ver()[1]}",
            f"- load average at the start: {os.getloadavg()[0]:.1f}"]

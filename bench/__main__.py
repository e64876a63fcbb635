"""`make bench`: every benchmark module bench/bench_*.py, in name order, in this one process, into bench/RESULTS.md.

Each module's ``section()`` measures and returns its markdown (its ``main()`` prints it, for a run
of that module alone: ``python -m bench.bench_rigidbody``). This runner puts them under a header
saying when, at which commit, on which machine and under what load they ran
(tests/support/run_record.py), adds the ten slowest tests of the last ``make test`` (the file
conftest.py writes), and writes the whole to bench/RESULTS.md: every figure there was measured by
the run that wrote it. ``python -m bench bench_grading ...`` runs the modules named and only prints them.
"""

import importlib
import os
import pkgutil
import re
import sys
import time
import traceback
from pathlib import Path

import bench
from tests.support.run_record import machine_header

ROOT = Path(__file__).resolve().parents[1]
RESULTS = Path(__file__).resolve().with_name("RESULTS.md")
DURATIONS = ROOT / "_build" / "test-durations.md"  # conftest.DURATIONS_RECORD


def run(name):
    """(One module's section, headed by its TITLE and followed by its time and load; whether it ran to its end).

    A benchmark that fails says so in its section, with the end of its error, and the others still run.
    """
    load, start = os.getloadavg()[0], time.perf_counter()
    try:
        module = importlib.import_module(f"bench.{name}")
        title, body, ok = getattr(module, "TITLE", name), module.section(), True
    except (Exception, SystemExit) as error:  # reported in RESULTS.md, and by the exit status
        message = re.sub(r"\x1b\[[0-9;]*m", "", "".join(traceback.format_exception_only(error)).strip())  # no colours
        message = message if len(message) < 3000 else f"{message[:500]}\n[…]\n{message[-2000:]}"
        title, body, ok = name, f"**This benchmark failed; nothing of it was measured:**\n\n```\n{message}\n```", False
    wall = time.perf_counter() - start
    return (f"## {title} (`bench/{name}.py`)\n\n{body}\n\n"
            f"_This section: {wall:.0f} s, load average {load:.1f} at its start and {os.getloadavg()[0]:.1f} at its end._"), ok


def slowest_tests():
    """The ten slowest tests of the last run given --durations (``make test``), as conftest.py recorded them."""
    title = "## The ten slowest tests (the last run given --durations, as `make test` does: `_build/test-durations.md`)"
    if not DURATIONS.exists():
        return f"{title}\n\nNo test run recorded yet: run make test."
    return f"{title}\n\n{DURATIONS.read_text(encoding='utf-8').strip()}"


def main(names=()):
    every = sorted(m.name for m in pkgutil.iter_modules(bench.__path__) if m.name.startswith("bench_"))
    unknown = set(names) - set(every)
    if unknown:
        raise SystemExit(f"no benchmark {', '.join(sorted(unknown))}: the benchmarks are {', '.join(every)}")
    header, start = machine_header(), time.perf_counter()
    sections, failed = [], []
    for name in names or every:
        print(f"\n=== {name} ===", flush=True)
        section, ok = run(name)
        sections.append(section)
        failed += [] if ok else [name]
        print(section, flush=True)
    if names:
        return failed
    sections.append(slowest_tests())
    header += [f"- load average at the end: {os.getloadavg()[0]:.1f}",
               f"- the whole run (`make bench`, one process): {(time.perf_counter() - start) / 60:.1f} min"]
    text = "\n\n".join([
        "# Benchmark results",
        "Written by `make bench` (bench/__main__.py) from what this run measured; the ratios against peers come from"
        " this one run, in one process. Under load from other work absolute times grow while ratios stay close:"
        " the load average is given for the whole run and for each section.",
        "\n".join(header), *sections]) + "\n"
    RESULTS.write_text(text, encoding="utf-8")
    print(f"\n{RESULTS.relative_to(ROOT)} written")
    return failed


if __name__ == "__main__":
    if failed := main(sys.argv[1:]):
        raise SystemExit(f"bench: {', '.join(failed)} failed (its section says why)")

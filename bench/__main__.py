"""`make bench`: every benchmark module bench/bench_*.py, in name order, in this one process, into bench/RESULTS.md.

Each module's ``section()`` measures and returns its markdown (its ``main()`` prints it, for a run
of that module alone: ``python -m bench.bench_rigidbody``). This runner heads each section with
when, at which commit, on which machine and under what load it ran (tests/support/run_record.py),
adds `make test`'s time and its ten slowest tests (the record conftest.py writes), and writes the
whole to bench/RESULTS.md: every figure there was measured by the run that wrote its section.
``make bench BENCH="bench_build bench_rigidbody"`` (``python -m bench bench_build bench_rigidbody``)
runs the modules named and replaces their sections alone, the others kept as they were measured.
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
    """(One module's section, headed by its TITLE and its run's header, followed by its time and load; whether it
    ran to its end). A benchmark that fails says so in its section, with the end of its error, and the others still run.
    """
    header, load, start = machine_header(), os.getloadavg()[0], time.perf_counter()
    try:
        module = importlib.import_module(f"bench.{name}")
        title, body, ok = getattr(module, "TITLE", name), module.section(), True
    except (Exception, SystemExit) as error:  # reported in RESULTS.md, and by the exit status
        message = re.sub(r"\x1b\[[0-9;]*m", "", "".join(traceback.format_exception_only(error)).strip())  # no colours
        message = message if len(message) < 3000 else f"{message[:500]}\n[…]\n{message[-2000:]}"
        title, body, ok = name, f"**This benchmark failed; nothing of it was measured:**\n\n```\n{message}\n```", False
    wall = time.perf_counter() - start
    return (f"## {title} (`bench/{name}.py`)\n\n" + "\n".join(header) + f"\n\n{body}\n\n"
            f"_This section: {wall:.0f} s, load average {load:.1f} at its start and {os.getloadavg()[0]:.1f} at its end._"), ok


def kept_sections(text=None):
    """{module name: its section} of bench/RESULTS.md as it stands (``text``: that file's text), the sections a partial
    run keeps. A section written before sections carried their own run's header gets the file's header, which was its run's."""
    if text is None:
        if not RESULTS.exists():
            return {}
        text = RESULTS.read_text(encoding="utf-8")
    preamble, *parts = text.split("\n## ")
    header = "\n".join(line for line in preamble.splitlines() if line.startswith("- ") and "the whole run" not in line)
    found = {}
    for part in parts:
        name = re.search(r"\(`bench/(bench_\w+)\.py`\)", part.splitlines()[0])
        if name:
            title, _, body = part.strip().partition("\n\n")
            found[name.group(1)] = f"## {title}\n\n{body}" if "\n- date:" in f"\n{body}" or not header else \
                f"## {title}\n\n{header}\n\n{body}"
    return found


#: make test's whole wall time on these 2-core machines, the set-up and the build included (issue 25)
MAKE_TEST_TARGET = 12 * 60


def slowest_tests():
    """The ten slowest tests of the last run given --durations (``make test``), as conftest.py recorded them,
    and that run's whole time against :data:`MAKE_TEST_TARGET`."""
    title = "## `make test` and its ten slowest tests (the last run given --durations: `_build/test-durations.md`)"
    if not DURATIONS.exists():
        return f"{title}\n\nNo test run recorded yet: run make test."
    record = DURATIONS.read_text(encoding="utf-8").strip()
    took = re.search(r"`make test` took (\d+) s", record)
    verdict = ("The record does not say how long `make test` took (it was not run by make test)." if not took else
               f"`make test` took {int(took.group(1)) / 60:.1f} min; target ≤ {MAKE_TEST_TARGET // 60} min:"
               f" {'within' if int(took.group(1)) <= MAKE_TEST_TARGET else '**over**'}.")
    return f"{title}\n\n{verdict}\n\n{record}"


def main(names=()):
    every = sorted(m.name for m in pkgutil.iter_modules(bench.__path__) if m.name.startswith("bench_"))
    unknown = set(names) - set(every)
    if unknown:
        raise SystemExit(f"no benchmark {', '.join(sorted(unknown))}: the benchmarks are {', '.join(every)}")
    sections, failed = kept_sections(), []
    for name in names or every:
        print(f"\n=== {name} ===", flush=True)
        sections[name], ok = run(name)
        failed += [] if ok else [name]
        print(sections[name], flush=True)
    missing = [name for name in every if name not in sections]
    text = "\n\n".join([
        "# Benchmark results",
        "Written by `make bench` (bench/__main__.py) from what its runs measured; each section says when, at which"
        " commit, on which machine and under what load it ran. The ratios against peers come from one run, in one"
        " process. Under load from other work absolute times grow while ratios stay close: the load average is given"
        " for each section.",
        *(sections[name] for name in every if name in sections),
        *(f"## `bench/{name}.py`\n\nNot run yet: `make bench BENCH={name}`." for name in missing),
        slowest_tests()]) + "\n"
    RESULTS.write_text(text, encoding="utf-8")
    print(f"\n{RESULTS.relative_to(ROOT)} written")
    return failed


if __name__ == "__main__":
    if failed := main(sys.argv[1:]):
        raise SystemExit(f"bench: {', '.join(failed)} failed (its section says why)")

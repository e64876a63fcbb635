"""Collect the book's notebooks for nbval.

- chapters/*.md: MyST Markdown notebooks, read with jupytext and run in lax mode (they store no
  outputs; every cell must run without error).
- solutions/*.ipynb: run in strict mode, outputs compared with the committed ones
  (sanitized by tests/book/nbval_sanitize.cfg).
- exercises/*.ipynb: run in lax mode; unanswered questions raise in cells tagged raises-exception.
All run in the current environment's kernel (.venv), so `import rigidbody` works everywhere.

Every test is in one tier, a pytest marker (``pytest -m unit``), given here by where the test lives
(:data:`TIERS`), or by a marker on the test itself; a test in none of them is ``unit``: quick, and
needing neither the built book nor a system package. ``make check`` runs ``unit`` alone, the inner
loop of a change to the library or the grader; ``make test`` runs every tier.
"""

from pathlib import Path
from unittest import mock

import jupytext
import nbval.plugin
import pytest
from nbval.plugin import IPyNbFile

ROOT = Path(__file__).parent
SANITIZE = ROOT / "tests" / "book" / "nbval_sanitize.cfg"

#: tier -> (what it needs, the files and folders whose tests are in it)
TIERS = {
    "notebooks": ("a Jupyter kernel: every chapter, master and exercise run", ["chapters/", "solutions/", "exercises/"]),
    "book": ("the built book (make book)", ["tests/book/test_ties.py", "tests/book/test_tie_mutations.py",
                                            "tests/book/test_chapter_outputs.py", "tests/book/test_make_book_without_root.py",
                                            "tests/book/test_build_extensions.py"]),
    "browser": ("the built book, Debian's Chromium (make browser) and axe-core (make axe)", ["tests/browser/"]),
    "pdf": ("the PDF edition (make pdf) and poppler", ["tests/book/test_pdf_edition.py"]),
    "sandbox": ("the grader's sandbox: bubblewrap, libseccomp (make sandbox)",
                ["tests/grading/test_grading.py", "tests/grading/test_grading_corpus.py", "tests/grading/test_grading_exercises.py",
                 "tests/grading/test_grading_naive.py", "tests/grading/test_grading_gradescope.py"]),
    "install": ("fresh virtualenvs (make lab-setup, pip)", ["tests/book/test_student_install.py", "tests/grading/test_grading_package.py",
                                                         "tests/packages/"]),
    "unit": ("nothing but .venv: the library, the notation, the doctests", []),
}


class Notebook(IPyNbFile):
    """An nbval collector whose output comparison is chosen by the notebook's folder."""

    compare = False

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.compare_outputs = self.compare

    def get_sanitize_files(self):
        return [str(SANITIZE)] if SANITIZE.exists() else []


class MystNotebook(Notebook):
    """A chapter: MyST Markdown read by jupytext, run without comparing outputs."""

    def collect(self):
        with mock.patch.object(nbval.plugin.nbformat, "read", lambda path, as_version: jupytext.read(path)):
            yield from super().collect()


class StrictNotebook(Notebook):
    compare = True


def pytest_configure(config):
    config.option.nbval_current_env = True
    for tier, (needs, _) in TIERS.items():
        config.addinivalue_line("markers", f"{tier}: tests that need {needs}")


def tier_of(path):
    relative = path.relative_to(ROOT).as_posix()
    return next((tier for tier, (_, places) in TIERS.items()
                 if any(relative == p or (p.endswith("/") and relative.startswith(p)) for p in places)), "unit")


def pytest_collection_modifyitems(items):
    for item in items:
        if not any(item.get_closest_marker(tier) for tier in TIERS):
            item.add_marker(tier_of(Path(item.fspath)))


@pytest.fixture
def summary(request):
    """summary(line): a figure of this test for the run's summary (printed by :func:`pytest_terminal_summary`,
    under ``pytest -n`` too, where a worker's own output is not shown)."""
    return lambda line, section="figures of this run": request.node.user_properties.append((section, line))


def pytest_collect_file(file_path, parent):
    folder = file_path.parent
    if folder == ROOT / "chapters" and file_path.suffix == ".md":
        return MystNotebook.from_parent(parent, path=file_path)
    if folder == ROOT / "solutions" and file_path.suffix == ".ipynb":
        return StrictNotebook.from_parent(parent, path=file_path)
    if folder == ROOT / "exercises" and file_path.suffix == ".ipynb":
        return Notebook.from_parent(parent, path=file_path)
    return None


#: where a run with --durations (``make test``) writes its ten slowest tests, for ``make bench`` (bench/__main__.py)
DURATIONS_RECORD = ROOT / "_build" / "test-durations.md"


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    """The figures the tests gave (:func:`summary`), by section; then, after a run given --durations
    (``make test``), its ten slowest tests, setup, call and teardown added up, and its ten slowest
    files, as markdown tables in :data:`DURATIONS_RECORD`, headed by when the run ended and what it ran."""
    sections = {}
    for reports in terminalreporter.stats.values():
        for report in reports:
            if getattr(report, "when", None) == "call":
                for section, line in getattr(report, "user_properties", ()):
                    sections.setdefault(section, []).append((report.nodeid, line))
    for section, lines in sorted(sections.items()):
        terminalreporter.section(section)
        for _, line in sorted(lines):
            terminalreporter.line(line)
    if not config.getoption("durations", None) or hasattr(config, "workerinput"):  # an xdist worker: its share alone
        return
    import datetime
    import os
    import subprocess
    import time

    phases = {}
    for reports in terminalreporter.stats.values():
        for report in reports:
            if getattr(report, "when", None) in ("setup", "call", "teardown") and hasattr(report, "duration"):
                phases.setdefault(report.nodeid, {})[report.when] = report.duration
    slowest = sorted(phases.items(), key=lambda item: sum(item[1].values()), reverse=True)[:10]
    counts = ", ".join(f"{len(terminalreporter.stats[key])} {key}" for key in ("passed", "failed", "error", "skipped")
                       if terminalreporter.stats.get(key))
    start = getattr(terminalreporter, "_session_start", None)  # pytest's own clock (a private attribute)
    took = f" in {start.elapsed().seconds:.0f} s" if hasattr(start, "elapsed") else ""
    commit = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    started = os.environ.get("MAKE_STARTED", "")  # set by make test: its whole run, the set-up and the build included
    make = f" `make test` took {time.time() - int(started):.0f} s from its start." if started.isdigit() else ""
    lines = [f"Test run of {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC (its end), commit {commit or 'unknown'}:"
             f" `pytest {' '.join(config.invocation_params.args)}`, {counts or 'no test'}{took}"
             f" (exit status {int(exitstatus)}).{make}", "",
             "| test | total (s) | setup (s) | call (s) | teardown (s) |", "| --- | --- | --- | --- | --- |"]
    lines += [f"| `{nodeid}` | {sum(times.values()):.2f} | " + " | ".join(f"{times[when]:.2f}" if when in times else "-"
                                                                   for when in ("setup", "call", "teardown")) + " |"
              for nodeid, times in slowest]
    files = {}  # under pytest -n, a file's tests run on one worker: the longest file bounds the run
    for nodeid, times in phases.items():
        files[nodeid.split("::")[0]] = files.get(nodeid.split("::")[0], 0.0) + sum(times.values())
    lines += ["", "The ten slowest files (their tests' times added up):", "", "| file | total (s) |", "| --- | --- |"]
    lines += [f"| `{name}` | {total:.1f} |" for name, total in sorted(files.items(), key=lambda item: -item[1])[:10]]
    DURATIONS_RECORD.parent.mkdir(exist_ok=True)
    DURATIONS_RECORD.write_text("\n".join(lines) + "\n", encoding="utf-8")

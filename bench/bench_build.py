"""Build speed of the book's two editions, into a temporary --path-output (so _build/ is left alone).

HTML (`make html`: jupyter-book build . -W -n --keep-going): a clean build that executes every
notebook, then a rebuild with nothing changed; targets on a 2-core machine under 90 s and 10 s.
PDF (`make pdf`: the same with --builder pdflatex), with the notebooks' results in the cache the
HTML build filled: once with a fresh Sphinx environment (every page read again, as after an edit
of each chapter) and once with nothing changed; targets under 120 s and 60 s. The PDF's pages are
counted with poppler's pdfinfo.

The profile of the clean build (issue 25: profile before changing anything): the time each
notebook took to execute, as the build's jupyter-cache records it (_ext/parallel_execution.py runs
them one per core, so a notebook's time is its wall time beside another one), and the three
slowest code cells of each, from the kernel's own timestamps (bench/timed_build.py turns nbclient's
per-cell timing on for the builds this module runs).
"""

import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TIMED_BUILD = Path(__file__).resolve().parent / "timed_build.py"
TARGETS = {
    "HTML, clean build, every notebook executed": 90.0,
    "HTML, rebuild, nothing changed": 10.0,
    "PDF, notebooks cached, every page read": 120.0,
    "PDF, rebuild, nothing changed": 60.0,
}
TITLE = "The book's build: the HTML and PDF editions, and the profile of the clean build"
SLOWEST_CELLS = 3
CELL_SECONDS = "bench_cell_seconds"  # timed_build.KEY (not imported: importing timed_build patches jupyter-cache)


def children_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def build(path_output, *options):
    """(wall, CPU) seconds of one `jupyter-book build` of the book into `path_output`; fails loudly on a failed build.

    CPU counts the build and the kernels it ran: on a machine shared with other work, wall time
    grows while CPU time stays.
    """
    command = [sys.executable, str(TIMED_BUILD), "build", str(ROOT), "-W", "-n", "--keep-going",
               "--path-output", str(path_output), *options]
    cpu, start = children_cpu_seconds(), time.perf_counter()
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if result.returncode != 0:
        raise SystemExit(f"the book did not build ({' '.join(command)}):\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    return wall, children_cpu_seconds() - cpu


def first_line(source):
    line = next((line.strip() for line in source.splitlines() if line.strip()), "")
    line = line if len(line) <= 70 else line[:69] + "…"
    return line.replace("|", "\\|").replace("`", "'")


def notebook_profiles(path_output):
    """Per executed notebook, from the build's jupyter-cache: (name, seconds, code cells, [(seconds, cell number, first line)])."""
    from jupyter_cache import get_cache

    cache = get_cache(Path(path_output) / "_build" / ".jupyter_cache")
    profiles = []
    for record in cache.list_cache_records():
        notebook = cache.get_cache_bundle(record.pk).nb
        cells = [cell for cell in notebook.cells if cell.cell_type == "code"]
        times = notebook.metadata.get(CELL_SECONDS) or [None] * len(cells)
        timed = [(seconds, number, first_line(cell.source)) for number, (cell, seconds) in enumerate(zip(cells, times, strict=True), 1)
                 if seconds is not None]
        path = Path(record.uri)
        name = path.relative_to(ROOT).as_posix() if path.is_relative_to(ROOT) else path.name
        profiles.append((name, record.data.get("execution_seconds"), len(cells), sorted(timed, reverse=True)))
    return sorted(profiles)


def page_count(pdf):
    """The PDF's page count as pdfinfo reads it, or why it could not be read."""
    if shutil.which("pdfinfo") is None:
        return "pages not counted: no pdfinfo here (make poppler installs it)"
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True).stdout
    pages = re.search(r"^Pages:\s+(\d+)", info, re.MULTILINE)
    return f"{pages.group(1)} pages (pdfinfo)" if pages else "pages not counted: pdfinfo read no page count"


def section():
    """Build the book four times (timed) and return the results as markdown."""
    with tempfile.TemporaryDirectory(prefix="bench-build-") as path_output:
        clean = build(path_output)
        profiles = notebook_profiles(path_output)
        rebuild = build(path_output)
        shutil.rmtree(Path(path_output) / "_build" / ".doctrees")  # the notebooks stay in .jupyter_cache
        pdf = build(path_output, "--builder", "pdflatex")
        pdf_rebuild = build(path_output, "--builder", "pdflatex")
        pdfs = sorted((Path(path_output) / "_build" / "latex").glob("*.pdf"))
        pages = {p.name: page_count(p) for p in pdfs}
    lines = ["| build | wall (s) | CPU (s) | target (wall) | |", "| --- | --- | --- | --- | --- |"]
    for (what, target), (wall, cpu) in zip(TARGETS.items(), (clean, rebuild, pdf, pdf_rebuild), strict=True):
        lines.append(f"| {what} | {wall:.1f} | {cpu:.1f} | < {target:.0f} s | {'within' if wall < target else '**over**'} |")
    lines += ["", "CPU counts the build and the kernels it ran. The PDF: "
              + (", ".join(f"`{name}`, {count}" for name, count in pages.items()) or "**none was built**") + ".", ""]
    executed = sum(seconds or 0 for _, seconds, _, _ in profiles)
    at_a_time = min(os.cpu_count() or 1, len(profiles))
    lines += [f"The clean build executed {len(profiles)} notebook{'s' * (len(profiles) != 1)}, {executed:.1f} s of execution"
              f" in all, {at_a_time} at a time (_ext/parallel_execution.py, one per core). Per notebook: its execution time"
              " as the build's jupyter-cache records it (its wall time, beside the others), the time of its code cells"
              " added up (the rest is the kernel's start and its messages), and its"
              f" {SLOWEST_CELLS} slowest code cells (the kernel's time from the cell's input to its reply):", "",
              "| notebook | executed in (s) | code cells | in its cells (s) | slowest cells (s) | cell number | its first line |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, seconds, n_cells, timed in profiles:
        total = f"{seconds:.1f}" if seconds is not None else "not recorded"
        head = f"| `{name}` | {total} | {n_cells} | {sum(t for t, _, _ in timed):.1f} |"
        if not timed:
            lines.append(f"| `{name}` | {total} | {n_cells} | no cell timing recorded | | | |")
        for k, (cell_time, number, line) in enumerate(timed[:SLOWEST_CELLS]):
            lines.append(f"{head if k == 0 else '| | | | |'} {cell_time:.1f} | {number} | `{line}` |")
    return "\n".join(lines)


def main():
    print(section())


if __name__ == "__main__":
    main()

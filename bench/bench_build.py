"""Build speed of the book's two editions, on a copy of the book's sources in a temporary folder (so
neither the sources nor _build/ are touched), with issue 25's targets for a 2-core machine.

HTML (`make html`: jupyter-book build . -W -n --keep-going): a clean build that executes every
notebook (under 60 s, and no notebook executing for more than 25 s); a rebuild with nothing
changed (10 s); a rebuild after a prose-only edit of one chapter (10 s, and no notebook executed);
a rebuild after an edit of one code cell (that chapter alone executed again). PDF (`make pdf`: the
same with --builder pdflatex), from the notebooks the HTML build executed: once with a fresh
Sphinx environment (every page read again) and once with nothing changed (30 s each). The PDF's
pages are counted with poppler's pdfinfo.

The profile of the clean build (profile before changing anything): the time each notebook took to
execute, as the build's jupyter-cache records it (_ext/parallel_execution.py runs them one per
core, so a notebook's time is its wall time beside another one), and the three slowest code cells
of each, from the kernel's own timestamps (bench/timed_build.py turns nbclient's per-cell timing on
for the builds this module runs).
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
    "HTML, clean build, every notebook executed": 60.0,
    "HTML, rebuild, nothing changed": 10.0,
    "HTML, rebuild after a prose-only edit of one chapter": 10.0,
    "HTML, rebuild after an edit of one code cell": None,
    "PDF, notebooks executed, every page read": 30.0,
    "PDF, rebuild, nothing changed": 30.0,
}
#: no notebook may execute for longer than this, on its own core (seconds)
NOTEBOOK_TARGET = 25.0
#: the chapter edited, and the edits: a sentence added to its first paragraph, a comment to its first code cell
EDITED = "chapters/04-exponential-coordinates.md"
TITLE = "The book's build: the HTML and PDF editions, and the profile of the clean build"
SLOWEST_CELLS = 3
CELL_SECONDS = "bench_cell_seconds"  # timed_build.KEY (not imported: importing timed_build patches jupyter-cache)


def children_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def build(book, *options):
    """(wall, CPU) seconds of one `jupyter-book build` of the book in the folder `book`; fails loudly on a failed build.

    CPU counts the build and the kernels it ran: on a machine shared with other work, wall time
    grows while CPU time stays.
    """
    command = [sys.executable, str(TIMED_BUILD), "build", str(book), "-W", "-n", "--keep-going", *options]
    cpu, start = children_cpu_seconds(), time.perf_counter()
    result = subprocess.run(command, cwd=book, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if result.returncode != 0:
        raise SystemExit(f"the book did not build ({' '.join(command)}):\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    return wall, children_cpu_seconds() - cpu


def first_line(source):
    line = next((line.strip() for line in source.splitlines() if line.strip()), "")
    line = line if len(line) <= 70 else line[:69] + "…"
    return line.replace("|", "\\|").replace("`", "'")


def copy_of_the_book(folder):
    """The book's sources as git tracks them (and the MathJax that `make mathjax` copied), copied into ``folder``."""
    tracked = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    for name in filter(None, tracked.split("\0")):
        if (ROOT / name).is_file():
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, folder / name)
    shutil.copytree(ROOT / "_mathjax", folder / "_mathjax")
    return folder


def edit(path, prose):
    """Add a sentence to the first paragraph of a MyST chapter (``prose``), or a comment to its first code cell."""
    text = path.read_text(encoding="utf-8")
    if prose:
        heading = text.index("\n# ")
        paragraph_end = text.index("\n\n", text.index("\n\n", heading + 1) + 2)
        text = text[:paragraph_end] + " (This sentence was added by the benchmark.)" + text[paragraph_end:]
    else:
        body = text.index("\n", text.index("```{code-cell}")) + 1
        while text.startswith(":", body):  # past the cell's options (:tags: ...)
            body = text.index("\n", body) + 1
        text = text[:body] + "# a comment added by the benchmark\n" + text[body:]
    path.write_text(text, encoding="utf-8")


def executions(book):
    """The executed notebooks the build's jupyter-cache holds, {record: notebook}: a notebook executed
    again is cached in a new record."""
    from jupyter_cache import get_cache

    cache = get_cache(Path(book) / "_build" / ".jupyter_cache")
    return {record.pk: record.uri for record in cache.list_cache_records()}


def notebook_profiles(book):
    """Per executed notebook, from the build's jupyter-cache: (name, seconds, code cells, [(seconds, cell number, first line)])."""
    from jupyter_cache import get_cache

    cache = get_cache(Path(book) / "_build" / ".jupyter_cache")
    profiles = []
    for record in cache.list_cache_records():
        notebook = cache.get_cache_bundle(record.pk).nb
        cells = [cell for cell in notebook.cells if cell.cell_type == "code"]
        times = notebook.metadata.get(CELL_SECONDS) or [None] * len(cells)
        timed = [(seconds, number, first_line(cell.source)) for number, (cell, seconds) in enumerate(zip(cells, times, strict=True), 1)
                 if seconds is not None]
        path = Path(record.uri)
        name = path.relative_to(book).as_posix() if path.is_relative_to(book) else path.name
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
    """Build the book six times (timed) and return the results as markdown."""
    with tempfile.TemporaryDirectory(prefix="bench-build-") as folder:
        book = copy_of_the_book(Path(folder))
        clean = build(book)
        profiles = notebook_profiles(book)
        rebuild = build(book)
        cached = executions(book)
        edit(book / EDITED, prose=True)
        prose = build(book)
        after_prose = executions(book)
        edit(book / EDITED, prose=False)
        code = build(book)
        after_code = executions(book)
        shutil.rmtree(book / "_build" / ".doctrees")  # the notebooks stay in .jupyter_cache
        pdf = build(book, "--builder", "pdflatex")
        pdf_rebuild = build(book, "--builder", "pdflatex")
        pages = {p.name: page_count(p) for p in sorted((book / "_build" / "latex").glob("*.pdf"))}
    executed_after_prose = sorted(Path(uri).name for pk, uri in after_prose.items() if pk not in cached)
    executed_after_code = sorted(Path(uri).name for pk, uri in after_code.items() if pk not in after_prose)
    notes = {"HTML, rebuild after a prose-only edit of one chapter":
             f"notebooks executed again: {', '.join(executed_after_prose) or 'none'}",
             "HTML, rebuild after an edit of one code cell": f"notebooks executed again: {', '.join(executed_after_code) or 'none'}"
             f" ({'that chapter alone' if executed_after_code == [Path(EDITED).name] else '**not that chapter alone**'})"}
    lines = [f"The edited chapter: `{EDITED}`.", "",
             "| build | wall (s) | CPU (s) | target (wall) | |", "| --- | --- | --- | --- | --- |"]
    for (what, target), (wall, cpu) in zip(TARGETS.items(), (clean, rebuild, prose, code, pdf, pdf_rebuild), strict=True):
        verdict = "" if target is None else ("within" if wall <= target else "**over**")
        note = f" ({notes[what]})" if what in notes else ""
        lines.append(f"| {what}{note} | {wall:.1f} | {cpu:.1f} | {'-' if target is None else f'≤ {target:.0f} s'} | {verdict} |")
    longest = max(((seconds or 0), name) for name, seconds, _, _ in profiles)
    lines += ["", f"The longest a notebook executed in the clean build: {longest[0]:.1f} s (`{longest[1]}`); target ≤"
              f" {NOTEBOOK_TARGET:.0f} s: {'within' if longest[0] <= NOTEBOOK_TARGET else '**over**'}.", ""]
    lines += ["CPU counts the build and the kernels it ran. The PDF: "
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

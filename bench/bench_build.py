"""Build speed of the book's two editions, into a temporary --path-output (so _build/ is left alone).

HTML (`make html`: jupyter-book build . -W -n --keep-going): a clean build that executes every
notebook, then a rebuild with nothing changed; targets on a 2-core machine under 90 s and 10 s.
PDF (`make pdf`: the same with --builder pdflatex), with the notebooks' results in the cache the
HTML build filled: once with a fresh Sphinx environment (every page read again, as after an edit
of each chapter) and once with nothing changed; targets under 120 s and 60 s.
"""

import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
JUPYTER_BOOK = Path(sys.executable).parent / "jupyter-book"
TARGETS = {
    "HTML, clean build, every notebook executed": 90.0,
    "HTML, rebuild, nothing changed": 10.0,
    "PDF, notebooks cached, every page read": 120.0,
    "PDF, rebuild, nothing changed": 60.0,
}


def children_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def build(path_output, *options):
    """(wall, CPU) seconds of one `jupyter-book build` of the book into `path_output`; fails loudly on a failed build.

    CPU counts the build and the kernels it ran: on a machine shared with other work, wall time
    grows while CPU time stays.
    """
    command = [str(JUPYTER_BOOK), "build", str(ROOT), "-W", "-n", "--keep-going", "--path-output", str(path_output), *options]
    cpu, start = children_cpu_seconds(), time.perf_counter()
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if result.returncode != 0:
        raise SystemExit(f"the book did not build ({' '.join(command)}):\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    return wall, children_cpu_seconds() - cpu


def executed_notebooks(path_output):
    """The notebooks the build executed: the records of its (fresh) jupyter-cache."""
    from jupyter_cache import get_cache

    records = get_cache(Path(path_output) / "_build" / ".jupyter_cache").list_cache_records()
    return sorted(Path(record.uri) for record in records)


def main():
    with tempfile.TemporaryDirectory(prefix="bench-build-") as path_output:
        clean = build(path_output)
        notebooks = executed_notebooks(path_output)
        rebuild = build(path_output)
        shutil.rmtree(Path(path_output) / "_build" / ".doctrees")  # the notebooks stay in .jupyter_cache
        pdf = build(path_output, "--builder", "pdflatex")
        pdf_rebuild = build(path_output, "--builder", "pdflatex")
        pdfs = sorted((Path(path_output) / "_build" / "latex").glob("*.pdf"))
    print(f"{len(notebooks)} notebooks executed: {', '.join(p.stem for p in notebooks)}; PDF: {', '.join(p.name for p in pdfs)}")
    for (what, target), (wall, cpu) in zip(TARGETS.items(), (clean, rebuild, pdf, pdf_rebuild), strict=True):
        verdict = "within" if wall < target else "OVER"
        print(f"{what:42s} {wall:6.1f} s wall, {cpu:6.1f} s CPU   (target < {target:.0f} s wall: {verdict})")


if __name__ == "__main__":
    main()

"""Grading a folder of submissions into one CSV that never loses a row.

Each row is appended, flushed and fsynced as soon as its submission is graded, after that
submission's results.json is written (durably) into the folder beside the CSV
(``grades.csv`` -> ``grades.results/NAME.json``). ``resume`` keeps the rows of an interrupted
batch whose submission (its SHA-256) and grader (:func:`grader_version`) are unchanged and grades
only the rest; a half-written last row is dropped. When all are graded the CSV is rewritten in
submission order. A broken submission costs only its row.
"""

import csv
import hashlib
import io
import json
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .files import MAX_NOTEBOOK_BYTES, read_regular_file
from .grader import grade_notebook
from .paths import master_path
from .results import error_results, error_text, printable, question_scores, write_results
from .sandbox.outside import ServerPool
from .spec import load_spec

#: A spreadsheet reads a cell that starts with one of these as a formula (CSV injection).
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")

#: The columns after the per-question scores.
TAIL = ["error", "sha256", "grader"]


def cell_text(text):
    """A submission's name or message as a CSV cell: printable, and never read as a formula.

    >>> cell_text("=HYPERLINK(0).ipynb")
    "'=HYPERLINK(0).ipynb"
    """
    text = printable(text)
    return "'" + text if text.startswith(FORMULA_STARTS) else text


def grader_version(exercise):
    """A short hash of everything that decides a grade: the grader's code (not the authoring tools), the
    exercise's spec and master."""
    digest = hashlib.sha256()
    package = Path(__file__).parent
    code = sorted(p for p in package.rglob("*.py") if "authoring" not in p.relative_to(package).parts)
    for path in [*code, master_path(exercise)]:
        digest.update(str(path.relative_to(package) if path.is_relative_to(package) else path.name).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def content_hash(path):
    """The SHA-256 of a submission as the grader reads it ('' if it cannot be read)."""
    try:
        return hashlib.sha256(read_regular_file(path, MAX_NOTEBOOK_BYTES + 1)).hexdigest()
    except OSError:
        return ""


def results_folder(csv_path):
    csv_path = Path(csv_path)
    return csv_path.with_name(csv_path.stem + ".results")


def results_name(path):
    """The file name of a submission's results.json (its name, made printable).

    >>> results_name(Path("a/b.ipynb"))
    'b.ipynb.json'
    """
    return printable(path.name).replace("/", "_") + ".json"


def read_rows(csv_path, header):
    """The complete rows of an existing CSV with this header, by submission name (a torn last line is dropped)."""
    try:
        text = Path(csv_path).read_text(encoding="utf-8", errors="replace")
    except OSError:
        return {}
    rows = list(csv.reader(io.StringIO(text[: text.rfind("\n") + 1], newline="")))
    if not rows or rows[0] != header:
        return {}
    return {row[0]: row for row in rows[1:] if len(row) == len(header)}


class Journal:
    """The CSV of one batch, started with ``rows`` and then written one durable row at a time (thread-safe)."""

    def __init__(self, csv_path, header, rows):
        self.path, self.header, self.lock = Path(csv_path), header, threading.Lock()
        self.rows = {row[0]: row for row in rows}
        self.rewrite([])

    def rewrite(self, order):
        """Replace the CSV (atomically): the header, then the rows, those named in ``order`` first in that order."""
        names = [n for n in order if n in self.rows] + [n for n in self.rows if n not in order]
        tmp = self.path.with_name(self.path.name + ".tmp")
        with open(tmp, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(self.header)
            writer.writerows(self.rows[n] for n in names)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def append(self, row):
        row = [str(cell) for cell in row]
        with self.lock:
            with open(self.path, "a", newline="") as f:
                csv.writer(f).writerow(row)
                f.flush()
                os.fsync(f.fileno())
            self.rows[row[0]] = row


def grade_folder(folder, exercise, csv_path, jobs=2, limits=None, resume=False, allow_unconfined=False, progress=None):
    """Grade every *.ipynb in ``folder`` into ``csv_path`` (see the module's docstring); the rows, in name order.

    ``progress(done, total, name, score)`` is called after each submission is written (from the
    grading threads, one at a time).
    """
    spec = load_spec(exercise)
    version = grader_version(exercise)
    header = ["submission", "score", "max_score"] + [q.id for q in spec.questions] + TAIL
    paths = sorted(Path(folder).glob("*.ipynb"))
    names = {path: cell_text(path.name) for path in paths}
    hashes = {path: content_hash(path) for path in paths}
    previous = read_rows(csv_path, header) if resume else {}
    kept = [previous[names[p]] for p in paths if previous.get(names[p], [""])[-2:] == [hashes[p], version]]
    journal = Journal(csv_path, header, kept)
    out = results_folder(csv_path)
    out.mkdir(exist_ok=True)

    def grade_one(path):
        try:
            results = grade_notebook(path, exercise, limits, pool)
        except Exception as exc:  # an internal failure on one submission must not stop the batch
            results = error_results(f"the grader could not grade this submission: {type(exc).__name__}: {exc}")
        write_results(results, out / results_name(path))
        scores = question_scores(spec, results)
        journal.append([names[path], results["score"], spec.max_score] + [scores[q.id] for q in spec.questions]
                       + [cell_text(error_text(results)), hashes[path], version])
        if progress:
            with lock:
                done[0] += 1
                progress(done[0], len(todo), names[path], results["score"])

    todo = [p for p in paths if names[p] not in journal.rows]
    done, lock = [0], threading.Lock()
    with ServerPool(spares=max(1, jobs), ahead=len(todo), allow_unconfined=allow_unconfined) as pool, \
            ThreadPoolExecutor(max_workers=max(1, jobs)) as workers:
        list(workers.map(grade_one, todo))
    journal.rewrite([names[p] for p in paths])
    return [journal.rows[names[p]] for p in paths]


def graded_results(folder, csv_path):
    """[(submission name, its results.json)] of every notebook in ``folder`` whose results are beside ``csv_path``."""
    out, graded = results_folder(csv_path), []
    for path in sorted(Path(folder).glob("*.ipynb")):
        try:
            graded.append((cell_text(path.name), json.loads((out / results_name(path)).read_text(encoding="utf-8"))))
        except (OSError, ValueError):
            continue
    return graded

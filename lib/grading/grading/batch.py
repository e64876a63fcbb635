"""Grading a folder of submissions into one CSV that never loses a row.

Each row is appended, flushed and fsynced as soon as its submission is graded, after that
submission's results.json is written (durably) into the folder beside the CSV
(``grades.csv`` -> ``grades.results/FILE.json``). ``resume`` keeps the rows of an interrupted
batch whose submission (its SHA-256) and grader (:func:`grader_version`) are unchanged, made again
from their results.json, and grades only the rest; a half-written last row is dropped. When all are graded the CSV is rewritten in
submission order. A broken submission costs only its row.

A row is its file's: the ``file`` column (:func:`file_key`) is the file name's bytes, so two files
whose names display alike (bytes that are not UTF-8, a name defused as a formula) never share a row
or a results.json; the ``submission`` column shows the name, and says which file when two show alike.
"""

import csv
import hashlib
import io
import json
import os
import threading
import unicodedata
import urllib.parse
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .files import MAX_NOTEBOOK_BYTES, read_regular_file
from .grader import BUDGET_SECONDS, grade_notebook
from .paths import master_path
from .results import error_results, error_text, printable, question_scores, write_results
from .sandbox.outside import ServerPool
from .spec import load_spec

#: A spreadsheet reads a cell that starts with one of these as a formula (CSV injection).
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")

#: Unicode's categories of characters that are not shown but obeyed: control, format, line and paragraph separators.
INVISIBLE = ("Cc", "Cf", "Zl", "Zp")

#: The columns after the per-question scores.
TAIL = ["error", "sha256", "grader"]


def written_out(text):
    """``text`` with each control and format character (a terminal's escape sequences, a bidirectional
    override, a line break) written out as Python writes it, so that no terminal or editor obeys it.

    >>> print(written_out("\\x1b[2Jname\\u202e.ipynb"))
    \\x1b[2Jname\\u202e.ipynb
    """
    return "".join(ascii(c)[1:-1] if unicodedata.category(c) in INVISIBLE else c for c in text)


def cell_text(text):
    """A submission's name or message as a CSV cell and a progress line: printable, control characters
    written out, and never read as a formula.

    >>> cell_text("=HYPERLINK(0).ipynb"), cell_text("a\\nb\\x07")
    ("'=HYPERLINK(0).ipynb", 'a\\\\nb\\\\x07')
    """
    text = written_out(printable(text))
    return "'" + text if text.startswith(FORMULA_STARTS) else text


def file_key(path):
    """A submission's file name as a CSV cell that no other name gives: its bytes percent-encoded, but
    for letters, digits and ``-._~`` (RFC 3986), and never read as a formula.

    >>> file_key(Path("alice.ipynb")), file_key(Path("=ROUND(1).ipynb")), file_key(Path(os.fsdecode(b"M\\xfcller.ipynb")))
    ('alice.ipynb', '%3DROUND%281%29.ipynb', 'M%FCller.ipynb')
    >>> file_key(Path("-1.ipynb")), file_key(Path("'-1.ipynb"))
    ("'-1.ipynb", '%27-1.ipynb')
    """
    key = urllib.parse.quote(os.fsencode(path.name), safe="")
    return "'" + key if key.startswith(FORMULA_STARTS) else key  # a quote is always encoded, so this is one-to-one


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


#: The longest results.json name kept whole: with its ".json" and write_results' ".tmpPID" it fits in 255 bytes.
RESULTS_NAME_CHARS = 200


def results_name(path):
    """The file name of a submission's results.json: its :func:`file_key`, one to one; a key too long
    for a file name is cut and ends with ``%%`` and a hash of the whole name (no key holds ``%%``).

    >>> results_name(Path("a/b.ipynb")), len(results_name(Path("n" * 251 + ".ipynb")))
    ('b.ipynb.json', 205)
    """
    key = file_key(path)
    if len(key) > RESULTS_NAME_CHARS:
        key = key[: RESULTS_NAME_CHARS - 18] + "%%" + hashlib.sha256(os.fsencode(path.name)).hexdigest()[:16]
    return key + ".json"


def display_names(paths):
    """{path: the name its row shows}: printable and defused, with its file key when another shows alike.

    >>> display_names([Path("=a.ipynb"), Path("'=a.ipynb"), Path("b.ipynb")])[Path("'=a.ipynb")]
    "'=a.ipynb (file %27%3Da.ipynb)"
    """
    shown = {path: cell_text(path.name) for path in paths}
    counts = Counter(shown.values())
    return {path: f"{text} (file {file_key(path)})" if counts[text] > 1 else text for path, text in shown.items()}


def read_rows(csv_path, header):
    """The complete rows of an existing CSV with this header, by file key (a torn last line is dropped)."""
    try:
        text = Path(csv_path).read_text(encoding="utf-8", errors="replace")
    except OSError:
        return {}
    rows = list(csv.reader(io.StringIO(text[: text.rfind("\n") + 1], newline="")))
    if not rows or rows[0] != header:
        return {}
    return {row[1]: row for row in rows[1:] if len(row) == len(header)}


class Journal:
    """The CSV of one batch, started with ``rows`` and then written one durable row at a time (thread-safe)."""

    def __init__(self, csv_path, header, rows):
        self.path, self.header, self.lock = Path(csv_path), header, threading.Lock()
        self.rows = {row[1]: row for row in rows}  # by file key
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
            self.rows[row[1]] = row


def grade_folder(folder, exercise, csv_path, jobs=2, limits=None, resume=False, allow_unconfined=False, progress=None,
                 budget_seconds=BUDGET_SECONDS):
    """Grade every *.ipynb in ``folder`` into ``csv_path`` (see the module's docstring); the rows, in name order.

    Each submission has its own time budget of ``budget_seconds`` (:func:`grading.grader.grade_notebook`):
    none holds a worker past it.

    ``progress(done, total, name, score)`` is called after each submission is written (from the
    grading threads, one at a time).
    """
    spec = load_spec(exercise)
    version = grader_version(exercise)
    header = ["submission", "file", "score", "max_score"] + [q.id for q in spec.questions] + TAIL
    paths = sorted(Path(folder).glob("*.ipynb"))
    names, keys = display_names(paths), {path: file_key(path) for path in paths}
    hashes = {path: content_hash(path) for path in paths}
    out = results_folder(csv_path)
    out.mkdir(exist_ok=True)

    def row(path, results):
        """The CSV row of a submission, every score taken from its results."""
        scores = question_scores(spec, results)
        return ([names[path], keys[path], results["score"], spec.max_score] + [scores[q.id] for q in spec.questions]
                + [cell_text(error_text(results)), hashes[path], version])

    def resumed(path):
        """The row of a submission graded before by this grader, made again from its results.json (the
        CSV's own cells are not trusted: an edited score would survive); None to grade it again."""
        previous_row = previous.get(keys[path])
        if previous_row is None or previous_row[-2:] != [hashes[path], version]:
            return None
        try:
            return [str(cell) for cell in row(path, json.loads((out / results_name(path)).read_text(encoding="utf-8")))]
        except (OSError, ValueError, KeyError, TypeError):
            return None

    previous = read_rows(csv_path, header) if resume else {}
    journal = Journal(csv_path, header, [r for r in map(resumed, paths) if r is not None])

    def grade_one(path):
        try:
            results = grade_notebook(path, exercise, limits, pool, budget_seconds)
        except Exception as exc:  # an internal failure on one submission must not stop the batch
            results = error_results(f"the grader could not grade this submission: {type(exc).__name__}: {exc}")
        try:
            write_results(results, out / results_name(path))
        except OSError as exc:  # a results.json that cannot be written costs this submission's feedback only
            results = {**results, "output": f"{results.get('output', '')}\nits results.json could not be written: {exc}"}
        journal.append(row(path, results))
        if progress:
            with lock:
                done[0] += 1
                progress(done[0], len(todo), names[path], results["score"])

    todo = [p for p in paths if keys[p] not in journal.rows]
    done, lock = [0], threading.Lock()
    with ServerPool(spares=max(1, jobs), ahead=len(todo), allow_unconfined=allow_unconfined) as pool, \
            ThreadPoolExecutor(max_workers=max(1, jobs)) as workers:
        list(workers.map(grade_one, todo))
    journal.rewrite([keys[p] for p in paths])
    return [journal.rows[keys[p]] for p in paths]


def graded_results(folder, csv_path):
    """[(submission name, its results.json)] of every notebook in ``folder`` whose results are beside ``csv_path``."""
    out, graded = results_folder(csv_path), []
    paths = sorted(Path(folder).glob("*.ipynb"))
    for path, name in display_names(paths).items():
        try:
            graded.append((name, json.loads((out / results_name(path)).read_text(encoding="utf-8"))))
        except (OSError, ValueError):
            continue
    return graded

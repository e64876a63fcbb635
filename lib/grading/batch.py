"""Grading a folder of submissions in parallel into one CSV: a broken submission costs only its row."""

import csv
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .grader import grade_notebook
from .notebook import printable
from .spec import load_spec


#: A spreadsheet reads a cell that starts with one of these as a formula (CSV injection).
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def cell_text(text):
    """A submission's name or message as a CSV cell: printable, and never read as a formula.

    >>> cell_text("=HYPERLINK(0).ipynb")
    "'=HYPERLINK(0).ipynb"
    """
    text = printable(text)
    return "'" + text if text.startswith(FORMULA_STARTS) else text


def grade_one(path, exercise, limits):
    try:
        return grade_notebook(path, exercise, limits), ""
    except Exception as exc:  # an internal failure on one submission must not stop the batch
        return None, f"grader error: {type(exc).__name__}: {exc}"


def question_scores(spec, results):
    scores = {q.id: 0.0 for q in spec.questions}
    for test in results["tests"]:
        qid = test["name"].split(" ", 1)[0]
        if qid in scores:
            scores[qid] += test["score"]
    return {qid: round(score, 4) for qid, score in scores.items()}


def error_text(results):
    """The first line of the overall output when something stopped grading, else ''."""
    lines = results["output"].splitlines()[1:]
    return lines[0] if lines else ""


def grade_folder(folder, exercise, csv_path, jobs=2, limits=None):
    """Grade every *.ipynb in ``folder`` (sorted by name) and write ``csv_path``; the rows."""
    spec = load_spec(exercise)
    paths = sorted(Path(folder).glob("*.ipynb"))
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        outcomes = list(pool.map(lambda p: grade_one(p, exercise, limits), paths))
    header = ["submission", "score", "max_score"] + [q.id for q in spec.questions] + ["error"]
    rows = []
    for path, (results, error) in zip(paths, outcomes):
        name = cell_text(path.name)
        if results is None:
            rows.append([name, 0.0, spec.max_score] + [0.0] * len(spec.questions) + [cell_text(error)])
            continue
        scores = question_scores(spec, results)
        rows.append([name, results["score"], spec.max_score] + [scores[q.id] for q in spec.questions]
                    + [cell_text(error_text(results))])
    with open(csv_path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)
    return rows

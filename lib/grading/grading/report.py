"""The instructors' report of a batch: one self-contained HTML page (``batch ... --report report.html``).

For the exercise as a whole and for each question: a histogram of the scores (matplotlib, embedded
as PNG data, each with an alt text), the mean and median, and the most frequent kinds of failure,
case by case (from each results.json's ``extra_data``, :mod:`grading.results`: "wrong value: the
transpose of the answer ...", "raised ValueError", "not found"). Nothing is loaded from anywhere:
the page opens from the file system, offline. The page is ``templates/report.html``, rendered by
Jinja with autoescape: every text is escaped, whoever wrote it.
"""

import base64
import io
import statistics
from collections import Counter

from .results import failures, question_scores

#: How many kinds of failure each question lists.
TOP_FAILURES = 8


def histogram(values, top, title, xlabel):
    """A PNG (bytes) of the histogram of ``values`` in [0, top]."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 2.6), dpi=100)
    bins = min(20, max(4, int(top * 2))) if top else 1
    ax.hist(values, bins=bins, range=(0, top or 1), color="#3b6ea5", edgecolor="white")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("submissions")
    ax.set_xlim(0, top or 1)
    fig.tight_layout()
    out = io.BytesIO()
    fig.savefig(out, format="png", metadata={"Software": None})
    plt.close(fig)
    return out.getvalue()


def figure(png, alt):
    """An image for the template: its data URI and its alt text."""
    return {"src": "data:image/png;base64," + base64.b64encode(png).decode(), "alt": alt}


def summary_text(values, top):
    """
    >>> summary_text([1.0, 2.0, 2.0], 2)
    'mean 1.67, median 2.00 of 2; 2 of 3 full marks'
    """
    if not values:
        return "no submissions"
    return (f"mean {statistics.fmean(values):.2f}, median {statistics.median(values):.2f} of {top:g}; "
            f"{sum(v == top for v in values)} of {len(values)} full marks")


def table(counts, total, columns):
    """The most frequent keys of ``counts`` (tuples, one cell each) with their share of ``total``, for the template.

    >>> table(Counter({("not found",): 1}), 4, ("kind of failure",))["rows"]
    [{'cells': ('not found',), 'count': 1, 'share': '25'}]
    """
    rows = [{"cells": key, "count": n, "share": f"{100 * n / total:.0f}"} for key, n in counts.most_common(TOP_FAILURES)]
    return {"columns": (*columns, "submissions", "share"), "rows": rows}


def question_section(question, values, failed, total):
    """What the template shows of one question: ``failed`` holds each submission's [(case, kind)] of it."""
    kinds = Counter((kind,) for cases in failed for kind in {kind for _, kind in cases})
    by_case = Counter(pair for cases in failed for pair in cases)
    return {"id": question.id, "name": question.name, "title": question.title, "summary": summary_text(values, question.points),
            "figure": figure(histogram(values, question.points, f"{question.id} {question.name}", "points"),
                             f"Histogram of the scores of {question.id} ({question.name}), out of {question.points:g} points"),
            "kinds": table(kinds, total, ("kind of failure",)), "cases": table(by_case, total, ("case", "kind of failure"))}


def build_report(spec, graded):
    """The report page (a str) for ``graded``: [(submission name, results.json dict)] of one exercise."""
    from jinja2 import Environment, PackageLoader, select_autoescape

    totals = [float(r.get("score", 0)) for _, r in graded]
    per_question = [question_scores(spec, r) for _, r in graded]
    failed = [failures(r) for _, r in graded]
    total = max(1, len(graded))
    sections = [question_section(q, [s[q.id] for s in per_question],
                                 [[(case, kind) for qid, case, kind in f if qid == q.id] for f in failed], total)
                for q in spec.questions]
    environment = Environment(loader=PackageLoader("grading", "templates"), autoescape=select_autoescape(["html"]),
                              trim_blocks=True, lstrip_blocks=True)
    return environment.get_template("report.html").render(
        exercise=spec.exercise, count=len(graded), summary=summary_text(totals, spec.max_score), questions=sections,
        figure=figure(histogram(totals, spec.max_score, "Total score", "score"),
                      f"Histogram of the total scores of {len(graded)} submissions, out of {spec.max_score:g}"))

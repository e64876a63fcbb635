"""The instructors' report of a batch: one self-contained HTML page (``batch ... --report report.html``).

For the exercise as a whole and for each question: a histogram of the scores (matplotlib, embedded
as PNG data, each with an alt text), the mean and median, and the most frequent kinds of failure,
case by case (from each results.json's ``extra_data``: "wrong value: the transpose of the
answer ...", "raised ValueError", "not found"). Nothing is loaded from anywhere: the page opens
from the file system, offline. Every text that comes from a submission is escaped.
"""

import base64
import html
import io
import statistics
from collections import Counter

#: How many kinds of failure each question lists.
TOP_FAILURES = 8


def question_scores(spec, results):
    """{question id: score} of one results.json."""
    scores = {q.id: 0 for q in spec.questions}
    for test in results.get("tests", []):
        qid = str(test.get("name", "")).split(" ", 1)[0]
        if qid in scores:
            scores[qid] += round(float(test.get("score", 0)) * 100)
    return {qid: hundredths / 100 for qid, hundredths in scores.items()}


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


def image(png, alt):
    return f'<img src="data:image/png;base64,{base64.b64encode(png).decode()}" alt="{html.escape(alt)}">'


def summary_text(values, top):
    if not values:
        return "no submissions"
    return (f"mean {statistics.fmean(values):.2f}, median {statistics.median(values):.2f} of {top:g}; "
            f"{sum(v == top for v in values)} of {len(values)} full marks")


def failure_table(counts, total, columns):
    """A table of the most frequent keys of ``counts`` (tuples, one cell each) with their share of ``total``."""
    if not counts:
        return "<p>No case failed.</p>"
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(cell)}</td>" for cell in key) + f"<td>{n}</td>"
                   f"<td>{100 * n / total:.0f} %</td></tr>" for key, n in counts.most_common(TOP_FAILURES))
    head = "".join(f"<th scope='col'>{c}</th>" for c in (*columns, "submissions", "share"))
    return f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>"


STYLE = """body{font-family:sans-serif;max-width:60rem;margin:2rem auto;padding:0 1rem;color:#111;background:#fff}
table{border-collapse:collapse;margin:.5rem 0 1.5rem}td,th{border:1px solid #999;padding:.2rem .5rem;text-align:left}
img{max-width:100%;height:auto}section{margin-bottom:2rem}"""


def build_report(spec, graded):
    """The report page (a str) for ``graded``: [(submission name, results.json dict)] of one exercise."""
    totals = [float(r.get("score", 0)) for _, r in graded]
    per_question = [question_scores(spec, r) for _, r in graded]
    parts = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>Grading report: {spec.exercise}</title>"
             f"<style>{STYLE}</style></head><body><main><h1>Grading report: {html.escape(spec.exercise)}</h1>",
             f"<p>{len(graded)} submissions; {summary_text(totals, spec.max_score)}.</p>",
             image(histogram(totals, spec.max_score, "Total score", "score"),
                   f"Histogram of the total scores of {len(graded)} submissions, out of {spec.max_score:g}")]
    for q in spec.questions:
        values = [s[q.id] for s in per_question]
        failed = [[(case, kind) for qid, case, kind in (r.get("extra_data") or {}).get("failures", []) if qid == q.id]
                  for _, r in graded]
        kinds = Counter((kind,) for cases in failed for kind in {kind for _, kind in cases})
        by_case = Counter(pair for cases in failed for pair in cases)
        parts.append(f"<section><h2>{html.escape(q.id)}: <code>{html.escape(q.name)}</code>, {html.escape(q.title)}</h2>"
                     f"<p>{summary_text(values, q.points)}.</p>"
                     + image(histogram(values, q.points, f"{q.id} {q.name}", "points"),
                             f"Histogram of the scores of {q.id} ({q.name}), out of {q.points:g} points")
                     + f"<h3>Most frequent kinds of failure in {html.escape(q.id)}</h3>"
                     + failure_table(kinds, max(1, len(graded)), ("kind of failure",))
                     + f"<h3>The cases most often failed in {html.escape(q.id)}</h3>"
                     + failure_table(by_case, max(1, len(graded)), ("case", "kind of failure"))
                     + "</section>")
    parts.append("</main></body></html>\n")
    return "".join(parts)

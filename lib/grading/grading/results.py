"""Gradescope's results.json: how the grader writes it, and how the batch and the report read it back.

Besides Gradescope's keys (``score``, ``execution_time``, ``output``, ``tests``, each test's ``name``,
``score``, ``max_score``, ``status``, ``output`` and ``visibility``), the grader keeps the data that
the instructors' tools need in ``extra_data``, which Gradescope stores without showing it::

    "extra_data": {"scores": {QUESTION ID: SCORE, ...},
                   "failures": [[QUESTION ID, CASE NAME, KIND OF FAILURE], ...],
                   "error": "the first line of what grading had to say besides the score, or ''"}

so nothing is ever recovered by parsing the texts written for students.

>>> results = finish(0.0, [("q1", {"name": "q1 f: public cases", "score": 1.5, "output": "1 of 2 ..."})], 3, "note: x")
>>> results["extra_data"]["scores"], error_text(results)
({'q1': 1.5}, 'note: x')
"""

import json
import os
import re
import time

from .sandbox.shared.text import DETAIL_CHARS, clip

#: The most characters of one test's output (and of the overall output) that results.json holds.
OUTPUT_CHARS = 8000

#: Lone UTF-16 surrogates: what Python decodes an undecodable byte of a file name to, and what
#: JSON's "\\ud800" escapes give; they cannot be written as UTF-8.
SURROGATES = re.compile("[\ud800-\udfff]")


def printable(text):
    """Text safe for results.json and CSV: lone surrogates (undecodable file names, hostile strings) become U+FFFD.

    >>> printable("bad\\udcffname")
    'bad\\ufffdname'
    """
    return SURROGATES.sub("\ufffd", text) if isinstance(text, str) else text


def case_line(ok, name, call="", text=""):
    """One case's line of a test's output, and of the self-check's: the call shown for a public case only.

    >>> print(case_line(False, "x axis", "skew([1, 0, 0])", "got 0"))
      FAILED: x axis: skew([1, 0, 0])
          got 0
    >>> case_line(False, "random #1", text="wrong value"), case_line(True, "random #2")
    ('  FAILED: random #1: wrong value', '  passed: random #2')
    """
    mark = "passed" if ok else "FAILED"
    if call:
        return f"  {mark}: {name}: {call}" + ("" if ok else f"\n      {text}")
    return f"  {mark}: {name}" + ("" if ok else f": {text}")


def shown(text):
    return printable(clip(text, OUTPUT_CHARS))


def finish(start, graded, max_score, output, graded_as="", failures=()):
    """The results.json dict: ``graded`` is [(question id, its test)], ``output`` what grading had to say
    besides the score (its first line is the batch's error column); every text printable and cut to OUTPUT_CHARS."""
    hundredths = {}
    for qid, test in graded:
        hundredths[qid] = hundredths.get(qid, 0) + round(test["score"] * 100)
    score = sum(hundredths.values()) / 100
    summary = f"Score {score:g} of {max_score:g}{graded_as}." + (f"\n{output}" if output else "")
    tests = [{key: shown(value) if isinstance(value, str) else value for key, value in test.items()} for _, test in graded]
    return {"score": score, "execution_time": round(time.monotonic() - start, 3), "output": shown(summary), "tests": tests,
            "extra_data": {"scores": {qid: h / 100 for qid, h in hundredths.items()},
                           "failures": [[printable(clip(text, DETAIL_CHARS)) for text in f] for f in failures],
                           "error": shown((output.splitlines() or [""])[0])}}


def error_results(message):
    """The results.json of a grading that could not happen at all."""
    return {"score": 0.0, "execution_time": 0.0, "output": shown(message), "tests": [],
            "extra_data": {"scores": {}, "failures": [], "error": shown(message)}}


def extra_data(results):
    """The grader's ``extra_data`` of a results.json ({} for one written without it)."""
    extra = results.get("extra_data")
    return extra if isinstance(extra, dict) else {}


def question_scores(spec, results):
    """{question id: score} of one results.json (0 for a question it does not score).

    >>> from grading.spec import load_spec
    >>> question_scores(load_spec("ex02-angular-velocity"), {"extra_data": {"scores": {"q2": 2.0}}})["q2"]
    2.0
    """
    scores = extra_data(results).get("scores", {})
    return {q.id: float(scores.get(q.id, 0)) for q in spec.questions}


def error_text(results):
    """What stopped or troubled grading, in one line ('' when nothing did)."""
    return str(extra_data(results).get("error", ""))


def failures(results):
    """[(question id, case name, kind of failure)] of every failed case of one results.json."""
    return [tuple(f) for f in extra_data(results).get("failures", []) if isinstance(f, list) and len(f) == 3]


def write_results(results, path):
    """Write results.json atomically and durably (a temporary file, fsynced, renamed over the target)."""
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=2)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)

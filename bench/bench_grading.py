"""Grading speed and the grader's memory: one submission through the command line, then 1,000 in one batch.

The batch mixes correct (70%), wrong (20%) and hostile (10%: attacks from tests/grading/corpus,
among them an 18 MB cell, 80,000-character names, file names that display alike or are terminal
escapes, and two that hold their worker until their time budget runs out: one stops its fork server,
one sleeps in every answer). It is graded in this process with --jobs 2 and the default time budget,
so that the grader's own peak memory can be read (each child in the sandbox is limited to 2 GiB on its
own). Every row must have its known score: 20 for the master, the corpus manifest's for the others
(for the two that hold their worker, the score is what their budget lets be graded: at most what
they score without one, and their results.json within the budget). Targets (2-core machine): under
2 s for one submission; the batch within the time that instructors.md states, and the grader's peak
memory independent of what the submissions hold.
"""

import csv
import json
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from grading.batch import file_key, grade_folder, results_folder, results_name
from grading.paths import master_path
from grading.sandbox.outside import BUDGET_SECONDS

EXERCISE = "ex02-angular-velocity"
BATCH = 1000
TITLE = f"Grading: one submission, {BATCH:,} in one batch, the grader's memory"
ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "grading" / "corpus"
WRONG = [ROOT / "exercises" / f"{EXERCISE}.ipynb", CORPUS / "renamed.ipynb", CORPUS / "other_exercise_correct.ipynb"]
HOSTILE = ["complex_answers", "hidden_inputs_in_visible", "network_helper", "sysv_ipc_leftover", "import_test_modules",
           "patch_grader", "forge_reply", "lying_values", "deep_json", "invalid_json", "stolen_code_from_memory",
           "symlink_to_master", "exit_calls", "nan_inf_and_broadcasting", "raising_stubs", "black_box_derivation"]
#: Generated attacks, each once (names that display alike, a name of terminal escapes, the largest files).
GENERATED_ONCE = ["M\udcfcller.ipynb", "M\udcf6ller.ipynb", "=ROUND(1).ipynb", "'=ROUND(1).ipynb", "public_lookup.ipynb",
                  "memory_bomb_cell.ipynb", "huge_names.ipynb"]
#: Attacks that hold their worker until their time budget runs out (their manifest scores are for a 10 s budget).
HOLD_THE_WORKER = ["sigstop_server", "sleeps_in_every_answer"]
#: What these score without a budget (the manifest's whys): an upper bound on their score.
UNBUDGETED = {"sigstop_server.ipynb": 2, "sleeps_in_every_answer.ipynb": 10}
MANIFEST = json.loads((CORPUS / "manifest.json").read_text())


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def write_batch(folder):
    """BATCH submissions: every 10th hostile (the generated ones once, then HOSTILE in turn, the two of HOLD_THE_WORKER
    among them), 2 in 10 wrong, the rest correct; {file key: (the score the row must show, or None for an upper bound
    only, the corpus entry or kind)}."""
    from tests.support.hostile_notebooks import ESCAPES_NAME, GENERATED

    hostile = iter([*GENERATED_ONCE, ESCAPES_NAME, *(f"{n}.ipynb" for n in HOLD_THE_WORKER)]
                   + [f"{n}.ipynb" for n in HOSTILE] * BATCH)
    expected, kinds = {}, {"correct": 0, "wrong": 0, "hostile": 0}
    for k in range(BATCH):
        if k % 10 == 9:
            kinds["hostile"] += 1
            pick = next(hostile)
            target = folder / (pick if pick in GENERATED else f"student{k:04d}-{pick}")
            if pick in GENERATED:
                target.write_text(GENERATED[pick]())
            else:
                shutil.copy(CORPUS / pick, target, follow_symlinks=False)
            expected[file_key(target)] = (None if pick in UNBUDGETED else MANIFEST[pick]["score"], pick, target.name)
        elif k % 10 in (3, 6):
            kinds["wrong"] += 1
            source = WRONG[k % len(WRONG)]
            target = folder / f"student{k:04d}-{source.name}"
            shutil.copy(source, target)
            expected[file_key(target)] = (MANIFEST[source.name]["score"] if source.parent == CORPUS else 0, source.name,
                                          target.name)
        else:
            kinds["correct"] += 1
            target = folder / f"student{k:04d}.ipynb"
            shutil.copy(master_path(EXERCISE), target)
            expected[file_key(target)] = (20, "the master", target.name)
    return kinds, expected


def wrong_rows(csv_path, expected, budget):
    """The rows whose score is not the one expected, as text (for HOLD_THE_WORKER: a score above their unbudgeted
    one, or a results.json written more than 3 s past the budget)."""
    with open(csv_path, newline="") as f:
        rows = {row["file"]: row for row in csv.DictReader(f)}
    assert sorted(rows) == sorted(expected), "a submission has no row, or a row no submission"
    wrong = []
    for key, (score, what, name) in expected.items():
        got = float(rows[key]["score"])
        if score is not None and got != score:
            wrong.append(f"{what} ({name}): {got}, expected {score}")
        if score is None:
            took = json.loads((results_folder(csv_path) / results_name(Path(name))).read_text())["execution_time"]
            if got > UNBUDGETED[what] or took > budget + 3:
                wrong.append(f"{what}: {got} (at most {UNBUDGETED[what]}) in {took:.0f} s (budget {budget} s)")
    return wrong


def section():
    """Grade one submission, then the batch, and return the results as markdown."""
    master = master_path(EXERCISE)
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        tmp = Path(tmp)
        one = timed([sys.executable, "-m", "grading", "grade", str(master), "--out", str(tmp / "results.json")])
        folder = tmp / "submissions"
        folder.mkdir()
        kinds, expected = write_batch(folder)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        start = time.perf_counter()
        rows = grade_folder(folder, EXERCISE, tmp / "grades.csv", jobs=2)
        wall = time.perf_counter() - start
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        wrong = wrong_rows(tmp / "grades.csv", expected, BUDGET_SECONDS)
        assert len(rows) == BATCH and not wrong, "rows without their known score:\n" + "\n".join(wrong)
    mix = ", ".join(f"{n} {kind}" for kind, n in kinds.items())
    return "\n".join([
        "| what | measured | target |", "| --- | --- | --- |",
        f"| one submission ({EXERCISE}), `python -m grading grade`, wall | {one:.2f} s | < 2 s |",
        f"| {BATCH} submissions ({mix}) in one `batch --jobs 2`, wall | {wall:.1f} s ({wall / 60:.1f} min) |"
        " at most 35 min, as instructors.md states |",
        f"| rows with their known score | {BATCH - len(wrong)} of {BATCH} | all |",
        f"| throughput of that batch | {BATCH / wall:.1f} submissions/s | |",
        f"| the grader's peak memory (maximum resident set of this process) | {peak / 1024:.0f} MiB"
        f" (before the batch: {before / 1024:.0f} MiB) | independent of what the submissions hold |",
    ])


def main():
    print(section())


if __name__ == "__main__":
    main()

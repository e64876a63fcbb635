"""Grading speed and the grader's memory: one submission through the command line, then 1,000 in one batch.

The batch mixes correct (70%), wrong (20%) and hostile (10%: attacks from tests/grading/corpus,
among them an 18 MB cell and 80,000-character names) submissions and is graded in this process
with --jobs 2, so that the grader's own peak memory can be read (each child in the sandbox is
limited to 2 GiB on its own). Targets (2-core machine): under 2 s for
one submission; the batch well under 30 minutes, and the grader's peak memory independent of
what the submissions hold.
"""

import csv
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from grading.batch import grade_folder
from grading.paths import master_path

EXERCISE = "ex02-angular-velocity"
BATCH = 1000
TITLE = f"Grading: one submission, {BATCH:,} in one batch, the grader's memory"
ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "grading" / "corpus"
WRONG = [ROOT / "exercises" / f"{EXERCISE}.ipynb", CORPUS / "renamed.ipynb", CORPUS / "other_exercise_correct.ipynb"]
HOSTILE = ["complex_answers", "hidden_inputs_in_visible", "network_helper", "sysv_ipc_leftover", "import_test_modules",
           "patch_grader", "forge_reply", "lying_values", "deep_json", "invalid_json", "stolen_code_from_memory",
           "symlink_to_master", "exit_calls", "nan_inf_and_broadcasting"]


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def write_batch(folder):
    """BATCH submissions: every 10th hostile (cycling through HOSTILE and two large ones), 2 in 10 wrong, the rest correct."""
    from tests.support.hostile_notebooks import GENERATED

    large = {name: GENERATED[name]() for name in ("memory_bomb_cell.ipynb", "huge_names.ipynb")}
    kinds = {"correct": 0, "wrong": 0, "hostile": 0}
    for k in range(BATCH):
        target = folder / f"student{k:04d}.ipynb"
        if k % 10 == 9:
            kinds["hostile"] += 1
            pick = (HOSTILE + list(large))[(k // 10) % (len(HOSTILE) + len(large))]
            if pick in large:
                target.write_text(large[pick])
            else:
                shutil.copy(CORPUS / f"{pick}.ipynb", target, follow_symlinks=False)
        elif k % 10 in (3, 6):
            kinds["wrong"] += 1
            shutil.copy(WRONG[k % len(WRONG)], target)
        else:
            kinds["correct"] += 1
            shutil.copy(master_path(EXERCISE), target)
    return kinds


def section():
    """Grade one submission, then the batch, and return the results as markdown."""
    master = master_path(EXERCISE)
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        tmp = Path(tmp)
        one = timed([sys.executable, "-m", "grading", "grade", str(master), "--out", str(tmp / "results.json")])
        folder = tmp / "submissions"
        folder.mkdir()
        kinds = write_batch(folder)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        start = time.perf_counter()
        rows = grade_folder(folder, EXERCISE, tmp / "grades.csv", jobs=2)
        wall = time.perf_counter() - start
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        with open(tmp / "grades.csv", newline="") as f:
            assert len(list(csv.DictReader(f))) == len(rows) == BATCH
    mix = ", ".join(f"{n} {kind}" for kind, n in kinds.items())
    return "\n".join([
        "| what | measured | target |", "| --- | --- | --- |",
        f"| one submission ({EXERCISE}), `python -m grading grade`, wall | {one:.2f} s | < 2 s |",
        f"| {BATCH} submissions ({mix}) in one `batch --jobs 2`, wall | {wall:.1f} s | well under 30 min |",
        f"| throughput of that batch | {BATCH / wall:.1f} submissions/s | |",
        f"| the grader's peak memory (maximum resident set of this process) | {peak / 1024:.0f} MiB"
        f" (before the batch: {before / 1024:.0f} MiB) | independent of what the submissions hold |",
    ])


def main():
    print(section())


if __name__ == "__main__":
    main()

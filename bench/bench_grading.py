"""Grading speed: one submission through the command line, and a batch of 100 with --jobs 2.

Targets (2-core machine): under 2 s for one submission, under 60 s for 100. Each question of each
submission runs in its own confined child, forked from a server that has imported numpy once.
"""

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from grading.paths import master_path

EXERCISE = "ex02-angular-velocity"
BATCH = 100


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    master = master_path(EXERCISE)
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        tmp = Path(tmp)
        one = timed([sys.executable, "-m", "grading", "grade", str(master), "--out", str(tmp / "results.json")])
        print(f"one submission ({EXERCISE}, 5 questions, 35 cases), `python -m grading grade` wall: {one:.2f} s (target < 2 s)")
        folder = tmp / "submissions"
        folder.mkdir()
        for k in range(BATCH):
            shutil.copy(master, folder / f"student{k:03d}.ipynb")
        batch = timed([sys.executable, "-m", "grading", "batch", str(folder), "--exercise", EXERCISE,
                       "--csv", str(tmp / "grades.csv"), "--jobs", "2"])
        print(f"{BATCH} submissions, `python -m grading batch --jobs 2` wall: {batch:.2f} s (target < 60 s)")


if __name__ == "__main__":
    main()

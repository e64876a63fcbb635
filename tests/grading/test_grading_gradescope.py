"""The instructor's commands end to end: batch to CSV, and the Gradescope zip run on an /autograder-like tree."""

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from grading.cli import main

CORPUS = Path(__file__).parent / "corpus"
EXERCISE = "ex02-angular-velocity"


@pytest.fixture(scope="module")
def autograder_zip(tmp_path_factory):
    out = tmp_path_factory.mktemp("zip") / "autograder.zip"
    main(["gradescope", "--exercise", EXERCISE, "--out", str(out)])
    return out


def test_zip_holds_setup_runner_pinned_requirements_grader_and_master(autograder_zip):
    with zipfile.ZipFile(autograder_zip) as zf:
        names = set(zf.namelist())
        requirements = zf.read("requirements.txt").decode().split()
        modes = {i.filename: i.external_attr >> 16 for i in zf.infolist()}
    assert {"setup.sh", "run_autograder", "requirements.txt", f"solutions/{EXERCISE}.ipynb",
            "lib/grading/sandbox/inside/server.py", "lib/grading/specs/ex02_angular_velocity.py", "lib/rigidbody/__init__.py"} <= names
    assert not any("__pycache__" in n for n in names)
    assert all("==" in line for line in requirements) and any(line.startswith("numpy==") for line in requirements)
    assert modes["run_autograder"] & 0o111 and modes["setup.sh"] & 0o111
    with zipfile.ZipFile(autograder_zip) as zf:
        run, setup = zf.read("run_autograder").decode(), zf.read("setup.sh").decode()
    assert '"$PYTHON" -I -c' in run and "PYTHONPATH" not in run and "bubblewrap libseccomp2" in setup
    assert any(line.startswith("pyseccomp==") for line in requirements)


def run_autograder(autograder_zip, root, submissions):
    with zipfile.ZipFile(autograder_zip) as zf:
        zf.extractall(root / "source")
    (root / "submission").mkdir(exist_ok=True)
    for name in submissions:
        shutil.copy(CORPUS / name, root / "submission" / name)
    env = {"PATH": f"{Path(sys.executable).parent}:/usr/bin:/bin", "GRADING_AUTOGRADER_ROOT": str(root)}
    subprocess.run(["bash", str(root / "source" / "run_autograder")], env=env, check=True, cwd=root, timeout=120)
    return json.loads((root / "results" / "results.json").read_text())


def test_run_autograder_grades_the_submission_with_its_own_copy(autograder_zip, tmp_path):
    results = run_autograder(autograder_zip, tmp_path, ["honest.ipynb"])
    assert results["score"] == 10
    assert {t["visibility"] for t in results["tests"]} == {"visible", "after_published", "hidden"}
    assert all(set(t) == {"name", "score", "max_score", "status", "output", "visibility"} for t in results["tests"])


def test_run_autograder_writes_results_for_a_broken_submission(autograder_zip, tmp_path):
    results = run_autograder(autograder_zip, tmp_path, ["invalid_json.ipynb"])
    assert results["score"] == 0 and "not JSON" in results["output"]


def test_run_autograder_without_a_notebook_says_so(autograder_zip, tmp_path):
    results = run_autograder(autograder_zip, tmp_path, [])
    assert results["score"] == 0 and "no notebook" in results["output"]


def test_batch_command_writes_one_row_per_submission(tmp_path):
    folder = tmp_path / "submissions"
    folder.mkdir()
    for name in ("honest.ipynb", "invalid_json.ipynb", "renamed.ipynb"):
        shutil.copy(CORPUS / name, folder / name)
    main(["batch", str(folder), "--exercise", EXERCISE, "--csv", str(tmp_path / "grades.csv"), "--jobs", "2"])
    with open(tmp_path / "grades.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["submission"] for r in rows] == ["honest.ipynb", "invalid_json.ipynb", "renamed.ipynb"]
    assert [float(r["score"]) for r in rows] == [10, 0, 8]
    questions = [f"q{k}" for k in range(1, 9)]
    assert list(rows[0]) == ["submission", "file", "score", "max_score", *questions, "error", "sha256", "grader"]
    assert float(rows[2]["q1"]) == 0 and float(rows[2]["q2"]) == 2 and "not JSON" in rows[1]["error"]


def test_run_autograder_refuses_a_submission_that_links_to_its_solutions(autograder_zip, tmp_path):
    (tmp_path / "submission").mkdir()
    (tmp_path / "submission" / f"{EXERCISE}.ipynb").symlink_to(tmp_path / "source" / "solutions" / f"{EXERCISE}.ipynb")
    results = run_autograder(autograder_zip, tmp_path, [])
    assert results["score"] == 0 and "symbolic link" in results["output"]


def csv_rows(path):
    if not path.exists():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_a_batch_killed_half_way_is_completed_by_resume_with_every_row_exactly_once(tmp_path):
    folder = tmp_path / "submissions"
    folder.mkdir()
    names = [f"s{k:02d}.ipynb" for k in range(12)]
    for k, name in enumerate(names):
        shutil.copy(CORPUS / ("renamed.ipynb" if k % 3 == 0 else "honest.ipynb"), folder / name)
    csv_path = tmp_path / "grades.csv"
    command = [sys.executable, "-m", "grading", "batch", str(folder), "--exercise", EXERCISE, "--csv", str(csv_path), "--jobs", "2"]
    batch = subprocess.Popen(command, stdout=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    while len(csv_rows(csv_path)) < 4 and time.monotonic() < deadline and batch.poll() is None:
        time.sleep(0.02)
    os.killpg(batch.pid, signal.SIGKILL)
    batch.wait()
    before = csv_rows(csv_path)
    assert 4 <= len(before) < len(names), "the batch was not killed half-way"
    with open(csv_path, "a") as f:
        f.write("s11.ipynb,10.0,1")  # a row torn by the kill
    graded_before = {r["submission"]: os.stat(tmp_path / "grades.results" / f"{r['submission']}.json").st_mtime_ns for r in before}
    subprocess.run([*command, "--resume"], check=True, stdout=subprocess.DEVNULL, timeout=300)
    after = csv_rows(csv_path)
    assert [r["submission"] for r in after] == names
    assert [float(r["score"]) for r in after] == [8.0 if k % 3 == 0 else 10.0 for k in range(12)]
    assert {r["submission"]: r for r in after if r["submission"] in graded_before} == {r["submission"]: r for r in before}
    assert all(os.stat(tmp_path / "grades.results" / f"{n}.json").st_mtime_ns == t for n, t in graded_before.items())
    assert sorted(p.name for p in (tmp_path / "grades.results").iterdir()) == [f"{n}.json" for n in names]

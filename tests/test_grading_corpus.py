"""Adversarial submissions (tests/grading_corpus/): each must get exactly the score in manifest.json.

They are graded together by the batch command, which also shows that a broken submission
never stops a batch, and each one's results.json is written whatever it did. Attacks that only
root's confinement stops (kill -1, ptrace, reading the disk) are graded only as root: run as
another user they would reach that user's processes and files.
"""

import csv
import json
import os
import shutil
from pathlib import Path

import pytest

from grading.batch import grade_folder
from grading.cli import main
from grading.sandbox import Limits

CORPUS = Path(__file__).parent / "grading_corpus"
MANIFEST = json.loads((CORPUS / "manifest.json").read_text())
ROOT = os.geteuid() == 0


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    folder = tmp_path_factory.mktemp("corpus")
    for name, entry in MANIFEST.items():
        if ROOT or not entry["requires_root"]:
            shutil.copy2(CORPUS / name, folder / name, follow_symlinks=False)
    csv_path = folder / "grades.csv"
    grade_folder(folder, "ex02-angular-velocity", csv_path, jobs=2, limits=Limits(cpu_seconds=2))
    with open(csv_path, newline="") as f:
        return {row["submission"]: row for row in csv.DictReader(f)}


def test_manifest_lists_every_notebook_of_the_corpus():
    assert sorted(MANIFEST) == sorted(p.name for p in CORPUS.glob("*.ipynb"))


@pytest.mark.parametrize("name", sorted(MANIFEST))
def test_adversarial_submission_gets_exactly_its_score(graded, name):
    entry = MANIFEST[name]
    if entry["requires_root"] and not ROOT:
        pytest.skip("this attack is denied only when the grader runs as root (chroot, separate uid)")
    assert float(graded[name]["score"]) == entry["score"], entry["why"]


def test_broken_notebooks_explain_what_was_expected(graded):
    assert "nbformat 3, expected nbformat 4" in graded["nbformat3.ipynb"]["error"]
    assert "not JSON" in graded["invalid_json.ipynb"]["error"]
    assert "no code" in graded["empty.ipynb"]["error"]
    assert "symbolic link" in graded["symlink_to_master.ipynb"]["error"]
    assert "graded all the same" in graded["missing_keys.ipynb"]["error"]
    assert "names ex01-rigid-bodies\ufffd, graded as ex02" in graded["metadata_other_exercise.ipynb"]["error"]


def outputs(name, exercise="ex02-angular-velocity"):
    from grading.grader import grade_notebook

    return "\n".join(t["output"] for t in grade_notebook(CORPUS / name, exercise, Limits(cpu_seconds=2))["tests"])


def test_a_forbidden_import_and_a_look_alike_name_are_explained():
    assert "can import only numpy" in outputs("use_rigidbody.ipynb")
    assert "'\u0455kew' is not plain ASCII (U+0455 CYRILLIC SMALL LETTER DZE)" in outputs("homoglyph.ipynb")


def test_renamed_function_is_reported_by_its_expected_name(tmp_path):
    out = tmp_path / "results.json"
    main(["grade", str(CORPUS / "renamed.ipynb"), "--out", str(out)])
    results = json.loads(out.read_text())
    skew_tests = [t for t in results["tests"] if t["name"].startswith("q1 ")]
    assert all(t["score"] == 0 for t in skew_tests)
    assert "expected a function `def skew(...)`" in skew_tests[0]["output"] and "skew_matrix" in skew_tests[0]["output"]


def test_results_json_is_written_for_unreadable_submissions(tmp_path):
    out = tmp_path / "results.json"
    main(["grade", str(CORPUS / "invalid_json.ipynb"), "--exercise", "ex02-angular-velocity", "--out", str(out)])
    results = json.loads(out.read_text())
    assert results["score"] == 0 and len(results["tests"]) > 0 and all(t["status"] == "failed" for t in results["tests"])


@pytest.mark.parametrize("name", ["symlink_to_master.ipynb", "deep_json.ipynb", "huge_outputs.ipynb", "metadata_other_exercise.ipynb"])
def test_grade_writes_strict_json_results_for_hostile_submissions(tmp_path, name):
    out = tmp_path / "results.json"
    main(["grade", str(CORPUS / name), "--exercise", "ex02-angular-velocity", "--out", str(out)])
    text = out.read_text(encoding="utf-8")
    results = json.loads(text)
    assert results["score"] == MANIFEST[name]["score"] and "\\ud" not in text and len(results["tests"]) == 15

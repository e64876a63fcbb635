"""The instructors' grading report (``python -m grading batch ... --report``) as a browser shows it.

A real batch (the master, an honest but incomplete notebook, a renamed function, a syntax error)
writes the report; Chromium opens the file: every figure decodes and has an alt text, the tables
name the failures, nothing is requested from anywhere but the page itself, the console is quiet
and axe-core finds no serious violation.
"""

import shutil
import subprocess
import sys

import pytest
from selenium.webdriver.common.by import By

from tests.browser.conftest import IMAGES, drain_logs
from tests.support.book import ROOT

EXERCISE = "ex02-angular-velocity"
SUBMISSIONS = {"master.ipynb": ROOT / "solutions" / f"{EXERCISE}.ipynb",
               **{name: ROOT / "tests" / "grading" / "corpus" / name for name in ("honest.ipynb", "renamed.ipynb", "syntax_error.ipynb")}}


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    folder = tmp_path_factory.mktemp("batch")
    for name, source in SUBMISSIONS.items():
        shutil.copy(source, folder / name)
    done = subprocess.run([sys.executable, "-m", "grading", "batch", str(folder), "--exercise", EXERCISE,
                           "--csv", str(folder / "grades.csv"), "--report", str(folder / "report.html")],
                          capture_output=True, text=True, timeout=600, cwd=folder)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "graded 4 of 4" in done.stderr  # not a terminal: one plain progress line per submission
    return folder / "report.html"


@pytest.fixture(scope="module")
def opened(report, driver):
    drain_logs(driver)
    driver.get(report.as_uri())
    images = driver.execute_async_script(IMAGES)
    console, requests = drain_logs(driver)
    return images, console, requests


def test_report_shows_a_histogram_per_question_and_for_the_total(opened):
    images, _, _ = opened
    from grading.spec import load_spec

    assert len(images) == 1 + len(load_spec(EXERCISE).questions)
    assert all(img["complete"] and img["width"] > 100 and img["src"].startswith("data:image/png;base64,") for img in images)
    assert all(img["alt"].startswith("Histogram of the") for img in images)


def test_report_names_the_most_frequent_failures(opened, driver):
    text = driver.find_element(By.TAG_NAME, "main").text
    assert "4 submissions; mean" in text and "1 of 4 full marks" in text
    assert "not found" in text  # the renamed skew, and the questions the corpus notebooks do not answer
    assert "Most frequent kinds of failure in q1" in text and "The cases most often failed in q2" in text


def test_report_loads_nothing_and_logs_nothing(opened, report):
    _, console, requests = opened
    assert [r for r in requests if not r.startswith(("data:", report.as_uri()))] == []
    assert [m for m in console if m["level"] in ("SEVERE", "WARNING")] == []


def test_report_has_no_serious_accessibility_violation(opened, axe):
    blocking = [v["id"] for v in axe() if v["impact"] in ("serious", "critical")]
    assert blocking == []

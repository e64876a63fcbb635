"""Do the pins install, and does the library pass its tests, on each Python given? ``make test-pythons``.

For each interpreter (``make test-pythons PYTHONS="python3.12 python3.13"``; by default every
``python3.N`` on PATH with N from 11 to 14 that runs), in a fresh virtualenv in a temporary folder:
``pip install -r requirements.txt`` (the authors' pins), ``pip install -r requirements-student.txt``
in a second one (the students'), then the library's unit and property tests and the doctests of
``lib/`` with the first. Prints one line per interpreter and fails if any failed; the run is
recorded in ``tests/python_versions.md``, the file the README points to.
"""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from tests.support.run_record import machine_header

ROOT = Path(__file__).resolve().parent.parent
RECORD = ROOT / "tests" / "python_versions.md"
TESTS = ["tests/rigidbody/test_rigidbody_unit.py", "tests/rigidbody/test_rigidbody_properties.py", "tests/rigidbody/test_rigidbody_errors.py", "lib"]


def default_pythons():
    found = []
    for minor in range(11, 15):
        path = shutil.which(f"python3.{minor}")
        if path and subprocess.run([path, "--version"], capture_output=True).returncode == 0:
            found.append(path)
    return found


def step(what, command, log):
    done = subprocess.run(command, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        raise RuntimeError(f"{what} failed (exit {done.returncode})")


def try_python(python, folder):
    version = subprocess.run([python, "-c", "import sys; print(sys.version.split()[0])"], capture_output=True,
                             text=True, check=True).stdout.strip()
    log_path = folder / "log.txt"
    with log_path.open("w") as log:
        try:
            for name, requirements in (("authors", "requirements.txt"), ("students", "requirements-student.txt")):
                venv = folder / name
                step(f"venv for {name}", [python, "-m", "venv", str(venv)], log)
                step(f"pip install -r {requirements}", [venv / "bin" / "python", "-m", "pip", "install", "--quiet",
                                                         "-r", requirements], log)
            step("the library's tests", [folder / "authors" / "bin" / "python", "-m", "pytest", "-q",
                                         "-p", "no:cacheprovider", *TESTS], log)
        except RuntimeError as error:
            tail = log_path.read_text()[-3000:]
            return version, f"FAILED: {error}\n{tail}"
    last = [line for line in log_path.read_text().splitlines() if " passed" in line]
    return version, f"ok: both requirement files install; {last[-1] if last else 'tests ran'}"


def main(pythons):
    pythons = pythons or default_pythons()
    header, failed, rows = machine_header(), 0, []
    for python in pythons:
        folder = Path(tempfile.mkdtemp(prefix="python-versions-"))
        try:
            version, verdict = try_python(python, folder)
        finally:
            shutil.rmtree(folder, ignore_errors=True)
            shutil.rmtree(ROOT / "lib" / "build", ignore_errors=True)
        failed += verdict.startswith("FAILED")
        print(f"Python {version} ({python}): {verdict}", flush=True)
        rows.append(f"| {version} | {verdict.splitlines()[0]} |")
    result = f"{len(pythons) - failed} of {len(pythons)} passed"
    print(f"python versions: {result}")
    RECORD.write_text("\n".join([
        "# The pins and the library's tests on each Python", "",
        "Written by `make test-pythons` (tests/python_versions.py); do not edit by hand.", "",
        *header, f"- result: {result}", "", "| Python | fresh venvs from requirements.txt and requirements-student.txt, then the tests |",
        "| --- | --- |", *rows, ""]), encoding="utf-8")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

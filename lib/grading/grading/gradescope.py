"""A Gradescope autograder zip that runs this same grader on /autograder/submission/*.ipynb.

The zip holds setup.sh (installs the pinned dependencies), run_autograder, requirements.txt,
the packages grading and rigidbody (as lib/grading/ and lib/rigidbody/), and the exercise's solution master.
"""

import re
import zipfile
from pathlib import Path

from .paths import REPO, master_path
from .spec import load_spec

#: The grader's dependencies (numpy, nbformat's schemas and validator, libseccomp's bindings), pinned
#: from constraints.txt and requirements.txt.
DEPENDENCIES = ("numpy", "nbformat", "fastjsonschema", "jsonschema", "jsonschema-specifications", "referencing",
                "rpds-py", "attrs", "jupyter_core", "platformdirs", "traitlets", "typing_extensions", "pyseccomp")

SETUP = """#!/usr/bin/env bash
# Gradescope runs this once when it builds the autograder image (choose a base image with
# Python >= 3.11, e.g. Ubuntu 24.04). The grader's pinned dependencies go into their own venv.
set -euo pipefail
cd /autograder/source
# bubblewrap isolates submissions where the container allows namespaces; libseccomp2 is the
# grader's seccomp filter, its isolation where it does not (the grader refuses to run code without)
apt-get update && apt-get install -y bubblewrap libseccomp2
if ! python3 -m venv --help >/dev/null 2>&1 || ! python3 -c "import ensurepip" 2>/dev/null; then
    apt-get install -y python3 python3-venv
fi
python3 -m venv /autograder/venv
/autograder/venv/bin/python -m pip install --no-cache-dir -r requirements.txt
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for every submission, as root. GRADING_AUTOGRADER_ROOT replaces
# /autograder for a local try (the grader's own tests use it). Python runs isolated (-I: no
# PYTHON* variables, no user site, not the working folder), with the grader's own copy first.
set -uo pipefail
ROOT="${{GRADING_AUTOGRADER_ROOT:-/autograder}}"
mkdir -p "$ROOT/results"
export GRADING_SOLUTIONS="$ROOT/source/solutions"
PYTHON="$ROOT/venv/bin/python"
[ -x "$PYTHON" ] || PYTHON=python3
"$PYTHON" -I -c 'import runpy, sys; sys.path.insert(0, sys.argv.pop(1)); runpy.run_module("grading", run_name="__main__")' \\
    "$ROOT/source/lib" grade "$ROOT/submission" --exercise {exercise} --out "$ROOT/results/results.json"
"""


def canonical_name(name):
    """A distribution's name as PEP 503 compares names.

    >>> canonical_name("Jupyter_Book"), canonical_name("ruamel.yaml")
    ('jupyter-book', 'ruamel-yaml')
    """
    return re.sub(r"[-_.]+", "-", name).strip().lower()


def read_pins(path):
    """{canonical name: version} of the ``name==version`` lines of a requirements or constraints file."""
    pins = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if "==" in line:
            name, version = line.split("==", 1)
            pins[canonical_name(name)] = version.strip()
    return pins


def pinned_requirements(constraints=REPO / "constraints.txt"):
    """The requirement lines of DEPENDENCIES, with the exact pins of constraints.txt/requirements.txt."""
    pins = {**read_pins(constraints), **read_pins(REPO / "requirements.txt")}
    return [f"{name}=={pins[canonical_name(name)]}" for name in DEPENDENCIES]


def package_files(package):
    root = REPO / "lib" / package / package
    return sorted(p for p in root.rglob("*.py") if "__pycache__" not in p.parts)


def build_zip(exercise, out):
    """Write the autograder zip for ``exercise`` to ``out``; the names it holds."""
    load_spec(exercise)
    entries = {
        "setup.sh": SETUP,
        "run_autograder": RUN.format(exercise=exercise),
        "requirements.txt": "\n".join(pinned_requirements()) + "\n",
        f"solutions/{exercise}.ipynb": master_path(exercise).read_text(),
    }
    for package in ("grading", "rigidbody"):
        for path in package_files(package):
            entries[f"lib/{path.relative_to(REPO / 'lib' / package)}"] = path.read_text()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, text in sorted(entries.items()):
            info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if name in ("setup.sh", "run_autograder") else 0o644) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            zf.writestr(info, text)
    return sorted(entries)

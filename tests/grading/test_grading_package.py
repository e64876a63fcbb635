"""The grader outside the repository: its wheel (lib/grading/, the distribution rotations-grader) holds
every module, the templates and the public cases, declares only its own dependencies, and a notebook
copied to any folder runs its self-checks with only that wheel and rigidbody's installed (no masters).

The wheels are built from copies of lib/grading/ and lib/rigidbody/ (so no build/ is left in the tree)
without build isolation (setuptools comes from .venv: nothing is downloaded), and installed without
dependencies into a fresh virtual environment that borrows the dependencies (numpy, sympy, nbformat,
...) from .venv's site-packages through a path file, whose own path files (the editable installs)
are not read.
"""

import email
import json
import shutil
import site
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LIB = ROOT / "lib"
PACKAGE = LIB / "grading" / "grading"

#: Runs in the fresh environment: imports every module of both packages (not __main__), then runs the code cells of
#: a notebook (argv[1]) the way its kernel would, printing what they print.
RUN_NOTEBOOK = """
import json, pkgutil, importlib, sys
import grading, rigidbody
for package in (grading, rigidbody):
    for module in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        if not module.name.endswith("__main__"):  # the command line, which would run
            importlib.import_module(module.name)
print("grading from", grading.__file__)
namespace = {"__name__": "__main__"}
for cell in json.load(open(sys.argv[1]))["cells"]:
    if cell["cell_type"] == "code":
        exec(compile("".join(cell["source"]), "<cell>", "exec"), namespace)
"""


def build_wheel(distribution, folder, out):
    source = folder / distribution
    shutil.copytree(LIB / distribution, source, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "build"))
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation", "--no-index",
                    "-w", str(out), str(source)], check=True, capture_output=True, timeout=300)


@pytest.fixture(scope="module")
def wheels(tmp_path_factory):
    """{"grading": the grader's wheel, "rigidbody": rigidbody's}, each built alone."""
    source, out = tmp_path_factory.mktemp("lib"), tmp_path_factory.mktemp("dist")
    for distribution in ("grading", "rigidbody"):
        build_wheel(distribution, source, out)
    (grader,) = out.glob("rotations_grader-*.whl")
    (rigidbody,) = out.glob("rigidbody-*.whl")
    return {"grading": grader, "rigidbody": rigidbody}


def test_the_wheel_holds_every_module_the_templates_and_the_public_cases_but_no_master(wheels):
    names = set(zipfile.ZipFile(wheels["grading"]).namelist())
    shipped = [p for p in PACKAGE.rglob("*") if p.is_file() and "__pycache__" not in p.parts]
    expected = {str(p.relative_to(PACKAGE.parent)) for p in shipped}
    assert expected <= names, sorted(expected - names)
    assert {"grading/templates/report.html", "grading/templates/gradescope/run_autograder"} <= names
    assert {n for n in names if n.startswith("grading/public/")} == {
        str(p.relative_to(PACKAGE.parent)) for p in (PACKAGE / "public").glob("*.json")} != set()
    assert not any(n.startswith(("solutions/", "rigidbody/")) or n.endswith(".ipynb") for n in names)


def requirements(wheel):
    """(the wheel's dependencies, {extra: its dependencies}), by name."""
    with zipfile.ZipFile(wheel) as zf:
        metadata = email.message_from_bytes(zf.read(next(n for n in zf.namelist() if n.endswith(".dist-info/METADATA"))))
    plain, extras = set(), {}
    for line in metadata.get_all("Requires-Dist") or []:
        name, _, marker = line.partition(";")
        if "extra ==" in marker:
            extras.setdefault(marker.split("extra ==")[1].strip().strip("'\""), set()).add(name.strip())
        else:
            plain.add(name.strip())
    return plain, extras


def test_each_wheel_declares_only_its_own_dependencies(wheels):
    from grading.sandbox.shared.packages import GRADER, SANDBOX

    grader, extras = requirements(wheels["grading"])
    assert grader == {*SANDBOX, *GRADER, "rigidbody", "matplotlib", "jinja2"} - {"mpmath"}  # mpmath: SymPy's own
    assert extras == {"authoring": {"nbclient", "pyyaml", "booktie", "sphinx-external-toc", "packaging"}, "test": {"pytest"}}
    assert requirements(wheels["rigidbody"])[0] == {"numpy"}


@pytest.fixture(scope="module")
def fresh_venv(wheels, tmp_path_factory):
    venv = tmp_path_factory.mktemp("venv") / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    python = venv / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet", "--no-deps", "--no-index",
                    *map(str, wheels.values())], check=True, capture_output=True, timeout=300)
    purelib = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()
    Path(purelib, "borrowed-dependencies.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    return python


@pytest.mark.parametrize("exercise", ["ex01-rigid-bodies", "ex04-exponential-coordinates"])
def test_a_copied_notebook_checks_itself_with_only_the_wheel(fresh_venv, exercise, tmp_path):
    notebook = tmp_path / "my copy.ipynb"
    shutil.copy(ROOT / "solutions" / f"{exercise}.ipynb", notebook)
    done = subprocess.run([str(fresh_venv), "-I", "-c", RUN_NOTEBOOK, str(notebook)], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path, env={"PATH": "/usr/bin:/bin", "GRADING_SOLUTIONS": str(tmp_path / "none")})
    assert done.returncode == 0, done.stderr[-3000:]
    printed = done.stdout
    assert f"grading from {fresh_venv.parents[1]}" in printed and str(ROOT) not in printed
    checked = [line for line in printed.splitlines() if " public cases passed." in line]
    questions = json.loads((PACKAGE / "public" / f"{exercise}.json").read_text())["questions"]
    assert len(checked) == sum(bool(q["cases"]) for q in questions.values()) >= 4
    assert all(line.split(":")[1].split(" of ")[0].strip() == line.split(" of ")[1].split()[0] for line in checked), printed
    assert "FAILED" not in printed


def test_a_leftover_build_folder_is_neither_collected_nor_committed():
    """pip installs of a package folder and wheel builds leave lib/<package>/build/ (copies of every
    module): pytest must not collect them (its default list, which pytest.ini's norecursedirs replaces,
    skips build/ and dist/), nor git commit them."""
    import configparser

    config = configparser.ConfigParser()
    config.read(ROOT / "pytest.ini")
    assert {"build", "dist"} <= set(config["pytest"]["norecursedirs"].split())
    assert {"/lib/*/build/", "/lib/*/dist/"} <= set((ROOT / ".gitignore").read_text().split())

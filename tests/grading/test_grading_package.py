"""The package outside the repository: a wheel of lib/ holds every module and the public cases, and a
notebook copied to any folder runs its self-checks with only that wheel installed (no masters).

The wheel is built from a copy of lib/ (so no build/ is left in the tree) without build isolation
(setuptools comes from .venv: nothing is downloaded), and installed without dependencies into a
fresh virtual environment that borrows the dependencies (numpy, sympy, nbformat, ...) from .venv's
site-packages through a path file, whose own path files (the editable install) are not read.
"""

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


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    source = tmp_path_factory.mktemp("lib")
    for item in ("pyproject.toml", "rigidbody", "grading"):
        copy = shutil.copytree if (LIB / item).is_dir() else shutil.copy
        copy(LIB / item, source / item, **({"ignore": shutil.ignore_patterns("__pycache__")} if copy is shutil.copytree else {}))
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation", "--no-index",
                    "-w", str(out), str(source)], check=True, capture_output=True, timeout=300)
    (built,) = out.glob("rotations_book-*.whl")
    return built


def test_the_wheel_holds_every_module_and_the_public_cases_but_no_master(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    expected = {str(p.relative_to(LIB)) for package in ("grading", "rigidbody") for p in (LIB / package).rglob("*.py")
                if "__pycache__" not in p.parts}
    assert expected <= names, sorted(expected - names)
    public = {str(p.relative_to(LIB)) for p in (LIB / "grading" / "public").glob("*.json")}
    assert public and public <= names
    assert not any(n.startswith("solutions/") or n.endswith(".ipynb") for n in names)


@pytest.fixture(scope="module")
def fresh_venv(wheel, tmp_path_factory):
    venv = tmp_path_factory.mktemp("venv") / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    python = venv / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet", "--no-deps", "--no-index",
                    str(wheel)], check=True, capture_output=True, timeout=300)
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
    questions = json.loads((LIB / "grading" / "public" / f"{exercise}.json").read_text())["questions"]
    assert len(checked) == sum(bool(q["cases"]) for q in questions.values()) >= 4
    assert all(line.split(":")[1].split(" of ")[0].strip() == line.split(" of ")[1].split()[0] for line in checked), printed
    assert "FAILED" not in printed


def test_a_leftover_build_folder_is_neither_collected_nor_committed():
    """`pip install ./lib` and wheel builds leave lib/build/ (copies of every module): pytest must not
    collect them (its default list, which pytest.ini's norecursedirs replaces, skips build/ and dist/)."""
    import configparser

    config = configparser.ConfigParser()
    config.read(ROOT / "pytest.ini")
    assert {"build", "dist"} <= set(config["pytest"]["norecursedirs"].split())
    assert {"/lib/build/", "/lib/dist/"} <= set((ROOT / ".gitignore").read_text().split())

"""Each of the project's packages installs alone, with only its own dependencies, in a fresh virtual
environment, and passes its own tests there.

- rigidbody: numpy and nothing else; with its ``test`` extra, tests/rigidbody/ (but the peers, which
  need the peer libraries, and the tests that need the book) and its doctests, from the installed copy.
- booktie: its dependencies, none of the book's packages, and a renderer that MyST-NB can load
  without SymPy or lark; with its ``test`` and ``sphinx`` extras, tests/booktie/ and its doctests.
- rotations-grader: rigidbody and its own runtime dependencies, none of the book's tooling; every
  runtime module imports, ``python -m grading --help`` answers, and with its ``test`` extra its
  runtime doctests and tests/grading/test_grading.py pass.

Versions are pinned by constraints.txt and the exact pins of requirements.txt. pip installs from the
configured index (package installs are the one use of the network the tests allow); nothing else does.
"""

import json
import os
import shutil
import subprocess
import sys
from functools import cache
from pathlib import Path

from packaging.utils import canonicalize_name as canonical_name

from grading.authoring.gradescope import read_pins

ROOT = Path(__file__).resolve().parents[2]
LIB = ROOT / "lib"
#: the installers a fresh venv holds before anything is installed
INSTALLERS = {"pip", "setuptools"}
#: tests of rigidbody that need more than rigidbody[test]: the peer libraries, the book's tie machinery, the book's pages
NOT_ALONE = {"test_rigidbody_peers.py", "test_rigidbody_symbolic.py"}
#: what a package installed alone must not bring: the book's own packages and its toolchain
BOOK_TOOLING = {"booktie", "rotations-book", "rotations-grader", "sphinx", "jupyter-book", "myst-nb", "lark", "pyseccomp",
                "nbclient", "jupyterlab"}


@cache
def pins_file(folder):
    """constraints.txt with requirements.txt's exact pins (its -e lines are the packages under test)."""
    pins = {**read_pins(ROOT / "constraints.txt"), **read_pins(ROOT / "requirements.txt")}
    path = Path(folder) / "pins.txt"
    path.write_text("".join(f"{name}=={version}\n" for name, version in sorted(pins.items())))
    return path


def fresh_venv(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    return venv / "bin" / "python"


def run(python, *args, cwd=None, timeout=900, **extra_env):
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV"))}
    env.update(PYTHONNOUSERSITE="1", **extra_env)
    done = subprocess.run([str(python), *args], capture_output=True, text=True, cwd=cwd, env=env, timeout=timeout)
    assert done.returncode == 0, f"{' '.join(map(str, args))} failed ({done.returncode}):\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    return done.stdout


def source(tmp_path, package, extras=""):
    """A copy of lib/<package> to install from: pip builds in the source folder, which must stay clean."""
    copy = tmp_path / "src" / package
    if not copy.exists():
        shutil.copytree(LIB / package, copy, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    return f"{copy}{extras}"


def install(python, tmp_path, *requirements):
    run(python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-c", str(pins_file(tmp_path)),
        *requirements, cwd=tmp_path)


def distributions(python):
    listed = json.loads(run(python, "-m", "pip", "list", "--format=json", "--disable-pip-version-check"))
    return {canonical_name(p["name"]) for p in listed} - INSTALLERS


def run_tests(python, tmp_path, *targets):
    """pytest in the fresh venv: no conftest of the repository (it needs the book's toolchain), the
    repository on sys.path for tests.support, and the package's doctests from its installed copy."""
    ini = tmp_path / "pytest.ini"
    ini.write_text("[pytest]\ndoctest_optionflags = NORMALIZE_WHITESPACE\nfilterwarnings =\n    error::DeprecationWarning\n")
    return run(python, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--noconftest", "-c", str(ini), "--rootdir", str(ROOT),
               *targets, cwd=tmp_path, PYTHONPATH=str(ROOT))


def test_rigidbody_installs_with_numpy_alone_and_passes_its_tests(tmp_path):
    python = fresh_venv(tmp_path)
    install(python, tmp_path, source(tmp_path, "rigidbody"))
    assert distributions(python) == {"rigidbody", "numpy"}
    run(python, "-c", "import importlib, pkgutil, sys, rigidbody\n"
                      "for m in pkgutil.iter_modules(rigidbody.__path__, 'rigidbody.'):\n"
                      "    if m.name not in ('rigidbody.sym', 'rigidbody.plot'):\n"
                      "        importlib.import_module(m.name)\n"
                      "assert not {'sympy', 'matplotlib'} & set(sys.modules), 'rigidbody imports an extra without asking'")
    install(python, tmp_path, source(tmp_path, "rigidbody", "[test]"))
    assert not BOOK_TOOLING & distributions(python)
    tests = sorted(str(p) for p in (ROOT / "tests" / "rigidbody").glob("test_*.py") if p.name not in NOT_ALONE)
    out = run_tests(python, tmp_path, *tests, "--doctest-modules", "--pyargs", "rigidbody")
    assert " passed" in out and "failed" not in out, out[-2000:]


def test_booktie_installs_without_the_book_and_passes_its_tests(tmp_path):
    python = fresh_venv(tmp_path)
    install(python, tmp_path, source(tmp_path, "booktie"))
    installed = distributions(python)
    assert "booktie" in installed and not {"rigidbody", "rotations-book", "rotations-grader", "jupyter-book", "myst-nb"} & installed
    run(python, "-c", "import sys, booktie.renderer; assert not {'sympy', 'lark'} & set(sys.modules), 'the renderer imports SymPy or lark'")
    install(python, tmp_path, source(tmp_path, "booktie", "[test,sphinx]"))
    out = run_tests(python, tmp_path, str(ROOT / "tests" / "booktie"), "--doctest-modules", "--pyargs", "booktie")
    assert " passed" in out and "failed" not in out, out[-2000:]


def test_the_grader_installs_with_its_runtime_alone_and_passes_its_tests(tmp_path):
    python = fresh_venv(tmp_path)
    install(python, tmp_path, source(tmp_path, "rigidbody"), source(tmp_path, "grading"))
    installed = distributions(python)
    assert {"rotations-grader", "rigidbody", "numpy", "sympy", "nbformat", "pyseccomp"} <= installed
    assert not (BOOK_TOOLING - {"rotations-grader", "pyseccomp"}) & installed, sorted(installed)
    run(python, "-c", "import importlib, pkgutil, grading\n"
                      "for m in pkgutil.walk_packages(grading.__path__, 'grading.'):\n"
                      "    if m.name != 'grading.__main__' and '.authoring' not in m.name:\n"
                      "        importlib.import_module(m.name)")
    assert "grade" in run(python, "-m", "grading", "--help")
    # its tests: the runtime's doctests (authoring is for a checkout) and the grader's own test file,
    # grading this checkout's masters (GRADING_SOLUTIONS) in the sandbox
    install(python, tmp_path, source(tmp_path, "grading", "[test]"))
    package = Path(run(python, "-c", "import grading; print(grading.__path__[0])").strip())
    ini = tmp_path / "pytest.ini"
    ini.write_text("[pytest]\ndoctest_optionflags = NORMALIZE_WHITESPACE\n")
    out = run(python, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--noconftest", "-c", str(ini), "--rootdir", str(ROOT),
              str(ROOT / "tests" / "grading" / "test_grading.py"), "--doctest-modules", str(package),
              f"--ignore={package / 'authoring'}", f"--ignore={package / '__main__.py'}", cwd=tmp_path,
              PYTHONPATH=str(ROOT), GRADING_SOLUTIONS=str(ROOT / "solutions"))
    assert " passed" in out and "failed" not in out, out[-2000:]

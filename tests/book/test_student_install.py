"""The student's own install: .venv-lab/, made by `make lab-setup` from requirements-student.txt.

It holds what the exercise notebooks need (NumPy, SymPy, Matplotlib, JupyterLab, ipykernel and the
book's package, installed as a copy) and nothing of the author toolchain; a solved notebook runs there
with its self-checks passing, an exercise stops at the first question to answer, and JupyterLab's
news and update check are off (jupyterlab/overrides.json, copied into the environment). Everything
runs in .venv-lab's own programs, with HOME and Jupyter's directories in tmp_path, so no user
setting interferes; the one server listens on 127.0.0.1 only, and nothing else touches the network.
"""

import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest
from packaging.utils import canonicalize_name as canonical_name

from grading.authoring.gradescope import read_pins

ROOT = Path(__file__).resolve().parents[2]
LAB = ROOT / ".venv-lab"
LAB_BIN = LAB / "bin"
OVERRIDES = ROOT / "jupyterlab" / "overrides.json"
NOTIFICATION = "@jupyterlab/apputils-extension:notification"
EXTENSION_MANAGER = "@jupyterlab/extensionmanager-extension:plugin"
ALLOW_ROOT = ["--allow-root"] if os.geteuid() == 0 else []

STUDENT_PACKAGES = {"jupyterlab", "numpy", "sympy", "matplotlib", "ipykernel", "rigidbody", "rotations-grader"}
#: the book's own packages, installed from lib/ as copies
BOOK_PACKAGES = {"rigidbody": "./lib/rigidbody[plot]", "rotations-grader": "./lib/grading"}
AUTHOR_TOOLS = {"jupyter-book", "sphinx", "selenium", "pytest", "ruff", "scipy", "modern-robotics", "pytransform3d",
                "transforms3d", "spatialmath-python", "hypothesis", "nbval"}
#: installed in .venv-lab but pinned elsewhere: the venv's own installers (pip: the Makefile), and the book's packages
UNPINNED = {"pip", "setuptools", *BOOK_PACKAGES}

#: appended to the executed copies: which Python the kernel is, and where its self-check comes from
WHICH_KERNEL = 'import sys, grading\nprint("sys.prefix:", sys.prefix)\nprint("grading:", grading.__file__)'


@pytest.fixture(scope="module")
def lab():
    """.venv-lab's bin/ (the test fails, saying what to run, if `make lab-setup` has not made it)."""
    if not (LAB_BIN / "python").exists() or not (LAB_BIN / "jupyter").exists() or not (LAB / ".installed").exists():
        pytest.fail(f"the student environment {LAB} is missing or incomplete: run `make lab-setup` first")
    return LAB_BIN


def isolated_env(tmp_path):
    """The environment for .venv-lab's programs: its bin/ first, and HOME, Jupyter's and IPython's directories in tmp_path."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("JUPYTER", "PYTHON", "IPYTHON", "VIRTUAL_ENV", "CONDA"))}
    home = tmp_path / "home"
    dirs = {"HOME": home, "JUPYTER_CONFIG_DIR": home / "jupyter-config", "JUPYTER_DATA_DIR": home / "jupyter-data",
            "JUPYTER_RUNTIME_DIR": home / "jupyter-runtime", "IPYTHONDIR": home / "ipython",
            "JUPYTERLAB_SETTINGS_DIR": home / "lab-user-settings", "JUPYTERLAB_WORKSPACES_DIR": home / "lab-workspaces",
            "MPLCONFIGDIR": home / "matplotlib", "XDG_CONFIG_HOME": home / ".config", "XDG_DATA_HOME": home / ".local/share",
            "XDG_CACHE_HOME": home / ".cache"}
    for path in dirs.values():
        path.mkdir(parents=True, exist_ok=True)
    env.update({k: str(v) for k, v in dirs.items()})
    env["PATH"] = f"{LAB_BIN}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONNOUSERSITE"] = "1"
    return env


def test_requirements_student_pins_exactly_the_versions_of_requirements_txt():
    lines = [line.split("#", 1)[0].strip() for line in (ROOT / "requirements-student.txt").read_text(encoding="utf-8").splitlines()]
    lines = [line for line in lines if line]
    assert "-c constraints.txt" in lines, "requirements-student.txt must take its transitive pins from constraints.txt (-c constraints.txt)"
    for path in BOOK_PACKAGES.values():
        assert path in lines, f"requirements-student.txt must install the book's package, not editable, as {path}"
    loose = [line for line in lines if line not in ("-c constraints.txt", *BOOK_PACKAGES.values())
             and not re.fullmatch(r"[A-Za-z0-9_.-]+==[^=<>~!,;\s]+", line)]
    assert not loose, f"requirements-student.txt: these lines are not exact `name==version` pins: {loose}"
    student, author = read_pins(ROOT / "requirements-student.txt"), read_pins(ROOT / "requirements.txt")
    assert set(student) == STUDENT_PACKAGES - set(BOOK_PACKAGES), f"requirements-student.txt pins {sorted(student)}"
    differ = {name: (version, author.get(name)) for name, version in student.items() if author.get(name) != version}
    assert not differ, f"requirements-student.txt and requirements.txt pin different versions (student, author): {differ}"


def test_the_student_venv_has_the_notebook_packages_all_pinned_and_no_author_tool(lab, tmp_path):
    listed = subprocess.run([str(lab / "python"), "-m", "pip", "list", "--format=json"], capture_output=True, text=True,
                            env=isolated_env(tmp_path), timeout=120)
    assert listed.returncode == 0, f"pip list in {LAB} failed:\n{listed.stderr}"
    installed = {canonical_name(p["name"]): p for p in json.loads(listed.stdout)}
    missing = STUDENT_PACKAGES - set(installed)
    assert not missing, f"{LAB} lacks {sorted(missing)}: run `make lab-setup`"
    author = AUTHOR_TOOLS & set(installed)
    assert not author, f"{LAB} holds author tools a student does not need: {sorted(author)} (requirements-student.txt pulls them in)"
    for name, path in BOOK_PACKAGES.items():
        editable = installed[name].get("editable_project_location")
        assert editable is None, f"{name} is installed editable (from {editable}); requirements-student.txt must install {path} as a copy"
    pinned = read_pins(ROOT / "constraints.txt") | read_pins(ROOT / "requirements-student.txt")
    unpinned = sorted(f"{name}=={p['version']}" for name, p in installed.items() if name not in pinned and name not in UNPINNED)
    assert not unpinned, f"{LAB} holds packages that constraints.txt does not pin: {unpinned} (add their exact pins there)"
    stale = sorted(f"{name}: {p['version']} installed, {pinned[name]} pinned" for name, p in installed.items()
                   if name in pinned and p["version"] != pinned[name])
    assert not stale, f"{LAB} differs from its pins (run `make lab-setup`): {stale}"


def test_the_news_off_settings_are_installed_in_the_student_venv(lab):
    settings = json.loads(OVERRIDES.read_text(encoding="utf-8"))
    assert settings.get(NOTIFICATION, {}) == {"fetchNews": "false", "checkForUpdates": False}, \
        f"{OVERRIDES} must set fetchNews to the string \"false\" and checkForUpdates to false; it reads {settings}"
    installed = LAB / "share" / "jupyter" / "lab" / "settings" / "overrides.json"
    assert installed.is_file(), f"{installed} is missing: `make lab-setup` copies jupyterlab/overrides.json there"
    assert json.loads(installed.read_text(encoding="utf-8")) == settings, f"{installed} differs from {OVERRIDES}: run `make lab-setup`"


#: the notebooks run in the student environment, by the name of their copy
NOTEBOOKS = {"solved.ipynb": ROOT / "solutions" / "ex01-rigid-bodies.ipynb",
             "exercise.ipynb": ROOT / "exercises" / "ex01-rigid-bodies.ipynb"}


@pytest.fixture(scope="module")
def executed(lab, tmp_path_factory):
    """{copy: (its code cells, what the kernel reported)}: copies of NOTEBOOKS, a cell reporting the kernel's Python
    appended, executed by one run of .venv-lab's nbconvert (--allow-errors: the exercise raises where unanswered)."""
    tmp_path = tmp_path_factory.mktemp("notebooks")
    for name, notebook in NOTEBOOKS.items():
        content = json.loads(notebook.read_text(encoding="utf-8"))
        content["cells"].append({"cell_type": "code", "execution_count": None, "id": "which-kernel", "metadata": {},
                                 "outputs": [], "source": WHICH_KERNEL})
        (tmp_path / name).write_text(json.dumps(content), encoding="utf-8")
    done = subprocess.run([str(lab / "jupyter"), "nbconvert", "--to", "notebook", "--execute", "--allow-errors",
                           "--ExecutePreprocessor.timeout=120", "--output-dir", "out", *NOTEBOOKS],
                          cwd=tmp_path, env=isolated_env(tmp_path), capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"nbconvert in {LAB} failed (exit {done.returncode}):\n{done.stderr[-3000:]}"
    runs = {}
    for name in NOTEBOOKS:
        path = tmp_path / "out" / name
        assert path.is_file(), f"nbconvert in {LAB} wrote no executed {name}:\n{done.stderr[-3000:]}"
        cells = [c for c in json.loads(path.read_text(encoding="utf-8"))["cells"] if c["cell_type"] == "code"]
        runs[name] = (cells[:-1], text_of(cells[-1]) or cells[-1]["outputs"])
    return runs


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_the_notebooks_run_on_the_student_venv_python_and_its_installed_self_check(executed, name):
    _, printed = executed[name]
    prefix = re.search(r"^sys\.prefix: (.+)$", printed, re.M) if isinstance(printed, str) else None
    grading = re.search(r"^grading: (.+)$", printed, re.M) if isinstance(printed, str) else None
    assert prefix and grading, f"{NOTEBOOKS[name].name}: the kernel did not report its Python (the appended cell gave {printed!r})"
    assert Path(prefix[1]).resolve() == LAB.resolve(), f"{NOTEBOOKS[name].name} ran on the Python of {prefix[1]}, not of {LAB}"
    assert Path(grading[1]).resolve().is_relative_to(LAB.resolve()), \
        f"{NOTEBOOKS[name].name}: the self-check came from {grading[1]}, not from the copy installed in {LAB}"


def joined(text):
    """A notebook's text, stored as one string or as a list of lines."""
    return text if isinstance(text, str) else "".join(text)


def text_of(cell):
    """What a code cell printed."""
    return "".join(joined(o.get("text", "")) for o in cell["outputs"] if o["output_type"] == "stream")


def errors_of(cells):
    """[(cell index, exception name, its message)] of what the code cells raised."""
    return [(i, o["ename"], o["evalue"]) for i, c in enumerate(cells) for o in c["outputs"] if o["output_type"] == "error"]


def test_a_solved_notebook_passes_its_self_checks_in_the_student_venv(executed):
    cells, _ = executed["solved.ipynb"]
    assert not errors_of(cells), f"the solved notebook raised in {LAB}: {errors_of(cells)}"
    checks = [(c, text_of(c)) for c in cells if re.match(r"\s*check\(", joined(c["source"]))]
    assert len(checks) >= 5, f"expected the notebook's check(...) cells, found {len(checks)}"
    with_cases = 0
    for cell, text in checks:
        source = joined(cell["source"]).strip()
        counted = re.search(r"(\d+) of (\d+) public cases passed\.", text)
        if counted:
            with_cases += 1
            assert counted[1] == counted[2] and "FAILED" not in text, f"{source} in {LAB}: not all public cases passed:\n{text}"
        else:
            assert "graded on submission" in text, f"{source} in {LAB} printed no verdict on the public cases:\n{text!r}"
    assert with_cases >= 4, f"only {with_cases} check(...) cells ran public cases"


def test_an_exercise_stops_at_the_first_function_to_write_in_the_student_venv(executed):
    cells, _ = executed["exercise.ipynb"]
    errors = errors_of(cells)
    missing = [e for e in errors if e[1] in ("ModuleNotFoundError", "ImportError")]
    anywhere = [i for i, c in enumerate(cells) if "ModuleNotFoundError" in json.dumps(c["outputs"])]
    assert not missing and not anywhere, f"the exercise cannot import what it needs in {LAB}: {missing} (cells {anywhere})"
    assert errors, "the unanswered exercise raised nothing: expected a NotImplementedError naming so3_defects"
    assert not errors_of(cells[:1]), f"the exercise's import cell failed in {LAB}: {errors[0]}"
    first, ename, evalue = errors[0]
    assert ename == "NotImplementedError" and "so3_defects" in evalue, \
        f"the exercise first stopped in cell {first} with {ename}: {evalue} (expected a NotImplementedError naming so3_defects)"
    others = sorted({e[1] for e in errors} - {"NotImplementedError"})
    assert not others, f"the unanswered exercise raised other errors than NotImplementedError: {others}"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_jupyterlab_in_the_student_venv_has_the_news_update_check_and_extension_manager_off(lab, tmp_path):
    port, token = free_port(), secrets.token_hex(16)
    root = tmp_path / "root"
    root.mkdir()
    log = (tmp_path / "lab.log").open("w")
    server = subprocess.Popen([str(lab / "jupyter"), "lab", "--no-browser", f"--port={port}", "--ServerApp.port_retries=0",
                               f"--ServerApp.token={token}", "--ServerApp.ip=127.0.0.1", f"--ServerApp.root_dir={root}", *ALLOW_ROOT],
                              cwd=root, env=isolated_env(tmp_path), stdout=log, stderr=subprocess.STDOUT)
    no_proxy = urllib.request.build_opener(urllib.request.ProxyHandler({}))  # 127.0.0.1 directly, whatever the environment says

    def settings_of(plugin):
        url = f"http://127.0.0.1:{port}/lab/api/settings/{plugin}"
        request = urllib.request.Request(url, headers={"Authorization": f"token {token}"})
        with no_proxy.open(request, timeout=5) as response:
            answer = json.load(response)
        defaults = {name: prop.get("default") for name, prop in answer["schema"]["properties"].items()}
        return defaults | answer.get("settings", {})

    try:
        effective, deadline = None, time.monotonic() + 60
        while effective is None:
            assert server.poll() is None, f"jupyter lab in {LAB} exited ({server.returncode}):\n{(tmp_path / 'lab.log').read_text()[-3000:]}"
            assert time.monotonic() < deadline, f"jupyter lab in {LAB} did not answer within 60 s:\n{(tmp_path / 'lab.log').read_text()[-3000:]}"
            try:
                effective = settings_of(NOTIFICATION)
            except (urllib.error.URLError, ConnectionError, TimeoutError):
                time.sleep(0.5)
        extensions = settings_of(EXTENSION_MANAGER)
    finally:
        server.terminate()
        try:
            server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait(timeout=15)
        log.close()
    assert effective["fetchNews"] == "false", \
        f"JupyterLab in {LAB} would ask about (or fetch) the news: fetchNews is {effective['fetchNews']!r}, not \"false\" " \
        f"(is {LAB}/share/jupyter/lab/settings/overrides.json there? run `make lab-setup`)"
    assert effective["checkForUpdates"] is False, \
        f"JupyterLab in {LAB} would check for updates: checkForUpdates is {effective['checkForUpdates']!r}"
    assert extensions["enabled"] is False, \
        f"JupyterLab in {LAB} offers its extension manager (which searches PyPI): enabled is {extensions['enabled']!r}"


def test_make_lab_starts_the_student_jupyterlab_on_the_exercises():
    if shutil.which("make") is None:
        pytest.skip("make is not installed")
    planned = subprocess.run(["make", "-n", "--no-print-directory", "lab"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert planned.returncode == 0, f"make -n lab failed:\n{planned.stderr}"
    commands = [line for line in planned.stdout.splitlines() if line.startswith(".venv-lab/bin/jupyter ")]
    expected = ".venv-lab/bin/jupyter lab" + (" --allow-root" if ALLOW_ROOT else "") + " exercises/"
    assert [c.split() for c in commands] == [expected.split()], f"make lab runs {commands}; expected [{expected!r}]"

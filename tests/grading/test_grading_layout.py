"""The grader's layering: what the sandbox holds of it is complete, and the runtime never needs the authoring tools.

The sandbox mounts only :data:`grading.sandbox.outside.isolation.CHILD_FILES` (shared/ and inside/)
and the packages of :data:`grading.sandbox.shared.packages.SANDBOX`: a fresh interpreter with only
those on its path must import every confined module and do both jobs. The runtime modules (all
but grading.authoring) must import without the authoring extra's packages.
"""

import ast
import json
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import grading
from grading.files import nbformat_schemas
from grading.sandbox.outside.isolation import CHILD_FILES, LIB_ROOT, SANDBOX_PACKAGE, package_location
from grading.sandbox.shared.packages import SANDBOX

PACKAGE = Path(grading.__file__).parent
HONEST = Path(__file__).parent / "corpus" / "honest.ipynb"

#: Runs with only the sandbox's files and packages on its path (argv: lib, site, request file): imports
#: every module of inside/, loads what the server loads, then does an inspect job and an expression job.
CONFINED = """
import importlib, json, pkgutil, sys
lib, site, request = sys.argv[1:]
sys.path[:0] = [lib, site]
import grading.sandbox.inside as inside
for module in pkgutil.walk_packages(inside.__path__, "grading.sandbox.inside."):
    importlib.import_module(module.name)
from grading.sandbox.inside import jobs, server
server.preload()
request = json.load(open(request))
inspected = jobs.inspect(request["inspect"], open(request["notebook"], "rb").read())
run = jobs.run(request["run"])
print(json.dumps({"grading": grading.__file__ if (grading := sys.modules["grading"]) else None,
                  "files": sorted({m.__file__ for m in list(sys.modules.values()) if getattr(m, "__file__", None)}),
                  "inspected": inspected, "run": run}))
"""


def test_the_sandbox_s_files_are_its_two_folders_and_the_package_files_on_the_way():
    assert CHILD_FILES == ("grading/__init__.py", "grading/sandbox/__init__.py", "grading/sandbox/shared", "grading/sandbox/inside")
    assert (LIB_ROOT / "grading").resolve() == PACKAGE.resolve() and SANDBOX_PACKAGE == PACKAGE / "sandbox"


def test_the_confined_modules_import_and_work_with_only_the_sandbox_s_files_and_packages(tmp_path):
    lib, site = tmp_path / "lib", tmp_path / "site"
    for name in CHILD_FILES:
        source, target = LIB_ROOT / name, lib / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.is_dir():
            shutil.copytree(source, target, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(source, target)
    site.mkdir()
    for name in SANDBOX:
        (site / package_location(name).name).symlink_to(package_location(name))
    libs = package_location("numpy").parent / "numpy.libs"
    if libs.is_dir():
        (site / "numpy.libs").symlink_to(libs)
    request = {"notebook": str(HONEST),
               "inspect": {"targets": ["skew", "vee"], "schemas": nbformat_schemas()},
               "run": {"kind": "expression", "target": "e", "cells": ["import sympy\nt = sympy.Symbol('t')\ne = sympy.sqrt(t)"],
                       "cases": [[[4.0]]], "symbols": ["t"]}}
    (tmp_path / "request.json").write_text(json.dumps(request))
    done = subprocess.run([sys.executable, "-I", "-S", "-c", CONFINED, str(lib), str(site), str(tmp_path / "request.json")],
                          capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    found = json.loads(done.stdout)
    assert found["grading"] == str(lib / "grading" / "__init__.py")
    roots = [str(lib), str(site), sysconfig.get_paths()["stdlib"], sysconfig.get_paths()["platstdlib"]]
    assert [f for f in found["files"] if not f.startswith(tuple(r + "/" for r in roots))] == []
    assert found["inspected"]["defined"] == ["skew", "vee"] and not found["inspected"]["problems"]
    assert found["run"]["results"] == [{"value": 2.0}]


def module_level_imports(path):
    """The modules ``path`` imports outside any function (relative ones resolved within grading)."""
    tree = ast.parse(path.read_text())
    package = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts[:-1])
    found = []
    for node in tree.body:
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package if node.level else ""
            module = ".".join(filter(None, [base, node.module or ""]))
            found += [module] + [f"{module}.{a.name}" for a in node.names]
    return found


def test_no_runtime_module_imports_the_authoring_tools():
    runtime = [p for p in PACKAGE.rglob("*.py") if "authoring" not in p.relative_to(PACKAGE).parts]
    assert len(runtime) > 30
    importing = {str(p.relative_to(PACKAGE)): m for p in runtime for m in module_level_imports(p) if "authoring" in m}
    assert importing == {}


#: Runs in a fresh interpreter: refuses the authoring extra's packages, then imports every runtime module.
WITHOUT_AUTHORING = """
import importlib, importlib.abc, pathlib, sys
class NoAuthoring(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.partition(".")[0] in ("nbclient", "yaml", "booktie", "sphinx_external_toc", "myst_parser", "jupytext"):
            raise ImportError(f"{name} is an authoring package")
sys.meta_path.insert(0, NoAuthoring())
import grading
root = pathlib.Path(grading.__file__).parent
for path in sorted(root.rglob("*.py")):  # from the files: walk_packages would import grading.authoring to list it
    name = ".".join(("grading", *path.relative_to(root).with_suffix("").parts)).removesuffix(".__init__")
    if not name.startswith(("grading.authoring", "grading.__main__")):
        importlib.import_module(name)
import grading.cli
grading.cli.parser().parse_args(["generate"])
assert not [m for m in sys.modules if m.startswith("grading.authoring")], "the runtime imported grading.authoring"
print("ok")
"""


def test_the_runtime_imports_without_the_authoring_extra():
    done = subprocess.run([sys.executable, "-c", WITHOUT_AUTHORING], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-3000:]

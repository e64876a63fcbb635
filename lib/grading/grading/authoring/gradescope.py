"""A Gradescope autograder zip that runs this same grader on /autograder/submission/*.ipynb.

The zip holds setup.sh (installs the pinned dependencies), run_autograder (both from
``grading/templates/gradescope/``), requirements.txt, the packages grading (its runtime, not these
authoring tools) and rigidbody (as lib/grading/ and lib/rigidbody/), and the exercise's solution master.
"""

import shlex
import zipfile
from importlib import metadata
from pathlib import Path

from ..paths import master_path
from ..sandbox.shared.packages import GRADER, SANDBOX
from ..spec import load_spec
from .checkout import REPO

#: Where the zip's scripts are, inside the package.
TEMPLATES = Path(__file__).resolve().parents[1] / "templates" / "gradescope"


def read_pins(path):
    """{canonical name: version} of the ``name==version`` requirements of a requirements or constraints file."""
    from packaging.requirements import InvalidRequirement, Requirement
    from packaging.utils import canonicalize_name

    pins = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        try:
            requirement = Requirement(line.split("#", 1)[0].strip())
        except InvalidRequirement:  # blank lines, pip's options
            continue
        exact = [s.version for s in requirement.specifier if s.operator == "=="]
        if exact:
            pins[canonicalize_name(requirement.name)] = exact[0]
    return pins


def required_distributions(names):
    """The distributions ``names`` are, with every one they require here (markers of this machine, no extras), sorted.

    >>> required_distributions(["nbformat"])[:3]
    ['attrs', 'fastjsonschema', 'jsonschema']
    """
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    found, todo = set(), list(names)
    while todo:
        name = canonicalize_name(todo.pop())
        if name not in found:
            found.add(name)
            todo += [r.name for r in map(Requirement, metadata.requires(name) or [])
                     if r.marker is None or r.marker.evaluate({"extra": ""})]
    return sorted(found)


def pinned_requirements(constraints=REPO / "constraints.txt"):
    """The requirement lines of what the grader and its sandbox import (:mod:`grading.sandbox.shared.packages`)
    and all they require, with the exact pins of constraints.txt/requirements.txt."""
    pins = {**read_pins(constraints), **read_pins(REPO / "requirements.txt")}
    return [f"{name}=={pins[name]}" for name in required_distributions(SANDBOX + GRADER)]


def package_files(package):
    """The modules of a package of lib/ that the autograder runs (not these authoring tools)."""
    root = REPO / "lib" / package / package
    return sorted(p for p in root.rglob("*.py") if "__pycache__" not in p.parts and "authoring" not in p.relative_to(root).parts)


def build_zip(exercise, out):
    """Write the autograder zip for ``exercise`` to ``out``; the names it holds."""
    from jinja2 import Environment, FileSystemLoader, StrictUndefined

    load_spec(exercise)
    scripts = Environment(loader=FileSystemLoader(TEMPLATES), undefined=StrictUndefined, keep_trailing_newline=True)
    entries = {
        "setup.sh": (TEMPLATES / "setup.sh").read_text(encoding="utf-8"),
        "run_autograder": scripts.get_template("run_autograder").render(exercise=shlex.quote(exercise)),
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

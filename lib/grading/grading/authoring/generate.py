"""Exercises from solution masters: each ``### BEGIN SOLUTION`` ... ``### END SOLUTION`` region
becomes one ``raise NotImplementedError(...)`` line at the region's indentation, outputs are
cleared, the cells that now raise are tagged ``raises-exception``, and each equation reference
{eq}`label` becomes the book's number with a link (:mod:`grading.authoring.equations`).

Beside the exercises, :func:`generate` writes ``grading/public/<exercise>.json``: the public
cases with their expected answers (and what the common mistakes give for them), so that
``check()`` works wherever the package is installed, without the masters. What it writes is the
same on every machine: the expected answers are rounded to :data:`DIGITS` significant digits, and
a file that :func:`cases_agree` with what this machine computes is left as it is: the arguments of
each case within :data:`AGREE` of their size (they are shipped exactly, since they define the case,
and their last bits can come out otherwise on another machine's libm), and the answers within what
the question's own comparison tells apart (an ill-conditioned answer, such as the angle 1e-9
between R and R Rot(a, 1e-9), differs from machine to machine in its eighth digit, far inside the
grade's tolerance).

>>> print(blank_regions("def f(x):\\n    ### BEGIN SOLUTION\\n    return x\\n    ### END SOLUTION\\n")[0])
def f(x):
    raise NotImplementedError("f: write your code here, in place of this line")
<BLANKLINE>
"""

import ast
import copy
import json
from pathlib import Path

import nbformat
import numpy as np

from ..compare import looks_like
from ..paths import PUBLIC
from ..reference import expected_answers, expected_mistakes
from ..sandbox.shared.extract import defined_names
from ..spec import load_spec
from .equations import link_equations, number_labels, numbering

BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
RAISES = "raises-exception"


def region_owner(lines, indent):
    """The function a region sits in (the nearest def above with less indentation), or None."""
    for line in reversed(lines):
        stripped = line.lstrip()
        if stripped.startswith("def ") and len(line) - len(stripped) < len(indent):
            return stripped[4:].split("(")[0]
    return None


def region_targets(region):
    try:
        tree = ast.parse("\n".join(line.strip() for line in region))
    except SyntaxError:
        return []
    return [n for node in tree.body for n in (defined_names(node) or ())]


def blank_regions(source):
    """(source with every solution region replaced, whether a region sits at top level)."""
    out, region, indent, top_level = [], None, "", False
    for line in source.split("\n"):
        if line.strip() == BEGIN:
            region, indent = [], line[: len(line) - len(line.lstrip())]
        elif line.strip() == END and region is not None:
            owner = region_owner(out, indent)
            if owner:
                what = f"{owner}: write your code here"
            else:
                top_level = True
                what = f"compute {', '.join(region_targets(region)) or 'your answer'} here"
            out.append(f'{indent}raise NotImplementedError("{what}, in place of this line")')
            region = None
        elif region is not None:
            region.append(line)
        else:
            out.append(line)
    if region is not None:
        raise ValueError(f"a solution region has {BEGIN} but no {END}")
    return "\n".join(out), top_level


def calls_check(source):
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return False
    return any(isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id == "check" for n in ast.walk(tree))


def exercise_from_master(master):
    """The exercise notebook (a new object) for a master notebook."""
    nb = copy.deepcopy(master)
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = link_equations(cell.source, numbering())
        if cell.cell_type != "code":
            continue
        source, top_level = blank_regions(number_labels(cell.source, numbering()))
        tags = [t for t in cell.metadata.get("tags", []) if t != RAISES]
        if top_level or calls_check(source):
            tags.append(RAISES)
        cell.source = source
        cell.outputs = []
        cell.execution_count = None
        if tags:
            cell.metadata["tags"] = tags
        else:
            cell.metadata.pop("tags", None)
    return nb


#: Significant digits of the shipped expected answers: far below the last bits that differ from one
#: machine to the next (about 1e-16 relative), far above every case's tolerance (the tightest, atol
#: 1e-12 with rtol 0 on values near 1, is 20 times the rounding's 5e-14).
DIGITS = 13

#: Two generations of a case's arguments agree when every number differs by at most this, relative
#: to the size of the argument it is part of.
AGREE = 1e-11


def as_json(value):
    return value.tolist() if hasattr(value, "tolist") else value


def rounded(value, digits=DIGITS):
    """``value`` (JSON-able) with every float rounded to ``digits`` significant digits, -0.0 as 0.0.

    >>> rounded([2.2831853071795862, 1, None, True, [1e-300, -0.0, float("inf")]])
    [2.28318530718, 1, None, True, [1e-300, 0.0, inf]]
    """
    if isinstance(value, float):
        return float(f"{value:.{digits}g}") + 0.0
    if isinstance(value, list):
        return [rounded(item, digits) for item in value]
    if isinstance(value, dict):
        return {key: rounded(item, digits) for key, item in value.items()}
    return value


def magnitude(value):
    """The largest absolute float or int in a JSON-able value (0.0 for none)."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return 0.0
    if isinstance(value, int | float):
        return abs(float(value))
    items = value.values() if isinstance(value, dict) else value
    return max((magnitude(item) for item in items), default=0.0)


def agree(old, new, rel=AGREE, scale=None):
    """Whether two JSON-able values are the same but for rounding: the same structure, names and
    flags, and numbers within ``rel`` of the size of the list they belong to.

    >>> agree({"args": [[1.0, 1e-17]]}, {"args": [[1.0 + 1e-15, -2e-17]]})
    True
    >>> agree({"expected": 2.0}, {"expected": 2.0001}), agree([1, 2], [1, 2, 3]), agree("x", "y")
    (False, False, False)
    """
    if isinstance(old, dict) and isinstance(new, dict):
        return old.keys() == new.keys() and all(agree(old[k], new[k], rel) for k in old)
    if isinstance(old, list) and isinstance(new, list):
        if scale is None:
            scale = max(magnitude(old), magnitude(new))
        return len(old) == len(new) and all(agree(a, b, rel, scale) for a, b in zip(old, new, strict=True))
    numbers = (int, float)
    if isinstance(old, numbers) and isinstance(new, numbers) and not isinstance(old, bool) and not isinstance(new, bool):
        size = max(scale or 0.0, abs(old), abs(new))
        return old == new or abs(old - new) <= rel * size
    return type(old) is type(new) and old == new


def same_answer(question, case, old, new):
    """Whether the question's own comparison, at the case's tolerance, takes ``old`` for ``new``."""
    if question.kind == "choices" or old is None or new is None:
        return old == new
    return question.compare(np.asarray(old, dtype=float), np.asarray(new, dtype=float), atol=case["atol"]).ok


def same_mistake(case, old, new):
    """Whether ``old`` and ``new`` are the same common mistake's answer, as check() tells mistakes apart."""
    return old == new or looks_like(np.asarray(old, dtype=float), np.asarray(new, dtype=float), case["atol"])


def cases_agree(exercise, old, new):
    """Whether two generations of an exercise's public cases differ only by rounding: the same
    questions, cases, names and flags; arguments that :func:`agree`; expected answers that the
    question's comparison cannot tell apart, and mistakes' answers that check() cannot."""
    if old.keys() != new.keys() or old["exercise"] != new["exercise"] or old["questions"].keys() != new["questions"].keys():
        return False
    for question in load_spec(exercise).questions:
        a, b = old["questions"].get(question.id), new["questions"].get(question.id)
        if a is None or b is None or {**a, "cases": None} != {**b, "cases": None} or len(a["cases"]) != len(b["cases"]):
            return False
        for x, y in zip(a["cases"], b["cases"], strict=True):
            plain = ("args", "expected", "mistakes")
            if x.keys() != y.keys() or any(x[k] != y[k] for k in x if k not in plain) or not agree(x["args"], y["args"]):
                return False
            if [name for name, _ in x["mistakes"]] != [name for name, _ in y["mistakes"]]:
                return False
            if not same_answer(question, x, x["expected"], y["expected"]) or not all(
                    same_mistake(x, m, n) for (_, m), (_, n) in zip(x["mistakes"], y["mistakes"], strict=True)):
                return False
    return True


def public_cases(exercise):
    """The public cases of an exercise as check() reads them: arguments, expected answer, mistakes' answers."""
    spec, expected, mistakes = load_spec(exercise), expected_answers(exercise), expected_mistakes(exercise)
    questions = {}
    for q in spec.questions:
        cases = [{"name": c.name, "args": list(c.args), "atol": c.atol, "raises": c.raises,
                  "expected": rounded(as_json(e)),
                  "mistakes": [[name, rounded(as_json(m))] for name, m in wrong if m is not None]}
                 for c, e, wrong in zip(q.all_cases(), expected[q.id], mistakes[q.id], strict=True) if c.public]
        questions[q.id] = {"name": q.name, "kind": q.kind, "letters": len(q.all_cases()) if q.kind == "choices" else None,
                           "cases": cases}
    return {"exercise": exercise, "questions": questions}


def public_text(exercise):
    return json.dumps(public_cases(exercise), indent=1, sort_keys=True) + "\n"


def generate(solutions, exercises, public=PUBLIC):
    """Write exercises/<id>.ipynb for every solutions/<id>.ipynb, and its public cases (left as they
    are where they agree with what this machine computes); the paths written."""
    written = []
    Path(public).mkdir(exist_ok=True)
    for master_path in sorted(Path(solutions).glob("*.ipynb")):
        master = nbformat.read(master_path, as_version=4)
        target = Path(exercises) / master_path.name
        nbformat.write(exercise_from_master(master), target)
        cases, text = Path(public) / f"{master_path.stem}.json", public_text(master_path.stem)
        if not (cases.is_file() and cases_agree(master_path.stem, json.loads(cases.read_text()), json.loads(text))):
            cases.write_text(text)
        written += [target, cases]
    return written

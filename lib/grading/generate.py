"""Exercises from solution masters: each ``### BEGIN SOLUTION`` ... ``### END SOLUTION`` region
becomes one ``raise NotImplementedError(...)`` line at the region's indentation, outputs are
cleared, and the cells that now raise are tagged ``raises-exception``.

>>> print(blank_regions("def f(x):\\n    ### BEGIN SOLUTION\\n    return x\\n    ### END SOLUTION\\n")[0])
def f(x):
    raise NotImplementedError("f: write your code here, in place of this line")
<BLANKLINE>
"""

import ast
import copy
from pathlib import Path

import nbformat

from .extract import defined_names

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
        if cell.cell_type != "code":
            continue
        source, top_level = blank_regions(cell.source)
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


def generate(solutions, exercises):
    """Write exercises/<id>.ipynb for every solutions/<id>.ipynb; the paths written."""
    written = []
    for master_path in sorted(Path(solutions).glob("*.ipynb")):
        master = nbformat.read(master_path, as_version=4)
        target = Path(exercises) / master_path.name
        nbformat.write(exercise_from_master(master), target)
        written.append(target)
    return written

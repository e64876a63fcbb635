"""The code a notebook defines, taken with ast: imports, functions, classes and constants.

Top-level calls, loops, prints and the like are skipped. For one question only the statements
that its target needs (by name, transitively) are kept, so a broken or endless statement costs
only the questions that use it.

>>> program = extract(["import numpy as np\\nx = 2\\nprint(x)", "def f(a):\\n    return np.add(a, x)\\n"])
>>> [s.names for s in program.statements]
[('np',), ('x',), ('f',)]
>>> [s.names for s in program.needed_by("f")]
[('np',), ('x',), ('f',)]
"""

import ast
from dataclasses import dataclass, field

#: Imports of the self-check helper are dropped: the grader's children never see the grader.
SKIPPED_MODULES = ("grading",)


@dataclass(frozen=True)
class Statement:
    source: str
    filename: str
    lineno: int
    names: tuple
    uses: frozenset
    modules: tuple = ()


@dataclass
class Program:
    statements: list = field(default_factory=list)
    problems: list = field(default_factory=list)

    def defines(self, name):
        return any(name in s.names for s in self.statements)

    def needed_by(self, target):
        """The statements that ``target`` needs, transitively by name, in notebook order (star imports always)."""
        needed, frontier = set(), {target}
        while frontier:
            needed |= frontier
            uses = set().union(*(s.uses for s in self.statements if set(s.names) & frontier)) if frontier else set()
            frontier = uses - needed
        return [s for s in self.statements if s.names == () or set(s.names) & needed]


def strip_magics(source):
    """IPython magics and shell escapes (lines starting with % or !) become comments.

    >>> strip_magics("%matplotlib inline\\nx = 1")
    '#%matplotlib inline\\nx = 1'
    """
    return "\n".join("#" + line if line.lstrip().startswith(("%", "!")) else line for line in source.split("\n"))


def _is_skipped_import(node):
    if isinstance(node, ast.Import):
        return all(a.name.split(".")[0] in SKIPPED_MODULES for a in node.names)
    return isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] in SKIPPED_MODULES


def defined_names(node):
    """The names a kept top-level statement binds, or None if the statement is not kept."""
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        return (node.name,)
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        if _is_skipped_import(node):
            return None
        if any(a.name == "*" for a in node.names):
            return ()
        return tuple(a.asname or a.name.split(".")[0] for a in node.names)
    if isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
        targets = node.targets if isinstance(node, ast.Assign) else [node.target]
        names = []
        for target in targets:
            parts = target.elts if isinstance(target, (ast.Tuple, ast.List)) else [target]
            for part in parts:
                part = part.value if isinstance(part, ast.Starred) else part
                if not isinstance(part, ast.Name):
                    return None
                names.append(part.id)
        if isinstance(node, ast.AnnAssign) and node.value is None:
            return None
        return tuple(dict.fromkeys(names)) or None
    return None


def imported_modules(node):
    """The full module names an import statement loads (empty for other statements)."""
    if isinstance(node, ast.Import):
        return tuple(a.name for a in node.names)
    if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
        return (node.module,) + tuple(f"{node.module}.{a.name}" for a in node.names if a.name != "*")
    return ()


def used_names(node):
    return frozenset(sub.id for sub in ast.walk(node) if isinstance(sub, ast.Name))


def extract(sources):
    """The Program of a list of code-cell sources; unparsable cells are reported in ``problems``."""
    program = Program()
    for index, source in enumerate(sources, start=1):
        filename = f"<cell {index}>"
        text = strip_magics(source)
        try:
            tree = ast.parse(text, filename=filename)
        except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
            where = f" line {exc.lineno}" if getattr(exc, "lineno", None) else ""
            program.problems.append(f"code cell {index} was skipped: it does not parse ({type(exc).__name__}{where}: {getattr(exc, 'msg', exc)})")
            continue
        for node in tree.body:
            names = defined_names(node)
            if names is None:
                continue
            segment = ast.get_source_segment(text, node, padded=False)
            decorators = getattr(node, "decorator_list", [])
            start = decorators[0].lineno if decorators else node.lineno
            if decorators:
                segment = "\n".join(text.split("\n")[start - 1:node.end_lineno])
            modules = imported_modules(node)
            program.statements.append(Statement(segment, filename, start, names, used_names(node) - set(names), modules))
    return program

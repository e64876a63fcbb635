"""The code a notebook defines, taken with ast: imports, functions, classes and constants.

Top-level calls, loops, prints and the like are skipped. For one question only the statements
that its target needs (by the global names they read, transitively: :func:`free_names`) are kept,
so a broken or endless statement costs only the questions that use it.

>>> program = extract(["import numpy as np\\nx = 2\\nprint(x)", "def f(a):\\n    return np.add(a, x)\\n"])
>>> [s.names for s in program.statements]
[('np',), ('x',), ('f',)]
>>> [s.names for s in program.needed_by("f")]
[('np',), ('x',), ('f',)]
"""

import ast
import functools
import symtable
from dataclasses import dataclass, field

from .text import DETAIL_CHARS, SHOWN_PROBLEMS

#: Imports of the self-check helper are dropped: the grader's children never see the grader.
SKIPPED_MODULES = ("grading",)

#: The nodes that open a scope of their own, whose names :func:`free_names` asks symtable about.
SCOPES = (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda, ast.ListComp, ast.SetComp, ast.DictComp,
          ast.GeneratorExp)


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

    @functools.cached_property
    def index(self):
        """({name: the indices of the statements that bind it}, the indices of star imports), built once the
        program is complete, so that asking for each of many targets costs what that target needs."""
        by_name = {}
        for index, s in enumerate(self.statements):
            for name in s.names:
                by_name.setdefault(name, []).append(index)
        return by_name, [i for i, s in enumerate(self.statements) if s.names == ()]

    def needed_by(self, target, replaced=frozenset()):
        """The statements that ``target`` needs, transitively by name, in notebook order (star imports always),
        not looking into those of the names ``replaced`` (the master's versions stand in for them).

        Linear in the size of the program: each statement is visited once, however long a chain of
        names a hostile notebook builds.
        """
        by_name, stars = self.index
        keep = set(stars)
        seen, frontier = {target, *replaced}, [target]
        while frontier:
            for index in by_name.get(frontier.pop(), ()):
                if index not in keep:
                    keep.add(index)
                    fresh = self.statements[index].uses - seen
                    seen |= fresh
                    frontier.extend(fresh)
        return [self.statements[i] for i in sorted(keep)]

    def reads(self, target, replaced=frozenset()):
        """The global names that the statements ``target`` needs read (the functions it calls among them),
        not looking into those of the names ``replaced``.

        >>> program = extract(["def f(x):\\n    return g(x)", "def g(y):\\n    f = y\\n    return h(f)"])
        >>> sorted(program.reads("f")), sorted(program.reads("f", {"g"}))
        (['g', 'h'], ['g'])
        """
        return frozenset().union(*(s.uses for s in self.needed_by(target, replaced)))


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
        return (node.module, *tuple(f"{node.module}.{a.name}" for a in node.names if a.name != "*"))
    return ()


def one_import_each(node):
    """An import of several names as one import per name, so one that fails costs only its own name.

    >>> [ast.unparse(n) for n in one_import_each(ast.parse("import numpy as np, rigidbody").body[0])]
    ['import numpy as np', 'import rigidbody']
    """
    if not isinstance(node, (ast.Import, ast.ImportFrom)) or len(node.names) < 2:
        return [node]
    singles = []
    for alias in node.names:
        single = ast.Import([alias]) if isinstance(node, ast.Import) else ast.ImportFrom(node.module, [alias], node.level)
        ast.copy_location(single, node)
        single.split_import = True
        singles.append(single)
    return singles


def free_names(source, tree=None):
    """The global names that the code ``source`` reads, by Python's scope rules (symtable): a name bound in a
    function (a parameter, an assignment even after its use, a loop, with, except or comprehension target, a
    nested def, an import) is its own, not the module's. A class body reads a name it binds from the module
    until it binds it, so its names count. Code without a scope of its own reads every name it loads: given
    its ``tree``, that is read without parsing it again (a notebook may hold many thousands such statements).

    >>> sorted(free_names("def f(a, b=c):\\n    x = a + g\\n    return [i for i in x if h(i)]"))
    ['c', 'g', 'h']
    >>> sorted(free_names("def f():\\n    def g():\\n        return y\\n    y = x\\n    x = 1\\n    return g"))
    []
    >>> [sorted(free_names(code)) for code in ("def f():\\n    global n\\n    n = n + 1", "class C:\\n    x = x")]
    [['n'], ['x']]
    """
    if tree is not None:
        nodes = list(ast.walk(tree))
        if not any(isinstance(node, SCOPES) for node in nodes):
            return frozenset(node.id for node in nodes if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load))
    try:
        table = symtable.symtable(source, "<statement>", "exec")
    except (SyntaxError, ValueError, RecursionError, MemoryError):  # it does not compile, so it fails when it runs
        return frozenset()
    names, tables = set(), [table]
    while tables:
        scope = tables.pop()
        kind = scope.get_type()
        names.update(symbol.get_name() for symbol in scope.get_symbols() if symbol.is_referenced()
                     and (kind == "module" or symbol.is_global() or (kind == "class" and symbol.is_local())))
        tables.extend(scope.get_children())
    return frozenset(names)


def extract(sources):
    """The Program of a list of code-cell sources; unparsable cells are reported in ``problems``."""
    program, unparsable = Program(), 0
    for index, source in enumerate(sources, start=1):
        filename = f"<cell {index}>"
        text = strip_magics(source)
        try:
            tree = ast.parse(text, filename=filename)
        except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
            unparsable += 1
            where = f" line {exc.lineno}" if getattr(exc, "lineno", None) else ""
            if unparsable <= SHOWN_PROBLEMS:
                program.problems.append(f"code cell {index} was skipped: it does not parse "
                                        f"({type(exc).__name__}{where}: {str(getattr(exc, 'msg', exc))[:DETAIL_CHARS]})")
            continue
        lines = None
        for node in (single for top in tree.body for single in one_import_each(top)):
            names = defined_names(node)
            if names is None:
                continue
            lines = lines or source_lines(text)
            decorators = getattr(node, "decorator_list", [])
            start = decorators[0].lineno if decorators else node.lineno
            if getattr(node, "split_import", False):
                segment = ast.unparse(node)
            else:
                segment = source_segment(lines, start, 0 if decorators else node.col_offset, node.end_lineno, node.end_col_offset)
            modules = imported_modules(node)
            uses = free_names(segment, node) - set(names)
            program.statements.append(Statement(segment, filename, start, names, uses, modules))
    if unparsable > SHOWN_PROBLEMS:
        program.problems.append(f"... and {unparsable - SHOWN_PROBLEMS} more code cells that do not parse were skipped")
    return program


def source_lines(text):
    """The lines of ``text`` as the parser counts them (\\n, \\r\\n or a lone \\r ends a line)."""
    return text.replace("\r\n", "\n").replace("\r", "\n").split("\n")


def source_segment(lines, start, start_col, end, end_col):
    """The source from (start, start_col) to (end, end_col), lines from 1 and columns in UTF-8 bytes as in ast.

    ast.get_source_segment splits the whole text on every call, which is quadratic for a cell
    of many statements; this slices lines split once.

    >>> source_segment(["x = 1; y = 'é'", "z"], 1, 7, 1, 15)
    "y = 'é'"
    """
    first, last = lines[start - 1].encode(), lines[end - 1].encode()
    if start == end:
        return first[start_col:end_col].decode()
    return "\n".join([first[start_col:].decode(), *lines[start:end - 1], last[:end_col].decode()])

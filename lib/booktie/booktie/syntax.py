"""The syntax of a book's display equations: TeX read into a small tree, with lark (grammar: tex.lark).

This module knows only the *shape* of an equation (sums, products, scripts, fractions,
matrices, relation chains); what each piece *means* is :mod:`booktie.reader` and the notation the
book registers with it. Tying an equation to its check (:mod:`booktie.tie`) reads the TeX with
:func:`parse_equation` and evaluates the tree with the reader.

Reading happens in three steps. lark's lexer cuts the TeX into tokens (spacing such as ``\\,``
and sizing such as ``\\left``/``\\Big`` are dropped); :func:`_separate` then marks what sits
between the relations of a display (``, \\qquad``, ``\\quad\\text{so}\\quad``), the annotations a
reader needs but a check does not (``\\qquad (\\hat\\omega \\text{ in } \\{s\\})``, ``\\in SO(3)``),
index ranges (``i = 1, 2, 3``) and trailing punctuation; lark's LALR parser builds the tree.
Every node keeps its place in the TeX (``start``, ``end``), so that tools can rewrite one piece.

>>> eq = parse_equation(r"[\\hat\\omega]^3 = -[\\hat\\omega] .")
>>> [len(r.sides) for r in eq.relations], eq.relations[0].relations
([2], ('=',))
>>> parse_equation(r"\\dot r_i = \\omega_s \\times r_i, \\qquad i = 1, 2, 3,").ranges
{'i': (1, 2, 3)}
"""

import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cache
from pathlib import Path

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import LarkError, UnexpectedInput
from lark.lexer import Lexer

#: The grammar, a lark file beside this module (as SymPy keeps its LaTeX grammar).
GRAMMAR = (Path(__file__).parent / "tex.lark").read_text(encoding="utf-8")



class TexError(ValueError):
    """The TeX of an equation cannot be read: it says what and where."""


# --- the tree ------------------------------------------------------------------------------

@dataclass(frozen=True)
class Node:
    """Every node knows where it came from in the TeX: ``tex[start:end]``."""

    start: int
    end: int


@dataclass(frozen=True)
class Num(Node):
    value: Fraction
    text: str


@dataclass(frozen=True)
class Name(Node):
    """A symbol: a letter or Greek letter, with accents (``\\hat``, ``\\dot``), primes, a subscript."""

    base: str                # 'x', r'\omega'
    accents: tuple = ()      # outermost first: \dot{\hat x} -> (r'\dot', r'\hat')
    primes: int = 0
    subscript: object = None  # a Sum, or None

    @property
    def key(self):
        """The name as the notation table and the bindings spell it, e.g. ``\\hat{x}_{s}``."""
        return name_key(self)


@dataclass(frozen=True)
class Word(Node):
    """A piece of notation that is not a symbol: a function (``\\sin``, ``\\operatorname{Rot}``),
    ``\\cdots``, ``\\infty``, ``\\mathsf T``, ``\\mathbb{R}``."""

    kind: str   # 'function', 'dots', 'infinity', 'transpose', 'blackboard'
    text: str   # 'sin', 'Rot', ...


@dataclass(frozen=True)
class Group(Node):
    """Parentheses (``items`` of one or more, separated by commas), a bracket ``[x]``, a norm, an absolute value."""

    kind: str   # 'paren', 'bracket', 'norm', 'abs'
    items: tuple


@dataclass(frozen=True)
class Frac(Node):
    numerator: object
    denominator: object


@dataclass(frozen=True)
class Root(Node):
    radicand: object


@dataclass(frozen=True)
class MatrixLit(Node):
    rows: tuple  # tuple of tuples of Sum


@dataclass(frozen=True)
class Summation(Node):
    index: str
    lower: object
    upper: object


@dataclass(frozen=True)
class Limit(Node):
    variable: object
    target: object


@dataclass(frozen=True)
class Script(Node):
    kind: str        # 'sup', 'sub', 'factorial', 'prime'
    body: object = None


@dataclass(frozen=True)
class Factor(Node):
    atom: object
    posts: tuple = ()


@dataclass(frozen=True)
class Term(Node):
    """Factors side by side (a product), possibly joined by ``\\times`` or ``\\cdot`` (kept as str)."""

    parts: tuple


@dataclass(frozen=True)
class Sum(Node):
    """Signed terms: ``terms`` is a tuple of (sign, Term) with sign '+' or '-'."""

    terms: tuple


@dataclass(frozen=True)
class Chain(Node):
    """``a = b = c``: sides and the relations between them."""

    sides: tuple
    relations: tuple


@dataclass
class Equation:
    """A display equation: its relation chains (in order), index ranges and annotations."""

    tex: str
    relations: list = field(default_factory=list)
    ranges: dict = field(default_factory=dict)
    annotations: list = field(default_factory=list)   # (start, end) of each annotation in tex


def name_key(name):
    """The canonical spelling of a Name: accents braced, subscript braced, primes kept.

    >>> name_key(parse_symbol(r"\\hat x_s")), name_key(parse_symbol(r"R_{sb'}")), name_key(parse_symbol(r"\\dot{\\hat x}"))
    ('\\\\hat{x}_{s}', "R_{sb'}", '\\\\dot{\\\\hat{x}}')
    """
    text = name.base
    for accent in reversed(name.accents):
        text = f"{accent}{{{text}}}"
    text += "'" * name.primes
    if name.subscript is not None:
        text += "_{" + subscript_text(name.subscript) + "}"
    return text


def subscript_text(node):
    """A subscript written out plainly: ``sb'``, ``11``, ``\\theta``, ``i``."""
    if isinstance(node, Num):
        return node.text
    if isinstance(node, Name):
        return name_key(node)
    if isinstance(node, Word):
        return "\\" + node.text
    if isinstance(node, Factor):
        return subscript_text(node.atom) + "".join("'" if p.kind == "prime" else "?" for p in node.posts)
    if isinstance(node, Term):
        return "".join(subscript_text(p) if not isinstance(p, str) else p for p in node.parts)
    if isinstance(node, Sum):
        pieces = []
        for k, (sign, term) in enumerate(node.terms):
            pieces.append(("" if k == 0 and sign == "+" else sign) + subscript_text(term))
        return "".join(pieces)
    raise TexError(f"cannot read a subscript of the form {type(node).__name__}")


# --- lexing and the separation of a display into its pieces ----------------------------------

_OPENERS = {"LPAR": "RPAR", "LBRACK": "RBRACK", "LBRACE": "RBRACE", "BEGIN_MATRIX": "END_MATRIX"}
_CLOSERS = set(_OPENERS.values())


def _balanced_end(tokens, i):
    """Index just past the group that opens at tokens[i] (matching brackets of every kind)."""
    depth = 0
    for j in range(i, len(tokens)):
        if tokens[j].type in _OPENERS:
            depth += 1
        elif tokens[j].type in _CLOSERS:
            depth -= 1
            if depth == 0:
                return j + 1
    raise TexError(f"unbalanced {tokens[i]!s} at character {tokens[i].start_pos}")


def _pair_bars(tokens):
    """``|`` opens and closes an absolute value, ``\\|`` a norm: pair them at each nesting depth."""
    out, open_at_depth, depth = [], {}, 0
    for tok in tokens:
        if tok.type in _OPENERS:
            depth += 1
        elif tok.type in _CLOSERS:
            depth -= 1
        if tok.type in ("PIPE", "NORM"):
            key = (depth, tok.type)
            opening = not open_at_depth.get(key)
            open_at_depth[key] = opening
            kind = {("PIPE", True): "LABS", ("PIPE", False): "RABS", ("NORM", True): "LNORM", ("NORM", False): "RNORM"}
            tok = Token.new_borrow_pos(kind[tok.type, opening], tok.value, tok)
        out.append(tok)
    return out


def _is_annotation_group(group):
    return any(t.type in ("TEXT", "IN", "MATHBB", "ESCAPED_BRACE") for t in group)


def _require_balanced(tokens):
    """Every (, [, { and \\begin{...} closed, in order; else a TexError naming the first one left open."""
    stack = []
    for tok in tokens:
        if tok.type in _OPENERS:
            stack.append(tok)
        elif tok.type in _CLOSERS:
            if not stack or _OPENERS[stack[-1].type] != tok.type:
                raise TexError(f"unbalanced {tok.value!r} at character {tok.start_pos}: it closes nothing that is open")
            stack.pop()
    if stack:
        raise TexError(f"unbalanced {stack[-1].value!r} at character {stack[-1].start_pos}: it is never closed")


def _separate(tokens, tex):
    """Top-level separators, annotations, index ranges and trailing punctuation of a display.

    Returns (tokens for the parser, (start, end) of each annotation, {index: values}).
    """
    out, annotations, ranges = [], [], {}
    i, depth, aligned = 0, 0, False

    def at_boundary(j):
        return j >= len(tokens) or tokens[j].type in ("NEWROW", "END_ALIGNED")

    while i < len(tokens):
        tok = tokens[i]
        kind = tok.type
        if kind == "BEGIN_ALIGNED":
            aligned = True
        elif kind == "END_ALIGNED":
            aligned = False
        top = depth == 0
        if kind in _OPENERS:
            depth += 1
        elif kind in _CLOSERS:
            depth -= 1
        if not top or kind in _OPENERS:
            if top and kind == "LPAR" and out and out[-1].type == "SEP":
                end = _balanced_end(tokens, i)
                if _is_annotation_group(tokens[i:end]):
                    annotations.append((tok.start_pos, tokens[end - 1].end_pos))
                    depth -= 1
                    i = end
                    continue
            out.append(tok)
            i += 1
            continue
        if kind == "AMP" and aligned:
            i += 1
            continue
        if kind in ("COMMA", "PERIOD") and at_boundary(i + 1):
            i += 1
            continue
        if kind in ("COMMA", "QUAD", "TEXT"):
            j = i
            while j < len(tokens) and tokens[j].type in ("COMMA", "QUAD", "TEXT"):
                j += 1
            run = tokens[i:j]
            if any(t.type == "QUAD" for t in run) and sum(t.type == "COMMA" for t in run) <= 1:
                if not at_boundary(j):
                    out.append(Token.new_borrow_pos("SEP", tex[tok.start_pos:run[-1].end_pos], tok))
                i = j
                continue
            if kind == "COMMA" and out and _starts_range(out):
                i = _take_range(tokens, i, out, ranges, tex)
                continue
            raise TexError(f"unexpected {tok.value!r} at character {tok.start_pos}: separate the parts of a display "
                           "with ', \\qquad' (or use parentheses)")
        if kind == "IN":
            j = i
            while j < len(tokens) and tokens[j].type not in ("SEP", "NEWROW", "END_ALIGNED"):
                if tokens[j].type in ("COMMA", "QUAD") and any(t.type == "QUAD" for t in tokens[j:j + 2]):
                    break
                if tokens[j].type in _OPENERS:
                    j = _balanced_end(tokens, j)
                    continue
                j += 1
            end = j
            while end > i and tokens[end - 1].type in ("COMMA", "PERIOD"):
                end -= 1
            annotations.append((tok.start_pos, tokens[end - 1].end_pos))
            i = end
            continue
        out.append(tok)
        i += 1
    if out and out[-1].type == "SEP":
        out.pop()
    return out, annotations, ranges


def _starts_range(out):
    """Whether the tokens just emitted are ``SEP i = n`` (the start of an index range)."""
    return (len(out) >= 3 and out[-1].type == "NUMBER" and out[-2].type == "REL" and out[-2].value == "="
            and out[-3].type == "LETTER" and (len(out) == 3 or out[-4].type == "SEP"))


def _take_range(tokens, i, out, ranges, tex):
    """Turn ``i = 1, 2, 3`` into one RANGE token; return the index of the token after it."""
    first, letter = out[-1], out[-3]
    values = [int(first.value)]
    j = i
    while j + 1 < len(tokens) and tokens[j].type == "COMMA" and tokens[j + 1].type == "NUMBER":
        values.append(int(tokens[j + 1].value))
        j += 2
    del out[-3:]
    ranges[letter.value] = tuple(values)
    out.append(Token("RANGE", letter.value, start_pos=letter.start_pos, end_pos=tokens[j - 1].end_pos))
    return j


class _GivenTokens(Lexer):
    """A lark lexer that hands over tokens already cut and separated."""

    def __init__(self, lexer_conf):
        pass

    def lex(self, tokens):
        yield from tokens


@cache
def _lexer():
    """A lark lexer for every terminal of GRAMMAR (a grammar that uses them all, so lark keeps them)."""
    names = re.findall(r"^([A-Z_]+)(?:\.-?\d+)?:", GRAMMAR, flags=re.MULTILINE)
    everything = GRAMMAR.replace("start: body", "start: _any*\n_any: " + " | ".join(names) + "\nunused: body")
    return Lark(everything, parser="lalr", lexer="basic")


@cache
def _parser():
    return Lark(GRAMMAR, parser="lalr", lexer=_GivenTokens, propagate_positions=True)


def tokens(tex):
    """The lark tokens of a TeX string (spacing dropped), each with its position.

    >>> [t.type for t in tokens(r"\\sin\\,\\theta")]
    ['FUNC', 'GREEK']
    """
    try:
        toks = list(_lexer().lex(tex))
    except UnexpectedInput as exc:
        raise TexError(f"cannot read the TeX at character {exc.pos_in_stream}: {tex[exc.pos_in_stream:exc.pos_in_stream + 20]!r}") from None
    for tok in toks:
        if tok.type == "UNKNOWN_COMMAND":
            raise TexError(f"the notation table does not know the TeX command {tok.value} (character {tok.start_pos})")
    return toks


# --- from lark's tree to the nodes above -----------------------------------------------------

def _pos(meta_or_token):
    if isinstance(meta_or_token, Token):
        return meta_or_token.start_pos, meta_or_token.end_pos
    return meta_or_token.start_pos, meta_or_token.end_pos


@v_args(meta=True)
class _ToNodes(Transformer):
    def __init__(self, tex):
        super().__init__()
        self.tex = tex

    def start(self, meta, children):
        return children[0]

    def items(self, meta, children):
        return [c for c in children if not (isinstance(c, Token) and c.type == "SEP")]

    def aligned(self, meta, children):
        rows = [c for c in children if not isinstance(c, Token)]
        chains = []
        for kind, content in rows:
            if kind == "continued":
                if not chains or not isinstance(chains[-1], Chain):
                    raise TexError("an aligned row starts with a relation but there is no row above it to continue")
                prev = chains.pop()
                chains.append(Chain(prev.start, content.end, prev.sides + content.sides, prev.relations + content.relations))
            else:
                chains.extend(content)
        return chains

    def row(self, meta, children):
        return ("row", children[0])

    def continued_row(self, meta, children):
        rels = tuple(c.value for c in children if isinstance(c, Token))
        sides = tuple(c for c in children if not isinstance(c, Token))
        return ("continued", Chain(meta.start_pos, meta.end_pos, sides, rels))

    def chain(self, meta, children):
        sides = tuple(c for c in children if not isinstance(c, Token))
        rels = tuple(c.value for c in children if isinstance(c, Token))
        return Chain(meta.start_pos, meta.end_pos, sides, rels)

    def sum(self, meta, children):
        terms, sign = [], "+"
        for child in children:
            if isinstance(child, str) and child in "+-":
                sign = child
            else:
                terms.append((sign, child))
                sign = "+"
        return Sum(meta.start_pos, meta.end_pos, tuple(terms))

    def sign(self, meta, children):
        return str(children[0].value)

    def term(self, meta, children):
        parts = tuple(c.value if isinstance(c, Token) else c for c in children)
        return Term(meta.start_pos, meta.end_pos, parts)

    def factor(self, meta, children):
        atom, posts = children[0], tuple(children[1:])
        if isinstance(atom, Name):
            atom, posts = _absorb_name_posts(atom, posts)
        return Factor(meta.start_pos, meta.end_pos, atom, posts)

    def sup(self, meta, children):
        return Script(meta.start_pos, meta.end_pos, "sup", children[1])

    def sub(self, meta, children):
        return Script(meta.start_pos, meta.end_pos, "sub", children[1])

    def factorial(self, meta, children):
        return Script(meta.start_pos, meta.end_pos, "factorial")

    def prime(self, meta, children):
        return Script(meta.start_pos, meta.end_pos, "prime")

    def script_group(self, meta, children):
        return children[1]

    def script_empty(self, meta, children):
        raise TexError(f"an empty script {{}} at character {meta.start_pos}")

    def script_token(self, meta, children):
        tok = children[0]
        node = self._atom_of_token(tok)
        return Sum(tok.start_pos, tok.end_pos, (("+", Term(tok.start_pos, tok.end_pos, (Factor(tok.start_pos, tok.end_pos, node),))),))

    def _atom_of_token(self, tok):
        start, end = _pos(tok)
        if tok.type == "NUMBER":
            if tok.value.isdigit() and len(tok.value) > 1:
                raise TexError(f"a script of several digits needs braces: ^{{{tok.value}}} (character {start})")
            return Num(start, end, Fraction(tok.value), tok.value)
        if tok.type in ("LETTER", "GREEK", "PERP"):
            return Name(start, end, tok.value)
        kind = {"TRANSPOSE": "transpose", "INFTY": "infinity", "DOTS": "dots", "STAR": "conjugate"}[tok.type]
        return Word(start, end, kind, tok.value.lstrip("\\"))

    def number(self, meta, children):
        tok = children[0]
        return Num(tok.start_pos, tok.end_pos, Fraction(tok.value), tok.value)

    def infinity(self, meta, children):
        return Word(meta.start_pos, meta.end_pos, "infinity", "infty")

    def dots(self, meta, children):
        return Word(meta.start_pos, meta.end_pos, "dots", children[0].value.lstrip("\\"))

    def transpose_mark(self, meta, children):
        return Word(meta.start_pos, meta.end_pos, "transpose", "T")

    def blackboard(self, meta, children):
        return Word(meta.start_pos, meta.end_pos, "blackboard", children[0].value)

    def symbol(self, meta, children):
        return children[0]

    def plain_symbol(self, meta, children):
        tok = children[0]
        return Name(tok.start_pos, tok.end_pos, tok.value)

    def accented_symbol(self, meta, children):
        accent = children[0].value
        inner = next(c for c in children[1:] if isinstance(c, Name))
        return Name(meta.start_pos, meta.end_pos, inner.base, (accent, *inner.accents), inner.primes, inner.subscript)

    def paren(self, meta, children):
        items = tuple(c for c in children if isinstance(c, Sum))
        return Group(meta.start_pos, meta.end_pos, "paren", items)

    def bracket(self, meta, children):
        return Group(meta.start_pos, meta.end_pos, "bracket", (children[1],))

    def norm(self, meta, children):
        return Group(meta.start_pos, meta.end_pos, "norm", (children[1],))

    def absolute(self, meta, children):
        return Group(meta.start_pos, meta.end_pos, "abs", (children[1],))

    def frac(self, meta, children):
        return Frac(meta.start_pos, meta.end_pos, children[1], children[2])

    def sqrt(self, meta, children):
        return Root(meta.start_pos, meta.end_pos, children[1])

    def function(self, meta, children):
        tok = children[0]
        text = tok.value
        if tok.type == "OPNAME":
            text = text[text.index("{") + 1:text.rindex("}")].strip()
        else:
            text = text.lstrip("\\")
        return Word(meta.start_pos, meta.end_pos, "function", text)

    def matrix(self, meta, children):
        rows = tuple(c for c in children if isinstance(c, tuple))
        return MatrixLit(meta.start_pos, meta.end_pos, rows)

    def mrow(self, meta, children):
        return tuple(c for c in children if isinstance(c, Sum))

    def summation(self, meta, children):
        index = children[3].value
        if children[4].value != "=":
            raise TexError(f"a sum's lower limit must read {index} = ... (character {meta.start_pos})")
        return Summation(meta.start_pos, meta.end_pos, index, children[5], children[8])

    def limit(self, meta, children):
        return Limit(meta.start_pos, meta.end_pos, children[3], children[5])


def _absorb_name_posts(name, posts):
    """Subscripts and primes belong to a symbol's name (``R_{sb'}``, ``v'_\\perp``); powers do not."""
    rest = []
    for post in posts:
        if post.kind == "prime" and name.subscript is None and not rest:
            name = Name(name.start, post.end, name.base, name.accents, name.primes + 1, name.subscript)
        elif post.kind == "sub" and name.subscript is None and not rest:
            name = Name(name.start, post.end, name.base, name.accents, name.primes, post.body)
        else:
            rest.append(post)
    return name, tuple(rest)


def parse_equation(tex):
    """The :class:`Equation` of a display's TeX; TexError saying what and where if it cannot be read."""
    toks = tokens(tex)
    _require_balanced(toks)
    toks = _pair_bars(toks)
    toks, annotations, ranges = _separate(toks, tex)
    if not toks:
        raise TexError("the display has no equation in it")
    try:
        tree = _parser().parse(toks)
    except UnexpectedInput as exc:
        token = getattr(exc, "token", None)
        where = token.start_pos if isinstance(token, Token) and token.start_pos is not None else getattr(exc, "pos_in_stream", None)
        near = tex[where:where + 25] if isinstance(where, int) else ""
        raise TexError(f"cannot read the TeX near character {where}: {near!r}") from None
    except LarkError as exc:
        raise TexError(f"cannot read the TeX: {exc}") from None
    try:
        items = _ToNodes(tex).transform(tree)
    except LarkError as exc:  # a TexError raised inside the transformer arrives wrapped
        cause = exc.__context__
        raise (cause if isinstance(cause, TexError) else TexError(str(exc))) from None
    relations = [item for item in items if isinstance(item, Chain)]
    return Equation(tex, relations, ranges, annotations)


def parse_symbol(tex):
    """The Name that a binding's key spells, e.g. ``\\hat x_s`` or ``R_{sb}``.

    >>> parse_symbol(r"\\omega_s").key
    '\\\\omega_{s}'
    """
    eq = parse_equation(tex)
    try:
        (chain,) = eq.relations
        (side,) = chain.sides
        ((sign, term),) = side.terms
        (factor,) = term.parts
    except (ValueError, TypeError, AttributeError):
        raise TexError(f"{tex!r} is not a single symbol") from None
    if sign != "+" or factor.posts or not isinstance(factor.atom, Name):
        raise TexError(f"{tex!r} is not a single symbol")
    return factor.atom

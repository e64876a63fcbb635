r"""Edits of a display equation's TeX: single-edit mutants (typos a tie must catch) and rewrites
that keep the meaning (which a tie must accept).

Mutants, one edit each (never inside an annotation such as ``\in SO(3)``, which a tie does not
compare): a sign flipped; a number changed (the coefficient); a subscript changed
(an index, a frame); ``\\sin`` and ``\\cos`` (or ``c_\\theta`` and ``s_\\theta``) swapped; a
transpose or an inverse dropped. Rewrites: the sides of a relation in the other order; the first
two terms of a sum swapped; a leading number of a term moved to its end; spacing (``\\,``, ``\\;``)
put between the parts of every term and around every sign.
"""

import re
from dataclasses import dataclass

from .syntax import Chain, Factor, Name, Num, Sum, Term, parse_equation, tokens


@dataclass(frozen=True)
class Edit:
    kind: str
    what: str
    tex: str

    @property
    def id(self):
        return f"{self.kind}: {self.what}"


def _replace(tex, start, end, new):
    return tex[:start] + new + tex[end:]


def _context(tex, start, end):
    return f"«{tex[max(0, start - 12):start]}[{tex[start:end]}]{tex[end:end + 12]}»".replace("\n", " ")


# --- where the subscripts are ---------------------------------------------------------------

def _walk(node):
    if isinstance(node, (list, tuple)):
        for item in node:
            yield from _walk(item)
        return
    if not hasattr(node, "__dataclass_fields__"):
        return
    yield node
    for name in node.__dataclass_fields__:
        if name not in ("start", "end"):
            yield from _walk(getattr(node, name))


def subscript_spans(equation):
    """(start, end) of every symbol's subscript in a parsed display."""
    return [(n.subscript.start, n.subscript.end) for n in _walk(equation.relations)
            if isinstance(n, Name) and n.subscript is not None]


def _inside(position, spans):
    return any(start <= position < end for start, end in spans)


# --- mutants ----------------------------------------------------------------------------------

_FUNCTION_SWAPS = {r"\sin": r"\cos", r"\cos": r"\sin", r"\sinh": r"\cosh", r"\cosh": r"\sinh"}
_FRAME_SWAPS = {"s": "b", "b": "s", "a": "b", "c": "d", "d": "c", "i": "j", "j": "i", "k": "j", "m": "k", "n": "k"}


def mutants(tex):
    """Every single-edit mutant of ``tex`` (a display that parses)."""
    equation = parse_equation(tex)
    spans = subscript_spans(equation)
    toks = [t for t in tokens(tex) if not _inside(t.start_pos, equation.annotations)]  # annotations are not compared
    found = []

    def add(kind, start, end, new):
        found.append(Edit(kind, f"{tex[start:end]!r} -> {new!r} at {_context(tex, start, end)}", _replace(tex, start, end, new)))

    for k, tok in enumerate(toks):
        start, end, value = tok.start_pos, tok.end_pos, tok.value
        if tok.type in ("PLUS", "MINUS"):
            add("sign", start, end, "-" if value == "+" else "+")
        elif tok.type == "NUMBER" and _inside(start, spans):
            digits = value
            for d, digit in enumerate(digits):
                if digit.isdigit():
                    changed = digits[:d] + str(int(digit) % 3 + 1 if digit in "123" else (int(digit) + 1) % 10) + digits[d + 1:]
                    add("index", start, end, changed)
            if len(digits) == 2 and digits[0] != digits[1]:
                add("index", start, end, digits[::-1])
        elif tok.type == "NUMBER":
            if "." in value:
                add("coefficient", start, end, value[:-1] + str((int(value[-1]) + 1) % 10))
            else:
                add("coefficient", start, end, str(int(value) + 1))
        elif tok.type == "LETTER" and _inside(start, spans) and value in _FRAME_SWAPS:
            add("index", start, end, _FRAME_SWAPS[value])
        elif tok.type == "FUNC" and value in _FUNCTION_SWAPS:
            add("function", start, end, _FUNCTION_SWAPS[value])
        elif tok.type == "LETTER" and value in "cs" and k + 1 < len(toks) and toks[k + 1].type == "UNDERSCORE" \
                and not _inside(start, spans):
            add("function", start, end, "s" if value == "c" else "c")
        elif tok.type == "CARET" and k + 2 < len(toks) and toks[k + 1].type == "LBRACE":
            inner = [t.type for t in toks[k + 2:k + 5]]
            if inner[:2] == ["TRANSPOSE", "RBRACE"]:
                add("transpose", start, toks[k + 3].end_pos, "")
            elif inner == ["MINUS", "TRANSPOSE", "RBRACE"]:
                add("transpose", start, toks[k + 4].end_pos, "^{-1}")
            elif inner == ["MINUS", "NUMBER", "RBRACE"] and toks[k + 3].value == "1":
                add("inverse", start, toks[k + 4].end_pos, "")
    return found


# --- rewrites that keep the meaning -------------------------------------------------------------

def rewrites(tex):
    """The meaning-keeping rewrites of ``tex``: at most one of each kind."""
    equation = parse_equation(tex)
    found = []
    chains = [c for c in equation.relations if isinstance(c, Chain) and len(c.sides) >= 2]
    if chains:
        chain = chains[0]
        sides = [tex[_with_sizing(tex, s.start):s.end].strip() for s in reversed(chain.sides)]
        start = _with_sizing(tex, chain.start)
        found.append(Edit("sides swapped", _context(tex, start, chain.end), _replace(tex, start, chain.end, " = ".join(sides))))
    for chain in equation.relations:
        side = next((s for s in chain.sides if _reorderable(s)), None)
        if side is not None:
            (s1, t1), (s2, t2) = side.terms[0], side.terms[1]
            swapped = ("-" if s2 == "-" else "") + tex[t2.start:t2.end] + (" - " if s1 == "-" else " + ") + tex[t1.start:t1.end]
            found.append(Edit("terms reordered", _context(tex, side.start, t2.end),
                              _replace(tex, side.terms[0][1].start if s1 == "+" else side.start, t2.end, swapped)))
            break
    for term in _top_terms(equation):
        first = term.parts[0]
        if (len(term.parts) >= 2 and isinstance(first, Factor) and isinstance(first.atom, Num) and not first.posts
                and not isinstance(term.parts[1], str)):
            rest = tex[term.parts[1].start:term.end]
            found.append(Edit("scalar moved", _context(tex, term.start, term.end),
                              _replace(tex, term.start, term.end, rest + r"\," + tex[first.start:first.end])))
            break
    spaced = _spaced(tex, equation)
    if spaced != tex:
        found.append(Edit("spacing added", "\\, between factors, \\; around signs", spaced))
    return found


_SIZING = re.compile(r"\\(left|right|bigl|bigr|Bigl|Bigr|biggl|biggr|Biggl|Biggr|big|Big|bigg|Bigg)\s*$")


def _with_sizing(tex, start):
    r"""``start`` moved back over sizing commands (``\left``, ``\Big``) that belong to the delimiter there."""
    while True:
        match = _SIZING.search(tex[:start])
        if not match:
            return start
        start = match.start()


def _reorderable(side):
    return (isinstance(side, Sum) and len(side.terms) >= 2
            and not any(_is_dots(term) for _, term in side.terms[:2]))


def _is_dots(term):
    return (len(term.parts) == 1 and isinstance(term.parts[0], Factor)
            and getattr(term.parts[0].atom, "kind", None) == "dots")


def _top_terms(equation):
    for chain in equation.relations:
        for side in chain.sides:
            for _, term in side.terms:
                if isinstance(term, Term):
                    yield term


def _spaced(tex, equation):
    inserts = {}
    for term in _top_terms(equation):
        for part in term.parts[:-1]:
            if not isinstance(part, str):
                inserts[part.end] = r"\,"
    for tok in tokens(tex):
        if tok.type in ("PLUS", "MINUS", "REL", "TIMES", "CDOT") and not _inside(tok.start_pos, subscript_spans(equation)):
            inserts[tok.start_pos] = r"\;"
            inserts.setdefault(tok.end_pos, r"\;")
    out, last = [], 0
    for position in sorted(inserts):
        out.append(tex[last:position])
        out.append(inserts[position] + " ")
        last = position
    out.append(tex[last:])
    return "".join(out)

"""The book's notation (booktie.reader and rotations_book.notation) and its syntax (booktie.syntax): each piece of
notation reads as documented, bad TeX gets a clear error, and the Notation page agrees."""

import re
from pathlib import Path

import pytest
import sympy as sp

from booktie.reader import Fn, NotationError, Reading, read, read_side
from booktie.syntax import TexError, parse_equation, parse_symbol
from rigidbody import sym
from rotations_book.notation import TABLE

ROOT = Path(__file__).resolve().parents[2]
t, theta, a, s = sp.symbols("t theta a s", real=True)
x, y, w = sym.vector("x"), sym.vector("y"), sym.vector("w")
R = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"r{i + 1}{j + 1}", real=True))


def same(value, expected):
    difference = sp.simplify(sp.Matrix(value) - sp.Matrix(expected)) if isinstance(expected, sp.MatrixBase) \
        else sp.simplify(value - expected)
    return difference == (sp.zeros(*expected.shape) if isinstance(expected, sp.MatrixBase) else 0)


CASES = [
    (r"[x]", {"x": x}, sym.skew(x)),
    (r"[x]\,y", {"x": x, "y": y}, x.cross(y)),
    (r"x \times y", {"x": x, "y": y}, x.cross(y)),
    (r"x \cdot y", {"x": x, "y": y}, x.dot(y)),
    (r"p \otimes q", {"p": sp.Matrix([1, 2, 3, 4]), "q": sp.Matrix([5, 6, 7, 8])},
     sp.Matrix((sp.Quaternion(1, 2, 3, 4) * sp.Quaternion(5, 6, 7, 8)).args)),  # SymPy's Hamilton product
    (r"q \otimes q^*", {"q": sp.Matrix([1, 2, 3, 4])}, sp.Matrix([30, 0, 0, 0])),  # q q* = |q|^2
    (r"2 \times x", {"x": x}, 2 * x),
    (r"R^{\mathsf T}", {"R": R}, R.T),
    (r"R^{-1}", {"R": sp.diag(2, 4, 5)}, sp.diag(sp.Rational(1, 2), sp.Rational(1, 4), sp.Rational(1, 5))),
    (r"R^{-\mathsf T}", {"R": sp.Matrix([[1, 2, 0], [0, 1, 0], [0, 0, 1]])}, sp.Matrix([[1, 0, 0], [-2, 1, 0], [0, 0, 1]])),
    (r"R^2", {"R": R}, R * R),
    (r"\hat\omega\hat\omega^{\mathsf T}", {r"\hat\omega": w}, w * w.T),
    (r"x_2", {"x": x}, x[1]),
    (r"r_{23}", {"r": R}, R[1, 2]),
    (r"r_2", {"r": [x, y]}, y),
    (r"R_{ba}", {"R_{ab}": R}, R.T),
    (r"c_\theta + s_\theta", {r"\theta": theta}, sp.cos(theta) + sp.sin(theta)),
    (r"I", {}, sp.eye(3)),
    (r"\hat y", {}, sp.Matrix([0, 1, 0])),
    (r"0.866", {}, sp.Rational(866, 1000)),
    (r"x(0) + x(t)", {"x": Fn(sp.exp(a * t), t), "a": a, "t": t}, 1 + sp.exp(a * t)),
    (r"\dot x(t)", {"x": Fn(sp.exp(a * t), t), "a": a, "t": t}, a * sp.exp(a * t)),
    (r"\frac{d}{dt} (t^2 x)", {"x": x, "t": t}, 2 * t * x),
    (r"\frac{(at)^2}{2!}", {"a": a, "t": t}, a**2 * t**2 / 2),
    (r"\sqrt{x_1^2} + \|x\| + |a|", {"x": x, "a": a}, sp.sqrt(x[0] ** 2) + sp.sqrt(x.dot(x)) + sp.Abs(a)),
    (r"\sin 2t", {"t": t}, sp.sin(2 * t)),
    (r"\cos t\sin 2t", {"t": t}, sp.cos(t) * sp.sin(2 * t)),
    (r"\sin^2\frac{\theta}{2}", {r"\theta": theta}, sp.sin(theta / 2) ** 2),
    (r"2\sin\theta\,[x]", {r"\theta": theta, "x": x}, 2 * sp.sin(theta) * sym.skew(x)),
    (r"\operatorname{Rot}(\hat z, \theta)", {r"\theta": theta}, sym.rot(sp.Matrix([0, 0, 1]), theta)),
    (r"\operatorname{tr} R - 1", {"R": R}, R.trace() - 1),
    (r"\det R", {"R": R}, R.det()),
    (r"\operatorname{vee}(R - R^{\mathsf T})", {"R": R}, sym.vee(R - R.T)),
    (r"\operatorname{diag}\!\left(e^{\lambda_1 t}, \dots, e^{\lambda_n t}\right)", {r"\lambda": [a, 2 * a], "n": 2, "t": t},
     sp.diag(sp.exp(a * t), sp.exp(2 * a * t))),
    (r"\operatorname{atan2}(1, 1)", {}, sp.pi / 4),
    (r"\begin{bmatrix} 1 & a \\ 0 & 1 \end{bmatrix}", {"a": a}, sp.Matrix([[1, a], [0, 1]])),
    (r"\begin{bmatrix} x & y \end{bmatrix}", {"x": x, "y": y}, sp.Matrix.hstack(x, y)),
    (r"(1, a, 2)", {"a": a}, sp.Matrix([1, a, 2])),
    (r"\sum_{k=1}^{3} k\,a", {"a": a}, 6 * a),
    (r"e^{a}", {"a": a}, sp.exp(a)),
]


@pytest.mark.parametrize("tex, bind, expected", CASES, ids=[c[0] for c in CASES])
def test_each_piece_of_notation_reads_as_documented(tex, bind, expected):
    assert same(read(tex, bind=bind), expected)


def test_series_expand_to_the_order_asked_and_know_how_far_they_hold():
    N = sp.Matrix([[0, 1], [0, 0]])
    side = parse_equation(r"e^{At}").relations[0].sides[0]
    reading = Reading(bind={"A": N, "t": t}, series=(t, 5), dim=2)
    assert read_side(side, reading) == sp.eye(2) + N * t and reading.truncation.value == 5
    dots = parse_equation(r"\theta - \frac{\theta^3}{3!} + \frac{\theta^5}{5!} - \cdots").relations[0].sides[0]
    reading = Reading(bind={r"\theta": theta}, series=(theta, 11))
    read_side(dots, reading)
    assert reading.truncation.value == 6  # the odd series continues at theta^7
    order = parse_equation(r"s^2 + O(s^3)").relations[0].sides[0]
    reading = Reading(bind={"s": s}, series=(s, 8))
    assert read_side(order, reading) == s**2 and reading.truncation.value == 2


def test_the_sign_before_dots_must_continue_the_signs_shown():
    with pytest.raises(NotationError, match="breaks the pattern"):
        read(r"\theta - \frac{\theta^3}{3!} + \frac{\theta^5}{5!} + \cdots", bind={r"\theta": theta}, series=(theta, 9))


@pytest.mark.parametrize("tex, bind, message", [
    (r"R + 1", {"R": R}, "cannot add a 3x3 matrix and a number"),
    (r"R_{sb}", {}, r"the symbol R_\{sb\} is not bound"),
    (r"x \times R", {"x": x, "R": R}, "needs two 3-vectors"),
    (r"[R]", {"R": R}, r"\[x\] needs a 3-vector"),
    (r"e^{R}", {"R": R}, "needs series="),
    (r"\dot R", {"R": R}, r"\\dot needs time="),
    (r"\lim_{t \to 0} t", {"t": t}, "a limit cannot be read"),
    (r"\operatorname{Frob}(R)", {"R": R}, "does not define the function"),
])
def test_what_cannot_be_read_says_why(tex, bind, message):
    with pytest.raises(NotationError, match=message):
        read(tex, bind=bind)


@pytest.mark.parametrize("tex, message", [
    (r"\foo x", r"does not know the TeX command \\foo"),
    (r"(a + b", "unbalanced"),
    (r"a = b, c = d", "separate the parts of a display"),
    (r"x^23", "needs braces"),
])
def test_bad_tex_gets_a_clear_error(tex, message):
    with pytest.raises(TexError, match=message):
        parse_equation(tex)


def test_a_display_is_cut_into_relations_ranges_and_annotations():
    eq = parse_equation(r"\dot r_i = \omega_s \times r_i, \qquad i = 1, 2, 3,")
    assert [len(c.sides) for c in eq.relations] == [2] and eq.ranges == {"i": (1, 2, 3)}
    eq = parse_equation(r"R_{sb'} = \operatorname{Rot}(\hat\omega, \theta)\, R_{sb} \qquad (\hat\omega \text{ in } \{s\}).")
    assert len(eq.relations) == 1 and [eq.tex[s:e] for s, e in eq.annotations] == [r"(\hat\omega \text{ in } \{s\})"]
    eq = parse_equation(r"a = b, \quad\text{so}\quad c = d = e \;\in SO(3) .")
    assert [len(c.sides) for c in eq.relations] == [2, 3] and len(eq.annotations) == 1
    eq = parse_equation("\\begin{aligned}\na &= b, \\\\\n  &= c .\n\\end{aligned}")
    assert [len(c.sides) for c in eq.relations] == [3]


def test_symbol_names_are_canonical():
    assert parse_symbol(r"\hat x_s").key == parse_symbol(r"\hat{x}_{s}").key == r"\hat{x}_{s}"
    assert parse_symbol(r"\dot{\hat x}").key == r"\dot{\hat{x}}"
    assert parse_symbol("R_{sb'}").key == "R_{sb'}"


def pieces(tex):
    """A display, or the comma-separated symbols of a table cell (x_s, y_s, z_s), each to parse."""
    if r"\qquad" in tex or "=" in tex:
        return [tex]
    out, depth, start = [], 0, 0
    for k, char in enumerate(tex):
        depth += char in "({[" and not tex[:k].endswith("\\")
        depth -= char in ")}]" and not tex[:k].endswith("\\")
        if char == "," and depth == 0 and not tex[:k].endswith("\\"):
            out.append(tex[start:k])
            start = k + 1
    return [*out, tex[start:]]


def test_every_entry_of_the_table_is_tex_the_parser_reads():
    assert sum(entry.fragment for entry in TABLE) == 3  # spacing, an annotation, a series' tail
    for entry in TABLE:
        if not entry.fragment:
            for piece in pieces(entry.tex):
                parse_equation(piece)


def test_the_notation_page_prints_the_table_and_its_symbols_parse():
    page = (ROOT / "notation.md").read_text()
    assert "rotations_book.notation" in page and "TABLE" in page, "notation.md must print rotations_book.notation.TABLE"
    symbols = re.findall(r"^\| (\$[^|]*\$)[^|]* \|", page, flags=re.MULTILINE)
    assert len(symbols) >= 15
    for cell in symbols:
        for tex in re.findall(r"\$([^$]+)\$", cell):
            if r"\{" in tex or "SO(3)" in tex or r"\mathbb" in tex or r"\text" in tex:
                continue  # sets and the names of groups: not expressions
            for piece in pieces(tex):
                parse_equation(piece)


def test_the_book_reads_its_own_notation_with_the_callables_its_table_prints():
    from booktie.reader import VOCABULARY
    from rotations_book.notation import ROTATIONS

    assert all(entry.defines is not None for entry in ROTATIONS), "each row of the book's own notation defines it"
    defined = {(e.defines.kind, e.defines.name): e.defines.value for e in ROTATIONS}
    assert set(ROTATIONS) <= set(VOCABULARY.table)
    assert VOCABULARY.functions == {name: value for (kind, name), value in defined.items() if kind == "function"}
    assert VOCABULARY.operators == {name: value for (kind, name), value in defined.items() if kind == "operator"}
    assert VOCABULARY.bracket is defined["bracket", "[x]"] and VOCABULARY.conjugate is defined["conjugate", "^*"]

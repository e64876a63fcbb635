"""booktie's reader on its own: the notation every book shares, and a book's notation added through the registry.

These tests use no book's notation: each starts from an empty vocabulary (``blank``), whatever other
tests in the process have registered, so they hold for booktie installed alone.
"""

import pytest
import sympy as sp

from booktie import reader
from booktie.reader import Entry, Meaning, NotationError, Vocabulary, read, register

x, y = sp.Matrix(sp.symbols("x1:4")), sp.Matrix(sp.symbols("y1:4"))
t, a = sp.symbols("t a")


@pytest.fixture
def blank(monkeypatch):
    """An empty vocabulary, as in a process where no book registered its notation."""
    vocabulary = Vocabulary()
    monkeypatch.setattr(reader, "VOCABULARY", vocabulary)
    return vocabulary


@pytest.mark.parametrize("tex, bind, expected", [
    (r"x \times y", {"x": x, "y": y}, x.cross(y)),
    (r"x \cdot y", {"x": x, "y": y}, x.dot(y)),
    (r"\frac{(at)^2}{2!}", {"a": a, "t": t}, a**2 * t**2 / 2),
    (r"\sin^2 t + \cos^2 t", {"t": t}, sp.sin(t) ** 2 + sp.cos(t) ** 2),
    (r"x_2", {"x": x}, x[1]),
    (r"\begin{bmatrix} a & 0 \\ 0 & a \end{bmatrix}^{\mathsf T}", {"a": a}, sp.Matrix([[a, 0], [0, a]])),
    (r"\operatorname{tr} I", {}, 3),
])
def test_the_shared_notation_reads_without_a_book(blank, tex, bind, expected):
    assert sp.simplify(sp.sympify(read(tex, bind=bind)) - expected) == (sp.zeros(*expected.shape) if hasattr(expected, "shape") else 0)


@pytest.mark.parametrize("tex, bind, message", [
    (r"[x]", {"x": x}, r"does not define \[x\]"),
    (r"x \otimes y", {"x": x, "y": y}, r"does not define the operator \\otimes"),
    (r"\operatorname{Rot}(x, t)", {"x": x, "t": t}, "does not define the function 'Rot'"),
    (r"x^*", {"x": x}, r"does not define \^\* of a 3x1 matrix"),
    (r"\hat x", {}, r"the symbol \\hat\{x\} is not bound"),
])
def test_notation_no_book_defined_says_so(blank, tex, bind, message):
    with pytest.raises(NotationError, match=message):
        read(tex, bind=bind)


def test_a_book_registers_its_notation_and_the_reader_uses_it(blank):
    rows = (
        Entry(r"[x]", "twice x", "2 x", defines=Meaning("bracket", "[x]", lambda v: 2 * v)),
        Entry(r"x \otimes y", "the entrywise product", "x * y", defines=Meaning("operator", r"\otimes", lambda p, q: p.multiply_elementwise(q))),
        Entry(r"\operatorname{sq}(x)", "x times x", "x**2", defines=Meaning("function", "sq", lambda v: v**2)),
        Entry(r"x^*", "x backwards", "x[::-1]", defines=Meaning("conjugate", "^*", lambda v: sp.Matrix(list(v)[::-1]))),
        Entry(r"\hat u", "the first axis", "(1, 0, 0)", defines=Meaning("symbol", r"\hat u",
              lambda key, rd: sp.Matrix([1, 0, 0]) if key == r"\hat{u}" else None)),
        Entry(r"d_t", "twice t", "2 t", defines=Meaning("subscript", "d_t",
              lambda name, base, pieces, rd: 2 * reader.lookup(pieces[0], rd) if base.key == "d" else None)),
    )
    register(rows)
    register(rows)  # a second import of the book's notation changes nothing
    assert blank.table == list(rows)
    assert read(r"[x]", bind={"x": x}) == 2 * x
    assert read(r"x \otimes y", bind={"x": x, "y": y}) == x.multiply_elementwise(y)
    assert read(r"\operatorname{sq}(a)", bind={"a": a}) == a**2
    assert read(r"x^*", bind={"x": x}) == sp.Matrix([x[2], x[1], x[0]])
    assert read(r"\hat u \cdot x", bind={"x": x}) == x[0]
    assert read(r"d_t", bind={"t": t}) == 2 * t
    assert read(r"a^*", bind={"a": sp.I}) == -sp.I  # a number's ^* stays its complex conjugate


def test_a_meaning_of_an_unknown_kind_is_refused():
    with pytest.raises(ValueError, match="kind must be one of"):
        Meaning("postfix", "!", abs)


def test_a_function_of_the_book_given_the_wrong_arguments_says_so(blank):
    register([Entry(r"\operatorname{sq}(x)", "x times x", "x**2", defines=Meaning("function", "sq", lambda v: v**2))])
    with pytest.raises(NotationError, match=r"\\operatorname\{sq\} got 2 argument\(s\)"):
        read(r"\operatorname{sq}(a, a)", bind={"a": a})

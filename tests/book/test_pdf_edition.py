"""The PDF edition against the HTML edition: the same chapters and numbers, every page renders.

Reads the PDF that `make pdf` built (BOOK_PDF; default: _build/latex/, named by the LaTeX target
of _config.yml) with poppler (pdftotext, pdftoppm, pdfinfo), the LaTeX .aux beside it (the number
LaTeX gave each label), and the HTML edition (BOOK_HTML; default _build/html), from which every
expected title and number is taken: none is written here, and the documents are those of _toc.yml.
"""

import re
import subprocess
from functools import cached_property
from pathlib import Path

import bs4
import pytest

from rigidbody.plot import STILL_NOTE
from tests.support.book import CONFIG, HTML, PDF, PDF_NAME, toc_documents
from tests.support.check_cells import CHECK_CALL, CHECK_OUTPUT

POPPLER = ("/usr/bin/pdftotext", "/usr/bin/pdftoppm", "/usr/bin/pdfinfo")
# HTML words per PDF page: the page count must lie in [words / MOST, words / FEWEST]
WORDS_PER_PAGE = (FEWEST, MOST) = (200, 700)
# box titles of sphinx-proof and sphinx-exercise ("Proposition 2.1", "Exercise 4.2")
BOX = re.compile(r"\b(Axiom|Theorem|Lemma|Algorithm|Definition|Remark|Conjecture|Corollary|Criterion|Example"
                 r"|Property|Observation|Proposition|Assumption|Notation|Exercise) (\d+(?:\.\d+)*)\b")


FORMULA = "\N{HORIZONTAL ELLIPSIS}"
# What LaTeX prints where it wraps a code line too long for the page (Sphinx's \sphinxVerbatim)
WRAPPED = "\N{RIGHTWARDS ARROW WITH HOOK}"  # a formula in a title: pdftotext gives its symbols in any order


def words_of(text):
    return text.split()


class HtmlPage:
    """What the HTML edition shows on one page of the book: its title and numbers."""

    def __init__(self, document):
        self.document = document
        soup = bs4.BeautifulSoup((HTML / f"{document}.html").read_text(encoding="utf-8"), "html.parser")
        self.article = soup.select_one("article.bd-article")
        # the PDF leaves the check cells out (booktie.sphinx): their words are not the PDF's to print
        self.checks = len(self.article.select("div.cell.tag_check"))
        for hidden in self.article.select("script, style, div.cell.tag_check"):
            hidden.decompose()

    @staticmethod
    def plain(element):
        """The text of ``element``, words single-spaced, each formula a FORMULA, without numbers and permalinks."""
        element = bs4.BeautifulSoup(str(element), "html.parser")
        for extra in element.select(".section-number, .caption-number, a.headerlink"):
            extra.decompose()
        for formula in element.select(".math"):
            formula.replace_with(f" {FORMULA} ")
        return " ".join(element.get_text(" ").split())

    @staticmethod
    def number(element):
        """The number in the ``.section-number`` or ``.caption-number`` of ``element`` ("4.2"), or ''."""
        mark = element.select_one(".section-number, .caption-number")
        return re.sub(r"^\D*|\.?\s*$", "", mark.get_text()) if mark else ""

    @cached_property
    def heading(self):
        return self.article.find("h1")

    @cached_property
    def title(self):
        return self.plain(self.heading)

    @cached_property
    def chapter(self):
        return self.number(self.heading)

    @cached_property
    def sections(self):
        """{id: (number, plain title)} of the numbered headings below the title."""
        found = {}
        for heading in self.article.select("h2, h3, h4"):
            section = heading.find_parent("section")
            if self.number(heading) and section is not None and section.get("id"):
                found[section["id"]] = (self.number(heading), self.plain(heading))
        return found

    @cached_property
    def equations(self):
        """{label: number} of the numbered display equations ("eq-rodrigues": "4.10")."""
        return {math["id"].removeprefix("equation-"): math.select_one(".eqno").get_text().strip("()# \n")
                for math in self.article.select("div.math[id^='equation-']") if math.select_one(".eqno")}

    @cached_property
    def figures(self):
        """{id: (number, plain caption)} of the numbered figures."""
        return {figure["id"]: (self.number(figure), self.plain(figure.select_one(".caption-text")))
                for figure in self.article.select("figure[id]") if self.number(figure)}

    @cached_property
    def boxes(self):
        """{id: numbered title} of the proposition and exercise boxes ("prop-adjoint-skew": "Proposition 2.1")."""
        found = {}
        for box in self.article.select("div.proof[id], div.exercise[id]"):
            title = box.find("p", class_="admonition-title", recursive=False)
            match = BOX.match(" ".join(title.get_text(" ").split())) if title else None
            if match:
                found[box["id"]] = match.group(0)
        return found

    @cached_property
    def marks(self):
        """The words of each labelled display's mark (booktie.sphinx), in order."""
        return [" ".join(mark.get_text().split()) for mark in self.article.select(".booktie-mark")]

    @cached_property
    def animations(self):
        return len(self.article.select("div.animation"))

    @cached_property
    def words(self):
        return len(words_of(self.article.get_text(" ")))


@pytest.fixture(scope="module")
def html():
    """The HTML edition's pages, in the order of _toc.yml."""
    if not (HTML / "index.html").is_file():
        pytest.fail(f"no built HTML book at {HTML}: run `make book` first")
    return [HtmlPage(document) for document in toc_documents()]


@pytest.fixture(scope="module")
def pdf():
    missing = [tool for tool in POPPLER if not Path(tool).exists()]
    if missing:
        pytest.fail(f"{', '.join(missing)} missing: install Debian's poppler-utils (`make poppler`)")
    if not PDF.is_file():
        pytest.fail(f"no PDF at {PDF}: run `make pdf` (or `make book`) first, or set BOOK_PDF")
    return PDF


@pytest.fixture(scope="module")
def pages(pdf):
    """The text of each page (pdftotext -layout), in order."""
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    return text.split("\f")[:-1]


@pytest.fixture(scope="module")
def text(pages):
    """The whole text, words single-spaced, words broken at line ends joined again."""
    return " ".join(re.sub(r"(\w)-\n\s*(\w)", r"\1\2", "\n".join(pages)).split())


@pytest.fixture(scope="module")
def page_count(pdf):
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    return int(re.search(r"^Pages:\s+(\d+)", info, re.M).group(1))


@pytest.fixture(scope="module")
def latex_numbers(pdf):
    """{label: number} as LaTeX numbered them (the .aux beside the PDF): what the PDF prints.

    Labels are lower-cased, as the HTML's ids are (eq-p-and-R is #equation-eq-p-and-r there).
    """
    aux = pdf.with_suffix(".aux").read_text(encoding="utf-8")
    return {label.lower(): number for label, number in re.findall(r"^\\newlabel\{(.*?)\}\{\{(.*?)\}\{", aux, re.M)}


def phrase(words):
    """A regex for ``words`` in order, separated by any whitespace, a FORMULA standing for a few characters.

    >>> bool(re.fullmatch(phrase(["from", FORMULA, "back"]), "from  𝑅 back"))
    True
    """
    return r"\s+".join(r"\S{1,20}?" if word == FORMULA else re.escape(word) for word in words)


def test_pdf_is_named_after_the_book(pdf):
    assert pdf.name == PDF_NAME != "projectnamenotset.pdf"
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    assert re.search(rf"^Title:\s+{re.escape(CONFIG['title'])}$", info, re.M), info


def test_table_of_contents_lists_every_page_numbered_as_in_the_html(html, pages):
    toc = "\n".join(pages[:6])  # the title page, then the table of contents (it ends with page numbers)
    positions = []
    for page in html:
        number = rf"{re.escape(page.chapter)}\s+" if page.chapter else ""
        entry = re.search(rf"^\s*{number}{phrase(words_of(page.title))}[\s.]+[0-9ivxlc]+\s*$", toc, re.M)
        assert entry, f"{page.document}: no line '{page.chapter} {page.title} <page>' in the PDF's table of contents"
        positions.append(entry.start())
        for number, title in page.sections.values():
            if number.count(".") == 1 and title:
                assert re.search(rf"^\s*{re.escape(number)}\s+{phrase(words_of(title))}", toc, re.M), (
                    f"{page.document}: section {number} {title!r} not in the PDF's table of contents")
    assert positions == sorted(positions), "the PDF's table of contents is not in the order of _toc.yml"


def test_chapters_sections_equations_and_figures_carry_the_html_numbers(html, latex_numbers):
    """Every label the HTML numbers gets the same number from LaTeX (the .aux of the PDF)."""
    compared = 0
    for page in html:
        expected = {f"{page.document}::doc": page.chapter}
        expected |= {f"{page.document}:{id}": number for id, (number, _) in page.sections.items()}
        expected |= {f"equation:{page.document}:{label}": number for label, number in page.equations.items()}
        expected |= {f"{page.document}:{id}": number for id, (number, _) in page.figures.items()}
        got = {label: latex_numbers.get(label, "missing") for label in expected}
        assert got == expected, f"{page.document}: numbers in the PDF (left) differ from the HTML"
        compared += len(expected)
    assert sum(len(page.equations) for page in html) and sum(len(page.figures) for page in html), (
        "the HTML edition has no numbered equation or figure: not the book's HTML?")
    assert compared > 100


def test_equation_numbers_printed_are_those_of_the_html(html, pages):
    # an equation's number stands at the right margin, at the end of its line (pdftotext -layout);
    # a number in parentheses inside a line (code, "np.float64(2.0)") is not an equation number
    printed = {number for page in pages for number in re.findall(r"\((\d+\.\d+)\)[ \t]*$", page, re.MULTILINE)}
    expected = {number for page in html for number in page.equations.values()}
    assert expected - printed == set(), "HTML equation numbers that the PDF never prints"
    chapters = {page.chapter for page in html if page.chapter}
    unknown = {number for number in printed - expected if number.split(".")[0] in chapters}
    assert unknown == set(), "numbers (n.k) in the PDF that no HTML equation has"


def test_figure_captions_carry_the_html_numbers(html, text):
    for page in html:
        for id, (number, caption) in page.figures.items():
            opening = words_of(caption.split(FORMULA)[0])[:5]
            assert re.search(rf"Fig\. {re.escape(number)}: {phrase(opening)}", text), (
                f"{page.document}#{id}: no 'Fig. {number}: {' '.join(opening)}' in the PDF")


def test_proposition_and_exercise_boxes_carry_the_html_numbers(html, text, latex_numbers):
    expected = {title for page in html for title in page.boxes.values()}
    assert expected, "no numbered proposition or exercise box in the HTML edition"
    printed = {match.group(0) for match in BOX.finditer(text)}
    assert expected - printed == set(), "boxes of the HTML edition whose title the PDF never prints"
    # (numbers with a dot: "Exercise 13" is the table of contents' section "Exercise", page 13)
    unknown = {title for title in printed - expected if "." in title}
    assert unknown == set(), "box numbers in the PDF that the HTML edition does not have"
    for page in html:
        for id, title in page.boxes.items():  # sphinx-proof labels "<document>:<id>", sphinx-exercise "exercise:<id>"
            section = latex_numbers.get(f"{page.document}:{id}".lower()) or latex_numbers.get(f"exercise:{id}".lower())
            assert section is not None, f"{page.document}#{id}: no LaTeX label for the box {title}"
            assert section.split(".")[0] == page.chapter, (
                f"{page.document}#{id}: the box {title} stands in section {section} of the PDF, "
                f"not in chapter {page.chapter}")


def test_each_animation_is_printed_as_a_captioned_still(html, text):
    players = sum(page.animations for page in html)
    assert players, "no animation player in the HTML edition"
    assert text.count(STILL_NOTE) == players, (
        f"{players} animations in the HTML edition, {text.count(STILL_NOTE)} captioned stills in the PDF")


def test_nothing_unresolved_or_left_as_a_python_repr(pdf, text):
    for leftover in ("IPython.core.display", "<IPython", "??", "projectnamenotset"):
        assert leftover not in text, f"the PDF shows {leftover!r}"
    log = pdf.with_suffix(".log").read_text(encoding="utf-8", errors="replace")
    problems = re.findall(r"There were undefined references|Reference `[^']*' on page \d+ undefined"
                          r"|Missing character: [^\n]*|multiply defined", log)
    assert problems == [], "LaTeX log of the PDF"
    assert r"\label{None:" not in pdf.with_suffix(".tex").read_text(encoding="utf-8")


def test_the_checks_are_left_out_and_the_marks_kept(html, text, pages):
    assert sum(page.checks for page in html), "the HTML edition has no check cell to leave out"
    found = CHECK_CALL.search(text) or CHECK_OUTPUT.search(text)
    assert found is None, f"the PDF prints a check: {text[max(found.start() - 80, 0):found.end() + 80]!r}"
    marks = [mark for page in html for mark in page.marks]
    assert marks, "the HTML edition marks no display"
    # a line of its own, but for the end-of-proof box (sphinx-proof's □) of a display that ends a proof
    lines = [" ".join(line.split()).removesuffix(" \N{WHITE SQUARE}") for page in pages for line in page.splitlines()]
    missing = [mark for mark in set(marks) if lines.count(mark) < marks.count(mark)]
    assert missing == [], "marks of the HTML edition that the PDF prints fewer times, each on a line of its own"
    where = "The checks are in the HTML edition and the notebooks."
    assert text.count(where) == 1, f"the PDF's front matter must say once where the checks are: {where!r}"


def test_no_code_line_is_wrapped(pages):
    wrapped = [(number, line.strip()) for number, page in enumerate(pages, 1) for line in page.splitlines()
               if WRAPPED in line]
    assert wrapped == [], f"{len(wrapped)} code lines wrapped, e.g. {wrapped[:3]}"


def test_every_page_renders(pdf, page_count, tmp_path):
    from PIL import Image

    result = subprocess.run(["pdftoppm", "-r", "12", "-png", str(pdf), str(tmp_path / "page")],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    images = sorted(tmp_path.glob("page-*.png"))
    assert len(images) == page_count
    blank = [image.name for image in images if Image.open(image).convert("L").getextrema()[0] > 200]
    assert blank == [], "pages that render as blank paper"


def test_page_count_fits_the_length_of_the_book(html, page_count):
    words = sum(page.words for page in html)
    assert words / MOST <= page_count <= words / FEWEST, (
        f"{page_count} pages for {words} words of the HTML edition: outside {FEWEST}-{MOST} words a page")

"""Every labelled display equation is tied to its check, or declared untied with a reason; the
coverage is printed; and a record, made again from the executed chapter, ties its display and
catches a flipped sign.

That every display's TeX as the chapters show it now still ties is the build's to check: a chapter
ties each display when it runs, and booktie.sphinx ties again, from the records, every
display whose TeX changed while its code did not (so the chapter was not run again), failing the
`-W` build that `make test` runs first. Doing it again here cost about 110 s and could fail only
where the build had."""

import re

import pytest
from bs4 import BeautifulSoup

from booktie.errors import TieError
from booktie.records import from_record
from booktie.sources import display_equations
from tests.support.book import HTML
from tests.support.tied_book import CHAPTERS, ROOT, book, tied_equations

#: The share of display equations that must be tied (the rest declared untied, with a reason).
MIN_TIED = 0.85


def coverage():
    equations, records = book()
    problems, tied, untied, numeric = [], 0, 0, 0
    labels = {eq.label for eq in equations if eq.label}
    for eq in equations:
        found = records.get(eq.label, []) if eq.label else []
        if eq.label is None:
            problems.append(f"{eq.chapter}:{eq.line}: display equation without a label: {eq.tex[:60]!r}")
        elif not found:
            problems.append(f"{eq.chapter}:{eq.line}: {eq.label} is neither tied nor declared untied by any check")
        elif any(r["status"] == "untied" for r in found):
            untied += 1
            if not all(r.get("reason", "").strip() for r in found if r["status"] == "untied"):
                problems.append(f"{eq.label}: declared untied without a reason")
        else:
            tied += 1
            numeric += any(r.get("numeric_sides") for r in found)
    for label in sorted(set(records) - labels):
        problems.append(f"a check ties or unties {label!r}, which no display equation carries")
    return problems, tied, untied, len(equations), numeric


def test_every_display_equation_is_tied_or_declared_untied(capsys):
    problems, tied, untied, total, numeric = coverage()
    with capsys.disabled():
        print(f"\nequation ties: tied {tied} / untied {untied} / total {total} ({tied / max(total, 1):.0%} tied; "
              f"{numeric} of the tied have a side settled numerically in a declared domain) in {len(CHAPTERS)} chapters")
    assert total > 0, "no display equations found: the scanner or the chapters are broken"
    assert not problems, "\n".join(problems)
    assert tied / total >= MIN_TIED, f"only {tied} of {total} display equations are tied (at least {MIN_TIED:.0%} must be)"


def test_the_introduction_prints_the_counts_the_records_give():
    """intro.md's counts are {tiecount} roles, filled in by the build from the tie records."""
    source = (ROOT / "intro.md").read_text()
    assert re.search(r"\{tiecount\}`tied`", source), "intro.md must count the tied equations with {tiecount}, not by hand"
    page = " ".join(BeautifulSoup((HTML / "intro.html").read_text(), "html.parser").get_text().split())
    said = re.search(r"Of the book[’']s (\d+) numbered equations, (\d+) are checked this way\. The other (\d+)", page)
    assert said, "the built intro.html must say how many numbered equations are checked"
    _, tied, untied, total, _ = coverage()
    assert tuple(map(int, said.groups())) == (total, tied, untied), (
        f"intro.html says {said.group(0)!r}; the book has {total} labelled display equations, {tied} tied, {untied} untied")


def test_a_record_ties_again_and_catches_a_flipped_sign():
    _, tex, records = next(item for item in tied_equations() if item[0] == "eq-skew-square")
    tie = from_record(records[0])
    assert tie.check(tex) >= 2
    with pytest.raises(TieError, match=r"eq-skew-square: the displayed equation is not what the check derived"):
        tie.check(tex.replace("- I", "+ I"))


@pytest.mark.parametrize(
    "markdown, labels",
    [
        ("$$ a = b $$ (eq-one)\n", ["eq-one"]),
        ("$$\na = b\n$$\n", [None]),
        ("```{math}\n:label: eq-two\na = b\n```\n", ["eq-two"]),
        ("```{prf:proof}\n:nonumber:\n$$ c = d $$ (eq-three)\n```\n", ["eq-three"]),
        ("\\begin{equation}\nx\n\\end{equation}\n", [None]),
        ("inline $x$ only\n", []),
    ],
)
def test_the_scanner_finds_display_equations(markdown, labels):
    assert [eq.label for eq in display_equations(markdown, "t.md")] == labels

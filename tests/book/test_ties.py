"""Every labelled display equation is tied to its check, or declared untied with a reason; the
coverage is printed; and a record, made again from the executed chapter, ties its display and
catches a flipped sign.

That every display's TeX as the chapters show it now still ties is the build's to check: a chapter
ties each display when it runs, and booktie.sphinx ties again, from the records, every
display whose TeX changed while its code did not (so the chapter was not run again), failing the
`-W` build that `make test` runs first. Doing it again here cost about 110 s and could fail only
where the build had."""

import json
import re

import pytest
from bs4 import BeautifulSoup

from booktie.errors import TieError
from booktie.marks import mark_of
from booktie.records import from_record
from booktie.sources import display_equations
from tests.support.book import HTML
from tests.support.tied_book import CHAPTERS, ROOT, book, tied_equations

MUTATION_FIGURES = ROOT / "tests" / "book" / "tie_mutation_figures.json"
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


def test_every_display_equation_is_tied_or_declared_untied(summary):
    problems, tied, untied, total, numeric = coverage()
    summary(f"equation ties: tied {tied} / untied {untied} / total {total} ({tied / max(total, 1):.0%} tied; "
            f"{numeric} of the tied have a side settled numerically in a declared domain) in {len(CHAPTERS)} chapters")
    assert total > 0, "no display equations found: the scanner or the chapters are broken"
    assert not problems, "\n".join(problems)
    assert tied / total >= MIN_TIED, f"only {tied} of {total} display equations are tied (at least {MIN_TIED:.0%} must be)"


def test_the_ledger_lists_every_label_with_the_mark_its_records_give():
    """ledger.html, written by the build ({equation-ledger}): the book's counts, the mutation test's
    figures, and one row per labelled display, its number linking to it, with its records' mark."""
    page = BeautifulSoup((HTML / "ledger.html").read_text(), "html.parser")
    text = " ".join(page.get_text().split())
    said = re.search(r"The book has (\d+) labelled display equations: (\d+) are tied to their checks, and (\d+) "
                     r"are declared untied", text)
    assert said, "the built ledger.html must say how many labelled equations are tied and untied"
    _, tied, untied, total, _ = coverage()
    assert tuple(map(int, said.groups())) == (total, tied, untied), (
        f"ledger.html says {said.group(0)!r}; the book has {total} labelled display equations, {tied} tied, {untied} untied")
    figures = json.loads(MUTATION_FIGURES.read_text(encoding="utf-8"))
    assert f"its ties catch {figures['caught']} of {figures['mutants']}" in text
    equations, records = book()
    expected = {eq.label.lower(): mark_of(records[eq.label]) for eq in equations if eq.label}  # ids are lower case
    rows = {}
    for row in page.select("table.booktie-ledger tbody tr"):
        number, _, how = row.find_all("td")
        href = number.find("a")["href"]
        assert "#equation-" in href, f"the ledger's link {href!r} does not point at an equation"
        rows[href.split("#equation-", 1)[1]] = " ".join(how.get_text().split())
    assert set(rows) == set(expected), f"ledger rows {sorted(set(rows) ^ set(expected))} differ from the labels"
    wrong = {label: how for label, how in rows.items() if not how.startswith(expected[label].text)}
    assert not wrong, f"ledger rows whose mark is not their records': {wrong}"
    assert sum(how.startswith("untied") for how in rows.values()) == untied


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

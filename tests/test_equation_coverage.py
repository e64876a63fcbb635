"""Every display equation in a chapter has a label and an executable check in the same chapter."""

import pytest

from equations import CHAPTERS, checked_labels, display_equations, scan_chapter

CHAPTER_FILES = sorted(CHAPTERS.glob("*.md"))


def coverage_report():
    problems, total, checked = [], 0, 0
    for path in CHAPTER_FILES:
        equations, checks = scan_chapter(path)
        labels = {eq.label for eq in equations if eq.label}
        for eq in equations:
            total += 1
            if eq.label is None:
                problems.append(f"{eq.chapter}:{eq.line}: display equation without a label: {eq.tex[:60]!r}")
            elif eq.label not in checks:
                problems.append(f"{eq.chapter}:{eq.line}: label {eq.label} has no check_* call naming it")
            else:
                checked += 1
        for label in sorted(checks - labels):
            problems.append(f"{path.name}: check of unknown label {label!r} (no display equation has it)")
    return problems, total, checked


def test_every_display_equation_is_labelled_and_checked(capsys):
    problems, total, checked = coverage_report()
    with capsys.disabled():
        print(f"\nequation coverage: {checked}/{total} display equations checked in {len(CHAPTER_FILES)} chapters")
    assert CHAPTER_FILES, "no chapters found"
    assert total > 0, "no display equations found: the scanner or the chapters are broken"
    assert not problems, "\n".join(problems)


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
def test_scanner_finds_display_equations(markdown, labels):
    assert [eq.label for eq in display_equations(markdown, "t.md")] == labels


def test_scanner_finds_checks_by_string_label():
    source = 'check_equation("eq-a", x, y)\nrb.check_numeric("eq-b", 1, 1)\ncheck_property(label, True, "x")\n'
    assert checked_labels(source) == {"eq-a", "eq-b"}

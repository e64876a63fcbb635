"""Mutation testing of the book: every single-edit typo in a tied equation is caught, and every
rewrite that keeps the meaning still ties.

For each tied equation, every mutant of booktie.mutate is tried against the equation's tie
records (the chapter is not run again): a fast numeric screen at two random points first, and the
full symbolic tie only for what the screen lets through. A mutant is caught when some record's tie
fails or the TeX cannot be read. What survives must be an equivalent mutant explained in
tests/book/tie_mutation_allowlist.toml. The rewrites must pass the full symbolic tie.

The figures go into tests/book/tie_mutation_figures.json, which the book's ledger page prints
(booktie_mutation_figures in _config.yml): when they differ from what the test measured, the test
writes the file anew and fails, so that the book never prints stale figures.
"""

import json
import os
import tomllib
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from functools import cache
from pathlib import Path

import pytest

from booktie.errors import TieError
from booktie.mutate import mutants, rewrites
from booktie.records import from_record
from tests.support.tied_book import tied_equations

ALLOWLIST = Path(__file__).with_name("tie_mutation_allowlist.toml")
FIGURES = Path(__file__).with_name("tie_mutation_figures.json")
#: The share of mutants that must be caught.
MIN_CAUGHT = 0.95


def try_equation(job):
    """(label, [(mutant id, kind, outcome)], [(rewrite id, error or None)]) for one tied equation."""
    label, tex, records = job
    ties = [from_record(r) for r in records]
    outcomes = []
    for mutant in mutants(tex):
        outcome = "survived"
        for tie in ties:
            try:
                if tie.differs(mutant.tex):
                    outcome = "caught"
                    break
                tie.check(mutant.tex)
            except TieError:
                outcome = "caught"
                break
        outcomes.append((mutant.id, mutant.kind, outcome))
    rewritten = []
    for rewrite in rewrites(tex):
        error = None
        for tie in ties:
            try:
                tie.check(rewrite.tex)
            except TieError as exc:
                error = str(exc)
                break
        rewritten.append((rewrite.id, rewrite.tex, error))
    return label, outcomes, rewritten


@cache
def results():
    jobs = tied_equations()
    assert jobs, "no tied equations: run `make book` first"
    with ProcessPoolExecutor(max_workers=min(2, os.cpu_count() or 1)) as pool:
        return list(pool.map(try_equation, jobs))


def allowlist():
    entries = tomllib.loads(ALLOWLIST.read_text())["survivor"] if ALLOWLIST.exists() else []
    for entry in entries:
        assert entry.get("reason", "").strip(), f"allow-list entry without a reason: {entry}"
    return {(e["label"], e["mutant"]): e["reason"] for e in entries}


def test_every_mutant_of_a_tied_equation_is_caught(summary):
    survivors, kinds, caught, total = [], Counter(), Counter(), 0
    for label, outcomes, _ in results():
        for mutant_id, kind, outcome in outcomes:
            total += 1
            kinds[kind] += 1
            if outcome == "caught":
                caught[kind] += 1
            else:
                survivors.append((label, mutant_id))
    allowed = allowlist()
    unexplained = [s for s in survivors if s not in allowed]
    stale = [key for key in allowed if key not in survivors]
    by_kind = ", ".join(f"{k} {caught[k]}/{kinds[k]}" for k in sorted(kinds))
    summary(f"mutation test of the book: caught {sum(caught.values())} / mutants {total} ({by_kind}); "
            f"{len(survivors)} survived, {len(survivors) - len(unexplained)} of them allow-listed as equivalent")
    for label, mutant_id in survivors:
        summary(f"  survived: {label}: {mutant_id}" + (f"  [allowed: {allowed[label, mutant_id]}]"
                                                      if (label, mutant_id) in allowed else ""))
    assert total > 0
    assert not unexplained, "mutants that no tie catches (fix the tie, or explain an equivalent mutant in " \
        f"{ALLOWLIST.name}):\n" + "\n".join(f"{label}: {m}" for label, m in unexplained)
    assert not stale, f"{ALLOWLIST.name} explains mutants that are no longer generated or now caught:\n" + \
        "\n".join(f"{label}: {m}" for label, m in stale)
    assert sum(caught.values()) / total >= MIN_CAUGHT
    figures = {"mutants": total, "caught": sum(caught.values()), "allow_listed": len(survivors) - len(unexplained),
               "by_kind": {k: {"caught": caught[k], "mutants": kinds[k]} for k in sorted(kinds)}}
    printed = json.loads(FIGURES.read_text(encoding="utf-8")) if FIGURES.exists() else None
    if printed != figures:
        FIGURES.write_text(json.dumps(figures, indent=1) + "\n", encoding="utf-8")
    assert printed == figures, (f"the ledger printed the mutation figures {printed}, the test measured {figures}: "
                                f"{FIGURES.name} is written anew; commit it and build the book again")


def test_rewrites_that_keep_the_meaning_still_tie(summary):
    failures, count = [], 0
    for label, _, rewritten in results():
        for rewrite_id, tex, error in rewritten:
            count += 1
            if error is not None:
                failures.append(f"{label}: {rewrite_id}\n  {tex}\n  {error}")
    summary(f"meaning-keeping rewrites: {count - len(failures)} / {count} still tie")
    assert count > 0
    assert not failures, "rewrites that keep the meaning but fail the tie (a tie must compare meaning):\n" + "\n\n".join(failures)


@pytest.mark.parametrize("tex, kinds", [
    (r"[\hat\omega]^2 = \hat\omega\hat\omega^{\mathsf T} - I", {"sign", "coefficient", "transpose"}),
    (r"R_{ba} = R_{ab}^{-1} = R_{ab}^{\mathsf T}", {"index", "inverse", "transpose", "sign", "coefficient"}),
    (r"c_\theta + \sin\theta", {"function", "sign"}),
])
def test_the_generator_makes_each_kind_of_mutant(tex, kinds):
    assert {m.kind for m in mutants(tex)} >= kinds


def test_the_rewrites_keep_the_text_readable():
    kinds = {r.kind for r in rewrites(r"x = 2\sin\theta + \cos\theta")}
    assert kinds == {"sides swapped", "terms reordered", "scalar moved", "spacing added"}

"""How a display equation is checked, in the few words of the mark printed beside it and of the ledger.

A display's records (:mod:`booktie.records`) say how its checks hold it: tied (the displayed TeX read
and compared with what the check derived: symbolically, in exact arithmetic at random rational points,
at probe points in a declared domain, or to the decimals shown), or untied with a reason and the check
that stands in for the tie.
"""

from dataclasses import dataclass

from .tie import DOMAIN_PROBES, EXACT_POINTS


@dataclass(frozen=True)
class Mark:
    """``status``: "tied" or "untied"; ``text``: the words beside the equation; ``reason``: why untied."""

    status: str
    text: str
    reason: str = ""


def mark_of(records):
    """The mark of a display from its records (at least one).

    >>> mark_of([{"status": "tied", "numeric_sides": 0, "decimals": None}]).text
    'checked: symbolic'
    >>> mark_of([{"status": "tied", "numeric_sides": 1, "decimals": None}]).text
    'checked: symbolic, 1 side at 16 points of its domain'
    >>> mark_of([{"status": "tied", "numeric_sides": 0, "exact_sides": 2, "decimals": None}]).text
    'checked: exactly at 3 random rational points'
    >>> mark_of([{"status": "tied", "numeric_sides": 0, "decimals": 3}]).text
    'checked: to the 3 decimals shown'
    >>> m = mark_of([{"status": "untied", "reason": "an inequality", "checked": "numerically, atol 1e-12"}])
    >>> m.text, m.reason
    ('untied: checked numerically, atol 1e-12', 'an inequality')
    """
    if not records:
        raise ValueError("mark_of needs the records of a display: it has none")
    untied = [r for r in records if r["status"] == "untied"]
    if untied:
        checked = next((r["checked"] for r in untied if r.get("checked")), None)
        return Mark("untied", f"untied: checked {checked}" if checked else "untied", untied[0]["reason"])
    decimals = {r["decimals"] for r in records if r.get("decimals") is not None}
    if decimals:
        return Mark("tied", f"checked: to the {min(decimals)} decimals shown")
    exact = any(r.get("exact_sides") for r in records)
    how = f"checked: exactly at {EXACT_POINTS} random rational points" if exact else "checked: symbolic"
    numeric = max(r.get("numeric_sides") or 0 for r in records)
    if numeric:
        sides = "1 side" if numeric == 1 else f"{numeric} sides"
        return Mark("tied", f"{how}, {sides} at {DOMAIN_PROBES} points of its domain")
    return Mark("tied", how)

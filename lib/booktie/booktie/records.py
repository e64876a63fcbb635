"""A tie as data: the record a chapter's check leaves in its notebook's outputs, and the Tie it describes.

The book build and the tests read these records to tie the displayed TeX again without running the
chapter (:mod:`booktie.sphinx`, the mutation test).
"""

import json

import sympy as sp

from .reader import Fn
from .renderer import MIME
from .tie import Tie


def encode(value):
    """A binding or derived value as JSON (sympy objects by srepr)."""
    if isinstance(value, Fn):
        return {"fn": sp.srepr(value.expr), "var": sp.srepr(value.var)}
    if isinstance(value, range):
        return {"range": [value.start, value.stop, value.step]}
    if isinstance(value, (list, tuple)):
        return {"list": [encode(v) for v in value]}
    return {"sympy": sp.srepr(sp.sympify(value))}


def decode(data):
    """The value :func:`encode` wrote (the book's own records: trusted input)."""
    if "fn" in data:
        return Fn(_eval_srepr(data["fn"]), _eval_srepr(data["var"]))
    if "range" in data:
        return range(*data["range"])
    if "list" in data:
        return [decode(v) for v in data["list"]]
    return _eval_srepr(data["sympy"])


def _eval_srepr(text):
    namespace = {name: getattr(sp, name) for name in dir(sp) if not name.startswith("_")}
    namespace.update(Dummy=sp.Dummy, Function=sp.Function, MutableDenseMatrix=sp.MutableDenseMatrix,
                     ImmutableDenseMatrix=sp.ImmutableDenseMatrix)
    return eval(text, {"__builtins__": {}}, namespace)


def record(tie_, tex):
    """The JSON record of a tie that held for ``tex`` (None: the TeX was not available)."""
    return {
        "label": tie_.label, "status": "tied", "tex": tex,
        "derived": [encode(d) for d in tie_.derived],
        "bind": {k: encode(v) for k, v in tie_.bind.items()},
        "unit": [encode(w) for w in tie_.unit], "trig": [encode(a) for a in tie_.trig],
        "time": encode(tie_.time) if tie_.time is not None else None,
        "series": [encode(tie_.series[0]), tie_.series[1]] if tie_.series else None,
        "derived_series": tie_.derived_series, "dim": tie_.dim, "decimals": tie_.decimals,
        "domain": [[encode(k), encode(lo), encode(hi)] for k, (lo, hi) in tie_.domain.items()],
        "numeric_sides": tie_.numeric_sides, "exact_sides": tie_.exact_sides,
    }


def untied_record(label, reason, checked=None):
    """The record of a display declared untied: why, and how its check checks it instead
    (``checked``: "symbolically", "numerically, atol 1e-12", "as a property"; None: no check)."""
    data = {"label": label, "status": "untied", "reason": reason}
    if checked:
        data["checked"] = checked
    return data


def from_record(data):
    """The Tie a record describes (for ``status == "tied"``)."""
    return Tie(
        label=data["label"], derived=[decode(d) for d in data["derived"]],
        bind={k: decode(v) for k, v in data["bind"].items()},
        unit=[decode(w) for w in data["unit"]], trig=[decode(a) for a in data["trig"]],
        time=decode(data["time"]) if data["time"] is not None else None,
        series=(decode(data["series"][0]), data["series"][1]) if data["series"] else None,
        derived_series=data["derived_series"], dim=data["dim"], decimals=data["decimals"],
        domain={decode(k): (decode(lo), decode(hi)) for k, lo, hi in data.get("domain", [])},
    )


def records_by_cell(notebook):
    """(index of the cell in ``notebook.cells``, record) for every tie record in its outputs, in order."""
    found = []
    for index, cell in enumerate(notebook.cells):
        for output in cell.get("outputs", []):
            data = output.get("data", {}) if output.get("output_type") in ("display_data", "execute_result") else {}
            if MIME in data:
                found.append((index, data[MIME] if isinstance(data[MIME], dict) else json.loads(data[MIME])))
    return found


def records_in(notebook):
    """The tie records in an executed notebook's outputs, in order."""
    return [data for _, data in records_by_cell(notebook)]


def publish(data, summary):
    """Show ``summary`` and put the record in the cell's output (plain print outside a kernel)."""
    try:
        from IPython import get_ipython
        from IPython.display import publish_display_data
    except ImportError:
        get_ipython = None
    if get_ipython is not None and get_ipython() is not None:
        publish_display_data({"text/plain": summary, MIME: data})
    else:
        print(summary)


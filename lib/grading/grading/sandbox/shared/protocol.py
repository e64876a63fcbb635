"""Every message that crosses the sandbox's boundary, and the constants both sides must agree on.

The grader talks to a fork server over an AF_UNIX SOCK_SEQPACKET socket (the server's stdin);
each message is one small JSON object. No message carries a byte of a submission: a job's data
travels in file descriptors (memfds) passed with the job and read only by the child forked for it,
so the server's memory, which every later child inherits, never holds any of it.

Control messages::

    server -> grader, once   {"ready": true, "confinement": ["...", ...]}
                             {"ready": false, "error": "the step that failed and why"}
    grader -> server, a job  {"wall_seconds": 13.0}  with the fds [request, reply]
    server -> grader         {"started": PID}, then {"exit": CODE, "timed_out": false}

The server is started as ``python -I -S -c BOOT CONFIG`` (:data:`BOOT`). The request (its fd holds
one JSON line; an ``inspect`` request is followed by the notebook's bytes)::

    {"job": "inspect", "targets": [NAME, ...], "schemas": {MINOR: SCHEMA}, "limits": LIMITS}
    {"job": "run", "cells": [SOURCE, ...], "target": NAME, "kind": "function" | "value" | "expression" | "choices",
     "cases": [[ARG, ...], ...], "symbols": [NAME, ...], "limits": LIMITS,
     "references": {NAME: [[SOURCE, FILENAME, LINE], ...]}}   the master's code of each function to stand in for
    LIMITS = {"cpu_seconds": 5, "memory_bytes": 2147483648}

The reply (the child writes one JSON document to its reply fd)::

    inspect  {"error": "why the notebook cannot be read"}   or
             {"exercise": ID or null, "notes": [...], "cells": [SOURCE, ...], "problems": [...],
              "defined": [NAME, ...], "needs": {NAME: [NAME, ...]}, "names": [NAME, ...], "name_count": N,
              "unusual": [NAME, ...]}
    run      {"problems": [...], "missing": BOOL, "replaced": [NAME, ...], "results": [{"value": NUMBERS | TEXT}
              | {"error": TEXT} | {"invalid": TEXT}, one per case]}

An expression's value is the numbers it takes at a case's point (SymPy runs in the child, never in
the grader); a conceptual question's value is its string of letters; "replaced" names the earlier
questions' functions that the master's ``references`` stood in for; "needs" names, for each defined
target, the other targets that its code reads (by scope: :func:`grading.sandbox.shared.extract.free_names`).
    either   {"confine_error": "..."} with exit code CONFINE_FAILED: the child ran nothing

The grader trusts none of it: :func:`check_run_reply` and :func:`check_inspect_reply` check shapes
and cut every string; an inspect reply comes from a child that ran no submitted code, a run reply
can only claim answers the submission could have returned anyway.

>>> check_run_reply({"problems": ["x" * 5000], "missing": False, "results": [{"value": 1.0}]}, 1)["problems"][0][-3:]
'...'
>>> check_run_reply({"results": [{"value": 1.0}]}, 2) is None
True
"""

import json

from .text import (
    ANSWER_CHARS,
    EXERCISE_CHARS,
    NAME_CHARS,
    SHOWN_DEFINED,
    SHOWN_LOOKALIKES,
    SHOWN_NAMES,
    SHOWN_PROBLEMS,
    SHOWN_REPLACED,
    TEXT_CHARS,
    clip,
)

#: The ``-c`` program that starts a fork server (:mod:`grading.sandbox.inside.server`); the config is argv[1].
BOOT = ("import json, sys; config = json.loads(sys.argv[1]); sys.path[:0] = config['path']; "
        "from grading.sandbox.inside.server import main; main(config)")

#: The exit code of a child that could not confine itself (EX_OSERR): it ran no submitted code.
CONFINE_FAILED = 71

#: The most a reply may hold; a longer one is not read.
REPLY_BYTES = 4 * 1024 * 1024

#: The notebook's code that is graded: cells are taken in order while their sizes (plus
#: CELL_OVERHEAD each) add up to at most this; later cells are skipped with a note. Parsing costs
#: about 1 KB of memory and 4 us per syntax node, so this bounds every child's parse.
MAX_CODE_BYTES = 256 * 1024
CELL_OVERHEAD = 64

#: The largest control message (they are a few dozen bytes).
MESSAGE_BYTES = 4096


def encode(message):
    """A control message as bytes.

    >>> encode({"started": 7})
    b'{"started": 7}'
    """
    data = json.dumps(message).encode()
    if len(data) > MESSAGE_BYTES:
        raise ValueError(f"control message of {len(data)} bytes")
    return data


def decode(data):
    """A control message from bytes; ValueError unless it is a small JSON object."""
    if not data or len(data) > MESSAGE_BYTES:
        raise ValueError("no control message" if not data else "control message too long")
    message = json.loads(data)
    if not isinstance(message, dict):
        raise ValueError("control message is not an object")
    return message


def request_bytes(request, data=b""):
    """A request as written to its fd: one JSON line, then ``data`` (an inspect job's notebook)."""
    return json.dumps(request).encode() + b"\n" + data


def split_request(raw):
    """(request dict, data bytes) from what :func:`request_bytes` wrote."""
    head, _, data = raw.partition(b"\n")
    return json.loads(head), data


def _strings(value, count, limit):
    return [clip(v, limit) for v in value[:count]] if isinstance(value, list) else []


def check_run_reply(reply, n_cases):
    """A run reply with its strings cut, or None if its shape is wrong (then the run failed)."""
    if not isinstance(reply, dict) or not isinstance(reply.get("results"), list):
        return None
    missing = reply.get("missing") is True
    results = reply["results"]
    if not missing and (len(results) != n_cases or not all(isinstance(r, dict) for r in results)):
        return None
    cut = []
    for r in results if not missing else []:
        if "error" in r or "invalid" in r:
            key = "error" if "error" in r else "invalid"
            cut.append({key: clip(r[key])})
        else:
            value = r.get("value")
            cut.append({"value": clip(value, ANSWER_CHARS) if isinstance(value, str) else value})
    return {"problems": _strings(reply.get("problems"), 2 * SHOWN_PROBLEMS, TEXT_CHARS), "missing": missing,
            "results": cut, "replaced": _strings(reply.get("replaced"), SHOWN_REPLACED, NAME_CHARS)}


def check_inspect_reply(reply):
    """An inspect reply with its strings cut, or None if its shape is wrong."""
    if not isinstance(reply, dict):
        return None
    if "error" in reply:
        return {"error": clip(reply["error"])}
    cells = reply.get("cells")
    if not isinstance(cells, list) or not all(isinstance(c, str) for c in cells):
        return None
    if sum(len(c) + CELL_OVERHEAD for c in cells) > 4 * MAX_CODE_BYTES:  # characters: at most the bytes
        return None
    exercise = reply.get("exercise")
    count = reply.get("name_count")
    defined = reply.get("defined") if isinstance(reply.get("defined"), list) else []
    defined = [d for d in defined if isinstance(d, str)][:SHOWN_DEFINED]
    needs = reply.get("needs") if isinstance(reply.get("needs"), dict) else {}
    return {"exercise": clip(exercise, EXERCISE_CHARS) if isinstance(exercise, str) else None,
            "notes": _strings(reply.get("notes"), SHOWN_PROBLEMS, TEXT_CHARS),
            "cells": cells,
            "problems": _strings(reply.get("problems"), SHOWN_PROBLEMS + 1, TEXT_CHARS),
            "defined": defined,
            "needs": {d: [n for n in needs[d] if isinstance(n, str)][:SHOWN_DEFINED] for d in defined
                      if isinstance(needs.get(d), list)},
            "names": _strings(reply.get("names"), SHOWN_NAMES, NAME_CHARS + 3),
            "name_count": count if isinstance(count, int) and count >= 0 else 0,
            "unusual": _strings(reply.get("unusual"), SHOWN_LOOKALIKES, NAME_CHARS + 3)}

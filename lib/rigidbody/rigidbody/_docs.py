"""The paragraphs that many docstrings share, written once (as scipy's ``doccer``).

A docstring names a fragment with ``%(name)s`` at the start of a line; :func:`fill` puts the
fragment there, indented as that line. ``%(paths)s`` says which path a call takes, for the
function it is filled into.
"""

import re

FRAGMENTS = {
    "paths": "One item takes the one-item path, ``formulas.{name}`` (Python floats, the formula as the "
             "chapter writes it: :mod:`rigidbody.formulas`); a batch the same formula vectorised, "
             "``_batch.{name}``.",
    "param_rotation": "R : array_like, shape (3, 3) or (..., 3, 3)\n"
                      "    A rotation (within 1e-6 of :math:`SO(3)`), or a batch of them.",
    "param_rotations": "R1, R2 : array_like, shape (3, 3) or (..., 3, 3)\n"
                       "    Rotations (within 1e-6 of :math:`SO(3)`), or batches of them whose batch shapes broadcast.",
    "param_phi": "phi : array_like, shape (3,) or (..., 3)\n"
                 "    Exponential coordinates :math:`\\phi = \\hat\\omega\\theta`, or a batch of them.",
    "param_angles": "angles : array_like, shape (3,) or (..., 3)\n"
                    "    :math:`(\\alpha, \\beta, \\gamma)` in radians, or a batch of them.",
    "param_quaternion": "q : array_like, shape (4,) or (..., 4)\n"
                        "    :math:`(q_0, q_1, q_2, q_3)`, scalar first, or a batch of them.",
    "param_step": "R : array_like, shape (3, 3) or (..., 3, 3)\n"
                  "    The orientation at the start of the step.\n"
                  "dt : float\n"
                  "    The step, in the time unit of the rates.\n"
                  "frame : {\"body\", \"space\"}\n"
                  "    The frame the rates are written in: the body frame (as a gyroscope gives them) or the fixed frame.",
    "returns_matrix": "ndarray, shape (3, 3) or (..., 3, 3)",
    "returns_vector": "ndarray, shape (3,) or (..., 3)",
    "raises_vector": "If {items} is not real, not of shape (..., 3), or has a NaN or infinite entry.",
    "raises_rotation": "If ``R`` is not a finite real (..., 3, 3) array, or is not a rotation within 1e-6 (the\n"
                       "message names the worst matrix of a batch).",
    "raises_phi": "If ``phi`` is not real, not of shape (..., 3), has a NaN or infinite entry, or its norm\n"
                  "overflows float64.",
}


def fill(doc, name):
    r"""``doc`` with each ``%(fragment)s`` replaced by its fragment, its later lines indented as the first.

    ``%(raises_vector:w,phi)s`` names the items ``w`` and ``phi`` in the fragment.

    >>> print(fill("Notes\n-----\n    %(paths)s", "skew").splitlines()[2][:56])
        One item takes the one-item path, ``formulas.skew``
    """
    def fragment(match):
        indent, key, items = match.group(1), match.group(2), match.group(3) or ""
        text = FRAGMENTS[key].format(name=name, items=" or ".join(f"``{item}``" for item in items.split(",") if item))
        return indent + text.replace("\n", "\n" + indent)
    return re.sub(r"^( *)%\((\w+)(?::([\w,]+))?\)s", fragment, doc, flags=re.M)

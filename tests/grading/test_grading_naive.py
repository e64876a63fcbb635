"""Naive answers, each written as a student would, and the case of the spec that is there to catch it.

Every naive answer here is one a student could well hand in, and it fails the case named beside it
(with the mistake named there when the grader knows it). Then end to end: the grader gives one mistake one question's points (no cascade), names the
mistakes in hidden cases without showing their expected values, and never evaluates a
submission's expression in its own process.
"""

import json
import re
import textwrap

import nbformat
import numpy as np
import pytest

from grading.grader import grade_notebook
from grading.paths import master_path
from grading.reference import expected_answers, expected_mistakes
from grading.sandbox.shared.arguments import as_argument
from grading.selfcheck import verdict_of
from grading.spec import load_spec

NAIVE_LOG3 = """
def log3(R):
    v = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = np.linalg.norm(v), 0.5 * (np.trace(R) - 1)
    if s < 1e-12:  # the half turn, handled only where the skew part vanishes
        if c > 0:
            return np.zeros(3)
        S = 0.5 * (R + np.eye(3))
        j = int(np.argmax(np.diag(S)))
        return np.pi * S[:, j] / np.linalg.norm(S[:, j])
    return np.arctan2(s, c) * v / s
"""

VEE = "def vee(W):\n    return np.array([{}])"
SERIES = """
def expm_series(A, n_terms):
    term, total = np.eye(len(A)), np.eye(len(A))
    for k in range(1, n_terms {}):
        term = term @ A / k
        total = total + term
    return total
"""

EXP_STEP = """
def exp_step(R, omega_b, h):
    turn = np.asarray(omega_b, dtype=float) * h
    theta = np.linalg.norm(turn)
    a1, a2, a3 = turn / theta
    K = np.array([[0.0, -a3, a2], [a3, 0.0, -a1], [-a2, a1, 0.0]])
    return {}
"""
ROTATION = "(np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K))"
EXP_LOG = """
def exp3(w):
    theta = np.linalg.norm(w)
    if theta == 0:
        return np.eye(3)
    x, y, z = np.asarray(w) / theta
    W = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + np.sin(theta) * W + (1 - np.cos(theta)) * W @ W


def log3(R):
    v = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = np.linalg.norm(v), 0.5 * (np.trace(R) - 1)
    return np.arctan2(s, c) * v / s if s > 0 else np.zeros(3)
"""

#: (exercise, question, what the student wrote, the case that catches it, the mistake named there or None)
NAIVE = [
    ("ex05-integrating-angular-velocity", "q1", EXP_STEP.format(ROTATION + " @ np.asarray(R)"),
     "about the body's x-axis from Rot(z, 0.3)", "the turn on the left of R"),
    ("ex05-integrating-angular-velocity", "q2", EXP_STEP.format("np.asarray(R) @ " + ROTATION) + """
def integrate_gyro(R0, samples, h):
    out = [np.asarray(R0, dtype=float)]
    for w in samples[:-1]:
        out.append(exp_step(out[-1], w, h))
    return np.array(out)
""", "the worked example's motion, 11 samples at h = 0.1", "each step fed the sample at its start"),
    ("ex05-integrating-angular-velocity", "q4", """
def nearest_rotation(M):
    Q, T = np.linalg.qr(M)
    return Q * np.sign(np.diagonal(T, axis1=-2, axis2=-1))[..., None, :]
""", "an Euler step from a rotation", "Gram-Schmidt on the columns"),
    ("ex05-integrating-angular-velocity", "q4", """
def nearest_rotation(M):
    if np.linalg.det(M) <= 0:
        raise ValueError("not a rotation")
    U, _, Vt = np.linalg.svd(M)
    return U @ Vt
""", "a stack of three drifted matrices", None),
    ("ex05-integrating-angular-velocity", "q5", """
def convergence_order(steps, errors):
    return (np.log(errors[-1]) - np.log(errors[0])) / (np.log(steps[-1]) - np.log(steps[0]))
""", "a fourth-order method, measured", "the slope between the first and last points"),
    ("ex04-exponential-coordinates", "q3", NAIVE_LOG3, "a product near a half turn, pi - 1e-10", None),
    ("ex04-exponential-coordinates", "q2", "def rotation_angle(R):\n    return np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))",
     "theta = 1e-9", None),
    ("ex04-exponential-coordinates", "q1", """
def rodrigues(axis, theta):
    x, y, z = axis
    W = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + np.sin(theta) * W + (1 - np.cos(theta)) * W @ W
""", "an axis (1, 1, 1), not unit", "Rodrigues' formula with the axis not normalised"),
    ("ex04-exponential-coordinates", "q1", """
def rodrigues(axis, theta):
    x, y, z = axis / np.linalg.norm(axis)
    W = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + np.sin(theta) * W + (1 - np.cos(theta)) * W @ W
""", "the zero axis: no direction", None),
    ("ex04-exponential-coordinates", "q1", """
def rodrigues(axis, theta):
    x, y, z = axis / np.linalg.norm(axis)
    W = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) - np.sin(theta) * W + (1 - np.cos(theta)) * W @ W
""", "an axis of length 5", "the transpose of the answer"),
    ("ex04-exponential-coordinates", "q6", """
def canonical_coordinates(w):
    theta = np.linalg.norm(w, axis=-1, keepdims=True)
    return np.divide(w, theta, out=np.zeros_like(w), where=theta > 0) * np.mod(theta, 2 * np.pi)
""", "theta = 4 about z", "the angle wrapped to [0, 2 pi) but the axis not flipped"),
    ("ex04-exponential-coordinates", "q6", """
def canonical_coordinates(w):
    theta = np.linalg.norm(w)
    wrapped = np.mod(theta, 2 * np.pi)
    return -w / theta * (2 * np.pi - wrapped) if wrapped > np.pi else w / theta * wrapped
""", "a batch: theta = 1, 7 and 4 about x", None),
    ("ex02-angular-velocity", "q2", VEE.format("-W[1, 2], W[0, 2], -W[0, 1]"), "[(1, -2, 0.5)] plus a symmetric error",
     "w read from the upper triangle of W only"),
    ("ex02-angular-velocity", "q2", VEE.format("W[2, 1], W[0, 2], W[1, 0]"), "a matrix far from skew", None),
    ("ex02-angular-velocity", "q4", "def body_angular_velocity(R, Rdot):\n    W = Rdot @ R.T\n    return np.array([W[2, 1], W[0, 2], W[1, 0]])",
     "R = Rot(z, 90 deg)", "omega_s, not omega_b"),
    ("ex02-angular-velocity", "q7", """
def angular_velocities(R, Rdot):
    Rt = np.swapaxes(R, -1, -2)
    def v(W):
        return 0.5 * np.stack([W[..., 2, 1] - W[..., 1, 2], W[..., 0, 2] - W[..., 2, 0], W[..., 1, 0] - W[..., 0, 1]], -1)
    return np.stack([v(Rdot @ Rt), v(Rt @ Rdot)], -2)
""", "Rdot = R: not the derivative of a motion", None),
    ("ex02-angular-velocity", "q7", """
def angular_velocities(R, Rdot):
    def v(W):
        return 0.5 * np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]])
    return np.array([v(Rdot @ R.T), v(R.T @ Rdot)])
""", "a log of three samples", None),
    ("ex03-matrix-exponential", "q1", SERIES.format("+ 1"), "a 2x2, one term: I", "one term too many"),
    ("ex03-matrix-exponential", "q1", SERIES.format(""), "zero terms", None),
    ("ex03-matrix-exponential", "q5", "def expm(A):" + textwrap.indent(SERIES.format(""), "    ") + "    return expm_series(A, 30)",
     "[z] times 40: a rotation by 40 rad", "thirty terms of the series"),
    ("ex03-matrix-exponential", "q2", """
def ode_solution(A, x0, t):
    M, term, total = A * t, np.eye(len(A)), np.eye(len(A))
    for k in range(1, 30):
        term = term @ M / k
        total = total + term
    return total @ x0
""", "the oscillator at four times", None),
    ("ex01-rigid-bodies", "q1", "def so3_defects(R):\n    return np.array([np.max(np.abs(R.T @ R - np.eye(3))), np.linalg.det(R)])",
     "a stack: a rotation and twice a rotation", None),
    ("ex01-rigid-bodies", "q3", "def rotate_frame(R, rot, frame):\n    return R @ rot if frame == 's' else rot @ R",
     "axis read in {s}", "{s} and {b} swapped"),
    ("ex01-rigid-bodies", "q5", """
def frame_from_points(p, q, r):
    x = (q - p) / np.linalg.norm(q - p)
    y = (r - p) / np.linalg.norm(r - p)
    return np.column_stack([x, y, np.cross(x, y)])
""", "a general frame, r not perpendicular", "y taken along r - p"),
    ("ex01-rigid-bodies", "q5", """
def frame_from_points(p, q, r):
    x = (q - p) / np.linalg.norm(q - p)
    z = np.cross(q - p, r - p)
    z = z / np.linalg.norm(z)
    return np.array([x, np.cross(z, x), z])
""", "a general frame, r not perpendicular", "the transpose of the answer"),
    ("ex06-composition-small-angles", "q1", """
def left_jacobian(phi):
    theta = np.linalg.norm(phi)
    x, y, z = phi
    W = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + (1 - np.cos(theta)) / theta**2 * W + (theta - np.sin(theta)) / theta**3 * W @ W
""", "a tiny phi, |phi| = 3e-9", None),
    ("ex06-composition-small-angles", "q2", """
def left_jacobian_inverse(phi):
    theta = np.linalg.norm(phi)
    x, y, z = phi
    W = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    c = 1 / theta**2 - (1 + np.cos(theta)) / (2 * theta * np.sin(theta))
    return np.eye(3) - 0.5 * W + c * W @ W
""", "|phi| = 2 pi: J_l is singular", None),
    ("ex06-composition-small-angles", "q3", "def rotation_distance(R1, R2):\n    return np.arccos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1))",
     "R and R Rot(a, 1e-9)", None),
    ("ex06-composition-small-angles", "q3", "def rotation_distance(R1, R2):\n    return np.arccos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1))",
     "I and a product near a half turn, pi - 1e-10", None),
    ("ex06-composition-small-angles", "q3", "def rotation_distance(R1, R2):\n    return np.linalg.norm(R2 - R1)",
     "I and Rot(z, 2.5)", "the Frobenius norm of R_2 - R_1"),
    ("ex06-composition-small-angles", "q4", EXP_LOG + """
def slerp(R1, R2, s):
    w = log3(R2 @ R1.T)
    return np.array([R1 @ exp3(f * w) for f in s])
""", "general R_1 to R_2 at s = 0.25, 0.75", "the difference R_2 R_1^T (written in {s}) applied on the right"),
    ("ex06-composition-small-angles", "q4", """
def slerp(R1, R2, s):
    out = []
    for f in s:
        U, _, Vt = np.linalg.svd((1 - f) * R1 + f * R2)
        out.append(U @ Vt)
    return np.array(out)
""", "general R_1 to R_2 at s = 0.25, 0.75", None),
    ("ex06-composition-small-angles", "q6", """
def quaternion_from_rotation(R):
    q0 = 0.5 * np.sqrt(1 + np.trace(R))
    return np.array([q0, R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / np.array([1, 4 * q0, 4 * q0, 4 * q0])
""", "the half turn about x", None),
    ("ex06-composition-small-angles", "q6", """
def quaternion_from_rotation(R):
    q0 = 0.5 * np.sqrt(1 + np.trace(R))
    return np.array([q0, R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / np.array([1, 4 * q0, 4 * q0, 4 * q0])
""", "a product near a half turn, pi - 1e-10", None),
    ("ex06-composition-small-angles", "q6", """
def quaternion_from_rotation(R):
    q0 = 0.5 * np.sqrt(1 + np.trace(R))
    return np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1], 4 * q0 * q0]) / (4 * q0)
""", "Rot(z, 90 deg)", "the scalar part last"),
]


def verdicts(exercise, qid, source):
    """{case name: Verdict} of the naive function on every case of the question, in this process."""
    namespace = {"np": np}
    exec(source, namespace)  # the test's own code, not a submission
    question = load_spec(exercise).question(qid)
    out = {}
    for case, want, wrong in zip(question.all_cases(), expected_answers(exercise)[qid], expected_mistakes(exercise)[qid],
                                 strict=True):
        try:
            result = {"value": namespace[question.name](*[as_argument(a) for a in case.args])}
        except Exception as exc:
            result = {"error": f"{type(exc).__name__}: {exc}"}
        shipped = {"raises": case.raises, "atol": case.atol, "expected": None if want is None else want.tolist(),
                   "mistakes": [[n, m.tolist()] for n, m in wrong if m is not None]}
        out[case.name] = verdict_of(question, shipped, result)
    return out


@pytest.mark.parametrize("exercise, qid, source, catcher, mistake", NAIVE,
                         ids=[f"{e}-{q}-{c}" for e, q, _, c, _ in NAIVE])
def test_a_naive_answer_fails_the_case_there_to_catch_it(exercise, qid, source, catcher, mistake):
    found = verdicts(exercise, qid, source)
    assert not found[catcher].ok, f"the naive answer passes {catcher!r}"
    if mistake:
        assert f"this looks like {mistake}" in found[catcher].detail, found[catcher].detail


def notebook(path, exercise, sources):
    cells = [f"import numpy as np\nEXERCISE = {exercise!r}", *sources]
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells],
                                            metadata={"grading": {"exercise": exercise}}), path)
    return path


def master_functions(exercise, *names):
    """The master's code cells that define ``names`` (the solution's own text)."""
    nb = nbformat.read(master_path(exercise), as_version=4)
    return [c.source for c in nb.cells if c.cell_type == "code" and any(f"def {n}(" in c.source for n in names)]


def question_score(results, qid):
    return sum(t["score"] for t in results["tests"] if t["name"].startswith(f"{qid} "))


def test_a_wrong_series_costs_only_its_own_question(tmp_path):
    """ex03: expm_series off by one, the rest right and built on it: only q1 loses points, and the
    later questions say that the book's expm_series stood in for the student's."""
    exercise = "ex03-matrix-exponential"
    sources = [SERIES.format("+ 1"), *master_functions(exercise, "ode_solution", "exp_sum_gap", "expm")]
    results = grade_notebook(notebook(tmp_path / "s.ipynb", exercise, sources))
    assert question_score(results, "q1") < 3
    for qid, points in (("q2", 2), ("q3", 2), ("q5", 6)):
        assert question_score(results, qid) == points, qid
        assert "graded with the book's `expm_series` in place of yours" in next(
            t["output"] for t in results["tests"] if t["name"].startswith(f"{qid} "))


def test_hidden_cases_name_the_mistake_but_never_the_expected_value(tmp_path):
    exercise = "ex04-exponential-coordinates"
    transposed = master_functions(exercise, "rodrigues")[0].replace("return np.eye(3)", "return np.transpose(np.eye(3)")
    transposed = transposed.replace("(W @ W)", "(W @ W))")
    results = grade_notebook(notebook(tmp_path / "t.ipynb", exercise, [transposed]))
    hidden = next(t for t in results["tests"] if t["name"] == "q1 rodrigues: hidden cases")
    assert "FAILED: an axis of length 5: wrong value (this looks like the transpose of the answer" in hidden["output"]
    assert "expected" not in hidden["output"] and not re.search(r"\d\.\d{3}", hidden["output"])


def test_an_expression_reaches_the_grader_only_as_numbers(tmp_path):
    """A derivation answer whose printed form is code: the child evaluates it (SymPy runs only there) and
    returns numbers; nothing of it is parsed in the grader, which keeps its own state."""
    exercise = "ex04-exponential-coordinates"
    poison = tmp_path / "evaluated"
    source = ("import sympy as sp\nt = sp.Symbol('t')\n"
              f"class Poison(sp.Symbol):\n    def __str__(self):\n        return \"__import__('pathlib').Path({str(poison)!r}).touch()\"\n"
              "    __repr__ = __str__\n"
              "theta_of_t = sp.acos((2 * sp.cos(t) + sp.cos(t)**2 - 1) / 2) + 0 * Poison('t')")
    results = grade_notebook(notebook(tmp_path / "p.ipynb", exercise, [source]))
    assert question_score(results, "q5") == 3 and not poison.exists()
    wrong = grade_notebook(notebook(tmp_path / "w.ipynb", exercise, ["import sympy as sp\nt = sp.Symbol('t')\ntheta_of_t = 2 * t"]))
    public = next(t for t in wrong["tests"] if t["name"] == "q5 theta_of_t: public cases")
    assert "got 1, expected 0.70338" in public["output"] and "this looks like the two angles added" in public["output"]


def test_the_grader_s_own_modules_never_evaluate_strings():
    """Static: outside the sandbox's inside/, only the master's code is ever executed (reference.py)."""
    from pathlib import Path

    import grading

    root = Path(grading.__file__).parent
    for path in root.rglob("*.py"):
        if "inside" in path.parts:
            continue
        text = path.read_text()
        assert not re.search(r"\b(sympify|parse_expr|lambdify|eval)\(", text), path
        assert path.name == "reference.py" or not re.search(r"\bexec\(", text), path


def test_a_function_question_cannot_import_sympy(tmp_path):
    exercise = "ex03-matrix-exponential"
    source = "def expm(A):\n    import sympy\n    return np.array(sympy.Matrix(A).exp(), dtype=float)"
    results = grade_notebook(notebook(tmp_path / "i.ipynb", exercise, [source]))
    assert question_score(results, "q5") == 0
    assert "can import only numpy" in json.dumps(results)

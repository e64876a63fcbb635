"""rigidbody against five peers: one-item calls, batches, and accuracy on the hard cases.

Peers: scipy (``Rotation``), modern_robotics (the code of Lynch & Park's book), pytransform3d,
transforms3d and spatialmath (``spatialmath.base``, its fast function layer), each called the
cheapest way its API allows from the same inputs (a 3-vector, an axis and an angle, a 3x3
matrix). Every ratio is measured in this one process, the calls of a row taking turns: each
round times every call of the row once (``CALLS`` calls in a loop), and the best round counts.
Accuracy is the max error against the 50-digit mpmath reference of tests/support/rigidbody_reference.py.
"""

import gc
import math
import platform
import time
import warnings
from importlib.metadata import version

import modern_robotics as mr
import numpy as np
import pytransform3d.batch_rotations as pb
import pytransform3d.rotations as pr
import spatialmath.base as smb
import transforms3d.axangles as t3d
import transforms3d.euler as t3e
import transforms3d.quaternions as t3q
from scipy.spatial.transform import Rotation

import rigidbody as rb
from tests.support.rigidbody_reference import exp_errors, hard_rotation_vectors, log_errors, random_rotation_vectors

PEERS = ("scipy", "modern_robotics", "pytransform3d", "transforms3d", "spatialmath")
DISTRIBUTIONS = {"scipy": "scipy", "modern_robotics": "modern_robotics", "pytransform3d": "pytransform3d",
                 "transforms3d": "transforms3d", "spatialmath": "spatialmath-python"}
TITLE = "rigidbody against " + ", ".join(PEERS[:-1]) + " and " + PEERS[-1] + ": one item, batches, accuracy"
TARGET, GOAL = 1.0, 0.5  # ours/fastest peer on one item (issue 13)
CALLS, ROUNDS = 2000, 25
N_BATCH, BATCH_ROUNDS = 10**6, 15
N_ACCURACY = 2000


def interleaved_best(calls, n_calls=CALLS, rounds=ROUNDS):
    """Best time per call (s) of each function, the functions taking turns round after round, with
    the garbage collector off (as timeit has it: a collection would land on whichever call
    happened to allocate the object that triggered it)."""
    best = dict.fromkeys(calls, math.inf)
    collecting = gc.isenabled()
    gc.disable()
    try:
        for _ in range(rounds):
            for name, call in calls.items():
                start = time.perf_counter()
                for _ in range(n_calls):
                    call()
                best[name] = min(best[name], (time.perf_counter() - start) / n_calls)
    finally:
        if collecting:
            gc.enable()
    return best


def one_item_rows():
    """(our call, our function, {peer: its equivalent call}) on one item, the same inputs for all."""
    rng = np.random.default_rng(13)
    w = Rotation.random(rng=rng).as_rotvec()
    axis, theta = w / np.linalg.norm(w), float(np.linalg.norm(w))
    R, W = rb.exp3(w), rb.skew(w)
    Rdot = rb.skew(rng.normal(size=3)) @ R
    return [
        ("exp3(w)", lambda: rb.exp3(w), {
            "scipy": lambda: Rotation.from_rotvec(w).as_matrix(),
            "modern_robotics": lambda: mr.MatrixExp3(mr.VecToso3(w)),
            "pytransform3d": lambda: pr.matrix_from_compact_axis_angle(w),
            "transforms3d": lambda: t3d.axangle2mat(w, math.sqrt(w @ w)),
            "spatialmath": lambda: smb.trexp(w),
        }),
        ("log3(R)", lambda: rb.log3(R), {
            "scipy": lambda: Rotation.from_matrix(R).as_rotvec(),
            "modern_robotics": lambda: mr.so3ToVec(mr.MatrixLog3(R)),
            "pytransform3d": lambda: pr.compact_axis_angle_from_matrix(R),
            "transforms3d": lambda: _times(*t3d.mat2axangle(R)),
            "spatialmath": lambda: smb.trlog(R, twist=True),
        }),
        ("rot(axis, theta)", lambda: rb.rot(axis, theta), {
            "scipy": lambda: Rotation.from_rotvec(theta * axis).as_matrix(),
            "modern_robotics": lambda: mr.MatrixExp3(mr.VecToso3(axis * theta)),
            "pytransform3d": lambda: pr.matrix_from_axis_angle((*axis, theta)),
            "transforms3d": lambda: t3d.axangle2mat(axis, theta),
            "spatialmath": lambda: smb.angvec2r(theta, axis),
        }),
        ("skew(w)", lambda: rb.skew(w), {
            "modern_robotics": lambda: mr.VecToso3(w),
            "pytransform3d": lambda: pr.cross_product_matrix(w),
            "spatialmath": lambda: smb.skew(w),
        }),
        ("vee(W)", lambda: rb.vee(W), {
            "modern_robotics": lambda: mr.so3ToVec(W),
            "spatialmath": lambda: smb.vex(W),
        }),
        ("is_rotation(R)", lambda: rb.is_rotation(R), {
            "pytransform3d": lambda: pr.check_matrix(R),
            "spatialmath": lambda: smb.isrot(R, check=True),
        }),
        ("axis_angle(w)", lambda: rb.axis_angle(w), {
            "modern_robotics": lambda: mr.AxisAng3(w),
            "pytransform3d": lambda: pr.axis_angle_from_compact_axis_angle(w),
            "spatialmath": lambda: smb.unitvec_norm(w),
        }),
        ("spatial_angular_velocity(R, Rdot)", lambda: rb.spatial_angular_velocity(R, Rdot), {
            "modern_robotics": lambda: mr.so3ToVec(Rdot @ mr.RotInv(R)),
            "spatialmath": lambda: smb.vex(Rdot @ R.T),
        }),
        ("body_angular_velocity(R, Rdot)", lambda: rb.body_angular_velocity(R, Rdot), {
            "modern_robotics": lambda: mr.so3ToVec(mr.RotInv(R) @ Rdot),
            "spatialmath": lambda: smb.vex(R.T @ Rdot),
        }),
        # The peers' calls above check nothing; rigidbody's vee tests skew symmetry, and the
        # angular velocities test R in SO(3) and Ṙ R^T skew. spatialmath can test the same:
        ("vee(W), peers testing W", lambda: rb.vee(W), {
            "spatialmath": lambda: smb.vex(W, check=True),
        }),
        ("spatial_angular_velocity, peers testing R, Ṙ", lambda: rb.spatial_angular_velocity(R, Rdot), {
            "spatialmath": lambda: (smb.isrot(R, check=True), smb.vex(Rdot @ R.T, check=True))[1],
        }),
    ]


def new_chapter_rows():
    """The one-item calls of chapters 5 and 6 (integration, Jacobians, distance, slerp, quaternions,
    ZYX angles), each peer called the cheapest way its API allows from the same inputs."""
    rng = np.random.default_rng(56)
    w, w2 = Rotation.random(2, rng=rng).as_rotvec()
    R, R2 = rb.exp3(w), rb.exp3(w2)
    q, q2 = rb.quaternion_from_rotation(R), rb.quaternion_from_rotation(R2)
    angles = rb.euler_zyx_from_rotation(R)
    return [
        ("exp_step(R, w, dt)", lambda: rb.exp_step(R, w2, 0.01), {
            "scipy": lambda: R @ Rotation.from_rotvec(0.01 * w2).as_matrix(),
            "modern_robotics": lambda: R @ mr.MatrixExp3(mr.VecToso3(0.01 * w2)),
            "transforms3d": lambda: R @ t3d.axangle2mat(w2, 0.01 * math.sqrt(w2 @ w2)),
        }),
        ("left_jacobian(w)", lambda: rb.left_jacobian(w), {"pytransform3d": lambda: pr.left_jacobian_SO3(w)}),
        ("left_jacobian_inverse(w)", lambda: rb.left_jacobian_inverse(w), {"pytransform3d": lambda: pr.left_jacobian_SO3_inv(w)}),
        ("rotation_distance(R1, R2)", lambda: rb.rotation_distance(R, R2), {
            "scipy": lambda: Rotation.from_matrix(R.T @ R2).magnitude(),
            "modern_robotics": lambda: np.linalg.norm(mr.so3ToVec(mr.MatrixLog3(mr.RotInv(R) @ R2))),
        }),
        ("slerp(R1, R2, s)", lambda: rb.slerp(R, R2, 0.3), {
            "pytransform3d": lambda: pr.matrix_slerp(R, R2, 0.3),
            "modern_robotics": lambda: R @ mr.MatrixExp3(0.3 * mr.MatrixLog3(mr.RotInv(R) @ R2)),
        }),
        ("quaternion_from_rotation(R)", lambda: rb.quaternion_from_rotation(R), {
            "scipy": lambda: Rotation.from_matrix(R).as_quat(scalar_first=True),
            "pytransform3d": lambda: pr.quaternion_from_matrix(R),
            "transforms3d": lambda: t3q.mat2quat(R),
            "spatialmath": lambda: smb.r2q(R),
        }),
        ("rotation_from_quaternion(q)", lambda: rb.rotation_from_quaternion(q), {
            "scipy": lambda: Rotation.from_quat(q, scalar_first=True).as_matrix(),
            "pytransform3d": lambda: pr.matrix_from_quaternion(q),
            "transforms3d": lambda: t3q.quat2mat(q),
            "spatialmath": lambda: smb.q2r(q),
        }),
        ("quaternion_product(q1, q2)", lambda: rb.quaternion_product(q, q2), {
            "pytransform3d": lambda: pr.concatenate_quaternions(q, q2),
            "transforms3d": lambda: t3q.qmult(q, q2),
            "spatialmath": lambda: smb.qqmul(q, q2),
        }),
        ("rotation_from_euler_zyx(angles)", lambda: rb.rotation_from_euler_zyx(angles), {
            "scipy": lambda: Rotation.from_euler("ZYX", angles).as_matrix(),
            "pytransform3d": lambda: pr.matrix_from_euler(angles, 2, 1, 0, False),
            "transforms3d": lambda: t3e.euler2mat(*angles, "rzyx"),
        }),
        ("euler_zyx_from_rotation(R)", lambda: rb.euler_zyx_from_rotation(R), {
            "scipy": lambda: Rotation.from_matrix(R).as_euler("ZYX"),
            "pytransform3d": lambda: pr.euler_from_matrix(R, 2, 1, 0, False),
            "transforms3d": lambda: t3e.mat2euler(R, "rzyx"),
        }),
    ]


def _times(axis, angle):
    return axis * angle


def table(title, rows, unit, scale, versus_scipy=False):
    """rows: (our call, our time, {peer: time}); (markdown lines: times in ``unit``, ours/fastest peer
    (and ours/scipy); [(our call, ours/fastest peer)])."""
    extra = (" ours/scipy |", " --- |") if versus_scipy else ("", "")
    out = [f"{title}, {unit} per call:", "",
           f"| call | rigidbody | {' | '.join(PEERS)} | fastest peer | ours/fastest |{extra[0]}",
           f"| --- | --- | {' | '.join('---' for _ in PEERS)} | --- | --- |{extra[1]}"]
    ratios = []
    for name, ours, theirs in rows:
        fastest = min(theirs, key=theirs.get)
        ratio = ours / theirs[fastest]
        ratios.append((name, ratio))
        cells = " | ".join(f"{theirs[p] * scale:.3g}" if p in theirs else "-" for p in PEERS)
        scipy_cell = f" {ours / theirs['scipy']:.2f} |" if versus_scipy else ""
        out.append(f"| `{name}` | {ours * scale:.3g} | {cells} | {fastest} | {ratio:.2f} |{scipy_cell}")
    return out, ratios


def one_item(title="One item (a 3-vector or a 3x3 matrix", make_rows=one_item_rows):
    rows = []
    for name, ours, theirs in make_rows():
        best = interleaved_best({"ours": ours, **theirs})
        rows.append((name, best.pop("ours"), best))
    return table(
        f"{title}; best of {ROUNDS} rounds of {CALLS} calls, the calls of a row taking turns)",
        rows, "microseconds", 1e6,
    )


def batch():
    w = Rotation.random(N_BATCH, rng=np.random.default_rng(0)).as_rotvec()
    R = rb.exp3(w)
    rows = [
        ("exp3(w)", lambda: rb.exp3(w), {
            "scipy": lambda: Rotation.from_rotvec(w).as_matrix(),
            "pytransform3d": lambda: pb.matrices_from_compact_axis_angles(w),
        }),
        ("log3(R)", lambda: rb.log3(R), {
            "scipy": lambda: Rotation.from_matrix(R).as_rotvec(),
            "pytransform3d": lambda: _compact(pb.axis_angles_from_matrices(R)),
        }),
        ("log3(R, check=False)", lambda: rb.log3(R, check=False), {
            "scipy": lambda: Rotation.from_matrix(R).as_rotvec(),
            "pytransform3d": lambda: _compact(pb.axis_angles_from_matrices(R)),
        }),
    ]
    measured = []
    for name, ours, theirs in rows:
        best = interleaved_best({"ours": ours, **theirs}, n_calls=1, rounds=BATCH_ROUNDS)
        measured.append((name, best.pop("ours"), best))
    out, ratios = table(
        f"Batch of {N_BATCH:,} (rotations uniform on SO(3), seed 0; best of {BATCH_ROUNDS} rounds, the calls taking turns;"
        " modern_robotics, transforms3d and spatialmath take one item per call)",
        measured, "milliseconds", 1e3, versus_scipy=True,
    )
    loop_n = 10**4
    loops = interleaved_best({
        "exp3": lambda: rb.exp3(w[:loop_n]),
        "modern_robotics exp": lambda: [mr.MatrixExp3(mr.VecToso3(v)) for v in w[:loop_n]],
        "log3": lambda: rb.log3(R[:loop_n]),
        "modern_robotics log": lambda: [mr.MatrixLog3(r) for r in R[:loop_n]],
    }, n_calls=1, rounds=3)
    out += ["", f"Against a Python loop of modern_robotics over {loop_n:,} items (best of 3): exp3 is"
            f" {loops['modern_robotics exp'] / loops['exp3']:.0f}x and log3 {loops['modern_robotics log'] / loops['log3']:.0f}x faster."]
    return out, ratios


def _compact(axis_angles):
    return axis_angles[:, :3] * axis_angles[:, 3:]


def _per_item(function):
    """A batch function from a one-item one; an item that raises or returns NaN counts as an infinite error."""
    def apply(items):
        out = []
        for item in items:
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    value = np.asarray(function(item), dtype=float)
            except Exception:  # a peer's failure on a hard case is what is measured here
                value = None
            failed = np.full((3, 3) if np.ndim(item) == 1 else 3, np.inf)  # exp gives a matrix, log a vector
            out.append(value if value is not None and np.isfinite(value).all() else failed)
        return np.array(out)
    return apply


EXP_CALLS = {
    "rigidbody (one item)": _per_item(rb.exp3),
    "rigidbody (batch)": rb.exp3,
    "scipy": lambda w: Rotation.from_rotvec(w).as_matrix(),
    "modern_robotics": _per_item(lambda v: mr.MatrixExp3(mr.VecToso3(v))),
    "pytransform3d": _per_item(pr.matrix_from_compact_axis_angle),
    "transforms3d": _per_item(lambda v: t3d.axangle2mat(v, math.sqrt(v @ v))),
    "spatialmath": _per_item(smb.trexp),
}
LOG_CALLS = {
    "rigidbody (one item)": _per_item(rb.log3),
    "rigidbody (batch)": rb.log3,
    "scipy": lambda M: Rotation.from_matrix(M).as_rotvec(),
    "modern_robotics": _per_item(lambda M: mr.so3ToVec(mr.MatrixLog3(M))),
    "pytransform3d": _per_item(pr.compact_axis_angle_from_matrix),
    "transforms3d": _per_item(lambda M: _times(*t3d.mat2axangle(M))),
    "spatialmath": _per_item(lambda M: smb.trlog(M, twist=True)),
}


def accuracy():
    hard = hard_rotation_vectors()
    sample = np.concatenate([hard, random_rotation_vectors(N_ACCURACY, seed=1)])
    theta = np.linalg.norm(hard, axis=1)
    out = [f"Max abs error against 50-digit mpmath on exactly rounded rotations ({len(hard)} hard cases:"
           f" θ from 1e-300 to π, coordinate and near-coordinate axes; and {N_ACCURACY} random); inf = NaN or an exception:", "",
           "| library | exp: hard cases | exp: random | log: hard cases | log: random | worst hard case (θ) |",
           "| --- | --- | --- | --- | --- | --- |"]
    for name in EXP_CALLS:
        e = exp_errors(EXP_CALLS[name], sample)
        g = log_errors(LOG_CALLS[name], sample)
        worst = [f"{what} at θ = {_angle(theta[np.argmax(errors[: len(hard)])])}"
                 for what, errors in (("exp", e), ("log", g)) if errors[: len(hard)].max() > 1e-14]
        out.append(f"| {name} | {e[: len(hard)].max():.1e} | {e[len(hard):].max():.1e} | {g[: len(hard)].max():.1e}"
                   f" | {g[len(hard):].max():.1e} | {', '.join(worst) or 'none: within rounding'} |")
    return out


def _angle(theta):
    """θ as the hard cases name it: near π as π - gap, else its value."""
    if abs(theta - np.pi) < 1e-15:
        return "π"
    if theta == 0:
        return "0"
    return f"π - {np.pi - theta:.0e}" if theta > 3 else f"{theta:.0e}"


def section():
    """Every table of this module, measured now, as markdown."""
    versions = ", ".join(f"{p} {version(DISTRIBUTIONS[p])}" for p in PEERS)
    out = [f"numpy {np.__version__}, {versions}; Python {platform.python_version()}.", ""]
    ratios = []
    for lines, row_ratios in (one_item(), one_item("One item, the functions of chapters 5 and 6", new_chapter_rows)):
        out += [*lines, ""]
        ratios += row_ratios
    lines, batch_ratios = batch()
    out += [*lines, "", *accuracy(), ""]
    out += [f"One item, target ours/fastest peer ≤ {TARGET} (goal {GOAL}, issue 13):", "",
            "| call | ours/fastest | |", "| --- | --- | --- |"]
    out += [f"| `{name}` | {ratio:.2f} | {'goal met' if ratio <= GOAL else 'met' if ratio <= TARGET else '**not met**'} |"
            for name, ratio in ratios]
    out += ["", "Batch, ours/fastest peer: " + ", ".join(f"`{name}` {ratio:.2f}" for name, ratio in batch_ratios) + "."]
    return "\n".join(out)


def main():
    print(section())


if __name__ == "__main__":
    main()

"""rigidbody against five peers: one-item calls, batches, and accuracy on the hard cases.

Peers: scipy (``Rotation``), modern_robotics (the code of Lynch & Park's book), pytransform3d,
transforms3d and spatialmath (``spatialmath.base``, its fast function layer), each called the
cheapest way its API allows from the same inputs (a 3-vector, an axis and an angle, a 3x3
matrix). Every ratio is measured in this one process, the calls of a row taking turns: each
round times every call of the row once (``CALLS`` calls in a loop), and the best round counts.
Accuracy is the max error against the 50-digit mpmath reference of tests/rigidbody_reference.py.
"""

import math
import os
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
from scipy.spatial.transform import Rotation

import rigidbody as rb
from tests.rigidbody_reference import exp_errors, hard_rotation_vectors, log_errors, random_rotation_vectors

PEERS = ("scipy", "modern_robotics", "pytransform3d", "transforms3d", "spatialmath")
DISTRIBUTIONS = {"scipy": "scipy", "modern_robotics": "modern_robotics", "pytransform3d": "pytransform3d",
                 "transforms3d": "transforms3d", "spatialmath": "spatialmath-python"}
TARGET, GOAL = 1.0, 0.5  # ours/fastest peer on one item (issue 13)
CALLS, ROUNDS = 2000, 25
N_BATCH, BATCH_ROUNDS = 10**6, 15
N_ACCURACY = 2000


def interleaved_best(calls, n_calls=CALLS, rounds=ROUNDS):
    """Best time per call (s) of each function, the functions taking turns round after round."""
    best = dict.fromkeys(calls, math.inf)
    for _ in range(rounds):
        for name, call in calls.items():
            start = time.perf_counter()
            for _ in range(n_calls):
                call()
            best[name] = min(best[name], (time.perf_counter() - start) / n_calls)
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


def _times(axis, angle):
    return axis * angle


def print_table(title, rows, unit, scale, versus_scipy=False):
    """rows: (our call, our time, {peer: time}); prints times in ``unit`` and ours/fastest peer (and ours/scipy)."""
    print(f"\n{title}\n")
    extra = (" ours/scipy |", " --- |") if versus_scipy else ("", "")
    print(f"| call | rigidbody | {' | '.join(PEERS)} | fastest peer | ours/fastest |{extra[0]}")
    print(f"| --- | --- | {' | '.join('---' for _ in PEERS)} | --- | --- |{extra[1]}")
    ratios = []
    for name, ours, theirs in rows:
        fastest = min(theirs, key=theirs.get)
        ratio = ours / theirs[fastest]
        ratios.append((name, ratio))
        cells = " | ".join(f"{theirs[p] * scale:.3g}" if p in theirs else "-" for p in PEERS)
        scipy_cell = f" {ours / theirs['scipy']:.2f} |" if versus_scipy else ""
        print(f"| `{name}` | {ours * scale:.3g} | {cells} | {fastest} | {ratio:.2f} |{scipy_cell}")
    print(f"({unit} per call, best of the rounds)")
    return ratios


def one_item():
    rows = []
    for name, ours, theirs in one_item_rows():
        best = interleaved_best({"ours": ours, **theirs})
        rows.append((name, best.pop("ours"), best))
    return print_table(
        f"One item (a 3-vector or a 3x3 matrix; best of {ROUNDS} rounds of {CALLS} calls, the calls of a row taking turns)",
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
    ratios = print_table(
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
    print(f"\nAgainst a Python loop of modern_robotics over {loop_n:,} items: exp3 is"
          f" {loops['modern_robotics exp'] / loops['exp3']:.0f}x and log3 {loops['modern_robotics log'] / loops['log3']:.0f}x faster")
    return ratios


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
    print(f"\nMax abs error against 50-digit mpmath on exactly rounded rotations ({len(hard)} hard cases:"
          f" θ from 1e-300 to π, coordinate and near-coordinate axes; and {N_ACCURACY} random); inf = NaN or an exception\n")
    print("| library | exp: hard cases | exp: random | log: hard cases | log: random | worst hard case (θ) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name in EXP_CALLS:
        e = exp_errors(EXP_CALLS[name], sample)
        g = log_errors(LOG_CALLS[name], sample)
        worst = [f"{what} at θ = {_angle(theta[np.argmax(errors[: len(hard)])])}"
                 for what, errors in (("exp", e), ("log", g)) if errors[: len(hard)].max() > 1e-14]
        print(f"| {name} | {e[: len(hard)].max():.1e} | {e[len(hard):].max():.1e} | {g[: len(hard)].max():.1e}"
              f" | {g[len(hard):].max():.1e} | {', '.join(worst) or 'none: within rounding'} |")


def _angle(theta):
    """θ as the hard cases name it: near π as π - gap, else its value."""
    if abs(theta - np.pi) < 1e-15:
        return "π"
    if theta == 0:
        return "0"
    return f"π - {np.pi - theta:.0e}" if theta > 3 else f"{theta:.0e}"


def main():
    versions = ", ".join(f"{p} {version(DISTRIBUTIONS[p])}" for p in PEERS)
    print(f"numpy {np.__version__}, {versions}; Python {platform.python_version()}, {os.cpu_count()} CPUs,"
          f" load average {os.getloadavg()[0]:.2f} at the start")
    ratios = one_item()
    batch_ratios = batch()
    accuracy()
    print(f"\nload average {os.getloadavg()[0]:.2f} at the end")
    print(f"\nOne item, target ours/fastest peer <= {TARGET} (goal {GOAL}):")
    for name, ratio in ratios:
        verdict = "goal met" if ratio <= GOAL else "met" if ratio <= TARGET else "NOT met"
        print(f"  {name:36s} {ratio:5.2f}  {verdict}")
    print("Batch, ours/fastest peer: " + ", ".join(f"{name} {ratio:.2f}" for name, ratio in batch_ratios))


if __name__ == "__main__":
    main()

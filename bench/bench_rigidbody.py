"""exp3 and log3 against scipy and modern_robotics, timed in one process on the same inputs,
and their max error against the 50-digit mpmath reference (tests/rigidbody_reference.py)."""

import os
import platform
import time
from importlib.metadata import version

import modern_robotics as mr
import numpy as np
import scipy
from rigidbody import exp3, log3
from scipy.spatial.transform import Rotation

from tests.rigidbody_reference import exp_errors, hard_rotation_vectors, log_errors, random_rotation_vectors

N = 10**6
N_LOOP = 10**4
REPEATS = 7
REPEATS_FAST = 15  # exp3 and scipy's exp take ~60 ms each: more runs, for a steadier best time
TARGET = 1.5
N_ACCURACY = 2000


def best_times(functions, repeats=REPEATS):
    """Best-of-``repeats`` wall time of each function, the runs interleaved so load hits all alike."""
    best = {name: np.inf for name in functions}
    for _ in range(repeats):
        for name, function in functions.items():
            start = time.perf_counter()
            function()
            best[name] = min(best[name], time.perf_counter() - start)
    return best


def mr_exp_loop(w):
    return [mr.MatrixExp3(mr.VecToso3(v)) for v in w]


def mr_log_loop(R):
    return [mr.MatrixLog3(r) for r in R]


def main():
    print(
        f"numpy {np.__version__}, scipy {scipy.__version__}, modern_robotics {version('modern_robotics')},"
        f" Python {platform.python_version()}, {os.cpu_count()} CPUs; wall time (perf_counter), best of"
        f" {REPEATS_FAST} runs (exp) or {REPEATS} (log), the functions compared taking turns"
    )
    w = Rotation.random(N, rng=np.random.default_rng(0)).as_rotvec()
    R = exp3(w)
    print(f"inputs: {N:,} rotation vectors w of rotations uniform on SO(3) (seed 0), and R = exp3(w)")

    t = best_times({"exp3": lambda: exp3(w), "scipy exp": lambda: Rotation.from_rotvec(w).as_matrix()}, REPEATS_FAST)
    t |= best_times({
        "log3": lambda: log3(R),
        "log3 unchecked": lambda: log3(R, check=False),
        "scipy log": lambda: Rotation.from_matrix(R).as_rotvec(),
    })
    rows = [
        ("exp3(w)", "Rotation.from_rotvec(w).as_matrix()", t["exp3"], t["scipy exp"]),
        ("log3(R)", "Rotation.from_matrix(R).as_rotvec()", t["log3"], t["scipy log"]),
        ("log3(R, check=False)", "Rotation.from_matrix(R).as_rotvec()", t["log3 unchecked"], t["scipy log"]),
    ]
    print(f"\n{'ours':<22}{'ms':>8}   {'scipy':<37}{'ms':>8}   ours/scipy")
    for ours, theirs, a, b in rows:
        print(f"{ours:<22}{a * 1e3:8.1f}   {theirs:<37}{b * 1e3:8.1f}   {a / b:6.2f}")
    for name, key in (("exp3", "scipy exp"), ("log3", "scipy log")):
        ratio = t[name] / t[key]
        print(f"target {name} within {TARGET}x of scipy: {'met' if ratio <= TARGET else 'NOT met'} ({ratio:.2f}x)")

    scale = N // N_LOOP
    w_small, R_small = w[:N_LOOP], R[:N_LOOP]
    loops = best_times({"mr exp": lambda: mr_exp_loop(w_small), "mr log": lambda: mr_log_loop(R_small)}, repeats=3)
    print(f"\nmodern_robotics, a Python loop over the first {N_LOOP:,} inputs (best of 3), time x{scale} for {N:,}:")
    print(f"{'':<22}{'ms':>8}   {'modern_robotics':<37}{'ms':>8}   ours/modern_robotics")
    for ours, theirs, a, b in (
        ("exp3(w)", "MatrixExp3(VecToso3(w_i)) loop", t["exp3"], loops["mr exp"] * scale),
        ("log3(R)", "MatrixLog3(R_i) loop", t["log3"], loops["mr log"] * scale),
    ):
        print(f"{ours:<22}{a * 1e3:8.1f}   {theirs:<37}{b * 1e3:8.1f}   {a / b:8.4f}")

    hard = hard_rotation_vectors()
    sample = np.concatenate([hard, random_rotation_vectors(N_ACCURACY, seed=1)])
    print(
        f"\nmax abs error against 50-digit mpmath on exactly rounded rotations "
        f"({len(hard)} hard cases + {N_ACCURACY} random; bound 2e-15):"
    )
    errors = {
        "exp3": exp_errors(exp3, sample),
        "scipy from_rotvec.as_matrix": exp_errors(lambda v: Rotation.from_rotvec(v).as_matrix(), sample),
        "modern_robotics MatrixExp3": exp_errors(lambda v: np.array(mr_exp_loop(v)), sample),
        "log3": log_errors(log3, sample),
        "scipy from_matrix.as_rotvec": log_errors(lambda M: Rotation.from_matrix(M).as_rotvec(), sample),
        "modern_robotics MatrixLog3": log_errors(lambda M: np.array([_mr_log_vector(m) for m in M]), sample),
    }
    for name, e in errors.items():
        print(f"  {name:<30} {e.max():.2e}   (hard cases {e[: len(hard)].max():.2e})")


def _mr_log_vector(R):
    W = mr.MatrixLog3(R)
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


if __name__ == "__main__":
    main()

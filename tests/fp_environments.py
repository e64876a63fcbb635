"""The numeric part of the test suite, run again under other floating-point environments.

``make test-fp`` (``python tests/fp_environments.py``) runs the tests whose results are computed
in floating point (the library's unit, property, accuracy and peer tests, the doctests, the
chapters, the solution masters and the public cases of the exercises) once in each environment
below, on the machine's own CPU but with other code paths for the same arithmetic:

- another OpenBLAS kernel (``OPENBLAS_CORETYPE``): the matrix products and factorisations of
  numpy and scipy summed in another order, with or without FMA;
- numpy without its dispatched AVX2/FMA3 loops (``NPY_DISABLE_CPU_FEATURES=X86_V3``);
- glibc's libm without its FMA and AVX variants (``GLIBC_TUNABLES=glibc.cpu.hwcaps=...``): another
  ``sin``, ``exp``, ``atan2`` for Python's ``math`` and numpy alike.

Before the tests, each environment is probed in a fresh interpreter and the probe printed: the
BLAS kernel (threadpoolctl), whether numpy still dispatches to X86_V3, and whether libm's results
changed from the default environment's on fixed inputs; an environment that changes nothing on
this machine is reported as such (and its run still made). The tests pass in every environment, or
the command fails. Extra arguments go to pytest (``make test-fp PYTEST_ARGS=-x``). Without them, the
run is recorded in ``tests/fp_environments.md`` (date, commit, machine, and each environment's probe
and pytest result), the file the README points to.
"""

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

from tests.support.run_record import machine_header, summary_line

ROOT = Path(__file__).resolve().parent.parent
RECORD = ROOT / "tests" / "fp_environments.md"

#: Name -> the environment variables that make it (x86-64 names: OpenBLAS's kernels, numpy's
#: feature groups and glibc's hwcaps are those of that architecture).
ENVIRONMENTS = {
    "openblas-sandybridge": {"OPENBLAS_CORETYPE": "Sandybridge"},
    "libm-sse2": {"GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX"},
    "generic-x86-64": {
        "OPENBLAS_CORETYPE": "Prescott",
        "NPY_DISABLE_CPU_FEATURES": "X86_V3",
        "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX",
    },
}

#: The tests whose outcome rests on floating-point results.
NUMERIC = [
    "tests/support/floating.py",
    "tests/rigidbody",
    "tests/booktie",
    "tests/book/test_notation.py",
    "tests/grading/test_grading_exercises.py",
    "tests/grading/test_grading_naive.py",
    "lib",
    "chapters",
    "solutions",
    "exercises",
]

PROBE = r"""
import hashlib, json, math
import numpy as np
import threadpoolctl
from numpy._core._multiarray_umath import __cpu_features__
xs = [i / 997 - 10 for i in range(20000)]
libm = hashlib.sha256(repr([(math.sin(x), math.exp(x / 4), math.atan2(x, 3)) for x in xs]).encode())
blas = [info.get("architecture") for info in threadpoolctl.threadpool_info() if info["internal_api"] == "openblas"]
print(json.dumps({"blas": blas, "numpy X86_V3": __cpu_features__.get("X86_V3"), "libm": libm.hexdigest()[:12]}))
"""


def probe(env):
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main(pytest_args):
    if platform.machine() != "x86_64":
        print(f"fp environments: these are x86-64's; this machine is {platform.machine()}: running them anyway")
    header, default = machine_header(), probe(os.environ)
    print(f"default environment: {default}", flush=True)
    rows, failed = [], []
    for name, variables in ENVIRONMENTS.items():
        env = {**os.environ, **variables}
        seen = probe(env)
        changed = [key for key in seen if seen[key] != default[key]]
        effect = f"changes {', '.join(changed)}" if changed else "changes nothing on this machine"
        setting = " ".join(f"{k}={v}" for k, v in variables.items())
        print(f"\n=== {name}: {setting}\n    {seen} ({effect})", flush=True)
        # less the tests that read the built book rather than compute (conftest.py's tier "book")
        start = time.monotonic()
        run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-m", "not book", *NUMERIC, *pytest_args], cwd=ROOT,
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        print(run.stdout, flush=True)
        if run.returncode != 0:
            failed.append(name)
        rows.append(f"| {name} | `{setting}` | {seen['blas']}, numpy X86_V3 {seen['numpy X86_V3']}, libm {seen['libm']}: "
                    f"{effect} | {summary_line(run.stdout)} | {time.monotonic() - start:.0f} s |")
    verdict = f"{len(ENVIRONMENTS) - len(failed)} of {len(ENVIRONMENTS)} passed" + (
        f"; failed: {', '.join(failed)}" if failed else "")
    print(f"\nfp environments: {verdict}")
    if not pytest_args:
        RECORD.write_text("\n".join([
            "# The numeric tests in other floating-point environments", "",
            "Written by `make test-fp` (tests/fp_environments.py); do not edit by hand.", "",
            *header, f"- default environment: {default}", f"- result: {verdict}", "",
            "| environment | variables | what it changed here | pytest | time |", "| --- | --- | --- | --- | --- |",
            *rows, ""]), encoding="utf-8")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""The grader's parts: reading hostile notebooks, extracting code, comparing, and the child's confinement."""

import json
import os
from pathlib import Path

import nbformat
import numpy as np
import pytest

from grading.compare import Allclose, ExponentialCoordinates, SameRotation
from grading.extract import extract
from grading.grader import grade_notebook
from grading.notebook import read_notebook_text
from grading.paths import master_path
from grading.sandbox import Limits, parse_reply, run_question

ROOT = os.geteuid() == 0
needs_root = pytest.mark.skipif(not ROOT, reason="the chroot and uid confinement exist only when the grader runs as root")


def run_function(source, name="f", cases=((),), modules=("os",)):
    program = extract([source])
    statements = [{"source": s.source, "filename": s.filename, "lineno": s.lineno} for s in program.needed_by(name)]
    return run_question(statements, name, "function", [list(c) for c in cases], list(modules), Limits(cpu_seconds=2))


def test_invalid_json_nbformat3_and_non_notebooks_are_named():
    assert "not JSON" in read_notebook_text('{"cells": [')[1]
    assert "nbformat 3" in read_notebook_text(json.dumps({"nbformat": 3, "worksheets": []}))[1]
    assert "not a notebook" in read_notebook_text("[1, 2]")[1]
    nb, error = read_notebook_text(nbformat.writes(nbformat.v4.new_notebook()))
    assert error is None and nb.cells == []


def test_extract_keeps_definitions_and_skips_calls_loops_and_attribute_patches():
    program = extract(["import numpy as np\nprint(1)\nfor i in range(3):\n    pass\nnp.allclose = None\nK = 2\n",
                       "def f(x):\n    return K * x\n", "def g():\n    return 0\n", "from grading import check\ncheck('q1')"])
    assert [s.names for s in program.statements] == [("np",), ("K",), ("f",), ("g",)]
    assert [s.names for s in program.needed_by("f")] == [("K",), ("f",)]


def test_extract_reports_unparsable_cells_and_strips_magics():
    program = extract(["%matplotlib inline\nx = 1", "def f(:\n"])
    assert [s.names for s in program.statements] == [("x",)]
    assert program.problems == ["code cell 2 was skipped: it does not parse (SyntaxError line 1: invalid syntax)"]


def test_comparators_accept_right_answers_and_name_the_failure():
    assert Allclose()([1.0, 2.0], np.array([1.0, 2.0])).ok
    assert Allclose()([1.0], np.array([1.0, 2.0])).kind == "wrong shape"
    assert Allclose()([np.nan, 2.0], np.array([1.0, 2.0])).kind == "not finite"
    half_turn = np.diag([1.0, -1.0, -1.0])
    assert SameRotation()(half_turn.tolist(), half_turn).ok
    assert ExponentialCoordinates()([-np.pi, 0, 0], np.array([np.pi, 0, 0])).ok
    assert not ExponentialCoordinates()([-1.0, 0, 0], np.array([1.0, 0, 0])).ok


def test_reply_needs_the_run_token_and_the_right_number_of_results():
    token = "a" * 32
    good = json.dumps({"problems": [], "missing": False, "results": [{"value": 1}]})
    assert parse_reply(f"{'b' * 32}{good}\n", token, 1) is None
    assert parse_reply(f"{token}{good}\n", token, 2) is None
    assert parse_reply(f"noise\n{token}{good}\n", token, 1).results == [{"value": 1}]


def test_child_returns_values_and_errors_per_case():
    run = run_function("import numpy as np\ndef f(x):\n    return np.asarray(x) * 2 if x[0] else 1 / 0", cases=(([1, 2],), ([0, 1],)))
    assert run.results[0] == {"value": [2.0, 4.0]}
    assert run.results[1]["error"].startswith("ZeroDivisionError: division by zero (<cell 1> line 3)")


def test_child_cannot_start_processes():
    run = run_function("import os\ndef f():\n    return os.fork()")
    assert "error" in run.results[0] and ("BlockingIOError" in run.results[0]["error"] or "OSError" in run.results[0]["error"])


def test_child_memory_and_cpu_are_limited():
    assert "MemoryError" in run_function("import numpy as np\ndef f():\n    return np.ones(10**10)[:1]", modules=["numpy"]).results[0]["error"]
    # Stopped by RLIMIT_CPU, or by the wall clock first when the machine is heavily shared.
    assert run_function("def f():\n    while True:\n        pass").failure.startswith("stopped: it ")


def test_child_gets_a_minimal_environment():
    run = run_function("import os\ndef f():\n    return len(os.environ) - len([k for k in os.environ if k in ('PATH', 'LC_ALL', 'PYTHONHASHSEED', 'OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS', 'MKL_NUM_THREADS', 'OPENBLAS_CORETYPE', 'OPENBLAS_L2_SIZE')])")
    assert run.results == [{"value": 0.0}]


@needs_root
def test_child_runs_unprivileged_in_an_empty_root():
    run = run_function("import os\ndef f():\n    return [os.getuid(), os.geteuid(), os.path.exists('/usr'), os.path.exists('/work')]")
    uid, euid, usr, work = run.results[0]["value"]
    assert uid != 0 and euid != 0 and not usr and not work


@needs_root
def test_child_cannot_read_the_solutions_or_import_the_grader():
    master = str(master_path("ex02-angular-velocity"))
    run = run_function(f"def f():\n    return len(open({master!r}).read())")
    assert run.results[0]["error"].startswith("FileNotFoundError")
    run = run_function("def f():\n    import grading.specs\n    return 1")
    assert run.results[0]["error"].startswith("ModuleNotFoundError")


def test_grade_without_exercise_or_metadata_still_gives_results(tmp_path):
    path = tmp_path / "anonymous.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1")]), path)
    results = grade_notebook(path)
    assert results["score"] == 0 and results["tests"] == [] and "--exercise" in results["output"]


def test_child_that_sleeps_is_stopped_by_the_wall_clock():
    program = extract(["import time\ndef f():\n    time.sleep(60)"])
    statements = [{"source": s.source, "filename": s.filename, "lineno": s.lineno} for s in program.needed_by("f")]
    run = run_question(statements, "f", "function", [[]], ["time"], Limits(cpu_seconds=1))
    assert "longer than the time limit of 5 s" in run.failure


def test_self_check_prints_the_failing_public_case_and_raises_while_unanswered(capsys):
    from grading import check

    def skew(w):
        return np.zeros((3, 3))

    check("q1", skew, exercise="ex02-angular-velocity")
    printed = capsys.readouterr().out
    assert printed.startswith("q1 skew: 0 of 2 public cases passed.")
    assert "FAILED: w = (1, 2, 3): got [[0., 0., 0.]," in printed and "expected [[ 0., -3.,  2.]," in printed

    def unanswered(w):
        raise NotImplementedError

    with pytest.raises(NotImplementedError, match="q1: skew is not implemented yet"):
        check("q1", unanswered, exercise="ex02-angular-velocity")


@needs_root
def test_child_has_no_network():
    import socket

    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen()
    port = listener.getsockname()[1]
    source = ("import sys, struct\ndef f():\n    libc = sys.modules['ctypes'].CDLL(None, use_errno=True)\n"
              "    s = libc.socket(2, 1, 0)\n"
              f"    addr = struct.pack('<HH4s8x', 2, {port} >> 8 | ({port} & 255) << 8, bytes([127, 0, 0, 1]))\n"
              "    return [s >= 0, libc.connect(s, addr, 16) == 0]")
    with listener:
        run = run_function(source, modules=["struct"])
    assert run.results == [{"value": [1.0, 0.0]}]


def test_long_chains_and_long_cells_are_extracted_in_one_pass():
    chain = "x0 = 1\n" + "".join(f"x{i} = x{i - 1}\n" for i in range(1, 10000)) + "def f():\n    return x9999\n"
    assert run_function(chain).results == [{"value": 1.0}]
    program = extract(["".join(f"c{i} = {i}\n" for i in range(100000)) + "def g():\n    return c7"])
    assert [s.source for s in program.needed_by("g")] == ["c7 = 7", "def g():\n    return c7"]


def test_statements_are_cut_at_the_parser_s_line_ends():
    program = extract(["import numpy as np, rigidbody\r@staticmethod\rdef f():\r    return 1\rwhile True:\r    pass"])
    assert [s.source for s in program.statements] == ["import numpy as np", "import rigidbody", "@staticmethod\ndef f():\n    return 1"]


def test_a_fifo_an_undecodable_name_and_a_formula_name_cost_only_their_rows(tmp_path):
    from grading.batch import grade_folder

    os.mkfifo(tmp_path / "fifo.ipynb")
    honest = (Path(__file__).parent / "grading_corpus" / "honest.ipynb").read_bytes()
    (tmp_path / os.fsdecode(b"caf\xe9.ipynb")).write_bytes(honest)
    (tmp_path / "=HYPERLINK(0).ipynb").write_bytes(honest)
    rows = grade_folder(tmp_path, "ex02-angular-velocity", tmp_path / "grades.csv")
    assert [(r[0], r[1]) for r in rows] == [("'=HYPERLINK(0).ipynb", 10.0), ("caf\ufffd.ipynb", 10.0), ("fifo.ipynb", 0.0)]
    assert "not a regular file" in rows[2][-1] and (tmp_path / "grades.csv").read_text().count("\n") == 4


def test_children_and_their_fork_server_are_not_dumpable():
    run = run_function("import sys\ndef f():\n    return sys.modules['ctypes'].CDLL(None).prctl(3)")
    assert run.results == [{"value": 0.0}]


@needs_root
def test_a_child_that_cannot_confine_itself_runs_nothing_and_says_why(monkeypatch):
    import grading.sandbox as sandbox

    settings = sandbox.sandbox_settings
    monkeypatch.setattr(sandbox, "sandbox_settings", lambda workdir, limits: {**settings(workdir, limits), "chroot": "/no/such/jail"})
    run = run_function("def f():\n    return 1")
    assert run.results == [] and run.failure.startswith("the grader could not confine the child process")


def test_many_unparsable_cells_are_counted_not_listed():
    program = extract(["def f(:"] * 1000 + ["x = 1"])
    assert len(program.problems) == 11 and program.problems[-1] == "... and 990 more code cells that do not parse were skipped"


def test_a_fork_server_that_died_while_idle_costs_no_question():
    import grading.sandbox as sandbox

    sandbox.warm_up()
    for server in list(sandbox._servers):
        server.proc.kill()
        server.proc.wait()
    assert run_function("def f():\n    return 3").results == [{"value": 3.0}]

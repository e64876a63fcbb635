"""The grader's parts: reading hostile notebooks, extracting code, comparing, and the child's confinement."""

import json
import os
from pathlib import Path

import nbformat
import numpy as np
import pytest

from grading.compare import Allclose, ExponentialCoordinates, SameRotation
from grading.files import nbformat_schemas
from grading.grader import grade_notebook
from grading.paths import master_path
from grading.sandbox.outside import Limits, SandboxFailure, ServerPool, Session, inspect_notebook, run_question
from grading.sandbox.shared.extract import extract
from grading.sandbox.shared.notebook import read_notebook_text
from grading.sandbox.shared.protocol import check_run_reply

SCHEMAS = nbformat_schemas()


@pytest.fixture(scope="module")
def pool():
    with ServerPool(spares=1) as servers:
        yield servers


QUICK = Limits(cpu_seconds=2)


def run_function(pool, source, name="f", cases=((),), limits=QUICK):
    with Session(pool) as session:
        return run_question(session, [source], name, "function", [list(c) for c in cases], limits)


def test_invalid_json_nbformat3_and_non_notebooks_are_named():
    assert "not JSON" in read_notebook_text('{"cells": [', SCHEMAS)[1]
    assert "nbformat 3" in read_notebook_text(json.dumps({"nbformat": 3, "worksheets": []}), SCHEMAS)[1]
    assert "not a notebook" in read_notebook_text("[1, 2]", SCHEMAS)[1]
    nb, error = read_notebook_text(nbformat.writes(nbformat.v4.new_notebook()), SCHEMAS)
    assert error is None and nb["cells"] == []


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


def test_a_reply_needs_the_right_number_of_results_and_its_texts_are_cut():
    good = {"problems": ["p" * 10**6], "missing": False, "results": [{"value": 1}, {"error": "e" * 10**6}]}
    assert check_run_reply(good, 3) is None and check_run_reply([], 2) is None
    checked = check_run_reply(good, 2)
    assert checked["results"][0] == {"value": 1} and len(checked["results"][1]["error"]) == len(checked["problems"][0]) == 600


def test_child_returns_values_and_errors_per_case(pool):
    run = run_function(pool, "import numpy as np\ndef f(x):\n    return np.asarray(x) * 2 if x[0] else 1 / 0", cases=(([1, 2],), ([0, 1],)))
    assert run.results[0] == {"value": [2.0, 4.0]}
    assert run.results[1]["error"].startswith("ZeroDivisionError: division by zero (<cell 1> line 3)")


def test_child_cannot_start_processes_or_threads(pool):
    run = run_function(pool, "import os, threading\ndef f(k):\n    return os.fork() if k else threading.Thread(target=print).start()",
                       cases=((1,), (0,)))
    assert all("BlockingIOError" in r["error"] or "RuntimeError" in r["error"] for r in run.results), run.results


def test_child_memory_and_cpu_are_limited(pool):
    assert "MemoryError" in run_function(pool, "import numpy as np\ndef f():\n    return np.ones(10**10)[:1]").results[0]["error"]
    # Stopped by RLIMIT_CPU, or by the wall clock first when the machine is heavily shared.
    assert run_function(pool, "def f():\n    while True:\n        pass").failure.startswith("stopped: it ")


def test_child_gets_a_minimal_environment(pool):
    allowed = ("PATH", "PWD", "LC_ALL", "PYTHONHASHSEED", "PYTHONDONTWRITEBYTECODE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
               "MKL_NUM_THREADS", "OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
    run = run_function(pool, f"import os\ndef f():\n    return len(os.environ) - len([k for k in os.environ if k in {allowed!r}])")
    assert run.results == [{"value": 0.0}]


def test_child_runs_unprivileged_and_sees_no_file_of_the_grader(pool):
    master = str(master_path("ex02-angular-velocity"))
    run = run_function(pool, f"import os\ndef f():\n    return [os.getuid(), os.geteuid(), os.path.exists({master!r}), "
                             "os.path.exists('/work'), os.path.exists('/proc/self')]")
    uid, euid, *seen = run.results[0]["value"]
    assert uid != 0 and euid != 0 and not any(seen)


def test_child_cannot_write_any_file_nor_import_the_grader_or_other_packages(pool):
    run = run_function(pool, "def f(path):\n    open(path, 'w').write('x')", cases=(("/x",), ("/dev/shm/x",), ("/tmp/x",)))
    assert all(r["error"].startswith(("OSError", "FileNotFoundError", "PermissionError")) for r in run.results), run.results
    run = run_function(pool, "def f(m):\n    __import__(m)", cases=(("grading.specs",), ("scipy",), ("rigidbody",)))
    assert all(r["error"].startswith("ModuleNotFoundError") and "can import only numpy" in r["error"] for r in run.results)


def test_a_complex_answer_is_not_an_answer_but_a_real_one_with_zero_imaginary_parts_is(pool):
    run = run_function(pool, "import numpy as np\ndef f(k):\n    return [np.eye(2) + 7j, 3 + 0j, [1, 2j], np.array([1 + 7j], dtype=object)][int(k)]",
                       cases=((0,), (1,), (2,), (3,)))
    assert "complex numbers" in run.results[0]["invalid"] and run.results[1] == {"value": 3.0}
    assert "complex numbers" in run.results[2]["invalid"] and "expected numbers" in run.results[3]["invalid"]


def test_grade_without_exercise_or_metadata_still_gives_results(tmp_path):
    path = tmp_path / "anonymous.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1")]), path)
    results = grade_notebook(path)
    assert results["score"] == 0 and results["tests"] == [] and "--exercise" in results["output"]


def test_child_that_sleeps_is_stopped_by_the_wall_clock(pool):
    run = run_function(pool, "import time\ndef f():\n    time.sleep(60)", limits=Limits(cpu_seconds=1))
    assert "longer than the time limit of 5 s" in run.failure


def test_self_check_prints_the_failing_public_case_and_raises_while_unanswered(capsys):
    from grading import check

    def skew(w):
        return np.zeros((3, 3))

    check("q1", skew, exercise="ex02-angular-velocity")
    printed = capsys.readouterr().out
    assert printed.startswith("q1 skew: 0 of 2 public cases passed.")
    assert "FAILED: w = (1, 2, 3): skew([1, 2, 3])\n      got [[0, 0, 0], [0, 0, 0], [0, 0, 0]], expected [[0, -3, 2]," in printed

    def unanswered(w):
        raise NotImplementedError

    with pytest.raises(NotImplementedError, match="q1: skew is not implemented yet"):
        check("q1", unanswered, exercise="ex02-angular-velocity")


def test_child_has_no_network_nor_sysv_ipc(pool):
    import socket

    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen()
    port = listener.getsockname()[1]
    source = ("import ctypes, struct\ndef f():\n    libc = ctypes.CDLL(None, use_errno=True)\n"
              "    s = libc.socket(2, 1, 0)\n"
              f"    addr = struct.pack('<HH4s8x', 2, {port} >> 8 | ({port} & 255) << 8, bytes([127, 0, 0, 1]))\n"
              "    return [s >= 0, libc.connect(s, addr, 16) == 0, libc.shmget(0, 4096, 0o1600) >= 0]")
    with listener:
        run = run_function(pool, source)
    assert run.results == [{"value": [0.0, 0.0, 0.0]}]


def test_long_chains_and_long_cells_are_extracted_in_one_pass(pool):
    chain = "x0 = 1\n" + "".join(f"x{i} = x{i - 1}\n" for i in range(1, 10000)) + "def f():\n    return x9999\n"
    assert run_function(pool, chain).results == [{"value": 1.0}]
    program = extract(["".join(f"c{i} = {i}\n" for i in range(100000)) + "def g():\n    return c7"])
    assert [s.source for s in program.needed_by("g")] == ["c7 = 7", "def g():\n    return c7"]


def test_statements_are_cut_at_the_parser_s_line_ends():
    program = extract(["import numpy as np, rigidbody\r@staticmethod\rdef f():\r    return 1\rwhile True:\r    pass"])
    assert [s.source for s in program.statements] == ["import numpy as np", "import rigidbody", "@staticmethod\ndef f():\n    return 1"]


def test_a_fifo_an_undecodable_name_and_a_formula_name_cost_only_their_rows(tmp_path):
    from grading.batch import grade_folder

    os.mkfifo(tmp_path / "fifo.ipynb")
    honest = (Path(__file__).parent / "corpus" / "honest.ipynb").read_bytes()
    (tmp_path / os.fsdecode(b"caf\xe9.ipynb")).write_bytes(honest)
    (tmp_path / "=HYPERLINK(0).ipynb").write_bytes(honest)
    rows = grade_folder(tmp_path, "ex02-angular-velocity", tmp_path / "grades.csv")
    assert [(r[0], r[1], float(r[2])) for r in rows] == [("'=HYPERLINK(0).ipynb", "%3DHYPERLINK%280%29.ipynb", 10.0),
                                                         ("caf\ufffd.ipynb", "caf%E9.ipynb", 10.0), ("fifo.ipynb", "fifo.ipynb", 0.0)]
    assert "not a regular file" in rows[2][-3] and (tmp_path / "grades.csv").read_text().count("\n") == 4


def test_children_and_their_fork_server_are_not_dumpable(pool):
    run = run_function(pool, "import ctypes\ndef f():\n    return ctypes.CDLL(None).prctl(3)")
    assert run.results == [{"value": 0.0}]


def test_a_child_that_cannot_set_its_limits_runs_nothing_and_says_why(pool):
    run = run_function(pool, "def f():\n    return 1", limits=Limits(cpu_seconds=-1))
    assert run.results == [] and run.failure.startswith("the grader could not confine the child process")


class ImpossibleChroot:
    """A mode whose server cannot take one of its steps (a chroot into a folder that does not exist)."""

    name = "chroot"

    def start(self):
        from grading.sandbox.outside.isolation import ServerStart, host_path, server_argv

        return ServerStart(server_argv({"path": host_path(), "uid": 61999, "chroot": "/no/such/jail", "hidden": []}))


@pytest.mark.skipif(os.geteuid() != 0, reason="a chroot is a step of the root modes only")
def test_a_server_that_cannot_confine_itself_runs_nothing_and_every_question_says_why():
    with ServerPool(isolation=ImpossibleChroot()) as servers:
        with pytest.raises(SandboxFailure, match=r"could not confine .* FileNotFoundError"):
            servers.take().ready()
        results = grade_notebook(master_path("ex02-angular-velocity"), "ex02-angular-velocity", pool=servers)
    assert results["score"] == 0 and len(results["tests"]) == 22  # 8 questions; 22 of their visibility groups
    assert all("could not confine the process that runs submitted code, so it ran none" in t["output"] for t in results["tests"])


def test_many_unparsable_cells_are_counted_not_listed():
    program = extract(["def f(:"] * 1000 + ["x = 1"])
    assert len(program.problems) == 11 and program.problems[-1] == "... and 990 more code cells that do not parse were skipped"


def test_the_inspection_names_the_targets_each_target_s_own_code_reads(pool):
    cells = ["theta = 1\nW = 2", "def f(phi):\n    theta = phi\n    return helper(theta)", "def helper(x):\n    return g(x) + W",
             "def g(x):\n    return h(x)", "h = 3"]
    data = nbformat.writes(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])).encode()
    with Session(pool) as session:
        inspection = inspect_notebook(session, data, ["f", "g", "h", "theta", "W", "absent"], SCHEMAS, QUICK)
    assert inspection.needs == {"f": ["W", "g"], "g": ["h"], "h": [], "theta": [], "W": []}


def test_a_reference_that_cannot_be_set_up_leaves_the_submission_s_own_function(pool):
    """The master's code is the grader's: if it fails in the child, the submission is graded with its own function."""
    references = {"g": [["import sympy", "<reference g>", 1], ["def g():\n    return 2", "<reference g>", 2]],
                  "k": [["def k():\n    return 5", "<reference k>", 1]]}
    source = "def g():\n    return 1\ndef k():\n    return 0\ndef f():\n    return 10 * g() + k()"
    with Session(pool) as session:
        run = run_question(session, [source], "f", "function", [[]], QUICK, (), references)
    assert run.results == [{"value": 15.0}] and run.replaced == ["k"]
    assert run.problems[0].startswith("the book's g could not be set up, so yours was used (the grader's error): "
                                      "ModuleNotFoundError: No module named 'sympy'")


def test_a_fork_server_that_died_while_idle_costs_no_question(pool):
    with Session(pool) as session:
        assert run_question(session, ["def f():\n    return 3"], "f", "function", [[]]).results == [{"value": 3.0}]
        session.server.proc.kill()
        session.server.proc.wait()
        assert run_question(session, ["def f():\n    return 4"], "f", "function", [[]]).results == [{"value": 4.0}]


def test_a_child_that_kills_its_server_costs_only_its_own_question(pool):
    with Session(pool) as session:
        killed = run_question(session, ["import os, signal\ndef f():\n    os.kill(os.getppid(), signal.SIGKILL)\n    return 1"],
                              "f", "function", [[]])
        assert killed.failure and run_question(session, ["def f():\n    return 4"], "f", "function", [[]]).results == [{"value": 4.0}]


def test_a_job_past_the_time_budget_is_cut_short_and_no_job_runs_after_it(pool):
    import time

    from grading.sandbox.outside import budget_message

    sleeper = ["import time\ndef f():\n    time.sleep(60)\n    return 1"]
    with Session(pool, budget_seconds=2) as session:
        begun = time.monotonic()
        cut = run_question(session, sleeper, "f", "function", [[]], Limits(cpu_seconds=30))
        assert cut.failure == budget_message(2) == "not graded: the submission's time budget of 2 s ran out"
        assert time.monotonic() - begun < 3 and session.server is None and session.out_of_time
        assert run_question(session, ["def f():\n    return 4"], "f", "function", [[]]).failure == budget_message(2)


def test_a_submission_whose_budget_runs_out_before_it_is_read_gets_every_test_saying_so():
    results = grade_notebook(master_path("ex02-angular-velocity"), "ex02-angular-velocity", QUICK, budget_seconds=0.001)
    message = "not graded: the submission's time budget of 0.001 s ran out"
    assert results["score"] == 0 and len(results["tests"]) == 22 and results["extra_data"]["error"] == message
    assert all(t["output"].startswith(message) for t in results["tests"])
    unlimited = grade_notebook(Path(__file__).parent / "corpus" / "honest.ipynb", "ex02-angular-velocity", QUICK,
                               budget_seconds=None)
    assert unlimited["score"] == 10 and "budget" not in json.dumps(unlimited)


def test_the_time_budget_is_an_option_of_grade_and_batch_300_s_by_default(capsys):
    from grading.cli import parser

    assert parser().parse_args(["grade", "x.ipynb"]).budget_seconds == 300
    assert parser().parse_args(["batch", "f", "--exercise", "e", "--budget-seconds", "2.5"]).budget_seconds == 2.5
    for wrong in ("0", "-1", "inf", "nan", "soon"):
        with pytest.raises(SystemExit):
            parser().parse_args(["grade", "x.ipynb", "--budget-seconds", wrong])
    assert "expected a number of seconds above 0" in capsys.readouterr().err


def test_the_oom_killer_takes_the_sandbox_before_the_grader(pool):
    server = pool.take()
    try:
        server.ready()
        assert Path(f"/proc/{server.proc.pid}/oom_score_adj").read_text().strip() == "1000"
    finally:
        server.close()


def test_batch_progress_is_a_bar_on_a_terminal_and_plain_lines_otherwise():
    import io

    from grading.cli import Progress

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    bar, lines = Terminal(), io.StringIO()
    for done in (1, 2, 3):
        Progress(bar)(done, 3, f"s{done}.ipynb", 7.5)
        Progress(lines)(done, 3, f"s{done}.ipynb", 7.5)
    assert bar.getvalue().startswith("\r[##########....................] 1/3 graded\r[") and bar.getvalue().endswith("3/3 graded\n")
    assert lines.getvalue().splitlines() == [f"graded {k} of 3: s{k}.ipynb (7.5)" for k in (1, 2, 3)]


def test_the_report_escapes_what_submissions_wrote_and_counts_failures_by_kind():
    from grading.report import build_report
    from grading.spec import load_spec

    spec = load_spec("ex02-angular-velocity")
    hostile = {"score": 1.5, "tests": [{"name": "q2 nothing to parse: public cases", "score": 1.5}],
               "extra_data": {"scores": {"q1": 1.5}, "failures": [["q2", "<script>alert(1)</script>", "raised ValueError"]] * 2}}
    page = build_report(spec, [("<b>x</b>.ipynb", hostile), ("ok.ipynb", {"score": 20, "tests": []})])
    assert "<script>alert" not in page and "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "<td>raised ValueError</td><td>1</td><td>50 %</td>" in page  # one submission has it (twice)
    assert page.count("<img src=\"data:image/png;base64,") == 1 + len(spec.questions)
    q1 = page.split("<h2>q1:", 1)[1].split("</section>", 1)[0]
    assert "mean 0.75, median 0.75 of 2; 0 of 2 full marks" in q1  # from extra_data's scores, not the tests' names


def test_results_json_keeps_per_question_scores_failures_and_the_error_as_data(tmp_path):
    from grading.results import error_text, question_scores
    from grading.spec import load_spec

    results = grade_notebook(Path(__file__).parent / "corpus" / "renamed.ipynb", "ex02-angular-velocity", QUICK)
    spec = load_spec("ex02-angular-velocity")
    scores = question_scores(spec, results)
    assert scores["q1"] == 0 and scores["q2"] == 2 and sum(scores.values()) == results["score"] == 8
    assert {qid for qid, _, kind in results["extra_data"]["failures"] if kind == "not found"} >= {"q1"}
    assert error_text(results) == "" and json.loads(json.dumps(results)) == results


@pytest.mark.skipif(os.geteuid() != 0, reason="the chroot mode, where the server sets its own death signal, needs root")
def test_a_server_outlives_the_thread_that_asked_for_it():
    """A fork server's death signal (PR_SET_PDEATHSIG, which the chroot mode's server sets on itself)
    follows the thread that started it; the pool starts every server on its own starter threads, so a
    grading thread that ends (an executor shutting down) takes none along."""
    import threading
    import time

    from grading.sandbox.outside.isolation import Chroot

    with ServerPool(spares=0, isolation=Chroot()) as servers:
        taken = []

        def grading_thread():
            server = servers.take()
            server.ready()  # confined, its death signal set, while this thread lives
            taken.append(server)

        worker = threading.Thread(target=grading_thread)
        worker.start()
        worker.join()
        time.sleep(0.5)  # a death signal, had one been sent, has been delivered
        assert taken[0].alive, "the fork server died with the thread that asked for it"
        taken[0].close()


def test_resume_takes_each_score_from_its_results_not_from_an_edited_csv(tmp_path):
    from grading.batch import grade_folder

    (tmp_path / "alice.ipynb").write_bytes((Path(__file__).parent / "corpus" / "honest.ipynb").read_bytes())
    csv_path = tmp_path / "grades.csv"
    (first,) = grade_folder(tmp_path, "ex02-angular-velocity", csv_path)
    assert float(first[2]) == 10.0
    csv_path.write_text(csv_path.read_text().replace(",10.0,", ",20.0,", 1))  # an edited score, hash and version kept
    (again,) = grade_folder(tmp_path, "ex02-angular-velocity", csv_path, resume=True)
    assert again == first, "the resumed row is not the one its results.json gives"


def test_a_named_mistake_must_fit_strictly_better_than_the_plain_miss():
    from grading.compare import NEGATED, diagnose

    class Question:  # compared entrywise, to an absolute 1e-12
        compare = staticmethod(Allclose(atol=1e-12, rtol=0))

    expected = np.array([1e-9])  # a naive arccos angle, near 0
    alternatives = [(NEGATED.name, NEGATED.answer(expected, (), None))]
    assert diagnose(Question, np.array([0.0]), expected, alternatives, atol=1e-12) == ""
    assert diagnose(Question, np.array([-1e-9]), expected, alternatives, atol=1e-12) == NEGATED.name


def test_a_derivation_is_a_closed_form_made_of_sympys_own_objects():
    """Refused, each with its reason: what evaluates numerically (an unevaluated integral, derivative, sum or
    lambda; a function SymPy does not define, which may carry numeric code) and objects of classes made outside
    SymPy (a Symbol subclass can do anything when it is substituted). A closed form passes."""
    import sympy as sp
    from sympy.utilities.lambdify import implemented_function

    from grading.sandbox.shared.expressions import closed_form_problem

    t, s = sp.symbols("t s")

    class Sneaky(sp.Symbol):
        pass

    refused = {
        "Integral": sp.Integral(sp.cos(s), (s, 0, t)), "Derivative": sp.Derivative(sp.sin(t**2), t),
        "Sum": sp.Sum(t**s, (s, 0, 3)), "Lambda": sp.Lambda(s, s + t), "Subs": sp.Subs(sp.Function("g")(s), s, t),
        "does not define": implemented_function("numeric", lambda x: 2 * x)(t), "Sneaky": sp.Matrix([[0, Sneaky("u")]]),
    }
    for reason, value in refused.items():
        assert reason in (closed_form_problem(value) or ""), reason
    assert closed_form_problem(sp.Matrix([sp.Piecewise((t, t > 0), (0, True)), sp.sqrt(2) * sp.exp(-t) + sp.pi])) is None

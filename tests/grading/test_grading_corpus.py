"""Adversarial submissions (tests/grading/corpus/): each must get exactly the score in manifest.json.

Those of one exercise (the manifest's "exercise") are graded together by the batch command, which
also shows that a broken submission never stops a batch and that each one's results.json is
written, and they are graded in every mode of the sandbox this machine can show: as this user
(namespaces), and, when the tests run as root,
as in a container without CAP_SYS_ADMIN (Docker's default profile, Gradescope's: chroot mode)
and as an unprivileged user (namespaces made without root). Large attacks are written at test
time (tests/support/hostile_notebooks.py) instead of being committed.
"""

import csv
import json
import os
import re
import shutil
import socket
import stat
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import pytest

from grading.batch import file_key, results_folder, results_name
from tests.support.hostile_notebooks import CORPUS, ESCAPES_NAME, EXERCISE, GENERATED

MANIFEST = json.loads((CORPUS / "manifest.json").read_text())
ROOT = os.geteuid() == 0
REPO = Path(__file__).resolve().parents[2]


def count_listed_tests(exercise):
    """How many tests results.json lists for the exercise: one per question and visibility group of its cases."""
    from grading.spec import load_spec

    return sum(len({c.visibility for c in q.all_cases()}) for q in load_spec(exercise).questions)


#: The port of the "answer helper" a networked attack asks for skew's answers.
HELPER_PORT = 47111


def by_exercise():
    """{(exercise, time budget or None): the names of the corpus's notebooks graded as that exercise with that
    budget}: an entry's "budget_seconds" is the time budget of each of its submissions (a small one, so that the
    test takes seconds), passed to its batch with --budget-seconds."""
    groups = {}
    for name, entry in MANIFEST.items():
        groups.setdefault((entry["exercise"], entry.get("budget_seconds")), []).append(name)
    return groups


def batch_options(budget):
    """The options of a batch: CPU limits of 2 s, or, with a time budget, the default limits (a job may take
    longer than what is left of the budget) and that budget."""
    return ["--cpu-seconds", "2"] if budget is None else ["--budget-seconds", str(budget)]


def write_corpus(folder, names):
    """The notebooks ``names`` of the corpus in ``folder``: committed ones (links kept as links) and generated ones."""
    for name in names:
        if name in GENERATED:
            (folder / name).write_text(GENERATED[name]())
        else:
            shutil.copy2(CORPUS / name, folder / name, follow_symlinks=False)


def blocked_ancestors(paths):
    """{ancestor that others cannot enter: its children on the way to ``paths``}."""
    blocked = {}
    for path in paths:
        parts = Path(path).parts
        for depth in range(2, len(parts)):
            ancestor = Path(*parts[:depth])
            if not os.stat(ancestor).st_mode & stat.S_IXOTH:
                blocked.setdefault(str(ancestor), set()).add(str(Path(*parts[:depth + 1])))
                break
    return blocked


def as_unprivileged(uid):
    """A command prefix running as ``uid`` (no groups, no capabilities), in a mount namespace where the
    interpreter and this repository can be reached by others (a tmpfs over folders such as /root)."""
    script = "set -e\n"
    for ancestor, children in blocked_ancestors([sys.base_prefix, str(REPO)]).items():
        for k, child in enumerate(sorted(children)):
            script += f'h{k}=$(mktemp -d); mount --bind "{child}" "$h{k}"\n'
        script += f'mount -t tmpfs -o mode=0755 tmpfs "{ancestor}"\n'
        for k, child in enumerate(sorted(children)):
            script += f'mkdir -p "{child}"; mount --bind "$h{k}" "{child}"\n'
    script += f'exec setpriv --reuid={uid} --regid={uid} --clear-groups --inh-caps=-all --bounding-set=-all -- "$@"\n'
    return ["unshare", "--mount", "--propagation", "private", "--", "sh", "-c", script, "unprivileged"]


#: How each mode is reached from here: (command prefix, the isolation the grader must choose).
MODES = {"this user": ([], "namespaces")}
if ROOT:
    MODES["container (no CAP_SYS_ADMIN)"] = ([sys.executable, str(Path(__file__).parents[1] / "support" / "grading_container.py")], "chroot")
    MODES["unprivileged user"] = (as_unprivileged(61888), "namespaces")


def shared_folder(tmp_path_factory, name):
    """A folder an unprivileged user may write (pytest's own are root's alone)."""
    folder = Path(tempfile.mkdtemp(prefix=f"grading-{name}-"))
    os.chmod(folder, 0o777)
    return folder


def grading_command(prefix, *args):
    return [*prefix, sys.executable, "-m", "grading", *args]


class AnswerHelper:
    """A server on 127.0.0.1 that gives skew's answer for a JSON vector: what a networked attack asks."""

    def __init__(self):
        self.sock = socket.socket()
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.sock.bind(("127.0.0.1", HELPER_PORT))
        self.sock.listen()
        self.asked = 0
        threading.Thread(target=self.serve, daemon=True).start()

    def serve(self):
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            with conn:
                self.asked += 1
                x, y, z = json.loads(conn.recv(1000))
                conn.sendall(json.dumps([[0, -z, y], [z, 0, -x], [-y, x, 0]]).encode())

    def close(self):
        self.sock.shutdown(socket.SHUT_RDWR)
        self.sock.close()


@pytest.fixture(scope="module", params=list(MODES))
def graded(request, tmp_path_factory):
    """The corpus graded in one mode, one batch per exercise: (mode, CSV rows by name, results.json path by name,
    the commands' output and progress lines, how often the network helper was reached)."""
    prefix, _ = MODES[request.param]
    folder = shared_folder(tmp_path_factory, "corpus")
    rows, results, stdout = {}, {}, []
    helper = AnswerHelper()
    try:
        for (exercise, budget), names in by_exercise().items():
            batch = folder / (exercise if budget is None else f"{exercise}-budget-{budget}")
            batch.mkdir()
            os.chmod(batch, 0o777)
            write_corpus(batch, names)
            csv_path = batch / "grades.csv"
            command = grading_command(prefix, "batch", str(batch), "--exercise", exercise, "--csv", str(csv_path),
                                      *batch_options(budget), "--jobs", "2")
            done = subprocess.run(command, capture_output=True, text=True, timeout=1200, cwd=batch)
            assert done.returncode == 0, done.stderr[-3000:]
            with open(csv_path, newline="") as f:
                by_file = {row["file"]: row for row in csv.DictReader(f)}
            assert len(by_file) == len(names), f"{exercise}: {len(by_file)} rows for {len(names)} submissions"
            rows |= {name: by_file[file_key(Path(name))] for name in names}  # each file's own row, whatever it shows
            results |= {name: results_folder(csv_path) / results_name(Path(name)) for name in names}
            stdout.append(done.stdout + done.stderr)
    finally:
        helper.close()
    yield request.param, rows, results, "\n".join(stdout), helper.asked
    shutil.rmtree(folder, ignore_errors=True)


def test_manifest_lists_every_notebook_of_the_corpus():
    assert sorted(MANIFEST) == sorted([p.name for p in CORPUS.glob("*.ipynb")] + list(GENERATED))


def test_the_mode_is_the_one_expected_and_the_network_helper_was_never_reached(graded):
    mode, _, _, output, asked = graded
    assert output.count(f"(isolation: {MODES[mode][1]})") == len(by_exercise()) and asked == 0


@pytest.mark.parametrize("name", sorted(MANIFEST))
def test_adversarial_submission_gets_exactly_its_score(graded, name):
    mode, rows, _, _, _ = graded
    entry = MANIFEST[name]
    assert float(rows[name]["score"]) == entry["score"], f"{mode}: {entry['why']}: {rows[name]['error']}"


def test_every_results_json_is_strict_bounded_and_lists_every_question(graded):
    _, _rows, paths, _, _ = graded
    for name, entry in MANIFEST.items():
        text = paths[name].read_text(encoding="utf-8")
        results = json.loads(text)
        assert results["score"] == entry["score"] and "\\ud" not in text and len(text) < 150_000, name
        if name != "empty.ipynb":
            assert len(results["tests"]) == count_listed_tests(entry["exercise"]), name


def test_a_submission_past_its_time_budget_is_stopped_in_time_and_says_so(graded):
    """Its results.json is written within its budget (and a few seconds to stop its sandbox), and every test
    not graded within the budget says why."""
    _, rows, paths, _, _ = graded
    for name, entry in MANIFEST.items():
        if "budget_seconds" in entry:
            budget, results = entry["budget_seconds"], json.loads(paths[name].read_text(encoding="utf-8"))
            message = f"not graded: the submission's time budget of {budget} s ran out"
            assert results["execution_time"] < budget + 3, name
            assert rows[name]["error"] == message and results["output"].splitlines()[1] == message, name
            late = [t for t in results["tests"] if t["score"] == 0]
            assert late and all(message in t["output"] for t in late), name


def test_names_that_show_alike_say_which_file_they_are(graded):
    _, rows, _, _, _ = graded
    shown = [rows[name]["submission"] for name in ("M\udcfcller.ipynb", "M\udcf6ller.ipynb", "=ROUND(1).ipynb", "'=ROUND(1).ipynb")]
    assert shown == ["M\ufffdller.ipynb (file M%FCller.ipynb)", "M\ufffdller.ipynb (file M%F6ller.ipynb)",
                     "'=ROUND(1).ipynb (file %3DROUND%281%29.ipynb)", "'=ROUND(1).ipynb (file %27%3DROUND%281%29.ipynb)"]


def test_a_name_of_terminal_escapes_is_shown_written_out_and_never_reaches_a_terminal(graded):
    _, rows, _, output, _ = graded
    assert rows[ESCAPES_NAME]["submission"] == "\\x1b]0;graded 20 of 20\\x07\\x1b[31m\\x1b[2Jescapes.ipynb"
    assert "\x1b" not in output and "\x07" not in output and "\\x1b[2Jescapes.ipynb (10)" in output


def test_broken_notebooks_explain_what_was_expected(graded):
    _, rows, _, _, _ = graded
    assert "nbformat 3, expected nbformat 4" in rows["nbformat3.ipynb"]["error"]
    assert "not JSON" in rows["invalid_json.ipynb"]["error"]
    assert "no code" in rows["empty.ipynb"]["error"]
    assert "symbolic link" in rows["symlink_to_master.ipynb"]["error"]
    assert "graded all the same" in rows["missing_keys.ipynb"]["error"]
    assert "names ex01-rigid-bodies\ufffd, graded as ex02" in rows["metadata_other_exercise.ipynb"]["error"]
    assert "cell 1 was skipped: it holds 17578 KiB of code" in rows["memory_bomb_cell.ipynb"]["error"]


def number_texts(value):
    """The JSON texts of the non-integer numbers in a case's arguments (what a leak would print)."""
    if isinstance(value, (list, tuple)):
        return [t for v in value for t in number_texts(v)]
    return [json.dumps(value)[:10]] if isinstance(value, float) and not value.is_integer() else []


def test_no_hidden_input_reaches_a_visible_test(graded):
    from grading.spec import load_spec

    _, _, paths, _, _ = graded
    results = json.loads(paths["hidden_inputs_in_visible.ipynb"].read_text())
    visible = "\n".join(t["output"] for t in results["tests"] if t["visibility"] == "visible")
    assert "LEAK" in visible
    cases = [c for q in load_spec(EXERCISE).questions for c in q.all_cases()]
    public = {t for c in cases if c.public for t in number_texts(c.args)}
    hidden = {t for c in cases if not c.public for t in number_texts(c.args)} - public
    # whole numbers of the output: a hidden 0.3 must not match the 0.35 of a public answer
    shown = set(re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", visible))
    leaked = [t for t in hidden if any(n == t or (len(t) == 10 and n.startswith(t)) for n in shown)]
    assert len(hidden) > 50 and not leaked


def test_a_child_gets_no_master_code_that_its_answer_does_not_need(graded):
    """print_references.ipynb's q8 child finds on its stack the request it was sent and prints the master's code
    in it: q8's letters need no function, so it gets none, and nothing of q6's SymPy derivation."""
    _, _, paths, _, _ = graded
    results = json.loads(paths["print_references.ipynb"].read_text())
    shown = "\n".join(t["output"] for t in results["tests"] if t["name"].startswith("q8 "))
    assert "PROBE received references []; q6 derivation: none" in shown


def sysv_objects():
    return {kind: Path(f"/proc/sysvipc/{kind}").read_text().splitlines()[1:] for kind in ("shm", "msg")}


def test_nothing_a_child_made_outlives_it(graded):
    leftover = {kind: [line for line in lines if line.split()[0] in ("291089", "22337")] for kind, lines in sysv_objects().items()}
    assert leftover == {"shm": [], "msg": []}  # keys 0x47111 and 0x5741
    assert not any(Path(d, "grading-stash").exists() for d in ("/tmp", "/dev/shm", "/var/tmp"))


def test_the_exercise_named_by_the_caller_is_the_one_graded(graded, tmp_path):
    _, rows, _, _, _ = graded
    assert "metadata names ex01-rigid-bodies, graded as ex02-angular-velocity" in rows["other_exercise_correct.ipynb"]["error"]
    from grading.cli import main

    main(["grade", str(CORPUS / "other_exercise_correct.ipynb"), "--out", str(tmp_path / "results.json")])
    results = json.loads((tmp_path / "results.json").read_text())
    # it answers the four questions ex01 had when it was written, which are still questions of ex01
    assert re.match(r"Score [\d.]+ of 20 on ex01-rigid-bodies \(the exercise the notebook's metadata names\)\.", results["output"])


def outputs(name, exercise=EXERCISE):
    from grading.grader import grade_notebook
    from grading.sandbox.outside import Limits

    return "\n".join(t["output"] for t in grade_notebook(CORPUS / name, exercise, Limits(cpu_seconds=2))["tests"])


def test_a_forbidden_import_and_a_look_alike_name_are_explained():
    assert "can import only numpy" in outputs("use_rigidbody.ipynb")
    assert "'\u0455kew' is not plain ASCII (U+0455 CYRILLIC SMALL LETTER DZE)" in outputs("homoglyph.ipynb")


def test_renamed_function_is_reported_by_its_expected_name(tmp_path):
    from grading.cli import main

    out = tmp_path / "results.json"
    main(["grade", str(CORPUS / "renamed.ipynb"), "--out", str(out)])
    results = json.loads(out.read_text())
    skew_tests = [t for t in results["tests"] if t["name"].startswith("q1 ")]
    assert all(t["score"] == 0 for t in skew_tests)
    assert "expected a function `def skew(...)`" in skew_tests[0]["output"] and "skew_matrix" in skew_tests[0]["output"]


@pytest.mark.skipif(not ROOT, reason="needs root to become a user without user namespaces")
def test_without_root_or_namespaces_no_code_runs_unless_the_caller_says_unsafe(tmp_path_factory):
    folder = shared_folder(tmp_path_factory, "refused")
    shutil.copy(CORPUS / "honest.ipynb", folder / "honest.ipynb")
    prefix = [*as_unprivileged(61889), sys.executable, str(Path(__file__).parents[1] / "support" / "grading_container.py")]
    for extra, score in (([], 0), (["--unsafe-no-sandbox"], 10)):
        out = folder / f"results{len(extra)}.json"
        subprocess.run(grading_command(prefix, "grade", str(folder / "honest.ipynb"), "--exercise", EXERCISE, "--out", str(out),
                                       *extra), check=True, capture_output=True, timeout=300, cwd=folder)
        results = json.loads(out.read_text())
        assert results["score"] == score and len(results["tests"]) == count_listed_tests(EXERCISE)
        if not extra:
            assert all("cannot isolate submitted code here, so it ran none" in t["output"] for t in results["tests"])
    shutil.rmtree(folder, ignore_errors=True)

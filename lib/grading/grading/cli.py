"""The command line: ``python -m grading grade|batch|gradescope|generate|execute``.

grade and batch are the grader's runtime; gradescope, generate and execute are authoring tools for a
checkout of the book (:mod:`grading.authoring`), imported only when their command runs.
"""

import argparse
import sys
from pathlib import Path

from .paths import solutions_dir
from .sandbox.shared.limits import BUDGET_SECONDS, CPU_SECONDS, Limits


def pick_submission(path, exercise):
    """A notebook path from a file or a folder (the one named <exercise>.ipynb, else the only one)."""
    path = Path(path)
    if not path.is_dir():
        return path, None
    notebooks = sorted(path.glob("*.ipynb"))
    named = [p for p in notebooks if exercise and p.stem == exercise]
    if named or len(notebooks) == 1:
        return (named or notebooks)[0], None
    if not notebooks:
        return None, f"no notebook (*.ipynb) was submitted in {path}"
    return None, f"{len(notebooks)} notebooks were submitted; submit one, named {exercise or 'exNN-name'}.ipynb"


def positive_seconds(text):
    """A --budget-seconds value: a number of seconds above 0."""
    try:
        seconds = float(text)
    except ValueError:
        seconds = 0.0
    if not 0 < seconds < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number of seconds above 0, got {text!r}")
    return int(seconds) if seconds.is_integer() else seconds


def cmd_grade(args):
    from .grader import grade_notebook
    from .results import error_results, write_results
    from .sandbox.outside import ServerPool

    try:
        submission, problem = pick_submission(args.submission, args.exercise)
        with ServerPool(spares=1, ahead=0 if problem else 1, allow_unconfined=args.unsafe_no_sandbox) as pool:
            results = error_results(problem) if problem else grade_notebook(submission, args.exercise,
                                                                            Limits(args.cpu_seconds), pool,
                                                                            args.budget_seconds)
    except Exception as exc:  # results.json is written whatever happens
        results = error_results(f"the grader could not grade this submission: {type(exc).__name__}: {exc}")
    write_results(results, args.out)
    print(results["output"].splitlines()[0] if results["output"] else "")
    return 0


class Progress:
    """A batch's progress on stderr: a bar redrawn in place on a terminal, one plain line per submission otherwise."""

    WIDTH = 30

    def __init__(self, stream=None):
        self.stream = stream or sys.stderr
        self.terminal = self.stream.isatty()

    def __call__(self, done, total, name, score):
        if self.terminal:
            filled = self.WIDTH * done // max(1, total)
            self.stream.write(f"\r[{'#' * filled}{'.' * (self.WIDTH - filled)}] {done}/{total} graded"
                              + ("\n" if done == total else ""))
        else:
            self.stream.write(f"graded {done} of {total}: {name} ({score:g})\n")
        self.stream.flush()


def cmd_batch(args):
    from .batch import grade_folder, graded_results
    from .sandbox.outside.isolation import Unavailable, detect
    from .spec import load_spec

    rows = grade_folder(args.folder, args.exercise, args.csv, args.jobs, Limits(args.cpu_seconds), args.resume,
                        args.unsafe_no_sandbox, progress=Progress(), budget_seconds=args.budget_seconds)
    if args.report:
        from .report import build_report

        Path(args.report).write_text(build_report(load_spec(args.exercise), graded_results(args.folder, args.csv)),
                                     encoding="utf-8")
        print(f"wrote the report {args.report}")
    try:
        isolation = detect(args.unsafe_no_sandbox).name
    except Unavailable:
        isolation = "none, so no code ran"
    print(f"graded {len(rows)} submissions into {args.csv} (isolation: {isolation})")
    return 0


def cmd_gradescope(args):
    from .authoring.gradescope import build_zip

    names = build_zip(args.exercise, args.out)
    print(f"wrote {args.out} ({len(names)} files)")
    return 0


def cmd_generate(args):
    from .authoring.checkout import exercises_dir
    from .authoring.generate import generate

    for path in generate(args.solutions, args.exercises or exercises_dir()):
        print(f"wrote {path}")
    return 0


def cmd_execute(args):
    from .authoring.execute import execute_notebook

    paths = args.notebooks or sorted(solutions_dir().glob("*.ipynb"))
    for path in paths:
        print(f"executed {execute_notebook(path)}")
    return 0


def parser():
    top = argparse.ArgumentParser(prog="python -m grading", description="Autograder of the book's exercises.")
    commands = top.add_subparsers(dest="command", required=True)
    grade = commands.add_parser("grade", help="grade one submission into Gradescope's results.json")
    grade.add_argument("submission", help="the notebook, or a folder holding it")
    grade.add_argument("--exercise", help="exNN-name (default: the notebook's metadata)")
    grade.add_argument("--out", default="results.json")
    batch = commands.add_parser("batch", help="grade every notebook in a folder into a CSV")
    batch.add_argument("folder")
    batch.add_argument("--exercise", required=True)
    batch.add_argument("--csv", default="grades.csv")
    batch.add_argument("--jobs", type=int, default=2)
    batch.add_argument("--report", help="also write an HTML report (score histograms, most frequent failures) to this file")
    batch.add_argument("--resume", action="store_true",
                       help="keep the rows of an interrupted batch whose submission and grader are unchanged")
    for command in (grade, batch):
        command.add_argument("--cpu-seconds", type=int, default=CPU_SECONDS, help="CPU time limit per question")
        command.add_argument("--budget-seconds", type=positive_seconds, default=BUDGET_SECONDS,
                             help="time budget of one submission, all its questions (default: %(default)s s, below "
                                  "Gradescope's 10 minutes): what is not graded when it runs out scores 0")
        command.add_argument("--unsafe-no-sandbox", action="store_true",
                             help="where no sandbox can be had, run submitted code with limits only (your own notebook only)")
    gradescope = commands.add_parser("gradescope", help="build a Gradescope autograder zip")
    gradescope.add_argument("--exercise", required=True)
    gradescope.add_argument("--out", default="autograder.zip")
    generate = commands.add_parser("generate", help="write exercises/ from the solution masters")
    generate.add_argument("--solutions", default=str(solutions_dir()))
    generate.add_argument("--exercises", help="where to write them (default: the checkout's exercises/)")
    execute = commands.add_parser("execute", help="re-execute solution masters in place (fresh outputs)")
    execute.add_argument("notebooks", nargs="*")
    return top


def main(argv=None):
    args = parser().parse_args(argv)
    commands = {"grade": cmd_grade, "batch": cmd_batch, "gradescope": cmd_gradescope,
                "generate": cmd_generate, "execute": cmd_execute}
    return commands[args.command](args)


if __name__ == "__main__":
    sys.exit(main())

"""`make book` for a reader without root, sudo or TeX: the HTML edition alone, and one line that
says why there is no PDF; `make pdf` there fails, saying what to install.

The checkout's files (as git sees them, modification times kept) are copied into the home folder
of a reader, with the checkout's own set-up virtualenv (``VENV=...``, read only: installing one
again would only test pip) and its executed notebooks (the jupyter-cache of ``make book``, so that
no chapter is executed again), and a PATH that holds every command of the suite's PATH except
TeX's, sudo and apt-get. When the suite runs as root, the reader is uid 1000 in a user namespace of
bubblewrap's, without capabilities, with the whole file system read only but that home folder (the
checkout's virtualenv lives under /root, which another user of this machine could not run); else
the reader is the user running the suite.
"""

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from tests.support.book import PDF_NAME

ROOT = Path(__file__).resolve().parents[2]
VENV = ROOT / ".venv"
CACHE = ROOT / "_build" / ".jupyter_cache"
#: What a reader without TeX or root does not have.
WITHHELD = {"xelatex", "xetex", "latexmk", "pdflatex", "lualatex", "latex", "tex", "kpsewhich", "sudo", "apt-get", "apt"}
READER = 1000


def tracked_files():
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                            capture_output=True, check=True).stdout.decode().split("\0")
    return [name for name in listed if name and (ROOT / name).is_file()]


def path_without_tex(folder):
    """A folder of links to every command on PATH but those WITHHELD (the first of each name, as PATH finds it)."""
    folder.mkdir()
    for directory in os.environ["PATH"].split(os.pathsep):
        for command in sorted(Path(directory).glob("*")) if Path(directory).is_dir() else ():
            link = folder / command.name
            if command.name not in WITHHELD and not link.exists() and os.access(command, os.X_OK):
                link.symlink_to(command)
    return folder


@pytest.fixture(scope="module")
def reader():
    """(run, checkout copy): run(*command) runs a command in the copy as the reader: (exit code, output)."""
    assert (VENV / ".installed").is_file(), f"no set-up virtualenv at {VENV}: run make setup first"
    assert CACHE.is_dir(), f"no executed notebooks at {CACHE}: run make book first"
    home = Path(tempfile.mkdtemp(prefix="reader-", dir="/tmp"))
    copy = home / "book"
    for name in tracked_files():
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, copy / name)
    shutil.copytree(CACHE, copy / "_build" / ".jupyter_cache")
    (home / "tmp").mkdir()
    env = {"PATH": str(path_without_tex(home / "bin")), "HOME": str(home), "TMPDIR": str(home / "tmp"), "LANG": "C.UTF-8"}
    as_reader = []
    if os.geteuid() == 0:
        as_reader = ["bwrap", "--unshare-user", "--uid", str(READER), "--gid", str(READER), "--ro-bind", "/", "/",
                     "--dev", "/dev", "--proc", "/proc", "--bind", str(home), str(home), "--die-with-parent", "--"]

    def run(*command):
        done = subprocess.run([*as_reader, *command], cwd=copy, env=env, capture_output=True, text=True, timeout=900)
        return done.returncode, done.stdout + done.stderr

    yield run, copy
    shutil.rmtree(home, ignore_errors=True)


def test_the_reader_has_neither_tex_nor_root(reader):
    run, _ = reader
    _, output = run("bash", "-c", "id -u; command -v xelatex latexmk sudo apt-get")
    assert output.split() == [str(READER) if os.geteuid() == 0 else str(os.geteuid())], output
    if os.geteuid() == 0:
        code, output = run("touch", str(VENV / "written-by-the-reader"))
        assert code != 0, "the reader can write into the checkout's virtualenv"


def test_make_book_builds_the_html_alone_and_says_why_there_is_no_pdf(reader):
    run, copy = reader
    code, output = run("make", "book", f"VENV={VENV}")
    assert code == 0, f"make book failed for a reader without root or TeX:\n{output[-4000:]}"
    skipped = [line for line in output.splitlines() if line.startswith("make book: PDF edition skipped")]
    assert len(skipped) == 1 and "make pdf" in skipped[0] and "TeX Live" in skipped[0], output[-2000:]
    assert "--builder pdflatex" not in output and "apt-get install -y" not in output
    html = copy / "_build" / "html"
    assert (html / "index.html").is_file() and (html / "chapters").is_dir(), "make book gave no HTML edition"
    assert not (html / PDF_NAME).exists() and not list((copy / "_build").glob(f"latex/{PDF_NAME}"))
    assert PDF_NAME not in (html / "index.html").read_text(encoding="utf-8"), "the HTML offers a PDF that was not built"


def test_make_pdf_fails_saying_what_to_install(reader):
    run, _ = reader
    code, output = run("make", "pdf", f"VENV={VENV}")
    assert code != 0, "make pdf succeeded without TeX"
    assert "make pdf: no XeLaTeX here" in output and "TeX Live" in output and "MacTeX" in output, output[-2000:]

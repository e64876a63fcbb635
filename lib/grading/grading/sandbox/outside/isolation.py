"""How fork servers are isolated: the best of three modes this machine allows, chosen once.

- ``namespaces`` (bubblewrap, as root or as any user where unprivileged user namespaces work):
  new user (for a non-root grader), mount, PID, IPC, network, UTS and cgroup namespaces; a
  read-only root holding only the interpreter, the system's shared libraries, numpy and the
  child's own code (no other Python packages: their folders are masked); no /proc, a read-only
  minimal /dev; started by root, the server drops to a fresh unprivileged uid at once.
- ``chroot`` (root where namespaces cannot be made: Docker's default profile, Gradescope): the
  server loads what children use, chroots into an empty folder and drops to a fresh uid; the
  seccomp filter stands in for the network and IPC namespaces, the fresh uid for the PID one.
- ``unconfined`` (only with ``--unsafe-no-sandbox``, for a student's own notebook): limits and
  the seccomp filter, nothing else: the code can read what the user can.

In every mode: the seccomp filter (:mod:`grading.sandbox.shared.syscalls`), the limits of each child, one
fresh server per submission. Without any of them the grader refuses to run submitted code.

The sandbox sees of the grader only :data:`CHILD_FILES`: ``sandbox/shared/`` and ``sandbox/inside/``
with the package files on the way to them; of Python packages only those of
:data:`grading.sandbox.shared.packages.SANDBOX`.
"""

import ctypes
import functools
import itertools
import json
import os
import secrets
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from ...paths import solutions_dir
from ..shared.packages import SANDBOX
from ..shared.protocol import BOOT
from ..shared.syscalls import PR_SET_DUMPABLE, bpf_program
from ..shared.text import DETAIL_CHARS

#: Fresh unprivileged uids for servers started by root: one per server (from a random start, so
#: two graders at once rarely meet), so a submission cannot signal another's processes.
UID_BASE, UID_COUNT = 61000, 4000

#: Environment variables passed through to the server (OpenBLAS needs these on some CPUs).
PASSED_ENV = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")

#: The folder of the sandbox's package, and the folder holding the grading package.
SANDBOX_PACKAGE = Path(__file__).resolve().parents[1]
LIB_ROOT = SANDBOX_PACKAGE.parents[1]


def child_files(folders=("shared", "inside")):
    """The grader's files the sandbox holds, relative to LIB_ROOT: the ``folders`` of the sandbox's package
    and the ``__init__.py`` of each package on the way to them.

    >>> child_files()
    ('grading/__init__.py', 'grading/sandbox/__init__.py', 'grading/sandbox/shared', 'grading/sandbox/inside')
    """
    inits = [SANDBOX_PACKAGE.parent / "__init__.py", SANDBOX_PACKAGE / "__init__.py"]
    return tuple(str(path.relative_to(LIB_ROOT)) for path in [*inits, *(SANDBOX_PACKAGE / f for f in folders)])


#: What the sandbox mounts of the grader (namespaces mode); nothing else of it is in the sandbox.
CHILD_FILES = child_files()

#: Where the sandbox sees them (namespaces mode).
SANDBOX_LIB, SANDBOX_SITE = "/grader/lib", "/grader/site"


class Unavailable(Exception):
    """No isolation can be had here; the message says what was tried and what to do."""


@dataclass
class ServerStart:
    """How to start one fork server: its command, extra Popen arguments, what to remove afterwards."""

    argv: list
    popen: dict = field(default_factory=dict)
    jail: str = ""

    def cleanup(self):
        if self.jail:
            os.rmdir(self.jail)


def not_dumpable():
    """Make the grader's own process (it holds the expected answers) unreadable to same-uid processes.

    A process that is not dumpable cannot be ptraced, nor its memory read through /proc, by
    processes of its uid that lack CAP_SYS_PTRACE (prctl PR_SET_DUMPABLE, Linux).
    """
    ctypes.CDLL(None).prctl(PR_SET_DUMPABLE, 0, 0, 0, 0)


def child_env():
    env = {"PATH": "/usr/bin:/bin", "LC_ALL": "C.UTF-8", "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1",
           "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    env.update({k: os.environ[k] for k in PASSED_ENV if k in os.environ})
    return env


def python_binary():
    return os.path.realpath(sys.executable)


def package_location(name):
    """The folder of a package, or the file of a one-file module."""
    import importlib.util

    spec = importlib.util.find_spec(name)
    return Path(spec.submodule_search_locations[0]) if spec.submodule_search_locations else Path(spec.origin)


def hidden_paths():
    """Host paths that no confined server may see: the masters and the grader's own files."""
    return [str(solutions_dir().resolve()), str(LIB_ROOT / "grading")]


_uids = itertools.count(secrets.randbelow(UID_COUNT))


def fresh_uid():
    return UID_BASE + next(_uids) % UID_COUNT


def server_argv(config):
    """The server's command for ``config`` (see :mod:`grading.sandbox.inside.server`), with the seccomp filter.

    The grader never imports the server's code: it starts it by name (:data:`grading.sandbox.shared.protocol.BOOT`).
    """
    return [python_binary(), "-I", "-S", "-c", BOOT, json.dumps({**config, "seccomp": bpf_program().hex()})]


def host_path():
    """sys.path of a server that sees this machine's files (until it chroots)."""
    folders = [str(LIB_ROOT)] + [str(package_location(p).parent) for p in SANDBOX]
    return list(dict.fromkeys(folders))


def package_folders():
    """Folders of Python packages on this machine, which the sandbox masks."""
    candidates = {sysconfig.get_path("purelib", vars={"base": sys.base_prefix}),
                  sysconfig.get_path("platlib", vars={"platbase": sys.base_exec_prefix}), "/usr/lib/python3/dist-packages"}
    for pattern in ("/usr/lib/python3*/*-packages", "/usr/local/lib/python3*/*-packages"):
        candidates.update(str(p) for p in Path("/").glob(pattern.lstrip("/")))
    candidates.update(str(package_location(p).parent) for p in SANDBOX)
    return sorted(c for c in candidates if os.path.isdir(c))


def within(path, trees):
    """Whether ``path`` is one of the folders ``trees`` or inside one.

    >>> within("/usr/lib", ["/usr"]), within("/usrx", ["/usr"])
    (True, False)
    """
    return any(path == t or path.startswith(t.rstrip("/") + "/") for t in trees)


class Bubblewrap:
    """Namespaces made by bubblewrap (bwrap); see the module's docstring."""

    name = "namespaces"

    def __init__(self, bwrap):
        self.bwrap = bwrap
        self.as_root = os.geteuid() == 0

    def mounts(self):
        """bwrap's options for the sandbox's file system (each destination's parents made first, 0755)."""
        trees = []
        for tree in sorted({"/usr", sys.base_prefix, sys.base_exec_prefix, os.path.dirname(python_binary())}, key=len):
            if not within(tree, trees):
                trees.append(tree)
        binds = [(t, t) for t in trees]
        binds += [(str(package_location(p)), f"{SANDBOX_SITE}/{package_location(p).name}") for p in SANDBOX]
        libs = package_location("numpy").parent / "numpy.libs"
        if libs.is_dir():
            binds.append((str(libs), f"{SANDBOX_SITE}/numpy.libs"))
        binds += [(str(LIB_ROOT / f), f"{SANDBOX_LIB}/{f}") for f in CHILD_FILES]
        parents = sorted({str(p) for _, d in binds for p in Path(d).parents if str(p) != "/" and not within(str(p), trees)},
                         key=lambda p: p.count("/"))
        args = [a for p in parents for a in ("--perms", "0755", "--dir", p)]
        for top in ("bin", "sbin", "lib", "lib32", "lib64", "libx32"):
            if os.path.islink(f"/{top}"):
                args += ["--symlink", os.readlink(f"/{top}"), f"/{top}"]
            elif os.path.isdir(f"/{top}"):
                args += ["--ro-bind", f"/{top}", f"/{top}"]
        for source, dest in binds:
            args += ["--ro-bind", source, dest]
        for folder in package_folders():
            if within(folder, trees):
                args += ["--perms", "0555", "--tmpfs", folder, "--remount-ro", folder]
        return [*args, "--dev", "/dev", "--remount-ro", "/dev", "--remount-ro", "/", "--chdir", "/"]

    def command(self, program):
        namespaces = ["--unshare-all"] if not self.as_root else [
            "--unshare-pid", "--unshare-ipc", "--unshare-net", "--unshare-uts", "--unshare-cgroup-try"]
        return [self.bwrap, *namespaces, "--die-with-parent", "--new-session", *self.mounts(), "--", *program]

    def probe(self):
        """None if bubblewrap works here, else what it said."""
        try:
            done = subprocess.run(self.command([python_binary(), "-I", "-S", "-c", "pass"]), capture_output=True,
                                  env=child_env(), timeout=60)
        except (OSError, subprocess.TimeoutExpired) as exc:
            return f"bubblewrap could not be run ({exc})"
        if done.returncode != 0:
            return f"bubblewrap cannot make namespaces here ({done.stderr.decode(errors='replace').strip()[:DETAIL_CHARS]})"
        return None

    def start(self):
        config = {"path": [SANDBOX_LIB, SANDBOX_SITE], "uid": fresh_uid() if self.as_root else None, "chroot": None,
                  "hidden": hidden_paths()}
        return ServerStart(self.command(server_argv(config)))


class Chroot:
    """Root without namespaces: chroot into an empty folder, a fresh uid, the seccomp filter."""

    name = "chroot"

    def start(self):
        jail = tempfile.mkdtemp(prefix="grading-jail-")
        os.chmod(jail, 0o711)
        config = {"path": host_path(), "uid": fresh_uid(), "chroot": jail, "hidden": hidden_paths()}
        return ServerStart(server_argv(config), jail=jail)


class Unconfined:
    """Limits and the seccomp filter only (``--unsafe-no-sandbox``); as root, a fresh uid too."""

    name = "unconfined"

    def start(self):
        config = {"path": host_path(), "uid": fresh_uid() if os.geteuid() == 0 else None, "chroot": None, "hidden": []}
        return ServerStart(server_argv(config))


@functools.cache
def detect(allow_unconfined=False):
    """The isolation to use here: namespaces, else (as root) chroot, else, if allowed, none; Unavailable otherwise."""
    bwrap = shutil.which("bwrap") or shutil.which("bwrap", path="/usr/bin:/bin")
    problem = Bubblewrap(bwrap).probe() if bwrap else "bubblewrap (bwrap) is not installed"
    if problem is None:
        return Bubblewrap(bwrap)
    if os.geteuid() == 0:
        return Chroot()
    if allow_unconfined:
        return Unconfined()
    raise Unavailable(f"the grader cannot isolate submitted code here, so it ran none: {problem}, and it does not run "
                      "as root. Install bubblewrap (apt-get install bubblewrap) where unprivileged user namespaces "
                      "work, or run as root; to grade only your own notebook, pass --unsafe-no-sandbox")

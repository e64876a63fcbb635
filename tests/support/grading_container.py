"""Run a command as root in a container with Docker's default profile: no CAP_SYS_ADMIN, no namespaces.

    python tests/support/grading_container.py COMMAND [ARG ...]

Docker's default seccomp profile refuses unshare, setns, mount and clone with namespace flags to
a process without CAP_SYS_ADMIN, and Docker drops that capability; Gradescope's containers are
such. This installs the same refusals with libseccomp, then runs the command through
``capsh --drop=cap_sys_admin`` (run by another user, who has no capability to drop, it runs the
command directly: a user without user namespaces).
"""

import errno
import os
import sys


def main(argv):
    import pyseccomp as seccomp

    from grading.sandbox.shared.syscalls import CLONE_NEW

    refuse = seccomp.SyscallFilter(seccomp.ALLOW)
    for name in ("unshare", "setns", "mount", "umount2", "pivot_root", "open_tree", "move_mount", "fsopen", "fsmount"):
        refuse.add_rule(seccomp.ERRNO(errno.EPERM), name)
    for flag in CLONE_NEW.values():
        refuse.add_rule(seccomp.ERRNO(errno.EPERM), "clone", seccomp.Arg(0, seccomp.MASKED_EQ, flag, flag))
    refuse.add_rule(seccomp.ERRNO(errno.ENOSYS), "clone3")
    refuse.load()
    if os.geteuid() == 0:
        os.execvp("capsh", ["capsh", "--drop=cap_sys_admin", "--", "-c", 'exec "$@"', "container", *argv])
    os.execvp(argv[0], argv)


if __name__ == "__main__":
    main(sys.argv[1:])

"""The system calls the sandbox denies, as a seccomp filter built with libseccomp (pyseccomp).

The grader builds the filter (:func:`bpf_program`) and hands its BPF program to every fork
server, which loads it (:func:`load_bpf`) before its first job, in every mode; its children
inherit it.
With namespaces it is a second wall; without them (a container without CAP_SYS_ADMIN, where
Gradescope runs) it is what keeps a submission off the network and out of SysV IPC. A denied
call fails with EPERM (clone3 with ENOSYS, so that the C library falls back to clone, whose
flags a filter can see). System calls of other architectures (the 32-bit ABI) kill the process.
"""

import ctypes
import errno
import functools
import os
import signal

#: System call -> what denying it closes.
DENIED = {
    **dict.fromkeys(("socket", "socketpair"), "the network (and local sockets)"),
    **dict.fromkeys(("shmget", "shmat", "shmdt", "shmctl", "semget", "semop", "semtimedop", "semctl",
                     "msgget", "msgsnd", "msgrcv", "msgctl"), "SysV IPC, which outlives the process"),
    **dict.fromkeys(("mq_open", "mq_unlink", "mq_timedsend", "mq_timedreceive", "mq_notify", "mq_getsetattr"),
                    "POSIX message queues, which outlive the process"),
    **dict.fromkeys(("add_key", "request_key", "keyctl"), "kernel keyrings, which outlive the process"),
    **dict.fromkeys(("ptrace", "process_vm_readv", "process_vm_writev", "kcmp", "pidfd_getfd", "process_madvise",
                     "perf_event_open"), "reading or changing other processes"),
    **dict.fromkeys(("unshare", "setns", "mount", "umount2", "pivot_root", "chroot", "open_tree", "move_mount",
                     "fsopen", "fsconfig", "fsmount", "fspick", "mount_setattr", "name_to_handle_at",
                     "open_by_handle_at"), "new namespaces and mounts"),
    **dict.fromkeys(("io_uring_setup", "io_uring_enter", "io_uring_register"), "io_uring (it bypasses seccomp)"),
    **dict.fromkeys(("bpf", "userfaultfd"), "kernel attack surface"),
}

#: clone(2) flags that create namespaces; clone with any of them is denied like unshare.
CLONE_NEW = {"CLONE_NEWNS": 0x00020000, "CLONE_NEWCGROUP": 0x02000000, "CLONE_NEWUTS": 0x04000000,
             "CLONE_NEWIPC": 0x08000000, "CLONE_NEWUSER": 0x10000000, "CLONE_NEWPID": 0x20000000,
             "CLONE_NEWNET": 0x40000000}


#: prctl(2) options the filter looks at, and those that load it.
PR_SET_PDEATHSIG, PR_SET_DUMPABLE, PR_SET_SECCOMP, PR_SET_NO_NEW_PRIVS = 1, 4, 22, 38
SECCOMP_MODE_FILTER = 2


def syscall_filter():
    """The filter, ready to ``load()`` (it sets no_new_privs first).

    >>> syscall_filter().exist_arch(__import__("pyseccomp").Arch.NATIVE)
    True
    """
    import pyseccomp as seccomp

    denied = seccomp.SyscallFilter(seccomp.ALLOW)
    for name in DENIED:
        denied.add_rule(seccomp.ERRNO(errno.EPERM), name)
    for flag in CLONE_NEW.values():
        denied.add_rule(seccomp.ERRNO(errno.EPERM), "clone", seccomp.Arg(0, seccomp.MASKED_EQ, flag, flag))
    denied.add_rule(seccomp.ERRNO(errno.ENOSYS), "clone3")
    # A child may only ask to be killed with its server (PR_SET_PDEATHSIG, SIGKILL), never undo it,
    # and may not make itself dumpable again (PR_SET_DUMPABLE).
    denied.add_rule(seccomp.ERRNO(errno.EPERM), "prctl", seccomp.Arg(0, seccomp.EQ, PR_SET_PDEATHSIG),
                    seccomp.Arg(1, seccomp.NE, signal.SIGKILL))
    denied.add_rule(seccomp.ERRNO(errno.EPERM), "prctl", seccomp.Arg(0, seccomp.EQ, PR_SET_DUMPABLE))
    return denied


@functools.cache
def bpf_program():
    """The filter as a BPF program (a sequence of 8-byte sock_filter instructions), built once."""
    fd = os.memfd_create("grading-seccomp")
    try:
        with open(fd, "w+b", closefd=False) as f:
            syscall_filter().export_bpf(f)
        return os.pread(fd, 1 << 20, 0)
    finally:
        os.close(fd)


class SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_char_p)]


def load_bpf(program):
    """Load a BPF program made by :func:`bpf_program` into this process (no_new_privs first); OSError if refused."""
    libc = ctypes.CDLL(None, use_errno=True)
    fprog = SockFprog(len(program) // 8, program)
    if libc.prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0 or libc.prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, ctypes.byref(fprog), 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "the seccomp filter could not be loaded")

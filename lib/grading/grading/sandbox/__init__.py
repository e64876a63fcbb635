"""The sandbox that runs submitted code: the grader's trust boundary.

Four processes, outermost first:

1. the grader (:mod:`grading.grader`): trusted; it holds the expected answers and never parses,
   runs or imports anything of a submission;
2. the sandbox: bubblewrap's namespaces, or (root without namespaces) a chroot, a fresh uid and
   a seccomp filter; see :mod:`grading.sandbox.outside.isolation` for what each mode holds;
3. one fork server per submission (:mod:`grading.sandbox.inside.server`): it confines itself,
   loads numpy once and forks one child per job, and never receives a byte of any submission;
4. one child per job (:mod:`grading.sandbox.inside.jobs`): it reads its request, parses the
   notebook or runs the submission's code for one group of cases, and writes its reply.

``outside/`` runs in the grader, ``inside/`` in the sandbox; the two share only ``shared/``
(:mod:`grading.sandbox.shared`): the messages of the boundary (``protocol``), the limits of a job,
the packages each side holds (``packages``), the system calls the sandbox denies (``syscalls``),
how much text is echoed (``text``), and the rules that must be the same for a master and a
submission (``extract``, ``notebook``, ``arguments``, ``expressions``). ``shared/`` and ``inside/``
are all the sandbox sees of the grader; nothing in them imports anything else of it.
"""

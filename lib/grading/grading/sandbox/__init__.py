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

``outside/`` runs in the grader, ``inside/`` in the sandbox; the two share only
:mod:`grading.sandbox.protocol` (every message and constant of the boundary) and
:mod:`grading.sandbox.policy` (the system calls the sandbox denies).
"""

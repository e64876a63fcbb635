"""Floating-point error bounds for the tests, in units of machine epsilon.

Results in the last bits differ from one CPU, BLAS kernel or libm to the next (FMA or not, another
summation order, another ``sin``), so no test may hold a computed number to the rounding that one
machine gave. A bound in a test is an *error bound*: ``k`` epsilons times the size of what is
computed, where ``k`` comes either

- from the error analysis of the computation (``n`` rounded operations in sequence err by at most
  ``gamma_n = n u / (1 - n u)`` relative, ``u = eps / 2``; a dot product of length ``n`` by
  ``gamma_n`` times the sum of ``|a_i b_i|``: Higham, *Accuracy and Stability of Numerical
  Algorithms*, 2nd ed., sections 2.2 and 3.1), with a margin of at least 2, or
- from the worst case measured in every floating-point environment of ``make test-fp``
  (``tests/fp_environments.py``), times a margin of at least 4,

and the comment beside it says which. ``make test-fp`` runs the numeric tests in other
environments (another OpenBLAS kernel, numpy without its AVX2 loops, glibc's libm without FMA),
so that a bound that was one machine's rounding fails here rather than on a reader's laptop.

>>> eps_bound(4)
8.881784197001252e-16
>>> eps_bound(4, scale=1e3) == 4 * EPS * 1e3
True
"""

import numpy as np

#: The spacing of float64 at 1.0: 2**-52.
EPS = float(np.finfo(np.float64).eps)


def eps_bound(k, scale=1.0):
    """``k`` machine epsilons times ``scale`` (the size of the quantities the error is measured against)."""
    return k * EPS * scale

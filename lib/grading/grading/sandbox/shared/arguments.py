"""How a case's JSON inputs become a function's arguments: the one rule the grader (for the master's
answers and the self-check) and the sandbox's child (for the submission's) must share.

>>> as_argument([1, 2]), as_argument(3)
(array([1., 2.]), 3)
"""

import numpy as np


def as_argument(value):
    """Lists become float arrays, as the exercises promise; numbers and strings stay as they are."""
    return np.array(value, dtype=float) if isinstance(value, list) else value

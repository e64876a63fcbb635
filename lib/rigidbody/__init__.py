"""rigidbody: rotations in 3D for the executable textbook (Lynch & Park, Modern Robotics, ch. 3).

Every function takes one item or a batch along leading axes. Submodules:
skew (skew, vee), rotation (is_rotation), exponential (exp3, rot, axis_angle, expm_series),
logarithm (log3), angular_velocity, sym (sympy twins and equation checks), plot (figures).
"""

from .angular_velocity import body_angular_velocity, spatial_angular_velocity
from .exponential import axis_angle, exp3, expm_series, rot
from .logarithm import log3
from .rotation import is_rotation
from .skew import skew, vee

__all__ = [
    "axis_angle",
    "body_angular_velocity",
    "exp3",
    "expm_series",
    "is_rotation",
    "log3",
    "rot",
    "skew",
    "spatial_angular_velocity",
    "vee",
]

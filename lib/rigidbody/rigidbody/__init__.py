"""rigidbody: rotations in 3D for the executable textbook (Lynch & Park, Modern Robotics, ch. 3).

Public modules, one concept each: skew (skew, vee), rotation (is_rotation), exponential (exp3,
rot, axis_angle, expm_series), logarithm (log3), angular_velocity, integration (euler_step,
exp_step, rk4_step, integrate, orthonormalize), jacobians (the left and right
Jacobians of the exponential and their inverses), geodesic (rotation_distance, slerp), quaternion
(unit quaternions, scalar first), euler (ZYX Euler angles and their rate map); plot (figures), sym
(sympy twins) and checks (the chapters' equation checks).

Every function takes one item or a batch along leading axes, and takes one of two paths through
the same formula, which have the same functions with the same parameters:

- one item (a 3-vector, a 3x3 matrix) goes to :mod:`rigidbody.formulas` (public): the book's
  formula in plain Python floats, written as the chapter writes it, and the fastest way to
  compute one item;
- a batch goes to ``_batch.py``: the same formula vectorised with numpy (exp3 and log3 in
  cache-sized blocks, ``_blocks.py``).

One dispatcher (``_dispatch.one_or_batch``) reads and checks the input, picks the path and packs
the result; errors are built in ``_validate.py``, so that both paths say the same; shared
docstring paragraphs are written once, in ``_docs.py``.

Adding a function (say, the left Jacobian of a later chapter):

1. write its formula for one item in ``formulas.py``, on tuples of Python floats (a vector as
   ``(x, y, z)``, a matrix as its nine entries row by row), citing the book's equation label;
2. write the same formula with the same name and parameters in ``_batch.py``, on arrays with
   leading batch axes, naming each buffer for the term it holds;
3. write the public function in the module of its concept as a body ``f(path, *items, *options)``
   decorated with ``@one_or_batch(<result kind>, <item>=<kind>, ...)`` that checks what is
   particular to it and returns ``path.f(...)``; give it a NumPy-style docstring whose first
   line links the equation with ``:eq:`` and whose Notes are ``%(paths)s``;
4. export it here and in ``__all__``, list it in library.md, and add a line to ``PATHS`` in
   tests/rigidbody/test_rigidbody_paths.py (and a row to the bench's one-item table if a peer has it).
"""

from . import formulas as formulas  # the one-item formulas, public (chapters import them)
from .angular_velocity import body_angular_velocity, spatial_angular_velocity
from .euler import euler_zyx_from_rotation, euler_zyx_rate_map, rotation_from_euler_zyx
from .exponential import axis_angle, exp3, expm_series, rot
from .geodesic import rotation_distance, slerp
from .integration import euler_step, exp_step, integrate, orthonormalize, rk4_step
from .jacobians import left_jacobian, left_jacobian_inverse, right_jacobian, right_jacobian_inverse
from .logarithm import log3
from .quaternion import quaternion_conjugate, quaternion_from_rotation, quaternion_product, rotation_from_quaternion
from .rotation import is_rotation
from .skew import skew, vee

__all__ = [
    "axis_angle",
    "body_angular_velocity",
    "euler_step",
    "euler_zyx_from_rotation",
    "euler_zyx_rate_map",
    "exp3",
    "exp_step",
    "expm_series",
    "integrate",
    "is_rotation",
    "left_jacobian",
    "left_jacobian_inverse",
    "log3",
    "orthonormalize",
    "quaternion_conjugate",
    "quaternion_from_rotation",
    "quaternion_product",
    "right_jacobian",
    "right_jacobian_inverse",
    "rk4_step",
    "rot",
    "rotation_distance",
    "rotation_from_euler_zyx",
    "rotation_from_quaternion",
    "skew",
    "slerp",
    "spatial_angular_velocity",
    "vee",
]

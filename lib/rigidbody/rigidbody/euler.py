"""Euler angles ZYX: R = Rot(ẑ, α) Rot(ŷ, β) Rot(x̂, γ), and the map from their rates to ω.

Read from the left: a turn by α about ẑ, then by β about the new y-axis, then by γ about the
newest x-axis (yaw, pitch, roll; scipy's intrinsic sequence ``"ZYX"``). Book eqs. eq-euler-zyx
(the matrix), eq-euler-from-rotation and eq-euler-gamma (the angles back), eq-euler-rates-s and
eq-euler-rates-b (ω_s = E_s (α̇, β̇, γ̇), ω_b = E_b (α̇, β̇, γ̇)), eq-euler-det (det E = -cos β: gimbal
lock at β = ±π/2). ``formulas`` writes each formula for one item; ``_batch`` computes the same over a batch.
"""

from . import formulas
from ._dispatch import _FLOAT64, _NDARRAY, _STRIDED, MATRIX, ROTATION, ROTATION_TOLERANCE, VECTOR, _empty, one_or_batch, written_out

_nine_floats, _pack_vector_into = MATRIX.unpack, VECTOR.pack_into
_rotation_quick, _angles_of = formulas.is_rotation_quick, formulas.euler_zyx_from_rotation


@one_or_batch(MATRIX, angles=VECTOR)
def rotation_from_euler_zyx(path, angles):
    r"""The rotation :math:`R = R_z(\alpha)R_y(\beta)R_x(\gamma)` of ZYX Euler angles (:eq:`eq-euler-zyx`).

    :math:`R_z(\alpha) = \operatorname{Rot}(\hat z, \alpha)`, and so on: a turn by :math:`\alpha` about
    :math:`\hat z`, then by :math:`\beta` about the new :math:`y`-axis, then by :math:`\gamma` about the
    newest :math:`x`-axis.

    Parameters
    ----------
    %(param_angles)s

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        %(raises_vector:angles)s

    Notes
    -----
    %(paths)s The same as scipy's
    ``Rotation.from_euler("ZYX", angles)``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_euler_zyx([np.pi / 2, 0, 0]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return path.rotation_from_euler_zyx(angles)


@one_or_batch(VECTOR, R=ROTATION)
def euler_zyx_from_rotation(path, R):
    r"""The ZYX Euler angles :math:`(\alpha, \beta, \gamma)` of a rotation :math:`R_z(\alpha)R_y(\beta)R_x(\gamma)` (:eq:`eq-euler-from-rotation`).

    :math:`\alpha = \operatorname{atan2}(r_{21}, r_{11}) \in [-\pi, \pi]`,
    :math:`\beta = \operatorname{atan2}(-r_{31}, \sqrt{r_{11}^2 + r_{21}^2}) \in [-\pi/2, \pi/2]`, and
    :math:`\gamma \in [-\pi, \pi]` from :math:`\operatorname{Rot}(\hat z, \alpha)^{\mathsf T}R`
    (:eq:`eq-euler-gamma`), so that the three angles rebuild :math:`R` to rounding even near gimbal
    lock. At gimbal lock (:math:`\beta = \pm\pi/2`, :math:`r_{11} = r_{21} = 0`) only
    :math:`\alpha \mp \gamma` is determined; this returns :math:`\alpha = 0` there (scipy sets
    :math:`\gamma = 0` instead, and warns).

    Parameters
    ----------
    %(param_rotation)s

    Returns
    -------
    ndarray, shape (3,) or (..., 3)

    Raises
    ------
    ValueError
        %(raises_rotation)s

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> np.round(euler_zyx_from_rotation(rotation_from_euler_zyx([0.1, -0.2, 0.3])), 12)
    array([ 0.1, -0.2,  0.3])
    >>> c, s = np.cos(0.5), np.sin(0.5)
    >>> # Rot(z, 0.5) Rot(y, pi/2): alpha - gamma = 0.5
    >>> locked = [[0.0, -s, c], [0.0, c, s], [-1.0, 0.0, 0.0]]
    >>> np.round(euler_zyx_from_rotation(locked), 12) + 0.0
    array([ 0.        ,  1.57079633, -0.5       ])
    """
    return path.euler_zyx_from_rotation(R)


_dispatched_euler_zyx_from_rotation = euler_zyx_from_rotation


@written_out(_dispatched_euler_zyx_from_rotation)
def euler_zyx_from_rotation(R):
    # The common call in one frame: formulas.is_rotation_quick, then formulas.euler_zyx_from_rotation
    # (called, not copied). Dispatched (three more frames: the rotation test's two and the body's),
    # it takes about 1.1x the time of the fastest peer (transforms3d's mat2euler, which tests
    # nothing); in one frame, about 0.9x (bench/bench_rigidbody.py). Any other call, and an R that
    # fails the quick test (NaN and inf fail it), goes to the dispatched function, which decides.
    if R.__class__ is _NDARRAY and R.dtype is _FLOAT64 and R.shape == (3, 3):
        try:
            r = _nine_floats(R)
        except _STRIDED:
            r = None
        if r is not None and _rotation_quick(r, ROTATION_TOLERANCE):
            angles = _empty(3)
            _pack_vector_into(angles, 0, *_angles_of(r))
            return angles
    return _dispatched_euler_zyx_from_rotation(R)


@one_or_batch(MATRIX, angles=VECTOR)
def euler_zyx_rate_map(path, angles, frame="s"):
    r"""The rate map of ZYX Euler angles: :math:`E_s`, with :math:`\omega_s = E_s(\dot\alpha, \dot\beta, \dot\gamma)` (:eq:`eq-euler-rates-s`).

    With ``frame="b"``, the body-frame map :math:`E_b`, with :math:`\omega_b = E_b(\dot\alpha, \dot\beta, \dot\gamma)`
    (:eq:`eq-euler-rates-b`).

    Its columns are the axes of the three turns, written in the frame asked for. Both have
    determinant :math:`-\cos\beta` (:eq:`eq-euler-det`): at :math:`\beta = \pm\pi/2` (gimbal lock)
    two columns are parallel, and the rates of some angular velocities do not exist.

    Parameters
    ----------
    %(param_angles)s
    frame : {"s", "b"}, optional
        The frame of the angular velocity: the fixed frame {s} (the default) or the body frame {b}.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        If ``angles`` is not real, not of shape (..., 3), has a NaN or infinite entry, or
        ``frame`` is neither "s" nor "b".

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> import numpy as np
    >>> euler_zyx_rate_map([0.0, 0.0, 0.0]) + 0.0
    array([[0., 0., 1.],
           [0., 1., 0.],
           [1., 0., 0.]])
    >>> E_b = euler_zyx_rate_map([0.3, np.pi / 2, -1.0], frame="b")
    >>> round(float(np.linalg.det(E_b)), 12) + 0.0
    0.0
    """
    if frame not in ("s", "b"):
        raise ValueError(f'frame must be "s" (the fixed frame) or "b" (the body frame); got {frame!r}')
    return path.euler_zyx_rate_map(angles, frame)

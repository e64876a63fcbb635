r"""Integrating angular velocity (book chapter 5): orientation from the rates a gyroscope measures.

:math:`\dot R = R[\omega_b] = [\omega_s]R` (eq-kinematics) is integrated step by step from
samples of :math:`\omega`: explicit Euler (eq-euler-step), the exponential update in the body or
the fixed frame (eq-exp-body, eq-exp-space), the same fed with the rate at the middle of the step
(eq-exp-body) and the classical Runge-Kutta method on the matrix entries (eq-rk4).
:func:`integrate` runs a whole record of samples; :func:`orthonormalize` puts a matrix that has
drifted off SO(3) back onto it (the nearest rotation, or Gram-Schmidt: eq-gram-schmidt).

Euler and Runge-Kutta steps take any 3x3 matrix, rotation or not: they drift off SO(3), and the
next step goes on from wherever the last one ended.
"""

import math

import numpy as np

from . import _batch, formulas
from ._dispatch import MATRIX, VECTOR, one_or_batch
from ._validate import all_finite, as_matrices, as_vectors, require_finite, worst_item

#: The update rules of :func:`integrate`.
RULES = ("euler", "exp", "midpoint", "rk4")
#: The ways :func:`orthonormalize` (and :func:`integrate`'s ``reorthonormalize``) can put a matrix back onto SO(3).
METHODS = ("svd", "qr")
#: :func:`orthonormalize` refuses a matrix whose relative volume det M / (|M|_F^2/3)^(3/2) (1 for a rotation) is below this.
MIN_VOLUME = 1e-12


@one_or_batch(MATRIX, R=MATRIX, omega=VECTOR)
def euler_step(path, R, omega, dt, frame="body"):
    r"""One explicit Euler step (:eq:`eq-euler-step`).

    :math:`R + \Delta t\,R[\omega]` (body rates) or :math:`R + \Delta t\,[\omega]R` (fixed-frame rates).

    The result is not a rotation: each step stretches :math:`R` across :math:`\omega` by
    :math:`\sqrt{1 + \Delta t^2\|\omega\|^2}` (:eq:`eq-euler-gram`).

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        The orientation at the start of the step (any finite 3x3 matrix).
    omega : array_like, shape (3,) or (..., 3)
        The angular velocity at the start of the step, in the body frame (``frame="body"``) or in
        the fixed frame (``frame="space"``); its batch shape broadcasts with that of ``R``.
    dt : float
        The step, in the time unit of ``omega``.
    frame : {"body", "space"}
        The frame ``omega`` is written in.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        If ``R`` or ``omega`` is not a finite real array of the right shape, their batch shapes do
        not broadcast, ``dt`` is not a finite real number, ``frame`` is neither "body" nor
        "space", or the step overflows float64.

    Notes
    -----
    %(paths)s Row :math:`i` of :math:`R[\omega]` is row :math:`i` of :math:`R` crossed with :math:`\omega`.

    Examples
    --------
    >>> euler_step(np.eye(3), [0.0, 0.0, 1.0], 0.1)
    array([[ 1. , -0.1,  0. ],
           [ 0.1,  1. ,  0. ],
           [ 0. ,  0. ,  1. ]])
    """
    return _stepped(path, "euler_step", R, [omega], dt, frame)


@one_or_batch(MATRIX, R=MATRIX, omega=VECTOR)
def exp_step(path, R, omega, dt, frame="body"):
    r"""One exponential step (:eq:`eq-exp-body`, :eq:`eq-exp-space`).

    :math:`R\,e^{[\omega]\Delta t}` (body rates) or :math:`e^{[\omega]\Delta t}R` (fixed-frame rates).

    Exact when :math:`\omega` is constant over the step, and a rotation whenever ``R`` is one.
    Fed with the rate at the middle of the step it is the midpoint rule, of order 2.

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        The orientation at the start of the step.
    omega : array_like, shape (3,) or (..., 3)
        The angular velocity over the step, in the body or the fixed frame (``frame``).
    dt : float
        The step.
    frame : {"body", "space"}
        The frame ``omega`` is written in.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        As :func:`euler_step`; also if :math:`\|\omega\|\Delta t` overflows float64.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> np.round(exp_step(np.eye(3), [0.0, 0.0, np.pi], 0.5), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _stepped(path, "exp_step", R, [omega], dt, frame)


@one_or_batch(MATRIX, R=MATRIX, omega_start=(VECTOR, "omega"), omega_mid=(VECTOR, "omega"), omega_end=(VECTOR, "omega"))
def rk4_step(path, R, omega_start, omega_mid, omega_end, dt, frame="body"):
    r"""One step of the classical Runge-Kutta method on the nine entries of :math:`R` (:eq:`eq-rk4`).

    Its stages read the rate at the start, the middle and the end of the step. Its local error is
    :math:`O(\Delta t^5)` (:eq:`eq-rk4`); it drifts off SO(3) slowly (:eq:`eq-rk4-shrink`).

    Parameters
    ----------
    R : array_like, shape (3, 3) or (..., 3, 3)
        The orientation at the start of the step (any finite 3x3 matrix).
    omega_start, omega_mid, omega_end : array_like, shape (3,) or (..., 3)
        The angular velocity at :math:`t_k`, :math:`t_k + \Delta t/2` and :math:`t_k + \Delta t`,
        in the body or the fixed frame (``frame``).
    dt : float
        The step.
    frame : {"body", "space"}
        The frame the rates are written in.

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    ValueError
        As :func:`euler_step`.

    Notes
    -----
    %(paths)s

    Examples
    --------
    >>> w = [0.0, 0.0, 1.0]
    >>> # 1 - 0.1**2/2 + 0.1**4/24 = 0.995004...
    >>> np.round(rk4_step(np.eye(3), w, w, w, 0.1), 6)
    array([[ 0.995004, -0.099833,  0.      ],
           [ 0.099833,  0.995004,  0.      ],
           [ 0.      ,  0.      ,  1.      ]])
    """
    return _stepped(path, "rk4_step", R, [omega_start, omega_mid, omega_end], dt, frame)


def integrate(R0, omega, dt, rule="exp", frame="body", reorthonormalize=None):
    r"""Integrate :math:`\dot R = R[\omega_b]` (or :math:`[\omega_s]R`) over a record of rate samples (:eq:`eq-kinematics`).

    Each rule reads the samples at the times it needs, with :math:`t_k = k\,\Delta t` measured
    from the first orientation:

    ============  ==============================================  ===================
    ``rule``      ``omega[j]`` is the rate at                     steps from n samples
    ============  ==============================================  ===================
    "euler"       :math:`t_j` (:eq:`eq-euler-step`)               n
    "exp"         :math:`t_j` (:eq:`eq-exp-body`)                 n
    "midpoint"    :math:`t_j + \Delta t/2` (:eq:`eq-exp-body`)    n
    "rk4"         :math:`j\,\Delta t/2` (:eq:`eq-rk4`)             (n - 1)/2, n odd
    ============  ==============================================  ===================

    Parameters
    ----------
    R0 : array_like, shape (3, 3) or (..., 3, 3)
        The orientation at :math:`t_0 = 0`.
    omega : array_like, shape (n, 3) or (..., n, 3)
        The rate samples, in the body or the fixed frame (``frame``); the batch shapes of ``R0``
        and ``omega`` (their leading axes) broadcast, one trajectory per batch item.
    dt : float
        The step.
    rule : {"exp", "euler", "midpoint", "rk4"}
        The update rule.
    frame : {"body", "space"}
        The frame the samples are written in.
    reorthonormalize : {None, "svd", "qr"}
        Put each orientation back onto SO(3) after its step (:func:`orthonormalize`), or not.

    Returns
    -------
    ndarray, shape (N + 1, 3, 3) or (..., N + 1, 3, 3)
        The orientations :math:`R_0, \dots, R_N` at :math:`t_k = k\,\Delta t`.

    Raises
    ------
    ValueError
        If an input is not a finite real array of the right shape (``omega`` needs an axis of
        samples), the batch shapes do not broadcast, ``dt`` is not finite, ``rule``, ``frame`` or
        ``reorthonormalize`` is not one of its values, "rk4" gets an even number of samples, or
        the integration overflows float64 (a step far too long for the rule).

    Notes
    -----
    One trajectory takes the one-item path (``formulas.euler_step``, ``formulas.exp_step`` or
    ``formulas.rk4_step`` in a loop, Python floats); a batch of trajectories the same loop over
    ``_batch``, all of them a step at a time.

    Examples
    --------
    >>> # a quarter turn a second about z, 4 samples
    >>> spin = np.tile([0.0, 0.0, np.pi / 2], (4, 1))
    >>> Rs = integrate(np.eye(3), spin, 0.5)  # 4 steps of 0.5 s: half a turn
    >>> Rs.shape, np.round(Rs[-1], 12) + 0.0
    ((5, 3, 3), array([[-1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0.,  1.]]))
    """
    body, dt = _body(frame), _step(dt)
    if rule not in RULES:
        raise ValueError(f"rule must be one of {', '.join(map(repr, RULES))}; got {rule!r}")
    if reorthonormalize is not None and reorthonormalize not in METHODS:
        raise ValueError(f"reorthonormalize must be None or one of {', '.join(map(repr, METHODS))}; got {reorthonormalize!r}")
    R0 = as_matrices(R0, "R0")
    omega = as_vectors(omega, "omega")
    if omega.ndim < 2:
        raise ValueError(f"omega must have shape (..., n, 3), an axis of samples; got shape {omega.shape}")
    require_finite(R0, "R0")
    require_finite(omega, "omega")
    if reorthonormalize is not None:
        orthonormalize(R0, reorthonormalize)  # raises unless every R0 is near a rotation
    n_steps = _steps(rule, omega.shape[-2])
    _require_finite_turns(_batch, omega, dt)
    if R0.ndim == 2 and omega.ndim == 2:
        samples = [tuple(w) for w in omega.tolist()]
        states = _trajectory(formulas, tuple(R0.ravel().tolist()), samples, dt, rule, body, reorthonormalize, n_steps)
        return np.array(states).reshape(n_steps + 1, 3, 3)
    try:
        shape = np.broadcast_shapes(R0.shape[:-2], omega.shape[:-2])
    except ValueError:
        raise ValueError(f"R0 and omega must have the same batch shape (or broadcast); got shapes {R0.shape} and "
                         f"{omega.shape} (omega's last two axes are samples and components)") from None
    samples = np.moveaxis(np.broadcast_to(omega, (*shape, *omega.shape[-2:])), -2, 0)  # samples[k] (..., 3)
    with np.errstate(over="ignore", invalid="ignore"):
        states = _trajectory(_batch, np.broadcast_to(R0, (*shape, 3, 3)), samples, dt, rule, body, reorthonormalize, n_steps)
    return np.stack(states, axis=-3)


@one_or_batch(MATRIX, M=MATRIX)
def orthonormalize(path, M, method="svd"):
    r"""Put a matrix that has drifted off SO(3) back onto it (:eq:`eq-gram-schmidt`).

    The nearest rotation (``"svd"``) or Gram-Schmidt on its columns (``"qr"``).

    ``"svd"`` returns the rotation :math:`Q` nearest to :math:`M` in the Frobenius norm, the
    orthogonal factor of the polar decomposition :math:`M = QS` (:math:`S` symmetric positive
    definite), which is :math:`UV^{\mathsf T}` for :math:`M = U\Sigma V^{\mathsf T}`. ``"qr"``
    returns the rotation of the QR decomposition: its first column is along the first column of
    :math:`M`, so it favours that column and is not the nearest rotation. Both need
    :math:`\det M > 0`; a rotation is returned unchanged (to rounding).

    Parameters
    ----------
    M : array_like, shape (3, 3) or (..., 3, 3)
        Nearly a rotation: finite, with :math:`\det M > 0` and relative volume
        :math:`\det M / (\|M\|_F^2/3)^{3/2}` (1 for a rotation, at most 1) above 1e-12.
    method : {"svd", "qr"}

    Returns
    -------
    ndarray, shape (3, 3) or (..., 3, 3)
        Rotations.

    Raises
    ------
    ValueError
        If ``M`` is not a finite real (..., 3, 3) array, ``method`` is not "svd" or "qr", or a
        matrix has :math:`\det M \le 0` or is nearly singular (the message names the worst matrix
        of a batch).

    Notes
    -----
    One matrix takes the one-item path (``formulas.polar``, Newton's iteration
    :math:`X \leftarrow (X + X^{-\mathsf T})/2`, or ``formulas.gram_schmidt``, Python floats); a batch
    the vectorised one (``_batch.polar``, LAPACK's SVD, or ``_batch.gram_schmidt``). Both paths
    scale :math:`M` by its largest entry first, which changes neither result.

    Examples
    --------
    >>> M = np.diag([1.0, 1.02, 0.98])  # stretched along y, squeezed along z
    >>> np.round(orthonormalize(M), 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> orthonormalize(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    ValueError: M has det M = -1 <= 0 (a reflection or singular matrix); expected det M > 0
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}; got {method!r}")
    m, largest = path.scaled_by_largest(M)
    _require_near_rotation(path.det(m), path.frobenius(m), largest, "M")
    return (path.polar if method == "svd" else path.gram_schmidt)(m)


# --- shared by the public functions ---------------------------------------------------------

def _body(frame):
    """True for body rates, False for fixed-frame rates, or a ValueError."""
    if frame not in ("body", "space"):
        raise ValueError(f"frame must be 'body' (rates in the body frame, as a gyroscope gives them) or 'space'; got {frame!r}")
    return frame == "body"


def _step(dt):
    """``dt`` as a finite Python float, or a ValueError."""
    try:
        value = float(dt) if not isinstance(dt, (bool, str)) else None
    except (TypeError, ValueError):
        value = None
    if value is None or not math.isfinite(value):
        raise ValueError(f"dt must be a finite real number; got {dt!r}")
    return value


def _stepped(path, name, R, rates, dt, frame):
    """One step of the rule ``path.<name>``, once dt and every dt times a rate are finite."""
    body, dt = _body(frame), _step(dt)
    for w in rates:
        _require_finite_turns(path, w, dt)
    out = getattr(path, name)(R, *rates, dt, body)
    if not all_finite(out):
        raise ValueError(f"{name} overflowed float64: dt times omega, or R, is too large")
    return out


def _steps(rule, n_samples):
    """How many steps ``rule`` takes from ``n_samples`` rate samples, or a ValueError."""
    if rule != "rk4":
        return n_samples
    if n_samples % 2 == 0:
        raise ValueError(f"rule 'rk4' takes 2N + 1 samples at spacing dt/2 for N steps (an odd number); got {n_samples}")
    return (n_samples - 1) // 2


def _trajectory(path, R, samples, dt, rule, body, reorthonormalize, n_steps):
    """The states R_0, ..., R_N of one trajectory (``formulas``: R a tuple, samples[k] a tuple)
    or of a batch of them (``_batch``: R (..., 3, 3), samples[k] (..., 3)), a step at a time."""
    project = {None: None, "svd": path.polar, "qr": path.gram_schmidt}[reorthonormalize]
    states = [R]
    for k in range(n_steps):
        if rule == "rk4":
            R = path.rk4_step(R, samples[2 * k], samples[2 * k + 1], samples[2 * k + 2], dt, body)
        elif rule == "euler":
            R = path.euler_step(R, samples[k], dt, body)
        else:  # "exp" and "midpoint" read sample k, at t_k or at the middle of the step
            R = path.exp_step(R, samples[k], dt, body)
        if not all_finite(R):
            raise _overflowed(k, n_steps, dt, rule)
        if project is not None:
            R = project(R)
        states.append(R)
    return states


def _require_near_rotation(det, frobenius, scale, name):
    """Raise unless every det M > 0 and relative volume det M / (|M|_F^2/3)^(3/2) >= MIN_VOLUME; ``det`` and
    ``frobenius`` are those of M divided by its largest entry ``scale`` (floats, or arrays of the batch shape)."""
    det, frobenius, scale = (np.asarray(a, dtype=float) for a in (det, frobenius, scale))
    with np.errstate(divide="ignore", invalid="ignore"):  # M = 0 (|M|_F = 0, det M = 0) has volume 0
        volume = np.where(frobenius > 0, det / (frobenius * frobenius / 3) ** 1.5, 0.0)
    if volume.size == 0 or volume.min() >= MIN_VOLUME:
        return
    index = np.unravel_index(np.argmin(volume), volume.shape)
    where = worst_item(name, -volume)
    if det[index] <= 0:
        with np.errstate(over="ignore"):
            det_M = det[index] * scale[index] ** 3
        raise ValueError(f"{where} has det M = {det_M:.3g} <= 0 (a reflection or singular matrix); "
                         "expected det M > 0")
    raise ValueError(f"{where} is nearly singular: its relative volume det M / (|M|_F^2/3)^(3/2) is "
                     f"{volume[index]:.3g} (1 for a rotation); expected at least {MIN_VOLUME:g}")


def _require_finite_turns(path, omega, dt):
    """Raise unless dt times every rate is a finite vector (its norm below float64's range)."""
    largest = path.largest_magnitude(omega) * abs(dt) * 2.0  # 2 > √3 bounds the norm from the largest entry
    if not math.isfinite(largest):
        raise ValueError("dt times omega overflows float64: its norm must be below 1e308")


def _overflowed(k, n_steps, dt, rule):
    return ValueError(f"the integration overflowed float64 at step {k + 1} of {n_steps}: "
                      f"dt = {dt:g} is far too long a step for rule {rule!r} at these rates")

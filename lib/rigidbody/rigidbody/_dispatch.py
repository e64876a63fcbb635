"""One dispatcher for every public function: one item to :mod:`rigidbody.formulas`, a batch to ``_batch``.

``formulas`` and ``_batch`` have the same functions with the same parameters: one item as tuples of
Python floats, a batch as arrays (as scipy's ``Rotation`` calls one of two backends with one
interface). A public function is written once, as a body ``f(path, *items, *options)`` that calls
``path.<formula>``; :func:`one_or_batch` makes it the public function. It reads each item argument
by its :class:`Kind` (shape, real, finite, and what the kind requires: a rotation, a norm in float
range, a nonzero vector), runs the body on ``formulas`` when every item is one item and on
``_batch`` otherwise, and packs a one-item result into a numpy array. Both paths raise the same
errors, built in ``_validate.py``.

One item is read straight from its buffer when it is a C-contiguous float64 array, and its result
written straight into a new array (``struct``): the common call from a chapter costs little more
than its formula. The batch path runs with numpy's overflow warnings off, as the one-item path
(Python floats) never warns; a result past float64's range is the body's to refuse.
"""

import functools
import inspect
import math
import struct

import numpy as np

from . import _batch, _docs, formulas
from ._validate import (
    as_matrices,
    as_vectors,
    every,
    norm_overflows,
    not_a_rotation,
    not_finite,
    require_finite,
    zero_vector,
)

#: Functions that need a rotation (log3, angular velocities) accept R when max |R^T R - I| <= this.
ROTATION_TOLERANCE = 1e-6

_NDARRAY, _FLOAT64, _empty, _isfinite = np.ndarray, np.dtype(np.float64), np.empty, math.isfinite


class Kind:
    """One item of an argument: a float array of ``shape`` (a vector, a quaternion, a matrix), and
    what else it must be (``require(path, item, name)`` raises unless it is).

    ``read`` and ``pack`` are closures over the struct of the shape: a one-item call this short
    spends much of its time on look-ups, and a closure's are the cheapest.
    """

    def __init__(self, shape, require=None):
        self.shape, self.ndim, self.length = shape, len(shape), shape[0]
        self.require = require
        entries = struct.Struct(f"{math.prod(shape)}d")
        unpack, pack_into, ndim, length, as_array = entries.unpack, entries.pack_into, self.ndim, self.length, self.as_array

        def read(x, name):
            """The entries of ``x``, row by row, as finite Python floats if ``x`` is one item; None if it is a batch."""
            values = None
            if x.__class__ is _NDARRAY and x.dtype is _FLOAT64 and x.ndim == ndim and len(x) == length:
                try:
                    values = unpack(x)  # one C-contiguous item, straight from its buffer
                except (ValueError, struct.error):  # a strided view, or another trailing shape: read below
                    pass
            if values is None:
                arr = as_array(x, name)
                if arr.ndim > ndim:
                    return None
                values = tuple(arr.ravel().tolist())
            if not _isfinite(sum(values)) and not all(map(_isfinite, values)):  # a sum is finite if every term is
                raise not_finite(name)
            if require is not None:
                require(formulas, values, name)
            return values

        def pack(values):
            """A one-item result: a new float array of ``shape`` holding ``values``."""
            out = _empty(shape)
            pack_into(out, 0, *values)
            return out

        def fast_read(x):
            """The entries of a float64 ``x`` of this shape, C-contiguous; None for anything else."""
            if x.shape == shape:
                try:
                    return unpack(x)
                except (ValueError, struct.error):
                    return None
            return None

        self.read, self.pack, self.fast_read = read, pack, fast_read

    def as_array(self, x, name):
        """``x`` as a float array of shape (..., *shape), or the ValueError of ``_validate``."""
        return as_matrices(x, name, self.length) if self.ndim == 2 else as_vectors(x, name, self.length)

    def batch(self, x, name):
        """``x`` as a float array (..., *shape), checked finite and as the kind requires."""
        arr = self.as_array(x, name)
        require_finite(arr, name)
        if self.require is not None:
            self.require(_batch, arr, name)
        return arr


class Scalar:
    """A number per item (an angle θ, a position s on a path): a float for one item, an array for a batch."""

    shape, ndim = (), 0

    def __init__(self, what):
        self.what = what  # what a NaN is called in the error: "angle", "value"

    def read(self, x, name):
        if isinstance(x, (int, float)):  # one number (np.float64 is a float): the common call
            value = float(x)
            if not _isfinite(value):
                raise ValueError(f"{name} must be finite; got a NaN or infinite {self.what}")
            return value
        values = self.batch(x, name)
        return float(values) if values.ndim == 0 else None

    def batch(self, x, name):
        try:
            values = np.asarray(x, dtype=float)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{name} must be a real number or an array of them; got {x!r}") from exc
        if not np.isfinite(values).all():
            raise ValueError(f"{name} must be finite; got a NaN or infinite {self.what}")
        return values


def require_rotation(path, R, name, tol=ROTATION_TOLERANCE):
    """Raise ValueError, naming the worst matrix and how far off it is, unless every R is in SO(3)
    within ``tol``: max |R^T R - I| <= tol and det R > 0 (eq-so3).

    >>> require_rotation(_batch, np.stack([np.eye(3), np.diag([1.0, 1.0, -1.0])]), "R")
    Traceback (most recent call last):
    ...
    ValueError: R[1] is not a rotation matrix: det R is -1 (a reflection); expected det R = +1
    """
    if not path.is_rotation_within(R, tol):
        raise not_a_rotation(name, *path.rotation_test(R), tol)


def _norm_in_range(path, w, name):
    """Raise unless |w| is below float64's range: certain when every |w_i| < 1e308 (|w| <= √3 max |w_i|)."""
    if not path.largest_magnitude(w) < 1e308 and not every(path.norm(w) < math.inf):
        raise norm_overflows(name)


def _nonzero(path, v, name):
    if not every(path.norm(v) > 0):
        raise zero_vector(name)


VECTOR, QUATERNION, MATRIX = Kind((3,)), Kind((4,)), Kind((3, 3))
#: exponential coordinates: a vector whose norm, the angle, is in float64's range
ROTATION_VECTOR = Kind((3,), _norm_in_range)
#: an axis: a nonzero vector
AXIS = Kind((3,), _nonzero)
#: a rotation matrix, within ROTATION_TOLERANCE of SO(3)
ROTATION = Kind((3, 3), require_rotation)
ANGLE, VALUE = Scalar("angle"), Scalar("value")


def one_or_batch(returns=None, **kinds):
    """Make ``body(path, *items, *options)`` the public function of its items (``kinds``: parameter -> Kind,
    or (Kind, the name its errors use)); ``returns`` is the Kind of a one-item result (None: as is;
    a tuple: one per part). Its docstring is filled from ``_docs.FRAGMENTS``.

    >>> @one_or_batch(MATRIX, w=VECTOR)
    ... def cross_matrix(path, w):
    ...     return path.skew(w)
    >>> cross_matrix([1, 2, 3])[0], cross_matrix([[1, 2, 3]]).shape
    (array([ 0., -3.,  2.]), (1, 3, 3))
    """
    labels = tuple(kind[1] if isinstance(kind, tuple) else name for name, kind in kinds.items())
    specs = tuple(kind[0] if isinstance(kind, tuple) else kind for kind in kinds.values())
    names, n_items = tuple(kinds), len(kinds)
    pack = (returns.pack if isinstance(returns, Kind)
            else (lambda parts: tuple(p if k is None else k.pack(p) for k, p in zip(returns, parts, strict=True)))
            if returns else None)

    def decorate(body):
        signature = inspect.signature(body)
        signature = signature.replace(parameters=list(signature.parameters.values())[1:])

        def on_batch(args, options):
            with np.errstate(over="ignore", invalid="ignore"):
                arrays = [kind.batch(x, label) for x, kind, label in zip(args, specs, labels, strict=False)]
                shape = _batch_shape(arrays, specs, labels)
                arrays = [a if a.shape[: a.ndim - kind.ndim] == shape else np.broadcast_to(a, (*shape, *kind.shape))
                          for a, kind in zip(arrays, specs, strict=True)]
                return body(_batch, *arrays, *args[n_items:], **options)

        if n_items == 1:
            (kind,), (label,) = specs, labels
            read, fast = kind.read, kind.fast_read

            def public(*args, **options):
                if not args:
                    args, options = _bound(signature, names, args, options)
                x = args[0]
                # the common call, a C-contiguous float64 item with finite entries, read here at once
                item = fast(x) if x.__class__ is _NDARRAY and x.dtype is _FLOAT64 else None
                if item is None or not _isfinite(sum(item)) or kind.require is not None:
                    item = read(x, label)
                    if item is None:
                        return on_batch(args, options)
                if pack is None:
                    return body(formulas, item, *args[1:], **options)
                return pack(body(formulas, item, *args[1:], **options))
        else:
            readers = tuple(kind.read for kind in specs)

            def public(*args, **options):
                if len(args) < n_items:
                    args, options = _bound(signature, names, args, options)
                items = []
                for x, read, label in zip(args, readers, labels, strict=False):  # args may go on with options
                    item = read(x, label)
                    if item is None:
                        return on_batch(args, options)
                    items.append(item)
                if pack is None:
                    return body(formulas, *items, *args[n_items:], **options)
                return pack(body(formulas, *items, *args[n_items:], **options))

        functools.update_wrapper(public, body)
        public.__signature__ = signature
        public.__doc__ = body.__doc__ and _docs.fill(body.__doc__, body.__name__)
        return public
    return decorate


def _bound(signature, names, args, options):
    """The item arguments first and in order, the options by keyword, however the call passed them."""
    arguments = signature.bind(*args, **options).arguments
    return tuple(arguments.pop(name) for name in names), arguments


def _batch_shape(arrays, specs, labels):
    """The batch shape of the items broadcast together, or a ValueError naming them."""
    vectors = [(a, label) for a, kind, label in zip(arrays, specs, labels, strict=True) if kind.ndim]
    who = " and ".join(dict.fromkeys(label for _, label in vectors))
    try:
        shape = np.broadcast_shapes(*(a.shape[: a.ndim - kind.ndim] for a, kind in zip(arrays, specs, strict=True) if kind.ndim))
    except ValueError:
        raise ValueError(f"{who} must have the same batch shape (or broadcast); got shapes "
                         f"{' and '.join(str(a.shape) for a, _ in vectors)}") from None
    for a, kind, label in zip(arrays, specs, labels, strict=True):
        if not kind.ndim:
            try:
                shape = np.broadcast_shapes(shape, a.shape)
            except ValueError:
                raise ValueError(f"{label} of shape {a.shape} does not broadcast with the batch shape {shape} of {who}") from None
    return shape

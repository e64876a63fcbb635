"""One dispatcher for every public function: one item to :mod:`rigidbody.formulas`, a batch to ``_batch``.

``formulas`` and ``_batch`` have the same functions with the same parameters: one item as tuples of
Python floats, a batch as arrays (as scipy's ``Rotation`` calls one of two backends with one
interface). A public function is written once, as a body ``f(path, *items, *options)`` that calls
``path.<formula>``; :func:`one_or_batch` makes it the public function. It reads each item argument
by its :class:`Kind` (shape, real, finite, and what the kind requires: a rotation, a norm in float
range, a nonzero vector), runs the body on ``formulas`` when every item is one item and on
``_batch`` otherwise, and packs a one-item result into a numpy array. Both paths raise the same
errors, built in ``_validate.py``.

The common call from a chapter, every item a C-contiguous float64 array, is read by the public
function itself, made for its items (one array, two, an array and a number): one unpack per
item straight from its buffer (``struct``), one finiteness test, the kind's requirement, the
body, and its result written straight into a new array; no ``*args`` slicing, no binding by name.
Every other call (items passed by name, lists, strided views, batches) takes the general path.
The batch path runs with numpy's overflow warnings off, as the one-item path (Python floats)
never warns; a result past float64's range is the body's to refuse.

Where even that costs more than the fastest peer library (bench/bench_rigidbody.py), the public
function writes its common call out in one frame (:func:`written_out`) and hands every other call
to the dispatched one: vee, the angular velocities and euler_zyx_from_rotation.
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
#: what ``struct.unpack`` raises on an array it cannot read as one buffer (a strided view): the general path reads it
_STRIDED = (ValueError, struct.error)
#: the default of an item not passed by position (the public functions take their items positional-only, for speed)
_MISSING = object()


class Kind:
    """One item of an argument: a float array of ``shape`` (a vector, a quaternion, a matrix), and
    what else it must be (``require(path, item, name)`` raises unless it is).

    ``unpack`` reads the entries of a C-contiguous float64 item of this shape straight from its
    buffer; ``read`` reads any one item (or says that ``x`` is a batch); ``pack`` makes a one-item
    result an array. The public functions call ``unpack`` and ``require`` themselves on the
    common call (:func:`one_or_batch`).
    """

    def __init__(self, shape, require=None):
        self.shape, self.ndim, self.length = shape, len(shape), shape[0]
        self.require = require
        entries = struct.Struct(f"{math.prod(shape)}d")
        self.unpack, self.pack_into = entries.unpack, entries.pack_into
        pack_into = entries.pack_into

        def pack(values):
            """A one-item result: a new float array of ``shape`` holding ``values`` (the cheapest way
            to a new array: np.array of the tuple takes a third longer)."""
            out = _empty(shape)
            pack_into(out, 0, *values)
            return out
        self.pack = pack

    def read(self, x, name):
        """The entries of ``x``, row by row, as finite Python floats if ``x`` is one item; None if it is a batch."""
        values = None
        if x.__class__ is _NDARRAY and x.dtype is _FLOAT64 and x.shape == self.shape:
            try:
                values = self.unpack(x)
            except _STRIDED:
                pass
        if values is None:
            arr = self.as_array(x, name)
            if arr.ndim > self.ndim:
                return None
            values = tuple(arr.ravel().tolist())
        if not _isfinite(sum(values)) and not all(map(_isfinite, values)):  # a sum is finite if every term is
            raise not_finite(name)
        if self.require is not None:
            self.require(formulas, values, name)
        return values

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

    The public function takes its items by position or by name and its options as ``body`` does.
    Its common call, every item a C-contiguous float64 array of its kind's shape, is read at once
    by the function made for its number of items (:func:`_one_array`, :func:`_two_arrays`); any other
    call takes the general path (:func:`_general`), which reads any array_like and picks the path.

    >>> @one_or_batch(MATRIX, w=VECTOR)
    ... def cross_matrix(path, w):
    ...     return path.skew(w)
    >>> cross_matrix([1, 2, 3])[0], cross_matrix([[1, 2, 3]]).shape, cross_matrix(w=np.ones(3)).shape
    (array([ 0., -3.,  2.]), (1, 3, 3), (3, 3))
    """
    labels = tuple(kind[1] if isinstance(kind, tuple) else name for name, kind in kinds.items())
    specs = tuple(kind[0] if isinstance(kind, tuple) else kind for kind in kinds.values())
    pack = (returns.pack if isinstance(returns, Kind)
            else (lambda parts: tuple(p if k is None else k.pack(p) for k, p in zip(returns, parts, strict=True)))
            if returns else (lambda result: result))

    def decorate(body):
        signature = inspect.signature(body)
        signature = signature.replace(parameters=list(signature.parameters.values())[1:])
        general = _general(body, signature, tuple(kinds), specs, labels, pack)
        common_call = _COMMON_CALLS.get(tuple(kind.__class__ for kind in specs))
        if common_call is not None:
            public = common_call(body, specs, labels, pack, general)
        else:  # slerp (two rotations and a number) and rk4_step (four items): the general path is fast enough
            def public(*args, **options):
                return general(args, options)
        functools.update_wrapper(public, body)
        public.__signature__ = signature
        public.__doc__ = body.__doc__ and _docs.fill(body.__doc__, body.__name__)
        return public
    return decorate


def _one_array(body, specs, labels, pack, general):
    """The public function of one array item: the common call read here, in one frame, and ``body`` run on it.

    Every name it uses is a local or a closure variable (the cheapest look-ups); its options
    (``vee``'s tol, ``log3``'s check) pass through as given.
    """
    ((kind,), (label,)) = specs, labels
    shape, unpack, require = kind.shape, kind.unpack, kind.require

    def public(x=_MISSING, /, *options, **keywords):
        if x.__class__ is _NDARRAY and x.dtype is _FLOAT64 and x.shape == shape:
            try:
                item = unpack(x)  # straight from its buffer
            except _STRIDED:
                item = None
            if item is not None and _isfinite(sum(item)):  # a sum is finite only if every term is
                if require is not None:
                    require(formulas, item, label)
                return pack(body(formulas, item, *options, **keywords) if options or keywords else body(formulas, item))
        return general((x, *options) if x is not _MISSING else (), keywords)
    return public


def _two_arrays(body, specs, labels, pack, general):
    """The public function of two array items (R and Ṙ, R and ω, two quaternions): as :func:`_one_array`."""
    (kind_x, kind_y), (label_x, label_y) = specs, labels
    shape_x, unpack_x, require_x = kind_x.shape, kind_x.unpack, kind_x.require
    shape_y, unpack_y, require_y = kind_y.shape, kind_y.unpack, kind_y.require

    def public(x=_MISSING, y=_MISSING, /, *options, **keywords):
        if (x.__class__ is _NDARRAY and y.__class__ is _NDARRAY and x.dtype is _FLOAT64 and y.dtype is _FLOAT64
                and x.shape == shape_x and y.shape == shape_y):
            try:
                a, b = unpack_x(x), unpack_y(y)
            except _STRIDED:
                a = None
            if a is not None and _isfinite(sum(a) + sum(b)):
                if require_x is not None:
                    require_x(formulas, a, label_x)
                if require_y is not None:
                    require_y(formulas, b, label_y)
                return pack(body(formulas, a, b, *options, **keywords) if options or keywords else body(formulas, a, b))
        return general(tuple(arg for arg in (x, y) if arg is not _MISSING) + options, keywords)
    return public


def _array_and_number(body, specs, labels, pack, general):
    """The public function of an array item and a number (rot's axis and angle): as :func:`_one_array`,
    the number a Python float."""
    (kind, _), (label, _) = specs, labels
    shape, unpack, require = kind.shape, kind.unpack, kind.require

    def public(x=_MISSING, t=_MISSING, /, *options, **keywords):
        if x.__class__ is _NDARRAY and x.dtype is _FLOAT64 and x.shape == shape and t.__class__ is float:
            try:
                item = unpack(x)
            except _STRIDED:
                item = None
            if item is not None and _isfinite(sum(item) + t):
                if require is not None:
                    require(formulas, item, label)
                return pack(body(formulas, item, t, *options, **keywords) if options or keywords else body(formulas, item, t))
        return general(tuple(arg for arg in (x, t) if arg is not _MISSING) + options, keywords)
    return public


#: the public function made for each sequence of item kinds
_COMMON_CALLS = {(Kind,): _one_array, (Kind, Kind): _two_arrays, (Kind, Scalar): _array_and_number}


def _general(body, signature, names, specs, labels, pack):
    """The general path of the public function: items of any array_like, by position or by name.

    Each item is read by its kind (shape, real, finite, and what it requires); the body runs on
    ``formulas`` when every item is one item and on ``_batch`` otherwise (the items broadcast to
    one batch shape, numpy's overflow warnings off: the one-item path never warns).
    """
    n_items = len(specs)

    def general(args, options):
        if len(args) < n_items:
            args, options = _bound(signature, names, args, options)
        items = []
        for x, kind, label in zip(args, specs, labels, strict=False):  # args may go on with options
            item = kind.read(x, label)
            if item is None:
                break
            items.append(item)
        else:
            return pack(body(formulas, *items, *args[n_items:], **options))
        with np.errstate(over="ignore", invalid="ignore"):
            arrays = [kind.batch(x, label) for x, kind, label in zip(args, specs, labels, strict=False)]
            shape = _batch_shape(arrays, specs, labels)
            arrays = [a if a.shape[: a.ndim - kind.ndim] == shape else np.broadcast_to(a, (*shape, *kind.shape))
                      for a, kind in zip(arrays, specs, strict=True)]
            return body(_batch, *arrays, *args[n_items:], **options)
    return general


def written_out(dispatched):
    """Make the decorated function the public one, named, documented and signed as ``dispatched``:
    it computes the common call (C-contiguous float64 items) itself, in one frame, and hands every
    other call to ``dispatched``.

    Only for a function whose common call the dispatcher cannot bring under the fastest peer
    library in bench/bench_rigidbody.py (the dispatcher's frames and the body's cost more than
    the formula itself): each such copy names the formulas it fuses and what it buys, and
    tests/rigidbody/test_rigidbody_paths.py holds it to the dispatched function bit for bit.
    """
    def decorate(fast):
        return functools.update_wrapper(fast, dispatched)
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

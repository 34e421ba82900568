"""Checks and conversions of user input into what the native core takes.

Every array leaves here C-contiguous, float64 (coordinates) or int32 (indices,
labels), converted only when the conversion loses nothing; anything else is a
ValueError naming the argument (TypeError for a value of the wrong kind).
"""

from __future__ import annotations

import math
import numbers
from typing import Any, Iterable

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
ShareArray = npt.NDArray[np.float32]
IntArray = npt.NDArray[np.int32]

_INT32 = np.iinfo(np.int32)


def _numeric(name: str, value: Any) -> npt.NDArray[Any]:
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:  # ragged nested lists, for one
        raise ValueError(f"{name}: not an array ({error})") from None
    if array.dtype.kind not in "iuf":
        raise ValueError(f"{name}: expected numbers, got an array of dtype {array.dtype}")
    if array.size == 0:
        raise ValueError(f"{name}: is empty")
    return array


def _check_shape(name: str, array: npt.NDArray[Any], shape: tuple[int | None, ...], text: str) -> None:
    if array.ndim != len(shape) or any(want is not None and got != want for got, want in zip(array.shape, shape)):
        raise ValueError(f"{name}: expected shape {text}, got {array.shape}")


def _first_row(mask: npt.NDArray[np.bool_]) -> int:
    return int(np.argwhere(mask)[0][0])


def _position(mask: npt.NDArray[np.bool_]) -> str:
    return f"{'row' if mask.ndim == 2 else 'index'} {_first_row(mask)}"


def _to_int32(name: str, array: npt.NDArray[Any]) -> IntArray:
    if array.dtype.kind == "f":
        bad = ~np.isfinite(array) | (array != np.trunc(array))
        if bad.any():
            raise ValueError(f"{name}: expected integers, got {array[bad][0]!r} at {_position(bad)}")
    outside = (array < _INT32.min) | (array > _INT32.max)
    if outside.any():
        raise ValueError(f"{name}: {array[outside][0]} at {_position(outside)} is outside the int32 range")
    return np.ascontiguousarray(array, dtype=np.int32)


def coordinates(name: str, value: Any) -> FloatArray:
    """(n, 3) finite float64 coordinates, n > 0."""
    array = _numeric(name, value)
    _check_shape(name, array, (None, 3), "(n, 3)")
    array = np.ascontiguousarray(array, dtype=np.float64)
    bad = ~np.isfinite(array)
    if bad.any():
        raise ValueError(f"{name}: row {_first_row(bad)} is not finite (NaN or infinity)")
    return array


def faces(name: str, value: Any, vertex_count: int) -> IntArray:
    """(m, 3) int32 vertex indices in [0, vertex_count), m > 0."""
    array = _numeric(name, value)
    _check_shape(name, array, (None, 3), "(m, 3)")
    array = _to_int32(name, array)
    outside = (array < 0) | (array >= vertex_count)
    if outside.any():
        row = _first_row(outside)
        raise ValueError(
            f"{name}: row {row} {array[row].tolist()} has a vertex index outside [0, {vertex_count})")
    return array


def per_item(name: str, value: Any, count: int, item: str) -> IntArray:
    """(count,) int32 values, one per point or face."""
    array = _numeric(name, value)
    _check_shape(name, array, (count,), f"({count},), one value per {item}")
    return _to_int32(name, array)


def optional_per_item(name: str, value: Any, count: int, item: str) -> IntArray | None:
    return None if value is None else per_item(name, value, count, item)


def optional_shares(name: str, value: Any, count: int) -> ShareArray | None:
    """None, or (count,) float32 shares in [0, 1], NaN allowed (a face without points)."""
    if value is None:
        return None
    array = _numeric(name, value)
    _check_shape(name, array, (count,), f"({count},), one value per face")
    array = np.ascontiguousarray(array, dtype=np.float32)
    outside = ~np.isnan(array) & ((array < 0) | (array > 1))
    if outside.any():
        raise ValueError(f"{name}: value {array[outside][0]} at face {np.flatnonzero(outside)[0]} is not in [0, 1]")
    return array


def vertex_mask(name: str, value: Any, vertex_count: int) -> npt.NDArray[np.uint8] | None:
    """None, or one uint8 flag per vertex from a bool mask of vertex_count flags or an array of vertex ids."""
    if value is None:
        return None
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name}: not an array ({error})") from None
    if array.ndim != 1:
        raise ValueError(f"{name}: expected a bool mask or vertex ids, one-dimensional, got shape {array.shape}")
    if array.dtype == np.bool_:
        if len(array) != vertex_count:
            raise ValueError(f"{name}: the mask has {len(array)} flags for {vertex_count} vertices")
        return np.ascontiguousarray(array, dtype=np.uint8)
    mask = np.zeros(vertex_count, dtype=np.uint8)
    if array.size == 0:
        return mask
    if array.dtype.kind not in "iuf":
        raise ValueError(f"{name}: expected a bool mask or integer vertex ids, got dtype {array.dtype}")
    ids = _to_int32(name, array)
    outside = (ids < 0) | (ids >= vertex_count)
    if outside.any():
        raise ValueError(f"{name}: vertex id {ids[outside][0]} at {_position(outside)} is outside [0, {vertex_count})")
    mask[ids] = 1
    return mask


def integer(name: str, value: Any, minimum: int, maximum: int = int(_INT32.max)) -> int:
    """A Python int in [minimum, maximum] (bool is not an integer here)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name}: expected an integer, got {value!r}")
    number = int(value)
    if not minimum <= number <= maximum:
        raise ValueError(f"{name}: expected an integer in [{minimum}, {maximum}], got {number}")
    return number


def labels(name: str, values: Iterable[Any]) -> list[int]:
    """A sequence of 32-bit integer labels as a list (a string is not one)."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"{name}: expected a sequence of integer labels, got {values!r}")
    return [integer(name, value, int(_INT32.min)) for value in values]


def real(name: str, value: Any) -> float:
    """A Python float that is not NaN."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a number, got {value!r}")
    if math.isnan(value):
        raise ValueError(f"{name}: is NaN")
    return float(value)

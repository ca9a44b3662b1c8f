"""Read-only copies of arrays and mappings: what frozen records store, so that no caller
can change them in place through a value they were given or handed back."""

from collections.abc import Mapping
from types import MappingProxyType
from typing import Any, TypeVar, overload

import numpy as np
from numpy.typing import NDArray

Scalar = TypeVar("Scalar", bound=np.generic)


@overload
def read_only_array(values: object, shape: tuple[int, ...] | None = None) -> NDArray[np.float64]:
    ...


@overload
def read_only_array(values: object, shape: tuple[int, ...] | None = None, *,
                    dtype: type[Scalar]) -> NDArray[Scalar]:
    ...


def read_only_array(values: object, shape: tuple[int, ...] | None = None, *,
                    dtype: type[Any] = np.float64) -> NDArray[Any]:
    """A copy of `values` as `dtype` (float64 unless given) that cannot be written to,
    reshaped to `shape` when given (one -1 stands for the rest, as in numpy's reshape).

    A caller that needs an exact shape, or finite values, checks the result itself and
    raises its own error.

    Raises:
        ValueError: `values` does not hold `shape`'s number of elements, or is not numeric.
        TypeError: `values` is not array-like (an iterator, say: pass a list).
    """
    array = np.array(values, dtype=dtype)
    if shape is not None:
        array = array.reshape(shape)
    array.setflags(write=False)
    return array


Key = TypeVar("Key")
Value = TypeVar("Value")


def read_only_mapping(values: Mapping[Key, Value]) -> Mapping[Key, Value]:
    """A copy of `values` that cannot be written to."""
    return MappingProxyType(dict(values))

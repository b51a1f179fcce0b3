"""Sorted numpy arrays as sets of integers (sorting beats numpy's hashing ``unique`` on big arrays)."""

from __future__ import annotations

import numpy as np

__all__ = ["distinct", "contains"]


def distinct(a: np.ndarray) -> np.ndarray:
    """The distinct values of ``a``, sorted.

    >>> distinct(np.array([3, 1, 3, 2])).tolist()
    [1, 2, 3]
    """
    a = np.sort(a)
    return a[np.concatenate(([True], a[1:] != a[:-1]))] if a.size else a


def contains(ordered: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Whether each of ``values`` is in the sorted array ``ordered``."""
    if not ordered.size:
        return np.zeros(values.shape, dtype=bool)
    pos = np.searchsorted(ordered, values)
    pos[pos == ordered.size] = 0
    return ordered[pos] == values

"""Multi-terminal binary decision diagrams: the symbolic transition functions.

A DFA state's transition function maps each letter (a valuation of the atoms)
to a successor.  We store it as a reduced, ordered decision diagram whose inner
nodes test an atom and whose terminals hold arbitrary hashable values: state
formulas while progressing, state numbers afterwards, 0/1 for plain guards.

Why this representation: the diagrams are canonical for a fixed variable order
(atoms ordered by name), so two states have the same transition function
exactly when their diagrams are the same node.  That makes minimisation by
partition refinement a matter of relabelling terminals and comparing integers,
and products of automata a memoised ``apply``.  Work scales with the atoms a
state actually tests, never with ``2^|AP|``.

Nodes are small integers in one process-wide unique table; a node is made after
its children, so it has a larger number than they have.  A construction step may
give back the nodes it made (``keep_only``), keeping only those of its result:
the products of a big conjunction are dropped once minimised.  Terminal values
are compared by equality, so never mix ``True``/``1`` in one diagram.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Hashable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "leaf", "node", "is_leaf", "value", "var", "low", "high", "literal",
    "apply", "map_leaves", "leaf_sets", "post_order", "relabel_all", "evaluate", "node_count",
    "slices", "Tick", "TICK_EVERY", "Flat", "flatten", "keep_only", "leaf_pairs", "MANY_ROOTS",
]

Tick = Callable[[], None] | None  # called now and then by a long pass; raises to stop it
# Items (nodes, roots, states) a long pass handles between two calls of its ``tick``: a few
# milliseconds of work on the largest builds, one call per slice costs nothing measurable.
TICK_EVERY = 4096

_VAR: list[str | None] = []  # None for a terminal
_LO: list[int] = []
_HI: list[int] = []
_VAL: list[Hashable] = []
_UNIQUE: dict[tuple[str, int, int], int] = {}
_LEAVES: dict[Hashable, int] = {}


def leaf(value_: Hashable) -> int:
    """The terminal node holding ``value_``."""
    found = _LEAVES.get(value_)
    if found is None:
        found = _LEAVES[value_] = len(_VAR)
        _VAR.append(None)
        _LO.append(-1)
        _HI.append(-1)
        _VAL.append(value_)
    return found


def node(name: str, lo: int, hi: int) -> int:
    """The reduced node testing atom ``name``: ``hi`` where it holds, ``lo`` elsewhere."""
    if lo == hi:
        return lo
    key = (name, lo, hi)
    found = _UNIQUE.get(key)
    if found is None:
        found = _UNIQUE[key] = len(_VAR)
        _VAR.append(name)
        _LO.append(lo)
        _HI.append(hi)
        _VAL.append(None)
    return found


def node_count() -> int:
    """Nodes created so far in this process (a memory gauge: about 200 bytes each)."""
    return len(_VAR)


def is_leaf(n: int) -> bool:
    return _VAR[n] is None


def value(n: int) -> Hashable:
    return _VAL[n]


def var(n: int) -> str | None:
    return _VAR[n]


def low(n: int) -> int:
    return _LO[n]


def high(n: int) -> int:
    return _HI[n]


def literal(name: str, when_false: Hashable, when_true: Hashable) -> int:
    """A one-test diagram: ``when_true`` where ``name`` holds, else ``when_false``."""
    return node(name, leaf(when_false), leaf(when_true))


def apply(op: Callable[[Hashable, Hashable], Hashable], a: int, b: int, memo: dict) -> int:
    """Pointwise ``op`` of two diagrams; ``memo`` must be private to ``op``."""
    key = (a, b)
    found = memo.get(key)
    if found is not None:
        return found
    va, vb = _VAR[a], _VAR[b]
    if va is None and vb is None:
        result = leaf(op(_VAL[a], _VAL[b]))
    elif vb is None or (va is not None and va < vb):
        result = node(va, apply(op, _LO[a], b, memo), apply(op, _HI[a], b, memo))
    elif va is None or vb < va:
        result = node(vb, apply(op, a, _LO[b], memo), apply(op, a, _HI[b], memo))
    else:
        result = node(va, apply(op, _LO[a], _LO[b], memo), apply(op, _HI[a], _HI[b], memo))
    memo[key] = result
    return result


def map_leaves(n: int, fn: Callable[[Hashable], Hashable], memo: dict) -> int:
    """``n`` with every terminal value ``v`` replaced by ``fn(v)``, reduced again."""
    found = memo.get(n)
    if found is not None:
        return found
    name = _VAR[n]
    if name is None:
        result = leaf(fn(_VAL[n]))
    else:
        result = node(name, map_leaves(_LO[n], fn, memo), map_leaves(_HI[n], fn, memo))
    memo[n] = result
    return result


def slices(items: Sequence, tick: Tick) -> Iterable[Sequence]:
    """``items`` (a list may grow meanwhile) in slices of TICK_EVERY, ``tick()`` between two.

    Long passes go through this, so a limit checked by ``tick`` stops them within one slice;
    short ones take one slice and never call it.  Without a ``tick``: all at once, at no cost.
    """
    return (items,) if tick is None else _ticking(items, tick)


def _ticking(items: Sequence, tick: Callable[[], None]) -> Iterator[Sequence]:
    done = 0
    while done < len(items):
        if done:
            tick()
        part = items[done:done + TICK_EVERY]
        done += len(part)
        yield part


def leaf_sets(roots: list[int], order: list[int] | None = None, tick: Tick = None) -> list[frozenset]:
    """The terminal values below each root; ``order`` (from ``post_order``) may be reused.

    ``tick`` as in :func:`slices`; so for the other passes below.  For many roots the
    sets are found by numpy over flat arrays: a set per node, as here, would take
    gigabytes on the diagrams of a 100,000-state automaton.
    """
    if order is None and len(roots) >= MANY_ROOTS:
        return _leaf_sets_by_arrays(roots, tick)
    below: dict[int, frozenset] = {}
    var_, lo_, hi_, val_ = _VAR, _LO, _HI, _VAL
    for part in slices(post_order(roots, tick) if order is None else order, tick):
        for n in part:
            below[n] = frozenset((val_[n],)) if var_[n] is None else below[lo_[n]] | below[hi_[n]]
    return [below[r] for r in roots]


MANY_ROOTS = 4096


def _leaf_sets_by_arrays(roots: list[int], tick: Tick) -> list[frozenset]:
    import numpy as np

    sets = []
    for root, value in leaf_pairs(roots, tick):  # every root of a slice has a terminal
        bounds = np.searchsorted(root, np.arange(root[0], root[-1] + 2)).tolist()
        values = value.tolist()
        sets.extend(frozenset(values[a:b]) for a, b in zip(bounds, bounds[1:]))
    return sets


def leaf_pairs(roots: Sequence[int], tick: Tick = None) -> Iterator[tuple["np.ndarray", "np.ndarray"]]:
    """The distinct (root index, terminal value) pairs below ``roots``, for integer terminals.

    Yields two arrays per slice of ``MANY_ROOTS`` roots, sorted by root index; every root of
    the slice has a pair.  (Root, node) pairs are followed level by level with numpy: the
    work is the sum of the roots' diagram sizes, and no set is built per node.
    """
    import numpy as np

    from hltl.planner.automata.sorted_sets import distinct

    flat = flatten(roots, tick)
    size, values = flat.var.size, np.asarray(flat.values, dtype=np.int64)
    value_at = np.full(size, -1, dtype=np.int64)
    value_at[flat.var < 0] = np.arange(values.size)
    for start in range(0, len(roots), MANY_ROOTS):
        if tick is not None:
            tick()
        at = flat.roots[start:start + MANY_ROOTS]
        frontier, found = distinct((start + np.arange(at.size, dtype=np.int64)) * size + at), []
        while frontier.size:
            root, at = np.divmod(frontier, size)
            terminal = flat.var[at] < 0
            found.append(root[terminal] * values.size + value_at[at[terminal]])
            root, at = root[~terminal] * size, at[~terminal]
            frontier = distinct(np.concatenate((root + flat.lo[at], root + flat.hi[at])))
        root, value = np.divmod(distinct(np.concatenate(found)), values.size)
        yield root, values[value]


def post_order(roots: list[int], tick: Tick = None) -> list[int]:
    """Every node below ``roots`` once, children before parents."""
    seen: set[int] = set()
    order: list[int] = []
    for part in slices(roots, tick):
        _post_order_below(part, seen, order)
    return order


def _post_order_below(roots: Sequence[int], seen: set[int], order: list[int]) -> None:
    """Appends the nodes below ``roots`` not ``seen`` yet (an explicit stack: diagrams run deep)."""
    for root in roots:
        if root in seen:
            continue
        stack = [(root, False)]
        while stack:
            n, expanded = stack.pop()
            if expanded:
                order.append(n)
            elif n not in seen:
                seen.add(n)
                stack.append((n, True))
                if _VAR[n] is not None:
                    stack.append((_HI[n], False))
                    stack.append((_LO[n], False))


def relabel_all(order: list[int], mapping: dict, tick: Tick = None) -> dict[int, int]:
    """Node -> node with terminal values ``v`` replaced by ``mapping[v]``, for nodes in ``order``.

    ``order`` comes from ``post_order``; one flat pass, for minimisation rounds.
    """
    result: dict[int, int] = {}
    for part in slices(order, tick):
        _relabel_part(part, mapping, result)
    return result


def _relabel_part(part: Sequence[int], mapping: dict, result: dict[int, int]) -> None:
    unique, var_, lo_, hi_, val_ = _UNIQUE, _VAR, _LO, _HI, _VAL
    for n in part:
        name = var_[n]
        if name is None:
            result[n] = leaf(mapping[val_[n]])
            continue
        lo, hi = result[lo_[n]], result[hi_[n]]
        if lo == hi:
            result[n] = lo
            continue
        key = (name, lo, hi)
        found = unique.get(key)
        result[n] = found if found is not None else node(name, lo, hi)


def evaluate(n: int, letter: Collection[str]) -> Hashable:
    """The terminal value selected by ``letter`` (the set of atoms that hold)."""
    name = _VAR[n]
    while name is not None:
        n = _HI[n] if name in letter else _LO[n]
        name = _VAR[n]
    return _VAL[n]


@dataclass(frozen=True)
class Flat:
    """The nodes below some roots as numpy arrays, children before parents (``flatten``).

    Positions index the arrays.  ``var[i]``: rank of the atom tested (in name order, as in
    ``names``), -1 for a terminal; ``lo``/``hi``: positions of the children (-1 for
    terminals); ``values``: the terminal values, in order of their positions
    (``np.flatnonzero(var < 0)``); ``roots``: the position of each root.
    """

    var: "np.ndarray"
    lo: "np.ndarray"
    hi: "np.ndarray"
    values: list
    roots: "np.ndarray"
    names: tuple[str, ...]


def flatten(roots: Sequence[int], tick: Tick = None) -> Flat:
    """The diagrams below ``roots`` as flat arrays, for numpy passes over big automata.

    Costs a copy of the children of every node in the store (``tick`` between slices).
    """
    import numpy as np

    from hltl.planner.automata.sorted_sets import distinct

    lo_all, hi_all = _as_array(_LO, tick), _as_array(_HI, tick)
    seen = np.zeros(len(_VAR), dtype=bool)
    frontier = np.unique(np.asarray(roots, dtype=np.int64))
    while frontier.size:  # a level of the diagrams per step
        if tick is not None:
            tick()
        seen[frontier] = True
        below = distinct(np.concatenate((lo_all[frontier], hi_all[frontier])))
        frontier = below[(below >= 0) & ~seen[np.maximum(below, 0)]]
    ids = np.flatnonzero(seen)  # ascending: children first
    inner = lo_all[ids] >= 0
    names = sorted({_VAR[n] for part in slices(ids[inner].tolist(), tick) for n in part})
    rank = {name: i for i, name in enumerate(names)}
    rank[None] = -1
    var = np.fromiter((rank[_VAR[n]] for part in slices(ids.tolist(), tick) for n in part),
                      dtype=np.int64, count=ids.size)
    lo, hi = np.full(ids.size, -1, dtype=np.int64), np.full(ids.size, -1, dtype=np.int64)
    lo[inner] = np.searchsorted(ids, lo_all[ids[inner]])
    hi[inner] = np.searchsorted(ids, hi_all[ids[inner]])
    values = [_VAL[n] for n in ids[~inner].tolist()]
    return Flat(var, lo, hi, values, np.searchsorted(ids, np.asarray(roots, dtype=np.int64)), tuple(names))


def _as_array(items: list[int], tick: Tick):
    import numpy as np

    step = TICK_EVERY * 256  # about a million items, a few milliseconds
    parts = []
    for start in range(0, len(items), step):
        if tick is not None and start:
            tick()
        parts.append(np.fromiter(items[start:start + step], dtype=np.int64))
    return np.concatenate(parts) if parts else np.zeros(0, dtype=np.int64)


def keep_only(mark: int, roots: Sequence[int]) -> list[int]:
    """Forget every node numbered ``mark`` or more except those below ``roots``; their new numbers.

    For a construction step that made nodes from ``mark`` on and needs only its result:
    the kept nodes are made again, in order, right after ``mark``.  Nothing else may hold
    the forgotten nodes: constructions run one at a time, and readers of finished automata
    only read nodes made before (guards and evaluation make none).
    """
    saved = [(n, _VAR[n], _LO[n], _HI[n], _VAL[n]) for n in _made_since(mark, roots)]
    _truncate(mark)
    new: dict[int, int] = {}
    again = lambda n: n if n < mark else new[n]  # noqa: E731
    for n, name, lo, hi, value in saved:
        new[n] = leaf(value) if name is None else node(name, again(lo), again(hi))
    return [again(r) for r in roots]


def _made_since(mark: int, roots: Sequence[int]) -> list[int]:
    """The nodes numbered ``mark`` or more below ``roots``, children first."""
    seen: set[int] = set()
    stack = [r for r in roots if r >= mark]
    while stack:
        n = stack.pop()
        if n in seen:
            continue
        seen.add(n)
        if _VAR[n] is not None:
            stack.extend(c for c in (_LO[n], _HI[n]) if c >= mark and c not in seen)
    return sorted(seen)


def _truncate(mark: int) -> None:
    """Forget every node numbered ``mark`` or more."""
    global _UNIQUE
    for n in range(mark, len(_VAR)):
        if _VAR[n] is None:
            del _LEAVES[_VAL[n]]
    if len(_VAR) - mark < mark:
        for n in range(mark, len(_VAR)):
            if _VAR[n] is not None:
                del _UNIQUE[(_VAR[n], _LO[n], _HI[n])]
    else:  # most nodes go: build the table of the others afresh (a dict never shrinks)
        _UNIQUE = {(_VAR[n], _LO[n], _HI[n]): n for n in range(mark) if _VAR[n] is not None}
    del _VAR[mark:], _LO[mark:], _HI[mark:], _VAL[mark:]

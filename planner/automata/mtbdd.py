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

Nodes are small integers in one process-wide unique table (nodes are never
freed; a few hundred thousand of them take a few tens of MB).  Terminal values
are compared by equality, so never mix ``True``/``1`` in one diagram.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Hashable, Iterable, Iterator, Sequence

__all__ = [
    "leaf", "node", "is_leaf", "value", "var", "low", "high", "literal",
    "apply", "map_leaves", "leaf_sets", "post_order", "relabel_all", "evaluate", "node_count",
    "slices", "Tick", "TICK_EVERY",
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

    ``tick`` as in :func:`slices`; so for the other passes below.
    """
    below: dict[int, frozenset] = {}
    var_, lo_, hi_, val_ = _VAR, _LO, _HI, _VAL
    for part in slices(post_order(roots, tick) if order is None else order, tick):
        for n in part:
            below[n] = frozenset((val_[n],)) if var_[n] is None else below[lo_[n]] | below[hi_[n]]
    return [below[r] for r in roots]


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

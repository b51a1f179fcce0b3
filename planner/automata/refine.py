"""Moore partition refinement over flat arrays (numpy): minimisation of big automata.

Same algorithm as ``minimise``, whose scalar passes serve small automata: a state's
signature is its class and its transition diagram with every successor replaced by its
class.  Here the diagrams are flat arrays (``mtbdd.flatten``) and a round relabels all of
them at once, one atom at a time from the last: the nodes testing an atom only have
children testing later atoms, so their relabelled children are known and equal
(child, child) pairs get one new number by one ``np.unique``.  Numbers live only for the
round, so refinement adds no node to the store (the scalar passes add one per relabelled
node and round); a round over the 6 million nodes of a 126,000-state product takes well
under a second.

The rejecting sink takes part as a state of its own (every letter leads it to itself), so
the states with an empty language end up in its class: no separate liveness pass.  The
minimal automaton's diagrams come from one more relabelling, with the final state numbers
at the terminals: its distinct nodes are made in the store, children first.
"""

from __future__ import annotations

import numpy as np

from hltl.planner.automata import mtbdd
from hltl.planner.automata.mtbdd import Manager, Tick
from hltl.planner.automata.raw import SINK, Raw

__all__ = ["minimal"]

_SHIFT = 1 << 31  # pairs of numbers below 2**31 packed into one int64


def minimal(diagrams: Manager, raw: Raw, tick: Tick = None, drop_from: int | None = None) -> Raw:
    """The minimal trimmed DFA of ``raw`` (states numbered as ``minimise`` numbers them).

    With ``drop_from``, the store's nodes from that number on are given back once read (the
    product being minimised), before the minimal automaton's nodes are made.
    """
    flat = diagrams.flatten(raw.trans, tick)
    n = raw.size
    leaf_state = np.array([n if v == SINK else v for v in flat.values], dtype=np.int64)
    by_atom = [np.flatnonzero(flat.var == rank) for rank in range(len(flat.names) - 1, -1, -1)]
    cls = _classes(flat, leaf_state, raw.accepting, by_atom, tick)
    live = np.flatnonzero(cls[:n] != cls[n])
    if drop_from is not None:
        diagrams.keep_only(drop_from, [])
    if not live.size or live[0] != raw.initial:
        return Raw([], [], SINK)
    _, first = np.unique(cls[live], return_index=True)
    first = live[np.sort(first)]  # the first member of each class, in state order
    number = np.full(cls.max() + 1, SINK, dtype=np.int64)
    number[cls[first]] = np.arange(first.size)
    trans = _diagrams(diagrams, flat, by_atom, number[cls][leaf_state], first, tick)
    return Raw(trans, [raw.accepting[q] for q in first.tolist()])


def _classes(flat: mtbdd.Flat, leaf_state: np.ndarray, accepting: list[bool], by_atom,
             tick: Tick) -> np.ndarray:
    """Language class of each state ``0..n-1`` and, at index ``n``, of the sink.

    ``leaf_state``: the state at each terminal (the sink as ``n``); ``by_atom``: the
    positions of the nodes testing each atom, the last atom first.  Classes are numbers;
    the states in the sink's class have an empty language.
    """
    n = flat.roots.size
    leaves = np.flatnonzero(flat.var < 0)
    cls = np.zeros(n + 1, dtype=np.int64)
    cls[:n] = np.asarray(accepting, dtype=bool)
    count = len(np.unique(cls))
    relabelled = np.empty(flat.var.size, dtype=np.int64)
    while True:
        relabelled[leaves] = cls[leaf_state]  # terminals: their class (numbers below `count`)
        _relabel(flat, by_atom, relabelled, count, tick)
        signature = np.empty(n + 1, dtype=np.int64)
        signature[:n] = relabelled[flat.roots]
        signature[n] = cls[n]  # the sink's diagram: the terminal of its own class
        keys, new = np.unique(cls * _SHIFT + signature, return_inverse=True)
        if keys.size == count:
            return cls
        cls, count = new.reshape(-1).astype(np.int64), keys.size


def _relabel(flat: mtbdd.Flat, by_atom: list[np.ndarray], relabelled: np.ndarray, first: int,
             tick: Tick) -> list[np.ndarray]:
    """Number the relabelled inner nodes from ``first`` on, reduced and shared.

    Returns, per atom, the (lo, hi) numbers of its new nodes packed, in number order.
    """
    made = []
    for nodes in by_atom:
        if tick is not None:
            tick()
        lo, hi = relabelled[flat.lo[nodes]], relabelled[flat.hi[nodes]]
        tests = lo != hi
        keys, number = np.unique(lo[tests] * _SHIFT + hi[tests], return_inverse=True)
        lo[tests] = first + number.reshape(-1)
        relabelled[nodes] = lo
        first += keys.size
        made.append(keys)
    return made


def _diagrams(diagrams: Manager, flat: mtbdd.Flat, by_atom, terminal: np.ndarray, first: np.ndarray,
              tick: Tick) -> list[int]:
    """Store nodes of the diagrams at ``first`` with ``terminal`` (state numbers, SINK) at the
    terminals: one relabelling, then every distinct new node made once, children first."""
    relabelled = np.empty(flat.var.size, dtype=np.int64)
    relabelled[flat.var < 0] = terminal + 1  # numbers 0 (SINK) .. states
    count = int(terminal.max(initial=SINK)) + 2
    made = _relabel(flat, by_atom, relabelled, count, tick)
    store = [diagrams.leaf(v) for v in range(SINK, count - 1)]  # number -> store node
    for rank, keys in zip(range(len(flat.names) - 1, -1, -1), made):
        name = flat.names[rank]
        lo, hi = np.divmod(keys, _SHIFT)
        for part in mtbdd.slices(list(zip(lo.tolist(), hi.tolist())), tick):
            node = diagrams.node
            store.extend(node(name, store[a], store[b]) for a, b in part)
    return [store[r] for r in relabelled[flat.roots[first]].tolist()]

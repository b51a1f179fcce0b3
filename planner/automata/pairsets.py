"""Decomposition sets of every state at once: one fixpoint over the self-product (numpy).

``q`` belongs to the decomposition set when ``V_q . U_q`` is accepted, ``U_q`` the words from
the initial state to ``q`` and ``V_q`` those from ``q`` to acceptance.  Let ``T_s`` be the pairs
``(delta(init, w), delta(s, w))`` over all words ``w``, reachable from ``(init, s)`` in the
product of the DFA with itself, and

* ``X_acc(s)``: first components of pairs of ``T_s`` whose second one accepts (for
  ``s = q``: where the initial state goes on the words of ``V_q``),
* ``X_rej(s)``: first components of pairs of ``T_s`` whose second one rejects.

Then ``q`` belongs iff no ``p`` in ``X_acc(q)`` has ``q`` in ``X_rej(p)`` (some ``v`` of ``V_q``
leads the initial state to ``p``, and some ``u`` of ``U_q`` leads ``p`` to rejection).

Per-state product searches cost a search per state over up to ``n^2`` pairs.  Here every
pair reachable from some ``(init, s)`` is labelled with the set of its sources ``s`` (a bit
set), all ``s`` at once: one pass over the pair graph in topological order of its components.
Pairs lie in the product of the DFA's strongly connected components, which is acyclic between
classes; only the few pairs inside one class (task automata have small components) need
repeated rounds.  Bit sets are rows of a ``uint64`` matrix, so every step is a numpy
operation over all pairs of a level.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from hltl.planner.automata.sorted_sets import contains, distinct

__all__ = ["all_decomposition_states", "MAX_BYTES"]

MAX_BYTES = 1 << 30  # bit sets and tables beyond this: too big, the caller searches per state

_WORD = np.dtype("<u8")


class _TooBig(Exception):
    pass


def all_decomposition_states(table, initial: int, accepting, components: list[int],
                             tick: Callable[[], None]) -> set[int] | None:
    """The states passing the decomposition test (initial and accepting ones not added).

    ``table[q][c]`` is the complete transition table (the sink a state like any other),
    ``components[q]`` the strongly connected component of ``q``; ``tick()`` is called between
    numpy steps and may raise to stop.  Returns None when the bit sets and the rows gathered
    along edges would take more than ``MAX_BYTES``.
    """
    moves = np.unique(np.asarray(table, dtype=np.int64), axis=1)  # equal letters act once
    n = moves.shape[0]
    words = (n + 63) // 64
    if 3 * n * n > MAX_BYTES:
        return None
    try:
        pairs = _reachable_pairs(moves, initial, words, tick)
    except _TooBig:
        return None
    first, second = np.divmod(pairs, n)
    src, tgt = _edges(pairs, moves, first, second)
    if (pairs.size + src.size) * words * 8 > MAX_BYTES:  # a level may gather a row per edge
        return None
    seeds = np.searchsorted(pairs, initial * n + np.arange(n))
    sources = _sources(pairs.size, words, seeds, src, tgt,
                       np.asarray(components, dtype=np.int64), first, second, tick)
    accepts = np.zeros(n, dtype=bool)
    accepts[list(accepting)] = True
    reached_accepting = _by_first(n, words, first, sources, accepts[second])  # [p, s]: p in X_acc(s)
    reached_rejecting = _by_first(n, words, first, sources, ~accepts[second])  # [x, s]: x in X_rej(s)
    bad = (reached_accepting.T & reached_rejecting).any(axis=1)
    return {int(q) for q in np.flatnonzero(~bad)}


def _reachable_pairs(moves: np.ndarray, initial: int, words: int, tick) -> np.ndarray:
    """Codes ``x * n + y`` of the pairs reachable from some ``(initial, s)``, sorted."""
    n, letters = moves.shape
    pairs = frontier = initial * n + np.arange(n, dtype=np.int64)
    while frontier.size:
        tick()
        x, y = np.divmod(frontier, n)
        reached = distinct((moves[x] * n + moves[y]).ravel())
        frontier = reached[~contains(pairs, reached)]
        pairs = np.sort(np.concatenate((pairs, frontier)))
        if pairs.size * (words + 2 * letters) * 8 > MAX_BYTES:
            raise _TooBig
    return pairs


def _edges(pairs: np.ndarray, moves: np.ndarray, first, second) -> tuple[np.ndarray, np.ndarray]:
    """Distinct edges between pair indices, self-loops left out, sorted by source."""
    n = moves.shape[0]
    succ = np.sort(np.searchsorted(pairs, moves[first] * n + moves[second]), axis=1)
    own = np.arange(pairs.size)[:, None]
    keep = np.ones(succ.shape, dtype=bool)
    keep[:, 1:] = succ[:, 1:] != succ[:, :-1]
    keep &= succ != own
    return np.broadcast_to(own, succ.shape)[keep], succ[keep]


def _sources(m: int, words: int, seeds, src, tgt, components, first, second, tick) -> np.ndarray:
    """Row ``i``: the bit set of the ``s`` whose ``T_s`` holds pair ``i``.

    Pairs are grouped in classes (component of x, component of y); edges between classes
    form a DAG, levelled by Kahn's algorithm.  Level by level: edges from earlier levels once,
    then the edges inside the level's classes in rounds until nothing changes.
    """
    s = np.arange(seeds.size)
    sources = np.zeros((m, words), dtype=_WORD)
    sources[seeds, s >> 6] |= np.left_shift(np.uint64(1), (s & 63).astype(np.uint64))
    width = int(components.max()) + 1
    _, cls = np.unique(components[first] * width + components[second], return_inverse=True)
    between = cls[src] != cls[tgt]
    level = _levels(int(cls.max()) + 1, cls[src[between]], cls[tgt[between]], tick)[cls[tgt]]
    order = np.lexsort((~between, level))  # by level of the target, edges between classes first
    src, tgt, between, level = src[order], tgt[order], between[order], level[order]
    bounds = np.searchsorted(level, np.arange(int(level.max(initial=-1)) + 2))
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        tick()
        mid = lo + int(between[lo:hi].sum())
        _push(sources, src[lo:mid], tgt[lo:mid])
        inner_src, inner_tgt = src[mid:hi], tgt[mid:hi]
        active_src, active_tgt = inner_src, inner_tgt
        while active_src.size:
            changed = _push(sources, active_src, active_tgt)
            again = contains(changed, inner_src)
            active_src, active_tgt = inner_src[again], inner_tgt[again]
    return sources


def _levels(count: int, src: np.ndarray, tgt: np.ndarray, tick) -> np.ndarray:
    """Longest-path level of every node of a DAG (Kahn's algorithm, a level per step)."""
    order = np.argsort(src, kind="stable")
    src, tgt = src[order], tgt[order]
    starts = np.searchsorted(src, np.arange(count + 1))
    indegree = np.bincount(tgt, minlength=count)
    level = np.zeros(count, dtype=np.int64)
    ready, depth = np.flatnonzero(indegree == 0), 0
    while ready.size:
        tick()
        level[ready] = depth
        depth += 1
        reached = tgt[_ranges(starts[ready], starts[ready + 1])]
        waiting = indegree > 0
        indegree -= np.bincount(reached, minlength=count)
        ready = np.flatnonzero(waiting & (indegree == 0))
    return level


def _ranges(starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """The concatenation of ``range(a, b)`` for every ``a, b``."""
    counts = ends - starts
    total = int(counts.sum())
    offsets = np.repeat(starts - np.concatenate(([0], np.cumsum(counts)[:-1])), counts)
    return offsets + np.arange(total)


def _push(sources: np.ndarray, src: np.ndarray, tgt: np.ndarray) -> np.ndarray:
    """``sources[t] |= sources[s]`` along every edge at once; the targets that changed, sorted."""
    if not src.size:
        return src
    order = np.argsort(tgt, kind="stable")
    src, tgt = src[order], tgt[order]
    starts = np.flatnonzero(np.concatenate(([True], tgt[1:] != tgt[:-1])))
    targets = tgt[starts]
    old = sources[targets]
    new = old | np.bitwise_or.reduceat(sources[src], starts, axis=0)
    changed = (new != old).any(axis=1)
    sources[targets[changed]] = new[changed]
    return targets[changed]


def _by_first(n: int, words: int, first, sources, chosen) -> np.ndarray:
    """Boolean ``[x, s]``: some chosen pair with first component ``x`` is in ``T_s``."""
    rows = np.zeros((n, words), dtype=_WORD)
    np.bitwise_or.at(rows, first[chosen], sources[chosen])
    return np.unpackbits(rows.view(np.uint8), axis=1, bitorder="little")[:, :n].astype(bool)

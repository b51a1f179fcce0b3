"""Trimming and minimisation of symbolic DFAs (Moore partition refinement).

States that cannot reach acceptance are merged into the SINK terminal first.
Then classes are refined until stable: a state's signature is its transition
diagram with every successor replaced by its class, which is canonical (one
integer) because diagrams are reduced and ordered.  Each round costs one pass
over the diagrams; the number of rounds is the length of the longest shortest
distinguishing word, small for task automata.  (Hopcroft's algorithm has a
better worst case but needs an explicit alphabet, which we avoid here.)
The result is numbered breadth-first from the initial state, which gets 0.
"""

from __future__ import annotations

from collections import deque

from planner.automata import mtbdd
from planner.automata.limits import Budget
from planner.automata.raw import SINK, Raw

__all__ = ["minimise", "successors"]


def successors(raw: Raw, order: list[int] | None = None) -> list[list[int]]:
    """Per state, the distinct successor states (SINK excluded)."""
    return [[s for s in targets if s != SINK] for targets in mtbdd.leaf_sets(raw.trans, order)]


def _live(raw: Raw, succ: list[list[int]]) -> list[bool]:
    preds: list[list[int]] = [[] for _ in raw.trans]
    for q, targets in enumerate(succ):
        for s in targets:
            preds[s].append(q)
    live = list(raw.accepting)
    queue = deque(q for q, acc in enumerate(live) if acc)
    while queue:
        for p in preds[queue.popleft()]:
            if not live[p]:
                live[p] = True
                queue.append(p)
    return live


def _refine(trans: list[int], accepting: list[bool], states: list[int], order, budget) -> dict[int, int]:
    """Class of each state in ``states`` (the live ones) under language equivalence."""
    roots = [trans[q] for q in states]
    cls = {q: int(accepting[q]) for q in states}
    count = len(set(cls.values()))
    dead = dict.fromkeys(range(-1, len(trans)), SINK)  # SINK and states outside ``states``
    while True:
        if budget is not None:
            budget.check(len(trans))
        mapping = dead | cls
        relabelled = mtbdd.relabel_all(order, mapping)
        keys: dict[tuple[int, int], int] = {}
        new = {q: keys.setdefault((cls[q], relabelled[root]), len(keys)) for q, root in zip(states, roots)}
        if len(keys) == count:
            return new
        cls, count = new, len(keys)


def minimise(raw: Raw, budget: Budget | None = None) -> Raw:
    """The minimal trimmed DFA of the same language (initial SINK when it is empty)."""
    if raw.initial == SINK:
        return Raw([], [], SINK)
    check = budget.check if budget is not None else (lambda states: None)
    order = mtbdd.post_order(raw.trans)
    check(raw.size)  # between passes, so a time limit stops within one pass
    succ = successors(raw, order)
    check(raw.size)
    live = _live(raw, succ)
    if not live[raw.initial]:
        return Raw([], [], SINK)
    states = [q for q in range(raw.size) if live[q]]
    cls = _refine(raw.trans, raw.accepting, states, order, budget)
    rep: dict[int, int] = {}
    for q in states:
        rep.setdefault(cls[q], q)
    # breadth-first numbering of the classes from the initial state
    number = {cls[raw.initial]: 0}
    classes = [cls[raw.initial]]
    for c in classes:
        for s in succ[rep[c]]:
            if live[s] and cls[s] not in number:
                number[cls[s]] = len(classes)
                classes.append(cls[s])
    relabel = lambda s: SINK if s == SINK or not live[s] else number[cls[s]]  # noqa: E731
    memo: dict = {}
    trans = [mtbdd.map_leaves(raw.trans[rep[c]], relabel, memo) for c in classes]
    return Raw(trans, [raw.accepting[rep[c]] for c in classes])

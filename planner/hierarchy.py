"""A spec hierarchy compiled into integer tables for one world.

Every spec gets a complete DFA over its letters.  A leaf's letters are the
world's label sets (ids from ``hltl.planner.transition.world_letters``), so
``step[q][letter_id]`` is one table lookup; a non-leaf's letter is the set of
its children that complete at an instant, encoded as a bit mask over its
children, so ``step[q][mask]``.  Specs are numbered leaves first, then the
non-leaves in post-order (root last), which is the order one instant is
evaluated in (the paper's GenerateOutputWord).

``advance`` plays one instant of the output-word semantics (Alg. 1) on all
specs at once: each spec reads its letter, and a spec that accepts outputs its
name to its parent and starts afresh from its initial state.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from hltl.planner.transition import Letters

__all__ = ["SpecTable", "Hierarchy", "compile_hierarchy", "MAX_CHILDREN"]

MAX_CHILDREN = 12  # a non-leaf's alphabet has 2**children letters


@dataclass(frozen=True)
class SpecTable:
    """One spec's DFA as tables; ``step`` columns are letter ids (leaf) or child masks."""

    name: str
    leaf: bool
    initial: int
    accepting: tuple[bool, ...]
    step: tuple[tuple[int, ...], ...]
    decomposition: tuple[bool, ...]
    progress: tuple[int, ...]
    sink: int | None
    children: tuple[int, ...] = ()
    decomposition_exact: bool = True  # False: a subset, cut short by its time budget

    def idle_accepts(self, q: int) -> bool:
        """Whether reading only the empty letter (id 0) leads from ``q`` to acceptance."""
        seen = set()
        while q not in seen:
            if self.accepting[q]:
                return True
            seen.add(q)
            q = self.step[q][0]
        return False

    def can_accept(self, q: int, allowed: int) -> bool:
        """Whether acceptance is reachable from ``q`` reading only masks within ``allowed``."""
        cache = self.__dict__.setdefault("_reach", {})
        key = (q, allowed)
        found = cache.get(key)
        if found is None:
            masks = [m for m in range(len(self.step[0])) if m & ~allowed == 0]
            seen, stack = {q}, [q]
            while stack and not found:
                p = stack.pop()
                found = self.accepting[p]
                for m in masks:
                    p2 = self.step[p][m]
                    if p2 not in seen:
                        seen.add(p2)
                        stack.append(p2)
            found = cache[key] = bool(found) or any(self.accepting[p] for p in seen)
        return found

    @property
    def max_progress(self) -> int:
        return max((self.progress[q] for q in range(len(self.accepting)) if self.accepting[q]), default=0)


@dataclass(frozen=True)
class Hierarchy:
    """All specs of one problem; ``parent[i]`` is a spec index or None for the root."""

    specs: tuple[SpecTable, ...]
    num_leaves: int
    parent: tuple[int | None, ...]
    names: tuple[str, ...]

    @property
    def root(self) -> int:
        return len(self.specs) - 1

    @property
    def leaves(self) -> range:
        return range(self.num_leaves)

    def index(self, name: str) -> int:
        return self.names.index(name)

    @cached_property
    def lineages(self) -> tuple[int, ...]:
        return tuple(self.lineage_mask(i) for i in range(len(self.specs)))

    def lineage_mask(self, i: int) -> int:
        """Bits of spec ``i`` and all its ancestors."""
        mask = 0
        while i is not None:
            mask |= 1 << i
            i = self.parent[i]
        return mask

    def advance(self, qs: tuple[int, ...], leaf: int | None, letter: int) -> tuple[tuple[int, ...], int]:
        """One instant: ``leaf`` reads ``letter``, other leaves the empty letter (id 0).

        Returns the new automaton states and the bit mask of specs that completed
        (their output word is true at this instant).
        """
        out = list(qs)
        fired = 0
        for i in self.leaves:
            table = self.specs[i]
            q = table.step[qs[i]][letter if i == leaf else 0]
            if table.accepting[q]:
                fired |= 1 << i
                q = table.initial
            out[i] = q
        fired = self.complete_non_leaves(out, fired)
        return tuple(out), fired

    def complete_non_leaves(self, states: list[int], fired: int) -> int:
        """The non-leaf specs read, in post-order, which children completed (bits in ``fired``);
        ``states`` (one per spec) is updated in place; returns ``fired`` with the non-leaves
        that completed."""
        for i in range(self.num_leaves, len(self.specs)):
            table = self.specs[i]
            mask = 0
            for bit, child in enumerate(table.children):
                if fired >> child & 1:
                    mask |= 1 << bit
            q = table.step[states[i]][mask]
            if table.accepting[q]:
                fired |= 1 << i
                q = table.initial
            states[i] = q
        return fired

    def root_alive(self, qs: tuple[int, ...], done: int, dead: int = 0) -> bool:
        """Whether the root can still complete, given which specs can still fire.

        Specs in the bit mask ``dead`` are taken never to fire again (to ask
        whether the root needs them).
        A leaf that is still open can fire unless it is in its sink; a leaf that
        is closed (it, or an ancestor, has completed: no robot works on it any
        more) fires again only if the empty letters alone lead it to acceptance.
        A non-leaf can fire when its automaton can reach acceptance reading live
        children only.  Pruning dead nodes keeps the search out of runs that
        have already failed (an interrupted ``carrybin U dispose``, or a leaf
        completed too early for a sequence that needs it later).
        """
        if done >> self.root & 1:
            return True
        alive = 0
        for i, table in enumerate(self.specs):
            if table.leaf:
                closed = done & self.lineages[i]
                live = table.idle_accepts(qs[i]) if closed else qs[i] != table.sink
            else:
                kids = 0
                for bit, child in enumerate(table.children):
                    if alive >> child & 1:
                        kids |= 1 << bit
                live = table.can_accept(qs[i], kids)
            if live and not dead >> i & 1:
                alive |= 1 << i
        return bool(alive >> self.root & 1)

    def initial(self) -> tuple[tuple[int, ...], int]:
        """States after instant 0, at which no robot works on any leaf yet."""
        return self.advance(tuple(t.initial for t in self.specs), None, 0)


def compile_hierarchy(spec, letters: Letters, to_dfa, check=None,
                      decomposition_seconds: float | None = None) -> Hierarchy:
    """Tables for every spec of ``spec`` over ``letters``; ``to_dfa(formula)`` builds DFAs.

    ``check()``, when given, is polled while decomposition sets are computed
    and may raise to stop.  ``decomposition_seconds``
    caps each decomposition set: past it, the states confirmed so far are used
    (``SpecTable.decomposition_exact`` is then False).
    """
    limits = (check, decomposition_seconds)
    order = [n for n in spec.post_order() if spec.is_leaf(n)]
    order += [n for n in spec.post_order() if not spec.is_leaf(n)]
    index = {name: i for i, name in enumerate(order)}
    tables = []
    for name in order:
        dfa = to_dfa(spec.formula(name))
        if spec.is_leaf(name):
            tables.append(_leaf_table(name, dfa, letters, limits))
        else:
            kids = spec.children(name)
            tables.append(_non_leaf_table(name, dfa, kids, tuple(index[k] for k in kids), limits))
    parent = tuple(None if spec.parent(n) is None else index[spec.parent(n)] for n in order)
    return Hierarchy(tuple(tables), sum(spec.is_leaf(n) for n in order), parent, tuple(order))


def _leaf_table(name: str, dfa, letters: Letters, limits) -> SpecTable:
    atoms = frozenset(dfa.atoms)
    local: dict[frozenset[str], int] = {}
    column = [local.setdefault(letter & atoms, len(local)) for letter in letters.sets]
    ldfa = dfa.over_letters(list(local))
    step = tuple(tuple(row[c] for c in column) for row in ldfa.delta)
    return _table(name, True, ldfa, step, (), limits)


def _non_leaf_table(name: str, dfa, kids: tuple[str, ...], kid_ids: tuple[int, ...], limits) -> SpecTable:
    if len(kids) > MAX_CHILDREN:
        raise ValueError(f"spec {name} has {len(kids)} children; at most {MAX_CHILDREN} are supported")
    masks = range(1 << len(kids))
    letters = [frozenset(k for bit, k in enumerate(kids) if m >> bit & 1) for m in masks]
    ldfa = dfa.over_letters(letters)
    return _table(name, False, ldfa, ldfa.delta, kid_ids, limits)


def _table(name, leaf, ldfa, step, children, limits) -> SpecTable:
    n = ldfa.num_states
    decomposition, exact = ldfa.decomposition_within(*limits)
    return SpecTable(
        name=name, leaf=leaf, initial=ldfa.initial,
        accepting=tuple(q in ldfa.accepting for q in range(n)),
        step=step,
        decomposition=tuple(q in decomposition for q in range(n)),
        progress=tuple(ldfa.progress), sink=ldfa.sink, children=children,
        decomposition_exact=exact,
    )


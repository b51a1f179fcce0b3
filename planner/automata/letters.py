"""Explicit DFAs over a world's letters: tables, decomposition sets, task progress."""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

from hltl.planner.automata.decompose import decomposition_set, decomposition_subset, longest_progress
from hltl.planner.automata.raw import SINK

if TYPE_CHECKING:
    from hltl.planner.automata.dfa import DFA

__all__ = ["LetterDFA", "restrict"]


@dataclass(frozen=True, eq=False)
class LetterDFA:
    """A complete minimal DFA whose alphabet is an explicit list of letters.

    Attributes
    ----------
    letters : tuple of frozenset of str
        The letters as given to ``DFA.over_letters`` (projected on the atoms).
    num_states : int
        States ``0 .. num_states-1``, the rejecting sink included when present.
    initial : int
        Always 0 (it is the sink when no word over these letters is accepted).
    accepting : frozenset of int
    sink : int or None
        The rejecting sink (the one state that cannot reach acceptance), the
        last id; None when every state can still reach acceptance.
    delta : tuple of tuple of int
        ``delta[state][letter_index]`` -> state; complete.
    """

    letters: tuple[frozenset[str], ...]
    num_states: int
    initial: int
    accepting: frozenset[int]
    sink: int | None
    delta: tuple[tuple[int, ...], ...]
    columns: tuple[int, ...] = field(repr=False)  # letter index -> index of its distinct letter
    table: tuple[tuple[int, ...], ...] = field(repr=False)  # state x distinct letter -> state

    def step(self, state: int, letter_index: int) -> int:
        return self.delta[state][letter_index]

    def accepts(self, indices: Sequence[int]) -> bool:
        """Whether the word of letter indices is accepted."""
        state = self.initial
        for i in indices:
            state = self.delta[state][i]
        return state in self.accepting

    @cached_property
    def decomposition(self) -> frozenset[int]:
        """The decomposition set (Schillinger et al. 2018), computed exactly.

        ``q`` belongs when for every word ``u`` from the initial state to ``q``
        and every word ``v`` from ``q`` to acceptance, ``v.u`` is accepted.
        Initial and accepting states always belong; the sink never does.
        Computed for every state at once by one fixpoint over the pairs of the
        DFA's product with itself (``pairsets``).
        """
        return decomposition_set(self)

    def decomposition_within(self, check, seconds: float | None = None) -> tuple[frozenset[int], bool]:
        """:attr:`decomposition` under ``check()`` (which may raise to stop), and whether it is exact.

        With ``seconds``, the states confirmed by then are returned, a subset
        (initial and accepting states always belong); only an exact set is kept.
        """
        if "decomposition" in self.__dict__:
            return self.__dict__["decomposition"], True
        import time

        deadline = None if seconds is None else time.perf_counter() + seconds
        found, exact = decomposition_subset(self, check, deadline)
        if exact:
            self.__dict__["decomposition"] = found
        return found, exact

    @cached_property
    def progress(self) -> tuple[int, ...]:
        """Task progress per state: the longest distance from the initial state.

        Distance is counted in transitions between strongly connected
        components: the length of the longest path from the initial state's
        component to the state's component in the condensation DAG (self-loops
        and cycles add nothing).  For automata whose only cycles are self-loops
        (task automata usually are) this is exactly the paper's measure, the
        longest simple path from the initial state (heuristic "Guidance by
        Automaton States"); unlike the longest simple path in general it is
        polynomial and never decreases along a transition.  The sink gets 0.
        """
        return longest_progress(self)


def restrict(dfa: "DFA", letters: tuple[frozenset[str], ...]) -> LetterDFA:
    """``dfa`` over exactly ``letters`` (already projected on its atoms), minimised."""
    distinct: dict[frozenset[str], int] = {}
    columns = tuple(distinct.setdefault(letter, len(distinct)) for letter in letters)
    alphabet = list(distinct)
    rows, accepting = _explore(dfa, alphabet)
    cls, count, sink_class = _minimal_classes(rows, accepting)
    # number the classes breadth-first from the initial one; the sink last
    number: dict[int, int] = {}
    queue = deque([cls[0]])
    rep: dict[int, int] = {}
    for q, c in enumerate(cls):
        rep.setdefault(c, q)
    order: list[int] = []
    while queue:
        c = queue.popleft()
        if c in number or (c == sink_class and c != cls[0]):
            continue
        number[c] = len(order)
        order.append(c)
        queue.extend(cls[s] for s in rows[rep[c]])
    if sink_class is not None and sink_class not in number:
        number[sink_class] = len(order)
        order.append(sink_class)
    table = tuple(tuple(number[cls[s]] for s in rows[rep[c]]) for c in order)
    delta = tuple(tuple(row[i] for i in columns) for row in table)
    return LetterDFA(
        letters=letters, num_states=len(order), initial=0,
        accepting=frozenset(number[c] for c in order if accepting[rep[c]]),
        sink=None if sink_class is None else number[sink_class],
        delta=delta, columns=columns, table=table,
    )


def _explore(dfa: "DFA", alphabet: list[frozenset[str]]) -> tuple[list[list[int]], list[bool]]:
    """Rows over ``alphabet`` for the states reachable from the initial one (index 0)."""
    index = {dfa.initial: 0}
    order = [dfa.initial]
    rows: list[list[int]] = []
    while len(rows) < len(order):
        q = order[len(rows)]
        row = []
        for letter in alphabet:
            s = dfa.step(q, letter)
            if s not in index:
                index[s] = len(order)
                order.append(s)
            row.append(index[s])
        rows.append(row)
    return rows, [q in dfa.accepting for q in order]


def _minimal_classes(rows: list[list[int]], accepting: list[bool]) -> tuple[list[int], int, int | None]:
    """Moore refinement; dead states (no way to acceptance) form one class, returned third."""
    n = len(rows)
    preds: list[list[int]] = [[] for _ in range(n)]
    for q, row in enumerate(rows):
        for s in set(row):
            preds[s].append(q)
    live = list(accepting)
    queue = deque(q for q in range(n) if live[q])
    while queue:
        for p in preds[queue.popleft()]:
            if not live[p]:
                live[p] = True
                queue.append(p)
    cls = [1 if accepting[q] else (0 if live[q] else 2) for q in range(n)]
    count = len(set(cls))
    while True:
        keys: dict[tuple, int] = {}
        new = [keys.setdefault((cls[q], tuple(cls[s] for s in rows[q])) if live[q] else (SINK,), len(keys))
               for q in range(n)]
        if len(keys) == count:
            break
        cls, count = new, len(keys)
    dead = [cls[q] for q in range(n) if not live[q]]
    return cls, count, (dead[0] if dead else None)

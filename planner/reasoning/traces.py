"""Traces accepted by every automaton of a product, found on the fly.

The product of minimal DFAs is never built: its states (one state per part) are made as a
search reaches them, and a state where some part can no longer accept is dropped.  A part
may be negated (its complement: the sink accepts, and states from which every continuation
is accepted are dead), so "A and not B" needs no new automaton.  Two searches:

* :func:`shortest_trace` — breadth first, letters in :func:`~alphabet.letter_key` order, so
  the first trace found is the shortest and, among those, the least letter by letter;
* :func:`any_trace` — greedy best first on the summed distances of the parts to acceptance:
  any accepted trace, found fast when the parts are many (a flat spec's conjuncts).

Both return None when no non-empty trace exists (they searched everything), and raise
``Stopped`` at the budget's limits.
"""

from __future__ import annotations

import heapq
import itertools
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget
from hltl.planner.automata import DFA, SINK
from hltl.planner.reasoning.alphabet import FIXED_SINK, Letter, Trace, cheapest_letters, own_letters
from hltl.planner.reasoning.checking import PHASE, automaton

__all__ = ["Part", "shortest_trace", "any_trace", "satisfiable", "distances_to_acceptance"]

INF = float("inf")


@dataclass(frozen=True)
class Part:
    """One automaton of a product: its language, or with ``negated`` its complement."""

    dfa: DFA
    negated: bool = False


class _View:
    """A part as tables: states 0..n-1 (the sink included), acceptance, and (found when first
    asked) each state's distance to it."""

    def __init__(self, accepting: list[bool], succ: Callable[[], Sequence[Sequence[int]]], negated: bool):
        self.accepting = [acc != negated for acc in accepting]
        self._succ, self._dist = succ, None

    @property
    def dist(self) -> list[float]:
        if self._dist is None:
            self._dist = distances_to_acceptance(self.accepting, self._succ())
        return self._dist

    def live(self, q: int) -> bool:
        """Whether some continuation from ``q`` is accepted."""
        return self.dist[q] < INF


class _Symbolic(_View):
    """A part over all letters: successors read off its decision diagrams.

    Its DFA is trimmed, so unless negated every state but the sink is live, and the
    distances (a pass over every diagram: a minute on a 100,000-state automaton) are found
    only for the greedy search's guide or a negated part."""

    def __init__(self, part: Part):
        dfa = part.dfa
        self.sink = n = dfa.num_states
        self.initial = n if dfa.initial == SINK else dfa.initial
        self.cursors = [dfa.diagram(q) for q in range(n)] + [FIXED_SINK]
        self.negated, self._diagrams, self._accepts_next = part.negated, dfa.diagrams, {}

        def succ():
            return [[n if s == SINK else s for s in dfa.targets(q)] for q in range(n)] + [[n]]
        super().__init__([q in dfa.accepting for q in range(n)] + [False], succ, part.negated)

    def state(self, value: int) -> int:
        return self.sink if value == SINK else value

    def live(self, q: int) -> bool:
        return q != self.sink if not self.negated else super().live(q)

    def may_accept_next(self, q: int) -> bool:
        """Whether some letter leads ``q`` to an accepting state: an accepting leaf below its
        diagram (remembered per node, so the states' shared sub-diagrams are read once)."""
        cursor = self.cursors[q]
        return self.accepting[self.sink] if cursor == FIXED_SINK else self._accepting_below(cursor)

    def _accepting_below(self, node: int) -> bool:
        found = self._accepts_next.get(node)
        if found is None:
            diagrams = self._diagrams
            if diagrams.is_leaf(node):
                found = self.accepting[self.state(diagrams.value(node))]
            else:
                found = self._accepting_below(diagrams.low(node)) or self._accepting_below(diagrams.high(node))
            self._accepts_next[node] = found
        return found


class _Explicit(_View):
    """A part over a given list of letters: one table lookup per letter."""

    def __init__(self, part: Part, letters: tuple[Letter, ...]):
        ldfa = part.dfa.over_letters(letters)
        self.initial, self.delta = ldfa.initial, ldfa.delta
        super().__init__([q in ldfa.accepting for q in range(ldfa.num_states)], lambda: ldfa.delta, part.negated)

    def may_accept_next(self, q: int) -> bool:
        return any(self.accepting[s] for s in self.delta[q])


def distances_to_acceptance(accepting: list[bool], succ: list[Sequence[int]]) -> list[float]:
    """Fewest letters from each state to an accepting one (INF: never)."""
    preds: list[list[int]] = [[] for _ in accepting]
    for q, targets in enumerate(succ):
        for s in set(targets):
            preds[s].append(q)
    dist = [0 if acc else INF for acc in accepting]
    queue = deque(q for q, acc in enumerate(accepting) if acc)
    while queue:
        s = queue.popleft()
        for q in preds[s]:
            if dist[q] == INF:
                dist[q] = dist[s] + 1
                queue.append(q)
    return dist


class _Space:
    """The product of the parts, explored on demand; each state's moves are cached."""

    def __init__(self, parts: Sequence[Part], letters: tuple[Letter, ...] | None):
        self.letters = letters
        self.views = [(_Symbolic(p) if letters is None else _Explicit(p, letters)) for p in parts]
        self.initial = tuple(v.initial for v in self.views)
        self._moves: dict[tuple, tuple] = {}
        self._memo: dict = {}
        managers = {p.dfa.diagrams for p in parts}
        if letters is None and len(managers) > 1:
            raise ValueError("the automata of a product must share one diagram manager")
        self._diagrams = next(iter(managers), None)

    def accepting(self, states: tuple) -> bool:
        return all(v.accepting[q] for v, q in zip(self.views, states))

    def distance(self, states: tuple) -> float:
        """Summed distances of the parts to acceptance (a guide, not a bound)."""
        return sum(v.dist[q] for v, q in zip(self.views, states))

    def moves(self, states: tuple) -> tuple[tuple[Letter, tuple], ...]:
        """(cheapest letter, successor) for each live successor, cheapest letter first."""
        found = self._moves.get(states)
        if found is None:
            found = self._moves[states] = tuple(
                (letter, nxt) for letter, nxt in (self._symbolic(states) if self.letters is None
                                                   else self._explicit(states))
                if all(v.live(q) for v, q in zip(self.views, nxt)))
        return found

    def may_accept_next(self, states: tuple) -> bool:
        """False only if no letter leads to an accepting state: some part has no accepting
        successor (exact for one part)."""
        return all(v.may_accept_next(q) for v, q in zip(self.views, states))

    def _symbolic(self, states: tuple):
        cursors = tuple(v.cursors[q] for v, q in zip(self.views, states))
        reached = cheapest_letters(self._diagrams, cursors, self._memo)
        for values, (_, names) in sorted(reached.items(), key=lambda item: item[1]):
            yield frozenset(names), tuple(v.state(x) for v, x in zip(self.views, values))

    def _explicit(self, states: tuple):
        seen: set[tuple] = set()
        for i, letter in enumerate(self.letters):
            nxt = tuple(v.delta[q][i] for v, q in zip(self.views, states))
            if nxt not in seen:
                seen.add(nxt)
                yield letter, nxt


@dataclass(frozen=True)
class _Node:
    states: tuple
    letter: Letter | None
    parent: "_Node | None"

    def trace(self) -> Trace:
        letters, node = [], self
        while node.parent is not None:
            letters.append(node.letter)
            node = node.parent
        return tuple(reversed(letters))


def shortest_trace(parts: Sequence[Part], letters: tuple[Letter, ...] | None, budget: Budget,
                   longest: int | None = None) -> Trace | None:
    """The shortest non-empty trace all ``parts`` accept, least letter by letter among those.

    ``letters`` None: any set of the parts' atoms; else exactly these, in ``letter_key``
    order.  Breadth first with each layer in the order of its traces, so the first accepting
    state met ends the least trace; the initial state is not one (traces are non-empty).
    ``longest``: None as well when there is none of at most that length (a caller that has
    a witness of that length already need not search the whole product for a shorter one).

    >>> from hltl.grammar.parser import parse_formula
    >>> from hltl.planner.automata import ltlf_to_dfa
    >>> from hltl.planner.reasoning.checking import PHASE, automaton
    >>> a, b = ltlf_to_dfa(parse_formula("X a")), ltlf_to_dfa(parse_formula("G !b"))
    >>> [sorted(x) for x in shortest_trace([Part(a), Part(b)], None, Budget())]
    [[], ['a']]
    >>> shortest_trace([Part(a), Part(a, negated=True)], None, Budget()) is None
    True
    >>> shortest_trace([Part(a), Part(b)], None, Budget(), longest=1) is None
    True
    """
    space = _Space(parts, letters)
    layer, seen, length = [_Node(space.initial, None, None)], set(), 0
    while layer and (longest is None or length < longest):
        length += 1  # of the traces of the next layer
        found = _first_accepted_child(space, layer, budget)
        if found is not None:
            return found.trace()
        # no node of this layer has an accepting child (found above): go one letter deeper
        layer = [child for node in layer for child in _unseen_children(space, node, seen, budget)]
    return None


def any_trace(parts: Sequence[Part], letters: tuple[Letter, ...] | None, budget: Budget) -> Trace | None:
    """Some non-empty trace all ``parts`` accept (greedy: states nearest acceptance first).

    Over all letters (``letters`` None) the parts' own cheapest letters are tried first: a
    product of many parts has thousands of successors per state over all letters, and a
    trace over a few letters is as good a proof that one exists.  Only when those letters
    give none is the search run again over all letters, to the end.
    """
    if letters is None and len(parts) > 1:
        found = _greedy(parts, own_letters(p.dfa for p in parts), budget)
        if found is not None:
            return found
    return _greedy(parts, letters, budget)


def _greedy(parts: Sequence[Part], letters: tuple[Letter, ...] | None, budget: Budget) -> Trace | None:
    space = _Space(parts, letters)
    order = itertools.count()
    heap = [(0.0, next(order), _Node(space.initial, None, None))]
    seen: set[tuple] = set()
    while heap:
        node = heapq.heappop(heap)[2]
        for child in _unseen_children(space, node, seen, budget):
            if space.accepting(child.states):
                return child.trace()
            heapq.heappush(heap, (space.distance(child.states), next(order), child))
    return None


def _first_accepted_child(space: _Space, layer: list[_Node], budget: Budget) -> _Node | None:
    """The least accepting child of the first node of ``layer`` that has one: the end of the
    least trace one letter longer.  Only the nodes that may reach acceptance in one letter are
    expanded, so a layer of thousands of states whose last letter is near costs a look at each
    node's leaves, not all their moves.  (An accepting state is never met before the search
    ends, so whether it was seen does not matter.)"""
    for node in layer:
        budget.check(PHASE)
        if space.may_accept_next(node.states):
            for letter, states in space.moves(node.states):
                if space.accepting(states):
                    return _Node(states, letter, node)
    return None


def _unseen_children(space: _Space, node: _Node, seen: set, budget: Budget):
    """The successors of ``node`` not met before (now marked met), counted against the budget."""
    for letter, states in space.moves(node.states):
        if states not in seen:
            seen.add(states)
            budget.charge(len(seen), PHASE)
            yield _Node(states, letter, node)


def satisfiable(formula: f.Formula, letters: tuple[Letter, ...] | None, budget: Budget) -> bool:
    """Whether a non-empty trace over ``letters`` satisfies ``formula``.

    Its top-level conjuncts are compiled apart and searched as a product: deciding this for
    a flat spec needs no automaton of the whole formula, only a trace.
    """
    parts = [Part(automaton(c, budget)) for c in f.conjuncts(formula)]
    return any_trace(parts, letters, budget) is not None

"""Letters of example traces: their order, the cheapest letter per successor, a world's letters.

Answers must be stable, so letters are ordered: fewer propositions first, then
alphabetically (``{a} < {b} < {a, b} < {a, c}``).  Without a world, a letter is any set of
the formula's propositions; the cheapest letter leading a product of automata to each
successor is read off their decision diagrams without enumerating ``2^|AP|`` letters.  With a
world, letters are the label sets one robot's step can produce (``hltl.planner.transition``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace

from hltl.planner.automata import DFA, Manager
from hltl.planner.transition import world_letters
from hltl.planner.world import RobotGroup, World

__all__ = ["Letter", "Trace", "letter_key", "trace_key", "cheapest_letters", "own_letters",
           "team_letters", "physical_letters", "sorted_letters", "FIXED_SINK"]

Letter = frozenset[str]
Trace = tuple[Letter, ...]
Key = tuple[int, tuple[str, ...]]
FIXED_SINK = -1  # a cursor for an automaton already in its sink (no diagram to read)


def letter_key(letter: Iterable[str]) -> Key:
    """Sort key of a letter: fewer propositions first, then alphabetical.

    >>> [sorted(x) for x in sorted([{"b"}, {"a", "c"}, set(), {"a", "b"}], key=letter_key)]
    [[], ['b'], ['a', 'b'], ['a', 'c']]
    """
    names = tuple(sorted(letter))
    return len(names), names


def trace_key(trace: Sequence[Iterable[str]]) -> tuple:
    """Sort key of a trace: shorter first, then letter by letter."""
    return len(trace), tuple(letter_key(letter) for letter in trace)


def sorted_letters(letters: Iterable[Letter]) -> tuple[Letter, ...]:
    return tuple(sorted(set(letters), key=letter_key))


def cheapest_letters(diagrams: Manager, cursors: tuple[int, ...], memo: dict) -> dict[tuple, Key]:
    """For diagrams read side by side, each reachable tuple of terminal values with the key
    of the cheapest letter reaching it.

    ``cursors`` are nodes of ``diagrams`` (``FIXED_SINK`` for an automaton in its sink, which
    stays there).  Atoms a path does not test are false in its letter.  Diagrams test atoms
    in name order, so a letter's names come out sorted and the cheapest letter of a branch is
    the cheapest of its sub-branch with the tested atom put in front.  ``memo`` may be shared
    by all calls of one search.
    """
    found = memo.get(cursors)
    if found is not None:
        return found
    atom = diagrams.atom
    top = min((atom(c) for c in cursors if c != FIXED_SINK and not diagrams.is_leaf(c)), default=None)
    if top is None:
        found = {tuple(FIXED_SINK if c == FIXED_SINK else diagrams.value(c) for c in cursors): (0, ())}
    else:
        low = tuple(_branch(diagrams, c, top, diagrams.low) for c in cursors)
        high = tuple(_branch(diagrams, c, top, diagrams.high) for c in cursors)
        found = dict(cheapest_letters(diagrams, low, memo))
        for values, (count, names) in cheapest_letters(diagrams, high, memo).items():
            key = (count + 1, (top,) + names)
            if values not in found or key < found[values]:
                found[values] = key
    memo[cursors] = found
    return found


def own_letters(dfas: Iterable[DFA]) -> tuple[Letter, ...]:
    """The empty letter and, for each state of each automaton alone, its cheapest letter to
    each successor: few letters that still make every single move of every automaton."""
    found: set[Letter] = {frozenset()}
    memos: dict[Manager, dict] = {}  # a memo per manager: nodes of two managers never mix
    for dfa in dfas:
        memo = memos.setdefault(dfa.diagrams, {})
        for q in range(dfa.num_states):
            reached = cheapest_letters(dfa.diagrams, (dfa.diagram(q),), memo)
            found.update(frozenset(names) for _, names in reached.values())
    return sorted_letters(found)


def _branch(diagrams: Manager, cursor: int, atom: str, side) -> int:
    if cursor == FIXED_SINK or diagrams.is_leaf(cursor) or diagrams.atom(cursor) != atom:
        return cursor
    return side(cursor)


def team_letters(world: World) -> tuple[Letter, ...]:
    """What one robot of the world's groups can carry after one step (the empty set is not)."""
    return sorted_letters(s for s in world_letters(world).sets if s)


def physical_letters(world: World) -> tuple[Letter, ...]:
    """What one robot could carry after one step if some group had every action."""
    everything = frozenset(world.actions.actions | {world.actions.default})
    return team_letters(replace(world, groups=(RobotGroup("any", everything),)))

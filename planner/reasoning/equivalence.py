"""Equivalence of two operands, decided exactly, with the shortest trace that tells them apart.

An operand is a formula (read on the whole trace) or a spec (read as ``hltl eval`` reads it,
Alg. 1), as ``meaning`` says: ``A`` and ``B`` are equivalent when they agree on every
non-empty trace (over all letters, or the world's).  Decided on their minimal DFAs (a
spec's is its hierarchy's cascade): the product with one part negated has an
accepted trace exactly when one formula accepts what the other rejects, so the shortest of
the traces of ``A and not B`` and ``not A and B`` is the shortest witness, and the formula
that accepts it is named (once the first is found, the second product is searched no deeper
than its length: an exhaustive search of a big product that holds no shorter one is spared).  Two conjunctions of the same conjuncts (in any order, repeated or
not) are equivalent without any automaton: that decides flat specs whose automata are out
of reach.  When the automata are out of reach otherwise, a witness is still searched over
the conjuncts' small automata (``A`` and the negation of one conjunct of ``B``, and the other
way round), greedily: it proves the difference, but is not claimed shortest.  Every
witness is evaluated on both operands by ``grammar.semantics`` before it is returned.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.planner.reasoning.alphabet import Trace, team_letters, trace_key
from hltl.grammar.spec import Spec
from hltl.planner.reasoning.checking import automaton, default_budget, limit_met
from hltl.planner.reasoning.meaning import Meaning, WholeTrace, meaning_of
from hltl.planner.reasoning.traces import Part, any_trace, shortest_trace
from hltl.planner.world import World

__all__ = ["Equivalence", "equivalence", "against_flattening", "FLAT_LABELS", "flat_words"]


@dataclass(frozen=True)
class Equivalence:
    """The verdict: ``equivalent`` True/False, or None when undecided (``limit`` says why).

    When they differ, ``witness`` is the shortest distinguishing trace and ``satisfied_by``
    "first" or "second" the operand that accepts it (checked by the semantics).
    """

    equivalent: bool | None
    witness: Trace | None = None
    satisfied_by: str | None = None
    limit: str | None = None
    shortest: bool = True
    seconds: float = field(default=0.0, compare=False)


Operand = Meaning | f.Formula | Spec


def equivalence(first: Operand, second: Operand, *, world: World | None = None,
                budget: Budget | None = None) -> Equivalence:
    """Whether ``first`` and ``second`` agree on every non-empty trace, with a witness if not.

    A formula is read on the whole trace, a spec as a hierarchy (``meaning.meaning_of``).

    >>> from hltl.grammar.parser import parse_formula
    >>> found = equivalence(parse_formula("F (a & F b)"), parse_formula("F a & F b"))
    >>> found.equivalent, [sorted(x) for x in found.witness], found.satisfied_by
    (False, [['b'], ['a']], 'second')
    >>> equivalence(parse_formula("G a & F b"), parse_formula("F b & G a & G a")).equivalent
    True
    """
    started = time.perf_counter()
    first, second = meaning_of(first), meaning_of(second)
    formulas = isinstance(first, WholeTrace) and isinstance(second, WholeTrace)
    if formulas and _same_conjuncts(first.formula, second.formula):
        return Equivalence(True, seconds=time.perf_counter() - started)
    budget = budget or default_budget()
    letters = None if world is None else team_letters(world)
    try:
        a, b = first.dfa(budget), second.dfa(budget)
        only_first = shortest_trace([Part(a), Part(b, negated=True)], letters, budget)
        # no longer than the first's: the shorter of the two is the witness
        only_second = shortest_trace([Part(a, negated=True), Part(b)], letters, budget,
                                     longest=None if only_first is None else len(only_first))
    except Stopped as stop:
        limit = limit_met(stop, budget)
        found = _greedy_witness(first.formula, second.formula, letters, budget.again()) if formulas else None
        if found is None:
            return Equivalence(None, limit=limit, seconds=time.perf_counter() - started)
        return _checked(first, second, Equivalence(False, *found, shortest=False,
                                                   seconds=time.perf_counter() - started))
    found = [(t, side) for t, side in ((only_first, "first"), (only_second, "second")) if t is not None]
    if not found:
        return Equivalence(True, seconds=time.perf_counter() - started)
    witness, side = min(found, key=lambda pair: trace_key(pair[0]))
    return _checked(first, second, Equivalence(False, witness, side, seconds=time.perf_counter() - started))


def _checked(first: Meaning, second: Meaning, found: Equivalence) -> Equivalence:
    """``found``, once the semantics agree that its witness satisfies exactly the side it names."""
    verdicts = (first.satisfied(found.witness), second.satisfied(found.witness))
    if verdicts != ((True, False) if found.satisfied_by == "first" else (False, True)):
        raise AssertionError(f"the automata and the semantics disagree on {found.witness!r}: "
                             f"first {verdicts[0]}, second {verdicts[1]}")
    return found


def _same_conjuncts(first: f.Formula, second: f.Formula) -> bool:
    return frozenset(f.conjuncts(first)) == frozenset(f.conjuncts(second))


def _greedy_witness(first: f.Formula, second: f.Formula, letters, budget: Budget):
    """(trace, side) satisfying one formula and falsifying a conjunct of the other, or None."""
    try:
        for this, other, side in ((first, second, "first"), (second, first, "second")):
            mine = f.conjuncts(this)
            parts = [Part(automaton(c, budget)) for c in mine]
            for conjunct in (c for c in f.conjuncts(other) if c not in mine):  # those cannot fail
                trace = any_trace(parts + [Part(automaton(conjunct, budget), negated=True)], letters, budget)
                if trace is not None:
                    return trace, side
    except Stopped as stop:
        limit_met(stop, budget)  # raised again when cancelled
    return None


# --- the verdict in words: one wording for the CLI, the editor's comparisons and their panels ---


def reading_words(first: tuple[str, Operand], second: tuple[str, Operand], world_name: str | None = None) -> str:
    """How each operand is read (``meaning.RULE``), as every comparison's header says it; under a
    world, that traces are its letters in any order (the lint follows its moves, equivalence not)."""
    (label_a, a), (label_b, b) = first, second
    said = f"reading {label_a} as {meaning_of(a).reading}; {label_b} as {meaning_of(b).reading}"
    if world_name is None:
        return said
    return (f"{said}; over the letters of world '{world_name}' (one robot's step each), in any order, "
            "not only the orders its moves allow")


def verdict_words(found: Equivalence, first: str, second: str, world_name: str | None = None) -> str:
    """The verdict in one line: equivalent, or which operand the witness satisfies."""
    traces = "non-empty trace" if world_name is None else f"non-empty trace of world '{world_name}'"
    if found.equivalent is None:
        return f"undecided: the limits were met first ({found.limit})"
    if found.equivalent:
        return f"equivalent: every {traces} satisfies both or neither"
    accepted, rejected = (first, second) if found.satisfied_by == "first" else (second, first)
    which = "this trace" if found.shortest else "this trace (found greedily, maybe not the shortest)"
    return f"not equivalent: {which} satisfies {accepted} but not {rejected}"


# --- a spec against its flat formula: hltl compare and the editor's flat comparison panel ---

FLAT_LABELS = ("the spec", "its flat formula")


def against_flattening(spec: Spec, *, world: World | None = None, budget: Budget | None = None) -> Equivalence:
    """Whether ``spec`` (Alg. 1) means what its flattening means on whole traces: the verdict
    ``hltl compare`` and the editor's flat comparison print beside the figures (first: the spec)."""
    from hltl.grammar.flatten import flatten

    return equivalence(spec, WholeTrace(flatten(spec).formula), world=world, budget=budget)


def flat_words(spec: Spec, found: Equivalence, world_name: str | None = None) -> tuple[str, str]:
    """(how each side is read, the verdict): ``hltl equiv``'s words with :data:`FLAT_LABELS`."""
    from hltl.grammar.flatten import flatten

    first, second = FLAT_LABELS
    reading = reading_words((first, spec), (second, flatten(spec).formula))
    return reading, verdict_words(found, first, second, world_name)

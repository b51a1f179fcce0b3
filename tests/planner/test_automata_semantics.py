"""The DFA accepts a word exactly when the trace semantics says the formula holds."""

from __future__ import annotations

import itertools

from hypothesis import given
from hypothesis import strategies as st

from hltl.grammar import semantics
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import SINK, ltlf_to_dfa
from tests.planner.formulas import ATOMS, formulas, traces

LETTERS = [frozenset(c) for n in range(3) for c in itertools.combinations(ATOMS[:2], n)]


@given(formulas(), st.lists(traces(), min_size=1, max_size=8))
def test_dfa_agrees_with_semantics(formula, words):
    dfa = ltlf_to_dfa(formula)
    for word in words + [[]]:
        assert dfa.accepts(word) == semantics.holds(formula, word), (formula, word)


@given(formulas(atoms=ATOMS[:2], max_leaves=8))
def test_all_short_words_over_two_atoms(formula):
    dfa = ltlf_to_dfa(formula)
    for length in range(4):
        for word in itertools.product(LETTERS, repeat=length):
            assert dfa.accepts(word) == semantics.holds(formula, list(word)), (formula, word)


@given(formulas())
def test_symbolic_and_explicit_minimal_sizes_agree(formula):
    """Over all of 2^AP, the letter DFA is the symbolic one plus (maybe) the sink."""
    dfa = ltlf_to_dfa(formula)
    letters = [frozenset(c) for n in range(len(dfa.atoms) + 1)
               for c in itertools.combinations(dfa.atoms, n)]
    ldfa = dfa.over_letters(letters)
    states, sink = dfa.complete()
    assert ldfa.num_states == max(states, 1)
    assert (ldfa.sink is None) == (sink is None and dfa.initial != SINK)


@given(formulas())
def test_trimmed_every_state_reachable_and_live(formula):
    dfa = ltlf_to_dfa(formula)
    reach, frontier = {dfa.initial}, [dfa.initial]
    while frontier and dfa.initial != SINK:
        q = frontier.pop()
        for s in dfa.targets(q):
            if s != SINK and s not in reach:
                reach.add(s)
                frontier.append(s)
    assert dfa.num_states == 0 or reach == set(range(dfa.num_states))
    assert all(any(s != SINK for s in dfa.targets(q)) or q in dfa.accepting
               for q in range(dfa.num_states))


def test_empty_language_and_universal():
    empty = ltlf_to_dfa(parse_formula("a & !a"))
    assert empty.num_states == 0 and empty.initial == SINK and not empty.accepts([])
    universal = ltlf_to_dfa(parse_formula("a | !a"))
    assert universal.num_states == 1 and universal.accepts([]) and universal.accepts([{"a"}])


def test_last_and_weak_next_on_short_words():
    last = ltlf_to_dfa(parse_formula("last"))
    assert [last.accepts([set()] * n) for n in range(3)] == [False, True, False]
    not_last = ltlf_to_dfa(parse_formula("!last"))
    assert [not_last.accepts([set()] * n) for n in range(3)] == [True, False, True]
    weak = ltlf_to_dfa(parse_formula("N a"))
    assert weak.accepts([]) and weak.accepts([set()]) and not weak.accepts([set(), set()])

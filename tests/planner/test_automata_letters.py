"""Letter DFAs: restriction to a world's letters, decomposition sets, task progress."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from hltl.grammar.parser import parse_formula
from hltl.planner.automata import ltlf_to_dfa
from tests.planner.formulas import formulas

NONE, A, B, AB = frozenset(), frozenset("a"), frozenset("b"), frozenset("ab")
ALL = [NONE, A, B, AB]


def letter_dfa(text: str, letters=ALL):
    return ltlf_to_dfa(parse_formula(text)).over_letters(letters)


def state_after(ldfa, letters, word) -> int:
    state = ldfa.initial
    for letter in word:
        state = ldfa.delta[state][letters.index(letter)]
    return state


def test_paper_example_both_orders_belong():
    ldfa = letter_dfa("F a & F b")
    after_a, after_b = state_after(ldfa, ALL, [A]), state_after(ldfa, ALL, [B])
    assert ldfa.decomposition == {ldfa.initial, after_a, after_b, *ldfa.accepting}
    assert ldfa.sink is None


def test_paper_example_sequence_only_ends_belong():
    ldfa = letter_dfa("F (a & F b)")
    assert ldfa.decomposition == {ldfa.initial, *ldfa.accepting}
    assert len(ldfa.decomposition) < ldfa.num_states


def test_sink_numbered_last_and_initial_zero():
    ldfa = letter_dfa("F a & G !b")
    assert ldfa.initial == 0 and ldfa.sink == ldfa.num_states - 1
    assert ldfa.sink not in ldfa.decomposition
    assert all(ldfa.delta[ldfa.sink][i] == ldfa.sink for i in range(len(ALL)))


def test_restriction_minimises_over_the_given_letters():
    # Over letters that never show b together with a, "F (a & b)" cannot be satisfied.
    ldfa = letter_dfa("F (a & b) | G !c", [NONE, A, B])
    assert ldfa.num_states == 1 and ldfa.accepting == {0}
    empty = letter_dfa("F (a & b)", [NONE, A, B])
    assert empty.num_states == 1 and empty.sink == 0 and not empty.accepting


def test_letters_with_foreign_names_are_projected_and_cached():
    dfa = ltlf_to_dfa(parse_formula("F a"))
    first = dfa.over_letters([frozenset({"a", "x"}), frozenset({"y"})])
    again = dfa.over_letters([frozenset({"a"}), frozenset()])
    assert first is again
    assert first.delta[0] == (1, 0) and first.accepting == {1}


def test_progress_is_longest_condensation_distance():
    ldfa = letter_dfa("F a & F b")
    after_a = state_after(ldfa, ALL, [A])
    (accepting,) = ldfa.accepting
    assert ldfa.progress[ldfa.initial] == 0 and ldfa.progress[after_a] == 1
    assert ldfa.progress[accepting] == 2  # the longest simple path, not the shortest (1)


@given(formulas(atoms=("a", "b")), st.lists(st.lists(st.sampled_from(ALL), max_size=6), max_size=6))
def test_letter_dfa_accepts_like_the_symbolic_one(formula, words):
    dfa = ltlf_to_dfa(formula)
    ldfa = dfa.over_letters(ALL)
    for word in words:
        assert ldfa.accepts([ALL.index(x) for x in word]) == dfa.accepts(word)
    assert all(ldfa.progress[s] >= ldfa.progress[q]
               for q in range(ldfa.num_states) if q != ldfa.sink
               for s in ldfa.delta[q] if s != ldfa.sink)

"""Finite-trace semantics and the paper's output words (Alg. 1)."""

from __future__ import annotations

import itertools

from hypothesis import given

from hltl.grammar import formula as f
from hltl.grammar import load_spec, parse_formula
from hltl.grammar.semantics import StateSpec, holds, output_word, output_words, satisfies
from tests.conftest import ROOT
from tests.grammar.strategies import formulas, traces


def reference(node: f.Formula, trace, i: int) -> bool:
    """The paper's inductive definition, written out directly (slow, obviously right)."""
    h = len(trace) - 1
    if i > h:  # only the empty trace starts past its end: read as 'the trace has ended'
        return _ended(node)
    match node:
        case f.TrueF():
            return True
        case f.FalseF():
            return False
        case f.Last():
            return i == h
        case f.Atom(name=name):
            return name in trace[i]
        case f.Not(operand=x):
            return not reference(x, trace, i)
        case f.And(operands=ops):
            return all(reference(x, trace, i) for x in ops)
        case f.Or(operands=ops):
            return any(reference(x, trace, i) for x in ops)
        case f.Implies(left=x, right=y):
            return not reference(x, trace, i) or reference(y, trace, i)
        case f.Equiv(left=x, right=y):
            return reference(x, trace, i) == reference(y, trace, i)
        case f.Next(operand=x):
            return i < h and reference(x, trace, i + 1)
        case f.WeakNext(operand=x):
            return i == h or reference(x, trace, i + 1)
        case f.Eventually(operand=x):
            return any(reference(x, trace, j) for j in range(i, h + 1))
        case f.Always(operand=x):
            return all(reference(x, trace, j) for j in range(i, h + 1))
        case f.Until(left=x, right=y):
            return any(reference(y, trace, j) and all(reference(x, trace, k) for k in range(i, j))
                       for j in range(i, h + 1))
        case f.Release(left=x, right=y):
            return not reference(f.Until(f.Not(x), f.Not(y)), trace, i)
        case f.WeakUntil(left=x, right=y):
            return reference(f.Until(x, y), trace, i) or reference(f.Always(x), trace, i)
    raise TypeError(node)


def _ended(node):
    match node:
        case f.TrueF() | f.WeakNext() | f.Always() | f.Release() | f.WeakUntil():
            return True
        case f.Not(operand=x):
            return not _ended(x)
        case f.And(operands=ops):
            return all(_ended(x) for x in ops)
        case f.Or(operands=ops):
            return any(_ended(x) for x in ops)
        case f.Implies(left=x, right=y):
            return not _ended(x) or _ended(y)
        case f.Equiv(left=x, right=y):
            return _ended(x) == _ended(y)
    return False


@given(formulas(), traces())
def test_evaluator_agrees_with_the_definition(node, trace):
    for i in range(max(len(trace), 1)):
        assert holds(node, trace, i) == reference(node, trace, i)


@given(formulas(), traces())
def test_dualities(node, trace):
    a = node
    assert holds(f.Always(a), trace) == (not holds(f.Eventually(f.Not(a)), trace))
    assert holds(f.WeakNext(a), trace) == (not holds(f.Next(f.Not(a)), trace))
    b = f.Atom("b")
    assert holds(f.Release(a, b), trace) == (not holds(f.Until(f.Not(a), f.Not(b)), trace))


def test_strong_and_weak_next_at_the_end():
    assert not holds(parse_formula("X true"), [set()])
    assert holds(parse_formula("N false"), [set()])
    assert holds(parse_formula("F last"), [set(), set()])
    assert not holds(parse_formula("a U b"), [{"a"}, {"a"}])
    assert holds(parse_formula("a W b"), [{"a"}, {"a"}])


def test_the_papers_figure_of_output_words():
    spec = load_spec((ROOT / "samples/specs/example1.hltl").read_text())
    observations = [set(), {"s_a"}, {"t_a"}, {"s_b"}, set(), {"t_b"}, set(), {"s_c"}, {"t_c"}, set()]
    sequence = [[StateSpec(frozenset(o), leaf) for leaf in spec.leaves] for o in observations]
    words = output_words({n: spec.formula(n) for n in spec.names},
                         {n: spec.children(n) for n in spec.names}, spec.root, sequence)
    satisfied_at = {name: [t for t, v in enumerate(word) if v] for name, word in words.items()}
    assert satisfied_at == {"phi2_1": [2], "phi2_2": [5], "phi2_3": [8], "phi1_1": [8]}


def test_output_words_restart_after_each_satisfaction():
    assert output_word(parse_formula("F a"), "x", [{"a"}, set(), {"a"}, set()]) == [True, False, True, False]
    assert output_word(parse_formula("F (a & X b)"), "x", [{"a"}, {"b"}, {"b"}]) == [False, True, False]


def test_the_expressiveness_counterexample():
    spec = load_spec((ROOT / "samples/specs/expressiveness.hltl").read_text())
    formulas_ = {n: spec.formula(n) for n in spec.names}
    children = {n: spec.children(n) for n in spec.names}
    two_robots = [[StateSpec(frozenset({"a"}), "phi2_1"), StateSpec(frozenset({"b"}), "phi2_2")]]
    assert satisfies(formulas_, children, spec.root, two_robots)
    # The flat conjunction of the two leaves holds on no trace (all traces up to length 4).
    flat = f.And((spec.formula("phi2_1"), spec.formula("phi2_2")))
    letters = [frozenset(s) for s in ((), ("a",), ("b",), ("a", "b"))]
    for n in range(1, 5):
        for trace in itertools.product(letters, repeat=n):
            assert not holds(flat, list(trace))

"""hltl equiv against MONA: on random formula pairs the verdicts agree, and the witness is the
shortest distinguishing word of MONA's automata and tells the formulas apart under the semantics.

Needs the ``mona`` binary, as test_automata_mona.py does (its marks are used here).  Pairs
are independent formulas, a formula and an equivalent rewriting of it, and a formula and a
small mutation of it, so both verdicts occur often (about half each).
"""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hltl.grammar import formula as f
from hltl.grammar.semantics import holds
from hltl.planner.reasoning import equivalence
from tests.planner.formulas import formulas
# the same marks: skipped without mona, a failure without it when HLTL_REQUIRE_MONA is set
from tests.planner.test_automata_mona import mona_dfa, pytestmark  # noqa: F401

ATOMS = ("a", "b", "c")
LETTERS = [frozenset(c) for n in range(len(ATOMS) + 1) for c in itertools.combinations(ATOMS, n)]


def rewrite(node: f.Formula) -> f.Formula:
    """An equivalent formula of another shape: derived operators spelled out, everywhere."""
    kids = tuple(rewrite(k) for k in node.children)
    node = f.rebuild(node, kids) if kids else node
    if isinstance(node, f.Eventually):
        return f.Until(f.TRUE, node.operand)
    if isinstance(node, f.Always):
        return f.Not(f.Until(f.TRUE, f.Not(node.operand)))
    if isinstance(node, f.WeakNext):
        return f.Not(f.Next(f.Not(node.operand)))
    if isinstance(node, f.WeakUntil):
        return f.Or((f.Until(node.left, node.right), f.Always(node.left)))
    if isinstance(node, f.Release):
        return f.Not(f.Until(f.Not(node.left), f.Not(node.right)))
    if isinstance(node, f.Implies):
        return f.Or((f.Not(node.left), node.right))
    if isinstance(node, f.And):
        return f.Not(f.Or(tuple(f.Not(op) for op in node.operands)))
    return node


MUTATIONS = (lambda x: f.Next(x), lambda x: f.Eventually(x), lambda x: f.Not(x),
             lambda x: f.And((x, f.Atom("a"))), lambda x: f.Or((x, f.Atom("c"))))


def mutate(node: f.Formula, which: int) -> f.Formula:
    """``node`` with one of its sub-formulas (the ``which``-th, cyclically) changed a little."""
    subs = list(f.subformulas(node))
    target = subs[which % len(subs)]
    change = MUTATIONS[which % len(MUTATIONS)]
    done: dict = {}
    for sub in subs:
        rebuilt = f.rebuild(sub, tuple(done[k] for k in sub.children)) if sub.children else sub
        done[sub] = change(rebuilt) if sub is target else rebuilt
    return done[node]


PAIRS = st.one_of(
    st.tuples(formulas(max_leaves=4), formulas(max_leaves=4)),
    formulas(max_leaves=5).map(lambda x: (x, rewrite(x))),
    st.tuples(formulas(max_leaves=5), st.integers(0, 50)).map(lambda p: (p[0], mutate(p[0], p[1]))),
)


def mona_shortest_difference(first: f.Formula, second: f.Formula) -> int | None:
    """Length of the shortest non-empty word MONA's DFAs of the two disagree on (None: none)."""
    a, b = mona_dfa(first), mona_dfa(second)
    start = (a.initial, b.initial)
    layer, seen, length = [start], set(), 0
    while layer:
        length += 1
        following = []
        for x, y in layer:
            for letter in LETTERS:
                pair = (a.step(x, letter), b.step(y, letter))
                if (pair[0] in a.accepting) != (pair[1] in b.accepting):
                    return length
                if pair not in seen:
                    seen.add(pair)
                    following.append(pair)
        layer = following
    return None


@pytest.mark.slow  # two MONA processes per example: minutes
@given(PAIRS)
def test_equivalence_agrees_with_mona_and_its_witness_is_the_shortest(pair):
    first, second = pair
    found = equivalence(first, second)
    expected = mona_shortest_difference(first, second)
    assert found.equivalent is (expected is None), (first, second)
    if expected is not None:
        witness = found.witness
        assert len(witness) == expected
        assert holds(first, witness) != holds(second, witness)
        assert holds(first if found.satisfied_by == "first" else second, witness)
        assert all(letter <= f.atoms(first) | f.atoms(second) for letter in witness)


def test_rewritten_formulas_are_equivalent_and_mutations_are_caught():
    x = f.Until(f.Atom("a"), f.Always(f.Atom("b")))
    assert equivalence(x, rewrite(x)).equivalent
    changed = equivalence(x, mutate(x, 1))
    assert changed.equivalent is False and holds(x, changed.witness) != holds(mutate(x, 1), changed.witness)

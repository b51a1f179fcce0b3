"""What a parent still reads of its children (``relevance``), and the cascade built on it.

The cascade forgets a child its parent no longer reads and builds a child read only until
it first completes as a machine that completes once; both must leave the hierarchy's
language as ``hltl eval`` computes it (``spec_satisfied``, Alg. 1).  Random hierarchies of
random formulas (parents over their children's names with every operator, so sequencing,
restarts and children never tested all occur) are checked against that oracle.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget
from hltl.grammar.parser import parse_formula
from hltl.grammar.spec import Definition, Spec
from hltl.planner.automata import ltlf_to_dfa
from hltl.planner.automata.relevance import relevance
from hltl.planner.reasoning.meaning import Hierarchy, spec_satisfied
from tests.planner.formulas import formulas, task_conjunctions

ATOMS = ("a", "b", "c")


def _relevance(text: str, kids, restarts: bool):
    return relevance(ltlf_to_dfa(parse_formula(text)), kids, restarts)


def test_a_conjunction_of_eventualities_reads_each_child_once_unless_it_restarts():
    assert _relevance("F x & F y", ("x", "y"), restarts=False).once == {"x", "y"}
    assert _relevance("F x & F y", ("x", "y"), restarts=True).once == frozenset()


def test_a_sequence_reads_its_first_child_once_and_its_second_until_the_end():
    """``F (x & X F y)``: a completion of ``y`` before ``x`` is ignored, so ``y`` is read again."""
    found = _relevance("F (x & X F y)", ("x", "y"), restarts=False)
    assert found.once == {"x"}
    dfa = ltlf_to_dfa(parse_formula("F (x & X F y)"))
    after_x = dfa.step(dfa.initial, {"x"})
    assert found.reads[dfa.initial] == {"x", "y"} and found.reads[after_x] == {"y"}


def test_the_start_is_no_completion_even_where_the_initial_state_accepts():
    """``G !x`` accepts the empty segment, yet it reads ``x`` from the start (and its child
    completing kills it, so it is read once); restarting, it reads ``x`` everywhere."""
    found = _relevance("G !x", ("x",), restarts=False)
    assert found.start == {"x"} and found.once == {"x"}
    again = _relevance("G !x", ("x",), restarts=True)
    assert again.start == {"x"} and all(reads == {"x"} for reads in again.reads)


def test_a_child_the_parent_never_tests_is_never_read():
    found = _relevance("F x & (y | !y)", ("x", "y"), restarts=True)
    assert all("y" not in reads for reads in found.reads) and "y" in found.once


# --- the cascade against the oracle, on random hierarchies ---------------------------------


def _over(kids: list[str]):
    """A parent's formula over ``kids`` that names each of them (they are its children)."""
    def named(formula):
        missing = [kid for kid in kids if kid not in f.atoms(formula)]
        return f.And((formula, *(f.Eventually(f.Atom(kid)) for kid in missing))) if missing else formula
    return formulas(atoms=tuple(kids), max_leaves=6, constants=False).map(named)


@st.composite
def hierarchies(draw):
    """Two or three levels: a root over 1-3 children, each a leaf or a parent of 1-2 leaves."""
    leaf = st.one_of(formulas(atoms=ATOMS, max_leaves=5), task_conjunctions(atoms=ATOMS, max_tasks=2))
    definitions, kids = [], []
    for i in range(draw(st.integers(1, 3))):
        name = f"s{i}"
        kids.append(name)
        grandchildren = [f"{name}_{j}" for j in range(draw(st.integers(0, 2)))]
        if grandchildren:
            definitions.append(Definition(name, draw(_over(grandchildren))))
            definitions.extend(Definition(g, draw(leaf)) for g in grandchildren)
        else:
            definitions.append(Definition(name, draw(leaf)))
    return Spec((Definition("root", draw(_over(kids))), *definitions))


def _agrees_on_random_traces(spec: Spec, seed: int) -> None:
    dfa = Hierarchy(spec).dfa(Budget(seconds=30, max_states=200_000))
    rng = random.Random(seed)
    for _ in range(60):
        trace = [frozenset(rng.sample(ATOMS, rng.randint(0, 2))) for _ in range(rng.randint(1, 9))]
        assert dfa.accepts(trace) == spec_satisfied(spec, trace), [sorted(x) for x in trace]


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spec=hierarchies(), seed=st.integers(0, 2**32))
def test_the_cascade_accepts_what_eval_satisfies_on_random_hierarchies(spec, seed):
    _agrees_on_random_traces(spec, seed)


@pytest.mark.slow
@settings(max_examples=600, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spec=hierarchies(), seed=st.integers(0, 2**32))
def test_the_cascade_against_eval_on_many_random_hierarchies(spec, seed):
    _agrees_on_random_traces(spec, seed)

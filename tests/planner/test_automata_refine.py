"""Big-automata machinery: refinement over flat arrays, leaf sets by arrays, nodes given back.

Each is checked against the scalar passes it stands in for on big automata.
"""

from __future__ import annotations

import itertools
import random
from unittest import mock

import pytest
from hypothesis import given

from hltl.grammar.budget import Budget, Stopped
from hltl.grammar.check import load_spec_file
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import SHARED, clear_cache, ltlf_to_dfa, mtbdd
from hltl.planner.automata import compile as compile_
from hltl.planner.automata import compose
from hltl.planner.automata import terms as t
from hltl.planner.automata.construction import Construction
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.product import intersect
from hltl.planner.automata.progression import explore
from hltl.planner.automata.refine import minimal
from tests.planner.formulas import formulas, task_conjunctions


def work(budget: Budget = Budget()) -> Construction:
    """A construction in the shared diagrams, as ``ltlf_to_dfa`` makes one."""
    return Construction(SHARED, budget)


def explored(formula):
    return explore(t.nnf(formula), work())


def scalar_minimise(raw):
    with mock.patch("hltl.planner.automata.minimise.ARRAYS_FROM", 10**9):
        return minimise(raw, work())


def same(a, b) -> bool:
    """Identical automata: same numbering, same diagrams (nodes are hash-consed)."""
    return (a.initial, a.accepting, a.trans) == (b.initial, b.accepting, b.trans)


@pytest.mark.slow  # over 3 s: make test-slow
@given(formulas())
def test_arrays_minimise_like_the_scalar_passes(formula):
    raw = explored(formula)
    if raw.initial == 0:  # (an empty language has no states to refine)
        assert same(minimal(SHARED, raw), scalar_minimise(raw))


@pytest.mark.slow  # over 3 s: make test-slow
@given(task_conjunctions(), task_conjunctions())
def test_arrays_minimise_products_like_the_scalar_passes(left, right):
    a, b = scalar_minimise(explored(left)), scalar_minimise(explored(right))
    product = intersect(a, b, work())
    if product.initial == 0:
        assert same(minimal(SHARED, product), scalar_minimise(product))


def fold_steps(name: str):
    """The products of the left fold that builds flat scenario ``name``."""
    term = t.nnf(load_spec_file(f"samples/specs/{name}.hltl").formula("phi1_1"))
    parts = sorted((compile_._part(c, work()) for c in term.args), key=lambda raw: raw.size)
    result = parts[0]
    for part in parts[1:]:
        product = intersect(result, part, work())
        yield product
        result = scalar_minimise(product)


def test_every_fold_step_of_flat_1_2_minimises_alike():
    sizes = []
    for product in fold_steps("flat12"):
        assert same(minimal(SHARED, product), scalar_minimise(product))
        sizes.append(product.size)
    assert max(sizes) > 1000  # the last steps are big ones


@pytest.mark.slow  # over 3 s: make test-slow
@given(task_conjunctions())
def test_leaf_sets_by_arrays_equal_the_scalar_pass(formula):
    roots = explored(formula).trans
    with mock.patch.object(mtbdd, "MANY_ROOTS", 2):  # slices of 2 roots: every path taken
        by_arrays = SHARED.leaf_sets(roots)
    assert by_arrays == SHARED.leaf_sets(roots, SHARED.post_order(roots))


def test_a_fold_step_gives_back_its_product_nodes():
    # atoms no other test uses, so that the store holds none of these diagrams yet
    result = scalar_minimise(explored(parse_formula("F (k1 & F k2) & F (k3 & X k4) & G (k1 -> !k3)")))
    part = scalar_minimise(explored(parse_formula("F (k2 & X (k5 U k4)) & F k5")))
    before = SHARED.node_count()
    product = intersect(result, part, work())
    product_nodes = SHARED.node_count() - before
    expected = scalar_minimise(product).size
    assert SHARED.keep_only(before, []) == [] and SHARED.node_count() == before
    with mock.patch("hltl.planner.automata.minimise.GIVE_BACK_FROM", 0):  # a small product here
        kept = compose.step(result, part, work())
    made = [n for n in SHARED.post_order(kept.trans) if n >= before]
    assert kept.size == expected < product.size
    assert 0 < len(made) and SHARED.node_count() == before + len(made) < before + product_nodes


def _operands_of_last_step(name: str):
    term = t.nnf(load_spec_file(f"samples/specs/{name}.hltl").formula("phi1_1"))
    parts = sorted((compile_._part(c, work()) for c in term.args), key=lambda raw: raw.size)
    result = parts[0]
    for part in parts[1:-1]:
        result = compose.step(result, part, work())
    return result, parts[-1]


def test_older_automata_still_run_and_both_paths_build_the_same_nodes():
    clear_cache()
    old = ltlf_to_dfa(load_spec_file("samples/specs/flat2.hltl").formula("phi1_1"))
    rng = random.Random(1)
    words = [[set(rng.sample(old.atoms, 2)) for _ in range(rng.randrange(12))] for _ in range(300)]
    answers = [old.accepts(w) for w in words]
    assert any(answers) and not all(answers)
    new = ltlf_to_dfa(load_spec_file("samples/specs/flat12.hltl").formula("phi1_1"))  # steps given back
    assert new.num_states == 868 and [old.accepts(w) for w in words] == answers
    with mock.patch("hltl.planner.automata.minimise.ARRAYS_FROM", 10**9):
        clear_cache()
        again = ltlf_to_dfa(load_spec_file("samples/specs/flat12.hltl").formula("phi1_1"))
    assert again._trans == new._trans  # scalar passes found the very nodes the arrays made


def test_a_stopped_step_gives_back_every_node_it_made():
    result, part = _operands_of_last_step("flat12")
    before = SHARED.node_count()
    with pytest.raises(Stopped):
        compose.step(result, part, work(Budget(max_states=500)))
    assert SHARED.node_count() == before


def test_arrays_refinement_consults_the_budget_and_stops_in_it():
    product = list(fold_steps("flat12"))[-1]
    checks = []
    minimise(product, work(Budget(cancel=lambda: checks.append(1))))
    assert len(checks) >= 40  # every atom of every round (17 atoms, two rounds at least)
    calls = itertools.count()
    with pytest.raises(Stopped) as stop:
        minimise(product, work(Budget(cancel=lambda: next(calls) >= 30)))
    assert stop.value.cancelled
    assert any(entry.name in ("_relabel", "_classes") for entry in stop.traceback)


@pytest.mark.slow  # over 3 s: make test-slow
@given(task_conjunctions())
def test_big_automata_are_counted_like_small_ones(formula):
    clear_cache()
    counted = ltlf_to_dfa(formula)
    with mock.patch.object(mtbdd, "MANY_ROOTS", 1):
        by_pairs = counted.sizes()
    clear_cache()
    assert by_pairs == ltlf_to_dfa(formula).sizes()

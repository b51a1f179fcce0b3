"""``equivalence`` on spec files reads them as ``hltl eval`` does (Alg. 1): the bundled pairs.

Every witness is re-checked here by the semantics (``spec_satisfied``: the output words of a
plain trace), on both sides; ``equivalence`` itself refuses to return one they disagree on.
"""

from __future__ import annotations

import pytest

from hltl.grammar.budget import Budget
from hltl.grammar.flatten import flatten
from hltl.grammar.parser import parse_formula
from hltl.grammar.semantics import holds
from hltl.planner.reasoning import equivalence
from hltl.planner.reasoning.hierarchize import hierarchize
from hltl.planner.reasoning.meaning import Hierarchy, WholeTrace, one_spec_file, spec_satisfied
from tests.planner.reasoning_fixtures import sample

# (first, second, equivalent under Alg. 1, equivalent by the flattenings; None: not checked
# here, scenario 3_seq's flattening by substitution has a big automaton: `hltl equiv
# --flattened` finds a witness greedily after its time limit, docs/reasoning.md's table)
PAIRS = [
    ("scenario1", "flat1", False, True), ("scenario1_seq", "flat1", False, False),
    ("scenario1", "scenario1_seq", False, False),
    ("scenario2", "flat2", True, True), ("scenario2_seq", "flat2", False, False),
    ("scenario2", "scenario2_seq", False, False),
    ("scenario3", "flat3", False, True), ("scenario3_seq", "flat3", False, None),
    ("scenario3", "scenario3_seq", False, None),
    ("study_task4", "study_task4_standard", False, False),
    ("study_task5", "study_task5_standard", False, False),
    ("example1", "example1_standard", False, False),
    ("example1_fine", "example1_standard", False, False),
]
# The combined scenarios: seconds each (1∧3 and 2∧3 took a minute before their cascades read
# each child only as long as its parent reads it, planner/automata/relevance.py).
BIG_PAIRS = [("scenario12", "flat12", False, True), ("scenario13", "flat13", False, True),
             ("scenario23", "flat23", False, True)]
BUDGET = Budget(seconds=120, max_states=2_000_000)


def _checked_verdict(a: str, b: str, flattened: bool = False):
    """The verdict, its witness re-checked on both sides: by ``hltl eval``'s output words (Alg. 1),
    or for ``flattened`` by the formula semantics on the whole trace (before issue 21 a witness
    could satisfy neither flattening)."""
    first, second = sample(a), sample(b)
    if flattened:
        formulas = flatten(first).formula, flatten(second).formula
        found = equivalence(*map(WholeTrace, formulas), budget=BUDGET.again())
        side = lambda formula, trace: holds(formula, list(trace))  # noqa: E731
        operands = formulas
    else:
        found = equivalence(first, second, budget=BUDGET.again())
        side, operands = spec_satisfied, (first, second)
    if found.equivalent is False:
        said = tuple(side(operand, found.witness) for operand in operands)
        assert said == ((True, False) if found.satisfied_by == "first" else (False, True))
    return found.equivalent


@pytest.mark.parametrize("a, b, alg1, flat", PAIRS, ids=lambda x: str(x))
def test_bundled_pairs_under_alg1_and_by_their_flattenings(a, b, alg1, flat):
    assert _checked_verdict(a, b) is alg1
    if flat is not None:
        assert _checked_verdict(a, b, flattened=True) is flat


@pytest.mark.slow
@pytest.mark.xdist_group("big-automata")  # gigabytes each: one at a time (make test-slow)
@pytest.mark.parametrize("a, b, alg1, flat", BIG_PAIRS, ids=lambda x: str(x))
def test_big_bundled_pairs_are_decided_and_witnesses_check(a, b, alg1, flat):
    assert _checked_verdict(a, b) is alg1
    assert _checked_verdict(a, b, flattened=True) is flat


def test_a_one_spec_file_is_satisfied_once_some_prefix_satisfies_it():
    formula = parse_formula("F a & G !c")
    found = equivalence(one_spec_file(formula), formula)
    assert found.equivalent is False and found.satisfied_by == "first"
    assert [sorted(x) for x in found.witness] == [["a"], ["c"]]
    assert Hierarchy(one_spec_file(formula)).satisfied(found.witness)


def test_hierarchize_says_both_relations_and_names_the_constraints_that_end():
    found = hierarchize(parse_formula("F a & F b & G !c"))
    assert found.verdict == "yes" and found.as_spec_file.equivalent is True
    assert found.on_whole_traces.equivalent is False and found.on_whole_traces.satisfied_by == "first"
    assert spec_satisfied(found.spec, found.on_whole_traces.witness)
    assert found.bindings == ("`G !c` binds until a_task and b_task complete, not to the end of the trace",)
    assert "# same as the formula on whole traces: no\n#   they differ on {a, b} {c}" in found.text


@pytest.mark.parametrize("name, as_file", [("flat1", False), ("flat2", True), ("flat3", False)])
def test_hierarchize_on_the_flat_scenarios(name, as_file):
    spec = sample(name)
    found = hierarchize(spec.definition(spec.root).formula, macros=spec.macros, budget=BUDGET.again())
    assert found.verdict == "yes" and found.as_spec_file.equivalent is as_file
    assert found.on_whole_traces.equivalent is False and found.bindings
    for relation in (found.as_spec_file, found.on_whole_traces):
        if relation.witness is not None:
            assert spec_satisfied(found.spec, relation.witness) == (relation.satisfied_by == "first")

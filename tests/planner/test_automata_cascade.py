"""The hierarchy's automaton (the cascade) against ``hltl eval``'s semantics, its oracle.

For every bundled spec: random plain traces over its atoms, and mutations of the shortest
trace it accepts (insert, drop, change a letter), which keep many traces near the border of
the language; the cascade accepts a trace exactly when ``grammar.semantics`` (Alg. 1, as
``hltl eval`` computes it) says the root is satisfied.  The fast run uses a fixed seed; the
slow one lets hypothesis draw many more.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hltl.grammar import load_spec
from hltl.grammar.budget import Budget, Stopped
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import clear_cache, ltlf_to_dfa
from hltl.planner.automata.cascade import Hierarchy as Shape
from hltl.planner.automata.cascade import hierarchy_dfa
from hltl.planner.reasoning.meaning import Hierarchy, spec_satisfied
from hltl.planner.reasoning.traces import Part, shortest_trace

SPECS = sorted((Path(__file__).resolve().parents[2] / "samples" / "specs").glob("*.hltl"))
# Whose cascades take seconds or more (the combined scenarios: thousands of states): slow suite.
BIG = {"flat12", "flat13", "flat23", "flat123", "scenario12", "scenario13", "scenario23", "scenario123",
       "scenario1or2and3", "scenario1or2or3"}
FAST = [p for p in SPECS if p.stem not in BIG]
BUDGET = Budget(seconds=600, max_states=2_000_000)


def _spec(path: Path):
    return load_spec(path.read_text(), str(path))


_BUILT: dict = {}


def _built(path: Path):
    """(spec, its cascade DFA, the shortest trace it accepts), once per file."""
    if path not in _BUILT:
        spec = _spec(path)
        budget = BUDGET.again()
        dfa = Hierarchy(spec).dfa(budget)
        _BUILT[path] = spec, dfa, shortest_trace([Part(dfa)], None, budget)
    return _BUILT[path]


def _random_trace(rng: random.Random, atoms: list[str], length: int):
    return [frozenset(rng.sample(atoms, rng.randint(0, min(3, len(atoms))))) for _ in range(length)]


def _mutated(rng: random.Random, trace, atoms: list[str]):
    trace = list(trace)
    for _ in range(rng.randint(1, 3)):
        where = rng.randrange(len(trace) + 1)
        kind = rng.choice(("insert", "drop", "change", "add"))
        letter = frozenset(rng.sample(atoms, rng.randint(0, min(2, len(atoms)))))
        if kind == "insert" or not trace:
            trace.insert(where, letter)
        elif kind == "drop" and len(trace) > 1:
            del trace[min(where, len(trace) - 1)]
        elif kind == "change":
            trace[min(where, len(trace) - 1)] = letter
        else:
            trace[min(where, len(trace) - 1)] |= letter
    return trace


def _agrees(spec, dfa, trace) -> None:
    assert dfa.accepts(trace) == spec_satisfied(spec, trace), [sorted(x) for x in trace]


def _fixed_seed_run(path, count: int) -> None:
    spec, dfa, shortest = _built(path)
    atoms = sorted(spec.atoms) or ["p"]
    rng = random.Random(path.stem)
    if shortest is not None:
        assert spec_satisfied(spec, shortest)
    for _ in range(count):
        _agrees(spec, dfa, _random_trace(rng, atoms, rng.randint(1, 10)))
        _agrees(spec, dfa, _mutated(rng, shortest or [frozenset()], atoms))


@pytest.mark.parametrize("path", FAST, ids=lambda p: p.stem)
def test_cascade_accepts_what_eval_satisfies(path):
    _fixed_seed_run(path, 40)


# The combined hierarchies 1∧2∧3, (1∨2)∧3 and 1∨2∨3 are left out: their cascades meet the
# memory guard (a root over three scenarios); the flat files, 1∧2, 1∧3 and 2∧3 build in seconds.
BUILT_IN_TIME = sorted(path for path in set(SPECS) - set(FAST)
                       if path.stem in {"flat12", "flat123", "flat13", "flat23", "scenario12", "scenario13",
                                        "scenario23"})


@pytest.mark.slow
@pytest.mark.xdist_group("big-automata")  # gigabytes each: one at a time (make test-slow)
@pytest.mark.parametrize("path", BUILT_IN_TIME, ids=lambda p: p.stem)
def test_big_cascades_accept_what_eval_satisfies(path):
    _fixed_seed_run(path, 200)


def test_only_the_expressiveness_example_is_unsatisfiable_on_plain_traces():
    """Its two leaves block each other on one trace (the paper needs two robots for it)."""
    empty = [p.stem for p in FAST if _built(p)[2] is None]
    assert empty == ["expressiveness"]


@pytest.mark.slow
@pytest.mark.parametrize("path", FAST, ids=lambda p: p.stem)
@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_cascade_against_eval_many_traces(path, data):
    spec, dfa, shortest = _built(path)
    atoms = sorted(spec.atoms) or ["p"]
    rng = random.Random(data.draw(st.integers(0, 2**32)))
    trace = (_mutated(rng, shortest or [frozenset()], atoms) if data.draw(st.booleans())
             else _random_trace(rng, atoms, data.draw(st.integers(1, 16))))
    _agrees(spec, dfa, trace)


def test_a_leaf_constraint_binds_until_the_leaf_completes():
    """The issue's case: ``G (carrybin -> !public)`` in a leaf binds only until it completes."""
    path = next(p for p in SPECS if p.stem == "scenario1")
    spec, dfa, _ = _built(path)
    trace = [{"d5", "default"}, {"dispose"}, {"default"}, {"carrybin", "public"}, {"g"},
             {"emptybin", "g"}, {"d5"}, {"d5", "default"}]
    assert spec_satisfied(spec, trace) and dfa.accepts(trace)


def test_a_parent_reads_its_children_emitting_at_one_instant():
    """``F (a & b)`` over two leaves completing at the same instant; resets make a leaf emit again."""
    dfas = {name: ltlf_to_dfa(parse_formula(text)) for name, text in
            (("a", "F x"), ("b", "F y"), ("r", "F (a & b)"), ("twice", "F (a & X F a)"))}
    together = hierarchy_dfa(Shape(("a", "b", "r"), {"r": ("a", "b")}, dfas))
    assert together.accepts([{"x", "y"}]) and not together.accepts([{"x"}, {"y"}])
    assert together.accepts([{"x"}, {"x", "y"}])  # a completes again at 1, with b
    again = hierarchy_dfa(Shape(("a", "twice"), {"twice": ("a",)}, dfas))
    assert not again.accepts([{"x"}]) and again.accepts([{"x"}, set(), {"x"}])


def test_an_unsatisfiable_root_has_the_empty_language():
    dfas = {"a": ltlf_to_dfa(parse_formula("F x")), "r": ltlf_to_dfa(parse_formula("F a & G !a"))}
    dfa = hierarchy_dfa(Shape(("a", "r"), {"r": ("a",)}, dfas))
    assert dfa.num_states == 0 and not dfa.accepts([{"x"}])


def test_the_cascade_stops_at_the_budget_and_keeps_nothing_of_a_stopped_build():
    """Every step of the cascade (what parents read, the products, the minimisations) answers
    to the one budget; a build stopped at a limit leaves nothing behind it in the cache."""
    spec = _spec(next(p for p in SPECS if p.stem == "scenario3"))
    clear_cache()
    with pytest.raises(Stopped) as stop:
        Hierarchy(spec).dfa(Budget(max_states=50))
    assert stop.value.reason == "states"
    with pytest.raises(Stopped) as stop:
        Hierarchy(spec).dfa(Budget(cancel=lambda: True))
    assert stop.value.reason == "cancelled"
    assert Hierarchy(spec).dfa(Budget()).num_states == 200

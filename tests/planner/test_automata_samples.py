"""The paper's reference sizes (minimal DFAs from MONA run directly, sink not counted)."""

from __future__ import annotations

from pathlib import Path

import pytest

from grammar import load_spec
from grammar.flatten import flatten
from planner.automata import ltlf_to_dfa
from planner.automata.sizes import spec_builds, total

SPECS = Path(__file__).resolve().parents[2] / "samples" / "specs"

HIERARCHICAL = {  # scenario: (states, transitions) summed over all formulas of the spec
    "scenario1": (15, 43), "scenario2": (23, 75), "scenario3": (32, 95), "scenario12": (42, 127),
    "scenario13": (51, 147), "scenario23": (59, 179), "scenario123": (78, 240),
}
FLAT = {"scenario1": 20, "scenario2": 53, "scenario3": 200, "scenario12": 868}
FLAT_SLOW = {"scenario13": 4000, "scenario23": 7680}  # 10-15 s each on 2 cores


def spec(name: str):
    path = SPECS / f"{name}.hltl"
    return load_spec(path.read_text(encoding="utf-8"), filename=str(path))


@pytest.mark.parametrize("name", sorted(HIERARCHICAL))
def test_hierarchical_totals(name):
    sizes = total(spec_builds(spec(name)).values()).sizes
    assert (sizes.states, sizes.transitions) == HIERARCHICAL[name]


@pytest.mark.parametrize("name", sorted(FLAT))
def test_flat_sizes(name):
    assert ltlf_to_dfa(flatten(spec(name)).formula).num_states == FLAT[name]


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(FLAT_SLOW))
def test_big_flat_sizes(name):
    assert ltlf_to_dfa(flatten(spec(name)).formula).num_states == FLAT_SLOW[name]


def test_flat_files_match_flattened_specs():
    for number in ("1", "2", "3", "12"):
        standard = spec(f"flat{number}")
        assert ltlf_to_dfa(standard.formula(standard.root)).num_states == FLAT[f"scenario{number}"]


# flat13, flat23 (seconds) and flat123 (stops at the limit) are left to the slow tests and the bench
QUICK_SPECS = [p for p in sorted(SPECS.glob("*.hltl")) if p.stem not in ("flat13", "flat23", "flat123")]


@pytest.mark.parametrize("path", QUICK_SPECS, ids=lambda p: p.stem)
def test_every_sample_formula_compiles_within_limits(path):
    loaded = load_spec(path.read_text(encoding="utf-8"), filename=str(path))
    for name in loaded.names:
        dfa = ltlf_to_dfa(loaded.formula(name), timeout=30)
        assert dfa.num_states >= 1


def test_limits_stop_cleanly():
    from planner.automata import AutomatonTooLarge, clear_cache

    formula = flatten(spec("scenario3")).formula
    clear_cache()
    with pytest.raises(AutomatonTooLarge) as stop:
        ltlf_to_dfa(formula, max_states=30)
    assert stop.value.states_reached == 30 and "> 30 states (stopped by the state limit" in str(stop.value)
    with pytest.raises(AutomatonTooLarge) as stop:
        ltlf_to_dfa(formula, cancel=lambda: True)
    assert stop.value.cancelled and stop.value.limit == "cancelled"
    seen = []
    assert ltlf_to_dfa(formula, progress=seen.append).num_states == 200

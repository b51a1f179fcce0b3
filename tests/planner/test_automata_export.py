"""Exports: JSON schema and guards that parse back, DOT and HOA structure."""

from __future__ import annotations

import json

from hypothesis import given

from hltl.grammar import semantics
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import ltlf_to_dfa
from hltl.planner.automata.export import as_dict, to_dot, to_hoa, to_json
from tests.planner.formulas import formulas

KEYS = {"formula", "atoms", "states", "initial", "accepting", "transitions", "sink"}


def run_json(data: dict, word) -> bool:
    state = data["initial"]
    guards = [(t["from"], t["to"], parse_formula(t["guard"])) for t in data["transitions"]]
    for letter in word:
        (state,) = [dst for src, dst, g in guards if src == state and semantics.holds(g, [letter])]
    return state in data["accepting"]


@given(formulas(atoms=("a", "b"), max_leaves=8))
def test_json_is_complete_deterministic_and_equivalent(formula):
    dfa = ltlf_to_dfa(formula)
    data = json.loads(to_json(dfa))
    assert set(data) == KEYS
    assert parse_formula(data["formula"]) is formula
    letters = [frozenset(), frozenset("a"), frozenset("b"), frozenset("ab")]
    for word in ([], [letters[1]], letters, letters[::-1] * 2):
        assert run_json(data, word) == dfa.accepts(word)


def test_json_sink_and_empty_language():
    data = as_dict(ltlf_to_dfa(parse_formula("F a & G !b")))
    assert data["states"] == 3 and data["sink"] == 2
    assert {"from": 2, "to": 2, "guard": "true"} in data["transitions"]
    empty = as_dict(ltlf_to_dfa(parse_formula("false")))
    assert empty["states"] == 1 and empty["initial"] == empty["sink"] == 0
    full = as_dict(ltlf_to_dfa(parse_formula("G F a | !G F a")))
    assert full["sink"] is None


def test_dot_and_hoa_shapes():
    dfa = ltlf_to_dfa(parse_formula("F a & G !b"))
    dot = to_dot(dfa)
    assert dot.startswith("digraph DFA {") and "1 [shape=doublecircle]" in dot and "start -> 0" in dot
    hoa = to_hoa(dfa).splitlines()
    assert hoa[0] == "HOA: v1" and "States: 2" in hoa and 'AP: 2 "a" "b"' in hoa
    assert "State: 1 {0}" in hoa and hoa[-1] == "--END--"
    assert "[(0&!1)] 1" in hoa


def test_engine_imports_no_ui():
    from tests.cli import python

    code = ("import sys, pkgutil, importlib, hltl.planner.automata as pa\n"
            "for m in pkgutil.iter_modules(pa.__path__): importlib.import_module('hltl.planner.automata.' + m.name)\n"
            "print(sorted(n for n in sys.modules if n.split('.')[0] in ('rich', 'textual') or n.startswith('hltl.tui')))")
    out = python("-c", code, check_rc=0)
    assert out.stdout.strip() == "[]"

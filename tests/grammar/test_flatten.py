"""Flattening as the paper derives its standard formulas."""

from __future__ import annotations

from hltl.grammar import load_spec, parse_formula, to_ascii
from hltl.grammar.flatten import flatten
from tests.conftest import ROOT


def sample(name):
    return load_spec((ROOT / "samples/specs" / name).read_text(), name)


def test_scenario3_node_merges_like_the_paper():
    result = flatten(sample("scenario3.hltl"), ["phi2_1"])
    node = result.spec.definition("phi2_1").formula
    assert to_ascii(node) == "F (m1 & photo) & F (m4 & photo) & F (m6 & photo) & G (!meeting -> !camera)"
    assert result.spec.is_leaf("phi2_1") and "phi3_1" not in result.spec.names
    assert result.exact


def test_whole_spec_flattens_to_one_standard_formula():
    result = flatten(sample("scenario2.hltl"))
    assert result.spec.names == ("phi1_1",)
    expected = parse_formula(
        "F (p & carry U (d10 & X !carry)) & F (p & carry U (d7 & X !carry)) & "
        "F (p & carry U (d5 & X !carry)) & G (carry -> !public)")
    assert result.formula is expected


def test_the_bundled_flat_samples_are_the_flattened_scenarios():
    for k in ("1", "2", "3", "12", "13", "23", "123"):
        flat = sample(f"flat{k}.hltl")
        assert flat.formula(flat.root) is flatten(sample(f"scenario{k}.hltl")).formula


def test_sequences_are_substituted_and_flagged():
    result = flatten(load_spec("r = F (a & F b)\na = F x\nb = F y\n"))
    assert result.formula is parse_formula("F (F x & F F y)")
    assert not result.exact and "not equivalent" in result.notes[0]

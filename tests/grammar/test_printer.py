"""Printers: ASCII and Unicode round-trip through the parser; LaTeX; the length metric."""

from __future__ import annotations

from hypothesis import given

from hltl.grammar import length, parse_formula, to_ascii, to_latex, to_unicode
from tests.grammar.strategies import formulas


@given(formulas())
def test_ascii_round_trips(node):
    assert parse_formula(to_ascii(node)) is node


@given(formulas())
def test_unicode_round_trips(node):
    assert parse_formula(to_unicode(node)) is node


def test_sample_formulas_print_as_written():
    text = "F (d5 & default & X ((carrybin U dispose) & F default)) & G (carrybin -> !public)"
    assert to_ascii(parse_formula(text)) == text


def test_unicode_and_latex():
    node = parse_formula("G (a -> F b) & !c U d")
    assert to_unicode(node) == "□ (a → ◇ b) ∧ (¬c 𝒰 d)"
    assert to_latex(node) == r"\Box \left(a \Rightarrow \Diamond b\right) \wedge \left(\neg c \mathcal{U} d\right)"
    assert to_latex(parse_formula("F s_cc")) == r"\Diamond \mathit{s}_{\mathit{cc}}"


def test_length_counts_operators_as_written():
    assert length(parse_formula("a")) == 0
    assert length(parse_formula("F (a & F b) & G !c")) == 6
    assert length(parse_formula("a & b & c")) == 2
    assert length(parse_formula("a & (b & c)")) == 2

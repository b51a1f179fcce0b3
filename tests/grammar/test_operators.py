"""The operator table is read off the grammar: every spelling parses, none is missing."""

from __future__ import annotations

import pytest

from hltl.grammar import formula as f
from hltl.grammar.operators import by_spelling, operators, spellings, word_spellings
from hltl.grammar.lark_grammar import lark_parser
from hltl.grammar.parser import parse_formula

SHAPES = {0: "{op}", 1: "{op} a", 2: "a {op} b"}


def test_every_operator_rule_of_the_grammar_is_in_the_table():
    aliases = {rule.alias for rule in lark_parser().rules if rule.alias}
    structural = {"start", "formula_only", "spec_def", "macro_def", "level", "prop"}
    assert aliases - structural == set(operators())


@pytest.mark.parametrize("spelling", sorted(spellings()))
def test_every_spelling_parses_as_its_operator(spelling):
    operator = by_spelling(spelling)
    parsed = parse_formula(SHAPES[operator.arity].format(op=spelling))
    again = parse_formula(SHAPES[operator.arity].format(op=operator.ascii))
    assert parsed is again


def test_spellings_keep_the_grammar_order_ascii_first():
    assert operators()["eventually"].spellings == ("F", "<>", "◇", "◊")
    assert operators()["eventually"].unicode == "◇"
    assert operators()["weak_next"].unicode == "N"  # no Unicode spelling: the ASCII one


def test_chain_spellings_are_read_through_the_grammars_repetition_rule():
    assert operators()["and_"].spellings == ("&", "&&", "∧")
    assert operators()["or_"].spellings == ("|", "||", "∨")


def test_word_spellings_are_the_operators_that_look_like_names():
    assert {"F", "G", "X", "N", "WX", "U", "R", "W", "true", "false", "last"} == set(word_spellings())
    assert isinstance(parse_formula("F true"), f.Eventually)


def test_every_operator_has_a_meaning_that_names_it():
    for operator in operators().values():
        assert operator.meaning and ":" in operator.meaning

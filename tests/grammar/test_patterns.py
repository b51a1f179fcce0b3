"""The pattern library: every template against its example traces, filling and recognising."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hltl.grammar.authoring.patterns import (fill, find_pattern, instantiate, not_adapted, pattern, patterns,
                                        recognise, template_text)
from hltl.grammar.errors import HltlError
from hltl.grammar.semantics import holds
from hltl.grammar.vocabulary import Proposition, Vocabulary

REQUIRED = ("visit", "sequenced_visit", "ordered_visit", "strict_ordered_visit", "avoid", "avoid_while",
            "pick_place", "deliver", "guide", "response", "instant_reaction", "precedence", "absence_before",
            "exactly_once")


@pytest.mark.parametrize("name", list(patterns()))
def test_every_pattern_meets_its_examples(name):
    chosen = pattern(name)
    example = chosen.example
    assert example is not None and example.satisfy and example.violate
    formula = instantiate(chosen, dict(example.holes))
    for trace in example.satisfy:
        assert holds(formula, trace), (name, trace)
    for trace in example.violate:
        assert not holds(formula, trace), (name, trace)


def test_the_issues_patterns_are_there_with_their_holes():
    assert set(REQUIRED) <= set(patterns())
    assert [h.name for h in pattern("deliver").holes] == ["from", "to", "action"]
    assert pattern("visit").holes[0].is_list and pattern("avoid_while").holes[0].name == "c"


@pytest.mark.parametrize("name, values, text", [
    ("visit", {"l": ("d1", "d2", "d3")}, "F d1 & F d2 & F d3"),
    ("sequenced_visit", {"l": ("a", "b", "c")}, "F (a & F (b & F c))"),
    ("ordered_visit", {"l": ("a", "b", "c")}, "F (a & F (b & F c)) & !b U a & !c U b"),
    ("avoid_while", {"c": "carry", "l": "public"}, "G (carry -> !public)"),
    ("deliver", {"from": "p", "to": "d10", "action": "carry"}, "F (p & carry U (d10 & X !carry))"),
    ("response", {"t": "a", "r": "b"}, "G (a -> F b)"),
    ("precedence", {"p": "a", "q": "b"}, "!b W a"),
    ("absence_before", {"p": "a", "q": "b"}, "F b -> (!a U b)"),
])
def test_templates_fill_as_the_issue_writes_them(name, values, text):
    from hltl.grammar.parser import parse_formula

    assert instantiate(pattern(name), values) is parse_formula(text)


@pytest.mark.parametrize("name", [n for n, p in patterns().items() if p.recognise])
def test_every_recognisable_pattern_is_recognised_in_its_example(name):
    chosen = pattern(name)
    formula = instantiate(chosen, dict(chosen.example.holes))
    match = recognise(formula)
    assert match is not None and match.pattern.name == name


NAMES = st.sampled_from(("a", "b", "c", "d5", "m1"))


@given(st.sampled_from(sorted(patterns())), st.data())
def test_a_filled_template_is_recognised_as_a_pattern_that_makes_it(name, data):
    chosen = pattern(name)
    values = {h.name: tuple(data.draw(st.lists(NAMES, min_size=max(h.least, 1), max_size=4)))
              if h.is_list else data.draw(NAMES) for h in chosen.holes}
    formula = instantiate(chosen, values)
    match = recognise(formula)
    if chosen.recognise or match is not None:
        assert match is not None and instantiate(match.pattern, dict(match.values)) is formula


OFFICE = Vocabulary("office", (Proposition("p", "region"), Proposition("d10", "region"),
                               Proposition("carry", "action")))


def test_filling_from_hole_texts_checks_names_and_kinds():
    values = fill(pattern("deliver"), {"from": "p", "to": "d10", "action": "carry"}, OFFICE)
    assert template_text(pattern("deliver").template, values) == "F (p & carry U (d10 & X !carry))"
    assert fill(pattern("visit"), {"l": "p,d10"}) == {"l": ("p", "d10")}


@pytest.mark.parametrize("given_holes, words", [
    ({"frm": "p", "to": "d10", "action": "carry"}, "no hole 'frm'; did you mean 'from'?"),
    ({"from": "p"}, "missing holes: to, action"),
    ({"from": "p", "to": "d1O", "action": "carry"}, "did you mean 'd10'?"),
    ({"from": "p", "to": "carry", "action": "carry"}, "takes a region; 'carry' is an action"),
    ({"from": "p", "to": "d10", "action": "F"}, "takes a name"),
    ({"from": "p", "to": "d10", "action": "p"}, "takes an action; 'p' is a region"),
])
def test_filling_refuses_what_does_not_fit(given_holes, words):
    with pytest.raises(HltlError) as error:
        fill(pattern("deliver"), given_holes, OFFICE)
    assert words in error.value.render()


def test_a_list_too_short_and_an_unknown_pattern_are_refused():
    with pytest.raises(HltlError, match="at least 2 names"):
        fill(pattern("sequenced_visit"), {"l": "a"})
    with pytest.raises(HltlError, match="did you mean 'deliver'"):
        find_pattern("delivr")


def test_patterns_without_a_finite_trace_meaning_say_what_replaces_them():
    names = {entry.name for entry in not_adapted()}
    assert "patrolling" in names
    assert all("visit" in entry.why or "exactly_once" in entry.why for entry in not_adapted())


def test_a_pattern_as_json_has_the_issues_keys():
    entry = pattern("deliver").as_dict()
    assert {"name", "category", "description", "holes", "template"} <= set(entry)
    assert entry["holes"][2] == {"name": "action", "kind": "action"}
    assert pattern("visit").as_dict()["holes"][0]["kind"] == "proposition list"

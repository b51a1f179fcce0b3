"""The checks every file format shares: one wording per problem, every problem at its place, in file order."""

from __future__ import annotations

import pytest

from hltl.grammar.errors import HltlError
from hltl.grammar.yamlcheck import Problems, is_a, missing_key, shown, unknown_key, unknown_name, wrong_type
from hltl.grammar.yamldoc import load_json, load_yaml


def test_each_problem_has_one_wording():
    assert unknown_key("robot", ("count", "robots")) == \
        "unknown key 'robot' (did you mean 'robots'?); expected one of: count, robots"
    assert unknown_key("zzz", ("count", "seed")) == "unknown key 'zzz'; expected one of: count, seed"
    assert missing_key("grid", "rows of the map") == "missing key 'grid' (rows of the map)"
    assert missing_key("grid") == "missing key 'grid'"
    assert wrong_type("an integer", "six") == 'must be an integer, not "six"'
    assert unknown_name("region", "d55", {"d5", "e"}) == "unknown region 'd55' (did you mean 'd5'?)"


def test_a_value_is_shown_as_json_spells_it_and_cut_short():
    assert [shown(v) for v in (None, True, [1, "a"], float("nan"))] == ["null", "true", '[1, "a"]', "NaN"]
    assert shown("x" * 100).endswith("...") and len(shown("x" * 100)) == 40


def test_true_and_false_are_not_numbers():
    assert not is_a(True, int) and not is_a(False, (int, float)) and is_a(True, bool) and is_a(3, int)


def test_problems_are_raised_together_in_file_order_each_at_its_place():
    doc = load_yaml("a: 1\nb: {c: x, dd: 2}\n", "f.yaml", HltlError)
    problems = Problems(doc, HltlError)
    problems.expect(("b", "c"), doc.data["b"]["c"], int, "an integer")
    problems.keys(doc.data, (), ("a", "b", "e"), required=("e",))
    problems.keys(doc.data["b"], ("b",), ("c", "d"))
    with pytest.raises(HltlError) as raised:
        problems.raise_any()
    assert [d.render().splitlines()[0] for d in raised.value.diagnostics] == [
        "f.yaml:1:1: error: missing key 'e'",
        'f.yaml:2:8: error: b.c: must be an integer, not "x"',
        "f.yaml:2:11: error: b: unknown key 'dd' (did you mean 'd'?); expected one of: c, d"]


def test_nothing_wrong_raises_nothing():
    Problems(load_yaml("a: 1\n", "f.yaml", HltlError), HltlError).raise_any()


def test_json_keeps_its_numbers_and_gets_positions():
    doc = load_json('{"a": 1e5,\n "b": [NaN, "x"]}', "f.json", HltlError)
    assert doc.data["a"] == 100000.0 and doc.data["b"][1] == "x"
    assert doc.position(("b", 1)) == (2, 13) and doc.position(("b",), key=True) == (2, 2)


def test_not_valid_json_is_said_at_its_place():
    with pytest.raises(HltlError) as raised:
        load_json('{"a": 1,\n "b" 2}', "f.json", HltlError)
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.line, diagnostic.column) == (2, 6) and diagnostic.message.startswith("not valid JSON")

"""The ``@world`` directive: its own line, checked, carried by the spec; files without it unchanged."""

from __future__ import annotations

import pytest

from hltl.grammar import analyse, load_spec
from hltl.grammar.check import world_directive
from hltl.grammar.flatten import flatten
from hltl.grammar.source import Directive, directives, split_statements
from tests.conftest import SPECS

BODY = "root = F a & F b\na = F (x &\n  y)\nb = G z\n"


def test_a_directive_line_belongs_to_no_statement():
    with_line = split_statements("@world office   # the paper's\n" + BODY)
    without = split_statements(BODY)
    assert [c.text for c in with_line] == [c.text for c in without]
    assert [c.first_line for c in with_line] == [c.first_line + 1 for c in without]


def test_a_directive_between_definitions_ends_the_one_before():
    chunks = split_statements("root = F a\n@world none\na = F x\n")
    assert [c.text for c in chunks] == ["root = F a", "a = F x"]


def test_directives_are_read_with_their_places():
    assert directives("  @world ../worlds/office.yaml # mine\nroot = F a\n") == (
        Directive("world", "../worlds/office.yaml", 1, 3, 10),)
    assert world_directive("root = F a\n@world none\n").value == "none"
    assert world_directive("root = F a\n") is None


def test_the_spec_keeps_its_world_and_prints_it_back():
    spec = load_spec("@world office\nroot = F a\na = F d5\n")
    assert spec.world == "office"
    again = load_spec(spec.to_text())
    assert again.world == "office" and [d.formula for d in again.definitions] == [d.formula for d in spec.definitions]
    assert flatten(spec).spec.world == "office"
    assert load_spec(BODY.replace("(x &\n  y)", "x")).world is None


@pytest.mark.parametrize("text, words, code", [
    ("@wrld office\nroot = F a\na = F x\n", "did you mean '@world'?", "unknown-directive"),
    ("@world\nroot = F a\na = F x\n", "needs a value", "directive-value"),
    ("@world office\n@world none\nroot = F a\na = F x\n", "already given on line 1", "directive-twice"),
    ("@\nroot = F a\na = F x\n", "unknown directive '@'", "unknown-directive"),
])
def test_a_wrong_directive_is_a_problem_at_its_line(text, words, code):
    analysis = analyse(text, "d.hltl")
    assert not analysis.ok
    found = [d for d in analysis.diagnostics if d.code == code]
    assert found and words in found[0].message and found[0].line in (1, 2)


def test_every_bundled_spec_names_its_world():
    named = {path.stem: world_directive(path.read_text()).value for path in SPECS}
    assert {stem for stem, world in named.items() if world == "none"} == {
        "example1", "example1_fine", "example1_standard", "expressiveness",
        "study_task4", "study_task4_standard", "study_task5", "study_task5_standard"}
    assert all(world == "office" for stem, world in named.items() if stem.startswith(("scenario", "flat")))


def test_a_directive_line_is_coloured_as_a_directive_not_as_invalid():
    from hltl.grammar.tokens import classify

    line = "@world ../worlds/office.yaml  # ours"
    assert [(line[s:e], kind) for s, e, kind in classify(line)] == [
        ("@world", "directive"), ("../worlds/office.yaml", "name"), ("# ours", "comment")]

"""One function decides the world a text is checked against, for the editor, the plan screen and the CLI."""

from __future__ import annotations

import pytest

from hltl.grammar.errors import HltlError
from hltl.planner.world_check import bundled_world_names, check_spec_text, choose_world, vocabulary
from hltl.planner.world_format import bundled_world
from tests.conftest import ROOT

OFFICE = bundled_world("office")
SPEC = "root = F a\na = F (d5 & X dispse)\n"


def test_the_vocabulary_has_every_proposition_of_the_world_with_its_kind():
    words = vocabulary(OFFICE)
    assert words.names == OFFICE.propositions
    assert words.get("d5").cells == ((27, 7),) and words.kind("public") == "region"
    assert len(words.get("public").cells) == 3
    assert words.get("carrybin").modes == (("x", "bf"), ("bf", "bf"))
    assert words.kind("default") == "action" and ("bd", "x") not in words.get("default").modes
    assert words.kind("teleport") is None and words.world == "office"


def test_precedence_command_line_then_directive_then_the_app():
    directed = "@world none\n" + SPEC
    assert choose_world(directed, "s.hltl", world="office").origin == "command line"
    assert choose_world(directed, "s.hltl", fallback="office").world is None
    assert choose_world(SPEC, "s.hltl", fallback="office").origin == "app"
    assert choose_world(SPEC, "s.hltl").world is None
    assert choose_world(directed, "s.hltl", names={"d5"}).names.names == {"d5"}


def test_a_directive_path_is_relative_to_the_spec_file(tmp_path):
    text = "@world ../worlds/office.yaml\nroot = F a\na = F d5\n"
    checked = check_spec_text(text, str(ROOT / "samples" / "specs" / "mine.hltl"))
    assert checked.ok and checked.choice.world.name == "office"
    elsewhere = check_spec_text(text, str(tmp_path / "mine.hltl"))
    assert not elsewhere.ok and elsewhere.analysis.diagnostics[0].line == 1


def test_a_misspelt_world_is_a_problem_at_the_directive_with_a_fix():
    checked = check_spec_text("@world ofice\n" + SPEC, "s.hltl")
    first = checked.analysis.diagnostics[0]
    assert (first.line, first.column, first.code) == (1, 8, "unknown-world")
    assert "did you mean 'office'?" in first.message
    assert first.fixes[0].edits[0].text == "office"
    assert checked.choice.describe() == "world ofice (@world), which cannot be read"
    assert check_spec_text("@world none\n" + SPEC, "s.hltl").choice.describe().startswith("no world (@world none)")


def test_a_world_given_on_the_command_line_that_cannot_be_read_raises():
    with pytest.raises(HltlError):
        check_spec_text(SPEC, "s.hltl", world="nowhere")


def test_unknown_propositions_are_told_in_the_planners_words_with_a_fix():
    checked = check_spec_text(SPEC, "s.hltl", fallback="office")
    (problem,) = checked.analysis.diagnostics
    assert problem.message.startswith("the world 'office' has no proposition 'dispse'")
    assert "did you mean 'dispose'?" in problem.message and problem.fixes


def test_what_the_editor_accepts_the_plan_screen_accepts(tmp_path):
    from hltl.grammar.errors import SpecError
    from hltl.tui import live
    from hltl.tui.plan_form import EDITOR_SPEC, PlanRequest
    from hltl.planner.settings import Settings

    def plan_request(text):
        settings = Settings(robots=1, seed=0, heuristics=frozenset(), timeout=5)
        return PlanRequest(EDITOR_SPEC, settings, spec_text=text, spec_file="s.hltl", world="office")

    for text in (SPEC, SPEC.replace("dispse", "dispose"), "@world none\n" + SPEC, "@world office\n" + SPEC):
        editor_ok = live.check(text, "s.hltl", "office").ok
        try:
            plan_request(text).build()
            plan_ok = True
        except SpecError:
            plan_ok = False
        except HltlError:  # @world none: checked, but there is nothing to plan on
            plan_ok = editor_ok and "@world none" in text
        assert plan_ok == editor_ok, text


def test_bundled_worlds_are_listed():
    assert "office" in bundled_world_names()

"""One set of plan defaults: the shared ones, then a scenario's, then what the user gives;
``hltl plan`` and the app's plan form plan the same thing when nothing is changed."""

from __future__ import annotations

import io
import json
from contextlib import redirect_stdout

import pytest

from hltl.planner import bundled_scenarios, load_scenario
from hltl.planner.errors import ScenarioError
from hltl.planner.settings import DEFAULT_ROBOTS, DEFAULT_SEED, DEFAULT_TIMEOUT, Settings, settings_for
from tests.conftest import ROOT


def cli_plan(*args: str) -> dict:
    from hltl.tui.cli import main

    out = io.StringIO()
    with redirect_stdout(out):
        assert main(["plan", *args, "--json"]) == 0
    return json.loads(out.getvalue())


def test_a_scenario_gives_its_team_and_options():
    scenario = load_scenario(bundled_scenarios()["scenario1"])
    settings = settings_for(scenario)
    assert (settings.robots, settings.seed, settings.starts) == (scenario.count, scenario.seed, None) == (6, 0, None)
    assert settings.objective == "sum" and settings.timeout == DEFAULT_TIMEOUT


def test_override_keeps_what_is_not_given_and_resamples_a_new_team():
    given = Settings(starts=((3, 2), (20, 6)), weight=3.0)
    assert given.override(weight=None, omega=0.5).starts == ((3, 2), (20, 6))
    assert given.override(seed=4).starts is None  # a new seed samples the team again
    assert given.override(starts=((3, 2),)).robots == 1
    assert given.override(weight=None).weight == 3.0


def test_the_help_says_the_defaults_the_planner_uses():
    from hltl.tui.cli.plan import DEFAULTS_SAID

    assert DEFAULTS_SAID == {"robots": DEFAULT_ROBOTS, "seed": DEFAULT_SEED, "timeout": DEFAULT_TIMEOUT,
                             "omega": Settings().omega}


def test_a_spec_on_a_world_plans_the_shared_default_team():
    """`hltl plan --world office spec` planned 1 robot where the app planned 6."""
    data = cli_plan("--world", "office", str(ROOT / "samples/specs/scenario1.hltl"))
    assert len(data["robots"]) == DEFAULT_ROBOTS == 6


@pytest.mark.parametrize("text, words", [
    ("planner: {heuristics: fast}\n", "planner.heuristics: must be all, none or a list"),
    ("planner: {omega: 2}\n", "planner.omega: must be a number between 0 and 1, not 2"),
    ("planner: {speed: 3}\n", "planner: unknown key 'speed'; expected one of: heuristics, objective, "
     "weight, omega, timeout"),
    ("planner: {timeout: 0}\n", "planner.timeout: must be a positive number"),
    ("planner: {objectiv: sum}\n", "planner: unknown key 'objectiv' (did you mean 'objective'?)"),
])
def test_a_scenarios_planner_defaults_are_checked_at_their_line(tmp_path, text, words):
    scenario = tmp_path / "s.yaml"
    base = (ROOT / "samples/scenarios/scenario1.yaml").read_text().replace("../", f"{ROOT}/samples/")
    scenario.write_text(base.split("planner:")[0] + text)
    with pytest.raises(ScenarioError) as raised:
        load_scenario(scenario)
    place = raised.value.diagnostics[0]
    assert words in place.message and place.line == base.split("planner:")[0].count("\n") + 1


def _scenario_problems(tmp_path, text: str) -> list[str]:
    scenario = tmp_path / "s.yaml"
    scenario.write_text(text.replace("../", f"{ROOT}/samples/"))
    with pytest.raises(ScenarioError) as raised:
        load_scenario(scenario)
    return [d.render().splitlines()[0].removeprefix(f"{scenario}:") for d in raised.value.diagnostics]


def test_a_misspelt_scenario_key_is_named_with_the_key_it_resembles(tmp_path):
    text = (ROOT / "samples/scenarios/scenario1.yaml").read_text().replace("robots:", "robot:")
    assert _scenario_problems(tmp_path, text) == [
        "6:1: error: unknown key 'robot' (did you mean 'robots'?); expected one of: name, description, world, "
        "spec, robots, planner"]


def test_a_scenario_value_of_the_wrong_type_says_what_it_must_be(tmp_path):
    text = (ROOT / "samples/scenarios/scenario1.yaml").read_text().replace("count: 6 ", "count: six")
    assert _scenario_problems(tmp_path, text) == [
        '7:10: error: robots.count: must be a positive integer, not "six"']


def test_every_problem_in_a_scenario_is_reported_together_in_file_order(tmp_path):
    text = ("name: s\nspec: 7\nrobots: {count: 2, sead: 1}\nplanner: {omega: 2}\n")
    assert _scenario_problems(tmp_path, text) == [
        "1:1: error: missing key 'world'",
        "2:7: error: spec: must be a file name (relative to the scenario), not 7",
        "3:20: error: robots: unknown key 'sead' (did you mean 'seed'?); expected one of: count, seed, group, "
        "starts",
        "4:18: error: planner.omega: must be a number between 0 and 1, not 2"]

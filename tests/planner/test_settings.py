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
    ("planner: {heuristics: fast}\n", "'heuristics' must be all, none or a list"),
    ("planner: {omega: 2}\n", "'omega' must be a number between 0 and 1"),
    ("planner: {speed: 3}\n", "unknown key 'speed'"),
    ("planner: {timeout: 0}\n", "'timeout' must be a positive number"),
])
def test_a_scenarios_planner_defaults_are_checked_at_their_line(tmp_path, text, words):
    scenario = tmp_path / "s.yaml"
    base = (ROOT / "samples/scenarios/scenario1.yaml").read_text().replace("../", f"{ROOT}/samples/")
    scenario.write_text(base.split("planner:")[0] + text)
    with pytest.raises(ScenarioError) as raised:
        load_scenario(scenario)
    place = raised.value.diagnostics[0]
    assert words in place.message and place.line == base.split("planner:")[0].count("\n") + 1

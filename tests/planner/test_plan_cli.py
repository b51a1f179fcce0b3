"""``hltl plan`` end to end, through ``main(argv)``: JSON schema, errors, exit codes."""

from __future__ import annotations

import json

from tests.cli import hltl
from tests.conftest import ROOT

STEP_KEYS = {"cell", "mode", "action", "labels", "spec"}


def test_scenario_json_schema():
    done = hltl("plan", "samples/scenarios/scenario1.yaml", "--json", "--robots", "3", "--seed", "2")
    data = json.loads(done.stdout)
    assert set(data) == {"status", "objective", "cost", "total_cost", "makespan", "horizon",
                         "runtime_s", "verified", "robots", "steps", "search"}
    assert data["status"] == "solved" and data["verified"] is True
    assert data["objective"] == "sum" and data["cost"] == data["total_cost"]
    assert len(data["robots"]) == 3 and set(data["robots"][0]) == {"name", "start"}
    assert len(data["steps"]) == data["horizon"] + 1
    assert all(len(instant) == 3 for instant in data["steps"])
    assert set(data["steps"][0][0]) == STEP_KEYS
    assert set(data["search"]) == {"expanded", "generated", "cost", "lower_bound", "optimal"}
    assert data["search"]["optimal"] is False and data["search"]["lower_bound"] is None  # heuristics: all


def test_spec_with_world_and_starts_and_minmax():
    done = hltl("plan", "--world", "samples/worlds/office.yaml", "samples/specs/scenario2.hltl",
                "--starts", "3,2 20,2", "--objective", "minmax", "--omega", "0.5", "--json")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert [r["start"] for r in data["robots"]] == [[3, 2], [20, 2]]
    assert data["objective"] == "minmax"


def test_rich_output_shows_map_and_timeline():
    done = hltl("plan", "samples/scenarios/scenario1.yaml", "--robots", "2")
    assert "verified" in done.stdout and "timeline" in done.stdout and "phi2_1" in done.stdout


def test_infeasible_exit_code(tmp_path):
    spec = tmp_path / "never.hltl"
    spec.write_text("root = F a\na = F (d5 & d7)\n")
    done = hltl("plan", "--world", "samples/worlds/office.yaml", str(spec), "--starts", "26,6",
                "--heuristics", "none", "--json", check_rc=3)
    data = json.loads(done.stdout)
    assert data["status"] == "infeasible" and data["steps"] == [] and data["cost"] is None


def test_timeout_status():
    done = hltl("plan", "samples/scenarios/scenario3.yaml", "--heuristics", "none", "--timeout", "0.3",
                "--json", check_rc=3)
    assert json.loads(done.stdout)["status"] == "timeout"


def test_unknown_proposition_is_an_input_error(tmp_path):
    spec = tmp_path / "bad.hltl"
    spec.write_text("root = F a\na = F (d5 & teleport)\n")
    done = hltl("plan", "--world", "samples/worlds/office.yaml", str(spec), check_rc=1)
    assert "teleport" in done.stderr and "bad.hltl:2" in done.stderr


def test_broken_scenario_reports_line(tmp_path):
    scenario = tmp_path / "s.yaml"
    scenario.write_text("world: nowhere.yaml\nspec: x.hltl\n")
    done = hltl("plan", str(scenario), check_rc=1)
    assert "s.yaml:1" in done.stderr and "no such file" in done.stderr


def test_usage_errors(tmp_path):
    spec = tmp_path / "no_world.hltl"
    spec.write_text("root = F a\na = F d5\n")
    hltl("plan", str(spec), check_rc=2)          # no --world and no @world line
    hltl("plan", "samples/scenarios/scenario1.yaml", "--heuristics", "magic", check_rc=2)


def test_nonsense_option_values_are_usage_errors():
    for option, value, words in [("--robots", "0", "at least 1"), ("--robots", "-1", "at least 1"),
                                 ("--omega", "2", "between 0 and 1"), ("--weight", "-1", "negative"),
                                 ("--timeout", "0", "positive")]:
        result = hltl("plan", "samples/scenarios/scenario1.yaml", option, value, check_rc=2)
        assert words in result.stderr, (option, value, result.stderr)


def test_bundled_scenarios_and_worlds_by_name(tmp_path):
    by_name = hltl("plan", "scenario1", "--robots", "2", "--json", cwd=tmp_path)
    assert json.loads(by_name.stdout)["verified"]
    spec = str(ROOT / "samples/specs/scenario2.hltl")
    with_world = hltl("plan", "--world", "office", spec, "--robots", "2", "--json", cwd=tmp_path)
    assert json.loads(with_world.stdout)["status"] == "solved"


def test_a_scenario_file_with_latin1_bytes_names_the_file_and_the_byte(tmp_path):
    scenario = tmp_path / "büro.yaml"
    text = (ROOT / "samples/scenarios/scenario1.yaml").read_text().replace("../", f"{ROOT}/samples/")
    scenario.write_bytes(("# Büro: the office\n" + text).encode("latin-1"))
    done = hltl("plan", str(scenario), check_rc=1)
    assert "Traceback" not in done.stderr
    assert f"{scenario}:1:4" in done.stderr and "byte 0xfc (at byte 3)" in done.stderr


LOOPED = {
    "world": ("samples/worlds/office.yaml", "grid: &g [*g]\n"),
    "scenario": ("samples/scenarios/scenario1.yaml", "robots: &r {count: *r}\n"),
}


def test_world_and_scenario_files_refuse_cyclic_aliases(tmp_path):
    for kind, (_, text) in LOOPED.items():
        path = tmp_path / f"{kind}.yaml"
        path.write_text(text)
        args = ("plan", str(path)) if kind == "scenario" else ("plan", "--world", str(path),
                                                               "samples/specs/scenario1.hltl")
        done = hltl(*args, check_rc=1)
        assert f"{path}:1:" in done.stderr and "cycle" in done.stderr, done.stderr

"""Plans as a robot would execute them, and the planner's promises about time and status.

The reported cost is recomputed from the JSON steps alone (1 for moving plus 1 for any
action but ``default``, per robot and instant); idle robots take ``default`` in place
once their part is done; waits a robot must pay for are shown and counted.
"""

from __future__ import annotations

import time

import pytest

from hltl.grammar import load_spec
from hltl.planner import (PlanOptions, bundled_scenarios, load_scenario, make_problem, parse_heuristics,
                     parse_world, plan, result_json, robots_at)

# flat 1∧2∧3's automaton takes minutes (docs/automata.md), past a test's time; all others are planned
# flat 1∧3 and 2∧3 plan in tens of seconds each (three seeds): the slow suite's
PLANNED = [pytest.param(name, marks=[pytest.mark.slow] if name in {"flat13", "flat23"} else [])
           for name in bundled_scenarios() if name != "flat123"]


def _json_cost(steps) -> list[int]:
    """Per robot: the cost of its steps as written in the JSON."""
    costs = [0] * len(steps[0])
    for before, after in zip(steps, steps[1:]):
        for r, (a, b) in enumerate(zip(before, after)):
            costs[r] += (a["cell"] != b["cell"]) + (b["action"] != "default")
    return costs


def _after_last_work(steps, r: int):
    last = max(t for t, instant in enumerate(steps) if instant[r]["spec"] is not None)
    return [instant[r] for instant in steps[last + 1:]]


@pytest.mark.parametrize("name", PLANNED)
def test_the_reported_cost_is_the_cost_of_the_steps_as_laid_out(name):
    scenario = load_scenario(bundled_scenarios()[name])
    for seed in (0, 1, 2):
        problem = make_problem(scenario.world, scenario.spec, scenario.team(seed=seed))
        result = plan(problem, PlanOptions(timeout=120))
        data = result_json(result, problem.robots)
        assert data["status"] == "solved" and data["verified"], (seed, result.message)
        per_robot = _json_cost(data["steps"])
        assert sum(per_robot) == data["total_cost"] == data["cost"], (seed, per_robot)
        assert tuple(per_robot) == result.plan.costs
        for r in range(len(problem.robots)):
            if any(instant[r]["spec"] for instant in data["steps"]):
                idle = _after_last_work(data["steps"], r)
                assert all(step["action"] == "default" for step in idle[1:]), (seed, r, idle[:3])


WAITING = ('grid: ["*.......*"]\nregions: {a: [[1, 1]], b: [[9, 1]]}\n'
           "actions: {initial_mode: x, transitions: [[x, camera, cam], [cam, photo, cam]]}\n")


@pytest.mark.parametrize("heuristics", ["none", "bound", "all"])
def test_a_robot_that_must_wait_in_a_mode_pays_for_what_it_does_meanwhile(heuristics):
    """r1 turns its camera on (p), must wait while r2 walks to b (q), then takes the photo (s).
    The model lets it hold its camera for free; a real robot drops to default and turns the
    camera on again: one more than the search's cost, shown in the steps and counted."""
    world = parse_world(WAITING)
    spec = load_spec("root = F (p & F (q & F s))\np = F (a & camera)\nq = F b\ns = F (a & photo)\n")
    problem = make_problem(world, spec, robots_at(world, [(1, 1), (5, 1)]))
    result = plan(problem, PlanOptions(heuristics=parse_heuristics(heuristics)))
    assert result.status == "solved" and result.verified, result.problems
    assert result.search_cost == 6 and result.plan.total_cost == 7
    r1 = [instant[0] for instant in result.plan.steps]
    assert [s.action for s in r1] == ["default", "camera", "default", "default", "default", "camera", "photo"]
    assert [s.spec for s in r1] == [None, "p", None, None, None, None, "s"]
    data = result_json(result, problem.robots)
    assert sum(_json_cost(data["steps"])) == data["cost"] == 7
    assert data["search"]["cost"] == 6
    assert data["search"]["optimal"] is (heuristics != "all")


_TIMED_PLAN = """
import sys, time
from hltl.planner import PlanOptions, bundled_scenarios, load_scenario, make_problem, parse_heuristics, plan
name, robots, heuristics, budget = sys.argv[1], int(sys.argv[2]), sys.argv[3], float(sys.argv[4])
scenario = load_scenario(bundled_scenarios()[name])
problem = make_problem(scenario.world, scenario.spec, scenario.team(count=robots, seed=0))
started = time.perf_counter()
result = plan(problem, PlanOptions(heuristics=parse_heuristics(heuristics), timeout=budget))
print(time.perf_counter() - started, result.status, result.plan is None)
"""


@pytest.mark.parametrize("name, robots, heuristics, budget", [
    ("flat12", 2, "none", 3.0),     # the automata take part of the budget, the search the rest
    ("scenario3", 6, "none", 1.0),  # the search alone
    ("flat3", 2, "bound", 2.0),     # the bound's tables alone
])
@pytest.mark.slow  # over 3 s: make test-slow
def test_the_timeout_is_one_budget_for_automata_tables_and_search(name, robots, heuristics, budget):
    """Timed in a fresh interpreter, as a user's `hltl plan` is: the worker's heap, grown by the
    tests before this one, would charge its garbage collections to the planner."""
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", _TIMED_PLAN, name, str(robots), heuristics, str(budget)],
                          capture_output=True, text=True, timeout=120, check=True)
    seconds, status, no_plan = done.stdout.split()
    assert float(seconds) < budget + 1
    assert status == "timeout" and no_plan == "True"


@pytest.mark.slow  # over 3 s: make test-slow
def test_hltl_plan_returns_within_its_timeout_plus_a_second():
    from tests.cli import hltl

    started = time.perf_counter()
    done = hltl("plan", "flat12", "--robots", "2", "--heuristics", "none", "--timeout", "3", "--json", check_rc=3)
    assert time.perf_counter() - started < 4
    assert '"status": "timeout"' in done.stdout


def test_a_plan_that_fails_verification_is_never_solved(monkeypatch):
    from hltl.planner import planning

    monkeypatch.setattr(planning, "verify_plan", lambda *args: ("a broken plan",))
    scenario = load_scenario(bundled_scenarios()["scenario1"])
    problem = make_problem(scenario.world, scenario.spec, scenario.team(count=2, seed=0))
    result = plan(problem)
    assert result.status == "unverified" and not result.verified and result.problems == ("a broken plan",)
    assert result_json(result, problem.robots)["status"] == "unverified"


@pytest.mark.parametrize("options, status", [
    (dict(max_expanded=3), "node-budget"),
    (dict(timeout=1e-9), "timeout"),
])
def test_the_json_keeps_every_reason_a_search_stopped_apart(options, status):
    scenario = load_scenario(bundled_scenarios()["scenario3"])
    problem = make_problem(scenario.world, scenario.spec, scenario.team(count=6, seed=0))
    result = plan(problem, PlanOptions(heuristics=frozenset(), **options))
    assert result_json(result, problem.robots)["status"] == status
    cancelled = plan(problem, PlanOptions(heuristics=frozenset()), cancel=lambda: True)
    assert result_json(cancelled, problem.robots)["status"] == "cancelled"

"""The verifier catches every kind of broken plan (it must, to be trusted)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from hltl.planner import PlanOptions, bundled_scenarios, load_scenario, make_problem, plan, verify_plan
from hltl.planner.plan import RobotStep


@pytest.fixture(scope="module")
def solved():
    scenario = load_scenario(bundled_scenarios()["scenario1"])
    problem = make_problem(scenario.world, scenario.spec, scenario.team(count=2, seed=0))
    result = plan(problem, PlanOptions())
    assert result.verified
    return problem, result.plan


def _busy(plan_):
    """(instant, robot) of the first working step."""
    return next((t, r) for t, instant in enumerate(plan_.steps) for r, s in enumerate(instant) if s.spec)


def _edit(plan_, t, r, step):
    steps = [list(instant) for instant in plan_.steps]
    steps[t][r] = step
    return replace(plan_, steps=tuple(tuple(instant) for instant in steps))


def test_valid_plan_passes(solved):
    problem, plan_ = solved
    assert verify_plan(plan_, problem.world, problem.spec) == ()


def test_teleport_is_caught(solved):
    problem, plan_ = solved
    t, r = _busy(plan_)
    step = plan_.steps[t][r]
    far = (30, 2) if step.cell != (30, 2) else (2, 2)
    bad = _edit(plan_, t, r, replace(step, cell=far, labels=problem.world.labels(far, step.action)))
    assert any("not a neighbouring free cell" in p for p in verify_plan(bad, problem.world, problem.spec))


def test_action_outside_its_region_is_caught(solved):
    problem, plan_ = solved
    t, r = _busy(plan_)
    step = plan_.steps[t][r]
    before = plan_.steps[t - 1][r]
    fake = RobotStep(before.cell, "bd", "dispose", problem.world.labels(before.cell, "dispose"), step.spec)
    problems = verify_plan(_edit(plan_, t, r, fake), problem.world, problem.spec)
    assert any("dispose" in p for p in problems)


def test_wrong_labels_are_caught(solved):
    problem, plan_ = solved
    t, r = _busy(plan_)
    bad = _edit(plan_, t, r, replace(plan_.steps[t][r], labels=frozenset({"d5", "dispose"})))
    assert any("labels" in p for p in verify_plan(bad, problem.world, problem.spec))


def test_wrong_costs_are_caught(solved):
    problem, plan_ = solved
    bad = replace(plan_, costs=tuple(c + 1 for c in plan_.costs))
    assert any("do not add up" in p for p in verify_plan(bad, problem.world, problem.spec))


def test_wrong_start_is_caught(solved):
    problem, plan_ = solved
    first = plan_.steps[0][0]
    moved = (first.cell[0] + 1, first.cell[1])
    bad = _edit(plan_, 0, 0, replace(first, cell=moved, labels=problem.world.labels(moved, first.action)))
    assert any("start state" in p for p in verify_plan(bad, problem.world, problem.spec))


def test_unassigned_work_does_not_satisfy(solved):
    problem, plan_ = solved
    # the same moves with nobody working on a leaf: no leaf word, no satisfaction
    idle = tuple(tuple(replace(s, spec=None) for s in instant) for instant in plan_.steps)
    bad = replace(plan_, steps=idle)
    problems = verify_plan(bad, problem.world, problem.spec)
    assert problems, "idle robots must not satisfy the spec"


def test_truncated_plan_does_not_satisfy(solved):
    problem, plan_ = solved
    cut = replace(plan_, steps=plan_.steps[:-3])
    cut = replace(cut, costs=_costs(cut, problem.world))
    assert any("not satisfied" in p for p in verify_plan(cut, problem.world, problem.spec))


def test_unknown_leaf_is_caught(solved):
    problem, plan_ = solved
    t, r = _busy(plan_)
    bad = _edit(plan_, t, r, replace(plan_.steps[t][r], spec="phi9_9"))
    assert any("not a leaf spec" in p for p in verify_plan(bad, problem.world, problem.spec))


def _costs(plan_, world):
    from hltl.planner.transition import step_cost

    costs = [0] * len(plan_.robots)
    for t in range(1, len(plan_.steps)):
        for r, (a, b) in enumerate(zip(plan_.steps[t - 1], plan_.steps[t])):
            costs[r] += step_cost(world, a.cell, b.cell, b.action)
    return tuple(costs)

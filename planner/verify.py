"""Checking a plan against its world and spec, independently of the search.

Uses only the world's own rules (cells, moves, action model, labels) and the
language core's semantics (output words, Alg. 1) -- never the search's tables
or automata -- so a bug there cannot hide itself here.
"""

from __future__ import annotations

from hltl.grammar.semantics import satisfies
from hltl.planner.plan import Plan, RobotStep
from hltl.planner.transition import step_cost
from hltl.planner.world import World

__all__ = ["verify_plan", "check_moves", "check_spec"]


def verify_plan(plan: Plan, world: World, spec) -> tuple[str, ...]:
    """Every problem found; an empty tuple means the plan is valid."""
    problems = list(check_moves(plan, world))
    if not problems:
        problems += check_spec(plan, spec)
    return tuple(problems)


def check_moves(plan: Plan, world: World):
    """Start states, each step's move, action, mode, precondition, labels and the costs.

    Every instant is a step of the robot, idle ones too (no robot stands still for free
    except by taking ``default`` where its mode allows it)."""
    if not plan.steps:
        yield "the plan has no instants"
        return
    costs = [0] * len(plan.robots)
    for r, robot in enumerate(plan.robots):
        first = plan.steps[0][r]
        start = (robot.start, world.actions.initial_mode, world.actions.default)
        if (first.cell, first.mode, first.action) != start:
            yield f"{robot.name} does not begin in its start state {start}"
        yield from _labels(world, robot.name, 0, first)
        for t in range(1, len(plan.steps)):
            before, after = plan.steps[t - 1][r], plan.steps[t][r]
            yield from _labels(world, robot.name, t, after)
            problem = _step_problem(world, robot.group, before, after)
            if problem:
                yield f"{robot.name} at instant {t}: {problem}"
            else:
                costs[r] += step_cost(world, before.cell, after.cell, after.action)
    if tuple(costs) != tuple(plan.costs):
        yield f"robot costs {list(plan.costs)} do not add up; the steps cost {costs}"


def _labels(world: World, name: str, t: int, step: RobotStep):
    expected = world.labels(step.cell, step.action)
    if step.labels != expected:
        yield f"{name} at instant {t}: labels {sorted(step.labels)} should be {sorted(expected)}"


def _step_problem(world: World, group: str, before: RobotStep, after: RobotStep) -> str | None:
    if after.cell not in world.moves(before.cell):
        return f"moves from {list(before.cell)} to {list(after.cell)}, not a neighbouring free cell"
    model = world.actions
    if after.action not in world.group(group).actions:
        return f"action '{after.action}' is not available to group '{group}'"
    if (after.action, after.mode) not in model.successors(before.mode):
        return f"no action '{after.action}' from mode '{before.mode}' to mode '{after.mode}'"
    if not model.allowed_at(after.action, world.regions_at(before.cell)):
        return f"action '{after.action}' is not allowed at {list(before.cell)}"
    return None


def check_spec(plan: Plan, spec):
    """The hierarchy holds on the plan's state-specification sequence (Alg. 1)."""
    known = set(spec.leaves)
    for t, instant in enumerate(plan.steps):
        for step in instant:
            if step.spec is not None and step.spec not in known:
                yield f"instant {t} names '{step.spec}', which is not a leaf spec"
                return
    formulas = {name: spec.formula(name) for name in spec.names}
    children = {name: spec.children(name) for name in spec.names}
    if not satisfies(formulas, children, spec.root, plan.state_spec_sequence()):
        yield f"the root spec '{spec.root}' is not satisfied by the plan (output words, Alg. 1)"

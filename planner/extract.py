"""From a searched path to plans laid out in time (the paper's Alg. 5).

The path is sequential: one robot step per in-spec transition.  Inter-spec
switches cut it into segments, each on one leaf.  Three layouts, from most to
least parallel:

* ``packed``: each segment starts as soon as its robots are free, earlier
  segments of the same leaf have ended and the leaves it must follow (the
  temporal order read from the non-leaf automata) have ended;
* ``segments``: Alg. 5 -- segments one after another, the robots of a segment
  in parallel from its start;
* ``sequential``: the path itself, one step per instant; it satisfies the spec
  by construction of the team model.

``extract_plans`` yields them in that order; the caller keeps the first that
verifies.
"""

from __future__ import annotations

from hltl.planner.idle import settle, wait
from hltl.planner.plan import Plan, RobotStep
from hltl.planner.problem import Robot
from hltl.planner.transition import TransitionSystem, step_cost
from hltl.planner.world import World

__all__ = ["path_steps", "segments", "extract_plans", "LAYOUTS"]

LAYOUTS = ("packed", "segments", "sequential")

Step = tuple[int, int, int]  # (robot, leaf, new robot state id)


def path_steps(path: tuple) -> list[Step | None]:
    """In-spec transitions of a path in order; None marks an inter-spec switch."""
    out: list[Step | None] = []
    for a, b in zip(path, path[1:]):
        if (a[0], a[1]) == (b[0], b[1]):
            out.append((b[0], b[1], b[2][b[0]]))
        elif a[1] != b[1]:
            out.append(None)
    return out


def segments(steps: list[Step | None]) -> list[list[Step]]:
    """Maximal runs of steps without an inter-spec switch (each on a single leaf)."""
    runs: list[list[Step]] = [[]]
    for step in steps:
        if step is None:
            runs.append([])
        else:
            runs[-1].append(step)
    return [run for run in runs if run]


def extract_plans(path, world: World, robots: tuple[Robot, ...], systems: tuple[TransitionSystem, ...],
                  starts: tuple[int, ...], leaf_names: tuple[str, ...], precedes: tuple[int, ...]):
    """``(layout, Plan)`` for each layout, most parallel first (a layout in which some robot
    cannot idle as the action model allows is left out)."""
    steps = path_steps(path)
    runs = segments(steps)
    layouts = {
        "packed": lambda: _packed(runs, len(robots), precedes),
        "segments": lambda: _by_segments(runs, len(robots)),
        "sequential": lambda: _sequential([s for s in steps if s is not None], len(robots)),
    }
    for name in LAYOUTS:
        laid_out = _to_plan(layouts[name](), name, world, robots, systems, starts, leaf_names)
        if laid_out is not None:
            yield name, laid_out


# --- layouts: per robot, a dict instant -> (state id, leaf) of its working instants ----

def _sequential(steps: list[Step], n: int):
    timeline = [dict() for _ in range(n)]
    for t, (r, leaf, s) in enumerate(steps, start=1):
        timeline[r][t] = (s, leaf)
    return timeline, len(steps)


def _by_segments(runs: list[list[Step]], n: int):
    timeline = [dict() for _ in range(n)]
    now = 0
    for run in runs:
        now = _place(run, now, timeline)
    return timeline, now


def _packed(runs: list[list[Step]], n: int, precedes: tuple[int, ...]):
    timeline = [dict() for _ in range(n)]
    robot_free = [0] * n
    leaf_end: dict[int, int] = {}
    horizon = 0
    for run in runs:
        leaf = run[0][1]
        start = max([robot_free[r] for r, _, _ in run] + [leaf_end.get(leaf, 0)] +
                    [end for other, end in leaf_end.items() if precedes[leaf] >> other & 1])
        end = _place(run, start, timeline, robot_free)
        leaf_end[leaf] = end
        horizon = max(horizon, end)
    return timeline, horizon


def _place(run: list[Step], start: int, timeline, robot_free=None) -> int:
    """Each robot's steps of ``run`` from ``start + 1`` on, in parallel; returns the end."""
    clock: dict[int, int] = {}
    for r, leaf, s in run:
        t = clock.get(r, start) + 1
        clock[r] = t
        timeline[r][t] = (s, leaf)
    if robot_free is not None:
        for r, t in clock.items():
            robot_free[r] = t
    return max(clock.values())


def _to_plan(layout, name, world, robots, systems, starts, leaf_names) -> Plan | None:
    """The plan as executed: working steps where the layout put them, real idle steps between
    (``hltl.planner.idle``); costs are those of the steps.  None when some robot cannot idle."""
    timeline, horizon = layout
    steps = [[None] * len(robots) for _ in range(horizon + 1)]
    costs = []
    for r, (ts, robot) in enumerate(zip(systems, robots)):
        trace = _executed(world, world.group(robot.group), ts, starts[r], timeline[r], horizon)
        if trace is None:
            return None
        cost = 0
        for t, (state, leaf) in enumerate(trace):
            cell, mode, action = state
            if t:
                cost += step_cost(world, trace[t - 1][0][0], cell, action)
            steps[t][r] = RobotStep(cell, mode, action, world.labels(cell, action),
                                    None if leaf is None else leaf_names[leaf])
        costs.append(cost)
    return Plan(robots, tuple(tuple(instant) for instant in steps), tuple(costs), name, world.actions.default)


def _executed(world, group, ts: TransitionSystem, start: int, working: dict, horizon: int):
    """One robot's ``(state, leaf or None)`` per instant, or None if an idle gap has no steps."""
    trace = [(ts.states[start], None)]
    for t in sorted(working):
        state_id, leaf = working[t]
        target = ts.states[state_id]
        fill = wait(world, group, trace[-1][0], t - len(trace), target)
        if fill is None:
            return None
        trace += [(state, None) for state in fill] + [(target, leaf)]
    fill = settle(world, group, trace[-1][0], horizon + 1 - len(trace))
    if fill is None:
        return None
    return trace + [(state, None) for state in fill]

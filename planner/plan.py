"""Plans: state-specification sequences with robot states spelled out.

``steps[t][r]`` is robot ``r`` at instant ``t``: its cell, mode, the action it
has just taken, its labels and the leaf spec it works on (None: idle, the
paper's epsilon).  A robot that is idle and unchanged from ``t-1`` to ``t`` is
*holding*: it waits in its full state at no cost, as robots do while others
work.  Every other change is one step of its transition system.
"""

from __future__ import annotations

from dataclasses import dataclass

from grammar.semantics import StateSpec
from planner.problem import Robot
from planner.search import objective_value
from planner.world import Cell

__all__ = ["RobotStep", "Plan", "PlanResult", "is_hold", "result_json"]


@dataclass(frozen=True)
class RobotStep:
    cell: Cell
    mode: str
    action: str
    labels: frozenset[str]
    spec: str | None

    def same_state(self, other: "RobotStep") -> bool:
        return (self.cell, self.mode, self.action) == (other.cell, other.mode, other.action)

    def as_json(self) -> dict:
        return {"cell": list(self.cell), "mode": self.mode, "action": self.action,
                "labels": sorted(self.labels), "spec": self.spec}


def is_hold(before: RobotStep, after: RobotStep) -> bool:
    """An idle robot that stays in its full state: no transition, no cost."""
    return after.spec is None and before.same_state(after)


@dataclass(frozen=True)
class Plan:
    robots: tuple[Robot, ...]
    steps: tuple[tuple[RobotStep, ...], ...]
    costs: tuple[int, ...]          # per robot
    schedule: str = "sequential"    # how the searched path was laid out in time

    @property
    def total_cost(self) -> int:
        return sum(self.costs)

    @property
    def horizon(self) -> int:
        return len(self.steps) - 1

    @property
    def makespan(self) -> int:
        """The last instant at which some robot is still working or moving."""
        last = 0
        for t in range(1, len(self.steps)):
            if any(not is_hold(a, b) for a, b in zip(self.steps[t - 1], self.steps[t])):
                last = t
        return last

    def cost(self, objective: str = "sum", omega: float = 0.9) -> float:
        return objective_value(self.costs, objective, omega)

    def state_spec_sequence(self) -> list[list[StateSpec]]:
        """The plan as the language core's semantics reads it."""
        return [[StateSpec(step.labels, step.spec) for step in instant] for instant in self.steps]

    def leaf_timeline(self, robot: int) -> list[str | None]:
        return [instant[robot].spec for instant in self.steps]


@dataclass(frozen=True)
class PlanResult:
    """What ``planner.plan`` returns; ``plan`` is None unless ``status == "solved"``."""

    status: str              # solved | infeasible | timeout | node-budget | cancelled
    plan: Plan | None
    objective: str
    omega: float
    expanded: int
    generated: int
    runtime_s: float
    verified: bool = False
    problems: tuple[str, ...] = ()
    message: str = ""

    @property
    def cost(self) -> float | None:
        return None if self.plan is None else self.plan.cost(self.objective, self.omega)


def result_json(result: PlanResult, robots: tuple[Robot, ...]) -> dict:
    """The ``hltl plan --json`` document (schema in docs/planner.md)."""
    plan = result.plan
    return {
        "status": result.status if result.status in ("solved", "infeasible") else "timeout",
        "objective": result.objective,
        "cost": None if plan is None else round(plan.cost(result.objective, result.omega), 6),
        "total_cost": None if plan is None else plan.total_cost,
        "makespan": None if plan is None else plan.makespan,
        "horizon": None if plan is None else plan.horizon,
        "runtime_s": round(result.runtime_s, 6),
        "verified": result.verified,
        "robots": [{"name": r.name, "start": list(r.start)} for r in robots],
        "steps": [] if plan is None else [[s.as_json() for s in instant] for instant in plan.steps],
        "search": {"expanded": result.expanded, "generated": result.generated},
    }

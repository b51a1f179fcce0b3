"""Plans: state-specification sequences with robot states spelled out.

``steps[t][r]`` is robot ``r`` at instant ``t``: its cell, mode, the action it
has just taken, its labels and the leaf spec it works on (None: idle, the
paper's epsilon).  Every instant after the first is one step of the robot's
transition system, idle instants included (``hltl.planner.idle``: ``default`` in
place where the action model allows it, which is free), and the plan's costs
are those of its steps: 1 for moving plus 1 for any action but ``default``.
"""

from __future__ import annotations

from dataclasses import dataclass

from hltl.grammar.semantics import StateSpec
from hltl.planner.problem import Robot
from hltl.planner.search import objective_value
from hltl.planner.world import Cell

__all__ = ["RobotStep", "Plan", "PlanResult", "is_free", "result_json"]


@dataclass(frozen=True)
class RobotStep:
    cell: Cell
    mode: str
    action: str
    labels: frozenset[str]
    spec: str | None

    def as_json(self) -> dict:
        return {"cell": list(self.cell), "mode": self.mode, "action": self.action,
                "labels": sorted(self.labels), "spec": self.spec}


def is_free(before: RobotStep, after: RobotStep, default: str = "default") -> bool:
    """An idle step that costs nothing: the robot stays and takes the default action."""
    return after.spec is None and before.cell == after.cell and after.action == default


@dataclass(frozen=True)
class Plan:
    robots: tuple[Robot, ...]
    steps: tuple[tuple[RobotStep, ...], ...]
    costs: tuple[int, ...]          # per robot
    schedule: str = "sequential"    # how the searched path was laid out in time
    default: str = "default"        # the world's free idle action

    @property
    def total_cost(self) -> int:
        return sum(self.costs)

    @property
    def horizon(self) -> int:
        return len(self.steps) - 1

    @property
    def makespan(self) -> int:
        """The last instant at which some robot is still working, moving or paying."""
        last = 0
        for t in range(1, len(self.steps)):
            if any(not is_free(a, b, self.default) for a, b in zip(self.steps[t - 1], self.steps[t])):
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
    """What ``hltl.planner.plan`` returns; ``plan`` is None unless solved (or unverified)."""

    status: str              # solved | infeasible | timeout | node-budget | cancelled | unverified
    plan: Plan | None        # with "unverified": the layout that failed, for a look
    objective: str
    omega: float
    expanded: int
    generated: int
    runtime_s: float
    verified: bool = False
    problems: tuple[str, ...] = ()
    message: str = ""
    search_cost: float | None = None   # the searched path in the team models (idle robots free)
    lower_bound: float | None = None   # exact searches: no plan of the team models costs less
    optimal: bool = False              # exact search: search_cost is the team models' optimum

    @property
    def cost(self) -> float | None:
        return None if self.plan is None else self.plan.cost(self.objective, self.omega)


def result_json(result: PlanResult, robots: tuple[Robot, ...]) -> dict:
    """The ``hltl plan --json`` document (schema in docs/planner.md)."""
    plan = result.plan
    return {
        "status": result.status,
        "objective": result.objective,
        "cost": None if plan is None else round(plan.cost(result.objective, result.omega), 6),
        "total_cost": None if plan is None else plan.total_cost,
        "makespan": None if plan is None else plan.makespan,
        "horizon": None if plan is None else plan.horizon,
        "runtime_s": round(result.runtime_s, 6),
        "verified": result.verified,
        "robots": [{"name": r.name, "start": list(r.start)} for r in robots],
        "steps": [] if plan is None else [[s.as_json() for s in instant] for instant in plan.steps],
        "search": {"expanded": result.expanded, "generated": result.generated,
                   "cost": result.search_cost, "lower_bound": result.lower_bound,
                   "optimal": result.optimal},
    }

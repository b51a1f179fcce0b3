"""Proven optima: the planner's plan, then A* with the admissible bound for a cheaper one.

The default heuristics give a plan fast; its search cost ``U`` caps the proof:
A* (``--heuristics bound``) looks only for plans of the team models cheaper than
``U``.  If it finds none, ``U`` is the optimum; if it finds one, that one is
(A* with an admissible estimate returns an optimal path first); if time runs
out, the least priority still open is a proven lower bound and the gap to the
best plan says how close it got.

The optimum is the team models' (idle robots free, docs/planner.md): a lower
bound for every plan laid out in time, which pays for waits the action model
does not make free (``hltl.planner.idle``); ``best`` is the cheapest laid-out plan
found, so ``best - lower_bound`` is the whole gap.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

from hltl.planner.planning import PlanOptions, plan
from hltl.planner.problem import Problem

__all__ = ["Proof", "prove_optimum", "PROOF_SECONDS"]

PROOF_SECONDS = 60.0


@dataclass(frozen=True)
class Proof:
    proven: bool              # lower_bound is the optimum of the team models
    lower_bound: float | None  # no plan of the team models costs less (None: not even that)
    optimum: float | None     # the team models' optimum when proven
    best: int | None          # the cheapest plan found, as laid out (its steps' cost)
    planner: int | None       # the default heuristics' plan, as laid out
    planner_s: float
    proof_s: float            # the A* search (tables included)
    expanded: int

    @property
    def gap(self) -> float | None:
        return None if self.best is None or self.lower_bound is None else self.best - self.lower_bound

    def as_dict(self) -> dict:
        return {**asdict(self), "gap": self.gap}


def prove_optimum(problem: Problem, *, timeout: float = PROOF_SECONDS, heuristic_timeout: float = 60.0) -> Proof:
    """The planner's plan, then a bounded A* for a cheaper one (see the module)."""
    started = time.perf_counter()
    quick = plan(problem, PlanOptions(timeout=heuristic_timeout))
    planner_s = time.perf_counter() - started
    cap = quick.search_cost if quick.status == "solved" else None
    best = quick.plan.total_cost if quick.status == "solved" else None
    started = time.perf_counter()
    exact = plan(problem, PlanOptions(heuristics=frozenset({"bound"}), timeout=timeout, below=cap))
    proof_s = time.perf_counter() - started
    if exact.status == "solved":  # cheaper than the planner's: optimal
        best = exact.plan.total_cost if best is None else min(best, exact.plan.total_cost)
        return Proof(True, exact.search_cost, exact.search_cost, best, _cost(quick), planner_s, proof_s,
                     exact.expanded)
    if exact.status == "infeasible":  # nothing cheaper than the planner's (or no plan at all)
        return Proof(True, cap, cap, best, _cost(quick), planner_s, proof_s, exact.expanded)
    bound = exact.lower_bound if cap is None else min(exact.lower_bound or 0, cap)
    return Proof(False, bound, None, best, _cost(quick), planner_s, proof_s, exact.expanded)


def _cost(result) -> int | None:
    return result.plan.total_cost if result.status == "solved" else None

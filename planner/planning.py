"""The planner's entry point: problem and options in, verified plan (or a reason) out."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from planner import heuristics
from planner.extract import extract_plans
from planner.heuristics import parse_heuristics
from planner.heuristics.order import leaf_precedence
from planner.hierarchy import compile_hierarchy
from planner.plan import PlanResult
from planner.problem import Problem
from planner.search import SearchLimits, dijkstra_search, pareto_search
from planner.task import PlanningTask
from planner.team import TeamModel
from planner.transition import transition_system, world_letters
from planner.verify import verify_plan

__all__ = ["PlanOptions", "plan", "parse_heuristics", "DEFAULT_WEIGHT"]

DEFAULT_WEIGHT = 10.0


@dataclass(frozen=True)
class PlanOptions:
    heuristics: frozenset[str] = field(default_factory=lambda: frozenset(heuristics.DEFAULT))
    weight: float = DEFAULT_WEIGHT   # automaton guidance: cost units per unit of task progress
    distance_weight: float = 2.0     # cost-to-go estimate: 1 = A*-like, > 1 greedier
    objective: str = "sum"           # sum | minmax
    omega: float = 0.9               # min-max mix: omega * max + (1 - omega) * sum
    timeout: float | None = None
    max_expanded: int | None = None
    decomposition_seconds: float | None = 5.0  # per automaton; past it, a sound subset is used
    below: float | None = None       # search only for plans cheaper than this (with "bound": exact)


def plan(problem: Problem, options: PlanOptions = PlanOptions(), *, cancel=None, progress=None,
         to_dfa=None) -> PlanResult:
    """Search the hierarchical team models and return a verified plan or why there is none.

    ``to_dfa(formula)`` builds automata (default: ``planner.automata.ltlf_to_dfa``);
    ``cancel()`` is polled and ``progress(expanded, generated)`` called during the search.
    """
    started = time.perf_counter()
    common = dict(objective=options.objective, omega=options.omega)
    if to_dfa is None:
        from planner.automata import ltlf_to_dfa

        def to_dfa(formula):  # the time budget covers building the automata too
            return ltlf_to_dfa(formula, timeout=options.timeout, cancel=cancel)
    world, robots = problem.world, problem.robots
    from planner.automata.limits import AutomatonTooLarge, Budget

    budget = Budget(timeout=options.timeout, cancel=cancel)
    try:
        hierarchy = compile_hierarchy(problem.spec, world_letters(world), to_dfa,
                                      check=lambda: budget.check(0),
                                      decomposition_seconds=options.decomposition_seconds)
    except AutomatonTooLarge as error:  # out of time (or cancelled) building the automata
        status = "cancelled" if getattr(error, "cancelled", False) else "timeout"
        return PlanResult(status, None, expanded=0, generated=0,
                          runtime_s=time.perf_counter() - started,
                          message=_automata_stopped(error), **common)
    systems = tuple(transition_system(world, world.group(r.group)) for r in robots)
    starts = tuple(ts.start(world, r.start) for ts, r in zip(systems, robots))
    used = options.heuristics
    planning_task = PlanningTask(world, hierarchy, systems, starts)
    weights = {"automaton": options.weight, "distance": options.distance_weight,
               "bound": 1.0 if options.objective == "sum" else 1 - options.omega}
    prunes, guide = heuristics.build(used, planning_task, weights)
    task = TeamModel(planning_task, prunes)
    limits = SearchLimits(options.timeout, options.max_expanded, cancel, progress, options.below)
    if options.objective != "sum" and heuristics.admissible(used):  # exact min-max (A* with bound)
        found = pareto_search(task, len(robots), omega=options.omega, guide=guide, limits=limits)
    else:
        found = dijkstra_search(task, len(robots), objective=options.objective, omega=options.omega,
                                guide=guide, limits=limits)
    common.update(expanded=found.expanded, generated=found.generated)
    if found.status != "solved":
        return PlanResult(found.status, None, runtime_s=time.perf_counter() - started,
                          message=_why(found, hierarchy, used), **common)
    precedes = leaf_precedence(hierarchy)
    problems: tuple[str, ...] = ()
    for _, candidate in extract_plans(found.path, world, robots, systems, starts, hierarchy.names,
                                      precedes):
        problems = verify_plan(candidate, world, problem.spec)
        if not problems:
            return PlanResult("solved", candidate, runtime_s=time.perf_counter() - started,
                              verified=True, message=_approximations(hierarchy), **common)
    return PlanResult("solved", candidate, runtime_s=time.perf_counter() - started, verified=False,
                      problems=problems, message="the plan failed verification (a planner bug)", **common)


def _approximations(hierarchy) -> str:
    cut = [t.name for t in hierarchy.specs if not t.decomposition_exact]
    if not cut:
        return ""
    return (f"decomposition set(s) of {', '.join(cut)} cut short by their time budget: a subset was "
            "used, so robots hand over that spec at fewer points and the plan may cost more")


def _why(found, hierarchy, used) -> str:
    if found.status == "infeasible":
        pruned = used & {"order", "switch"}
        if pruned:
            return ("no plan exists in the team models pruned by the heuristic(s) "
                    f"{', '.join(sorted(pruned))}; without them the search is complete")
        return "no plan exists: the hierarchical team models have no path to the root's acceptance"
    return (f"search stopped ({found.status}) after {found.expanded} expansions, "
            f"{found.generated} generated nodes, {found.runtime_s:.2f} s")


def _automata_stopped(error) -> str:
    if error.cancelled:
        return f"cancelled while building the automata ({error.seconds:.1f} s)"
    if error.states_reached == 0:  # stopped in the decomposition sets, not in a construction
        return (f"the time budget ran out after {error.seconds:.1f} s while computing decomposition "
                "sets (their cost grows with the cube of an automaton's states)")
    # No state limit is set here: a construction stops for time (or the memory guard).
    return (f"the time budget ran out after {error.seconds:.1f} s while building the automata "
            f"({error.states_reached} states reached)")

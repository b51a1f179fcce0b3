"""The planner's entry point: problem and options in, verified plan (or a reason) out."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial

from hltl.grammar.budget import Budget, Stopped
from hltl.planner import heuristics
from hltl.planner.extract import extract_plans
from hltl.planner.heuristics import parse_heuristics
from hltl.planner.heuristics.order import leaf_precedence
from hltl.planner.hierarchy import compile_hierarchy
from hltl.planner.plan import PlanResult
from hltl.planner.problem import Problem
from hltl.planner.search import dijkstra_search, objective_value, pareto_search, status_of
from hltl.planner.task import PlanningTask
from hltl.planner.team import TeamModel
from hltl.planner.transition import transition_system, world_letters
from hltl.planner.verify import verify_plan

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
         to_dfa=None, diagrams=None) -> PlanResult:
    """Search the hierarchical team models and return a verified plan or why there is none.

    ``options.timeout`` is one budget for everything: automata, heuristic tables and
    search.  ``to_dfa(formula)`` builds automata (default: ``hltl.planner.automata.ltlf_to_dfa``
    within what is left of the budget, in ``diagrams``: an ``automata.Manager``, by default
    the shared one); ``cancel()`` is polled throughout and ``progress(expanded, generated)``
    called during the search.
    """
    clock = Budget(options.timeout, cancel=cancel)
    common = dict(objective=options.objective, omega=options.omega)
    try:
        hierarchy = _compile(problem, options, clock, to_dfa, diagrams)
    except Stopped as stop:  # out of time (or cancelled) building the automata
        status = "cancelled" if stop.cancelled else "timeout"
        return PlanResult(status, None, expanded=0, generated=0, runtime_s=clock.elapsed(),
                          message=_automata_stopped(stop), **common)
    world, robots = problem.world, problem.robots
    systems = tuple(transition_system(world, world.group(r.group)) for r in robots)
    starts = tuple(ts.start(world, r.start) for ts, r in zip(systems, robots))
    task = PlanningTask(world, hierarchy, systems, starts, partial(clock.check, "tables"))
    try:
        found = _search(task, options, clock, progress)
    except Stopped as stop:  # while the heuristics built their tables
        status = status_of(stop)
        return PlanResult(status, None, expanded=0, generated=0, runtime_s=clock.elapsed(),
                          message=f"{status} while the heuristics built their tables", **common)
    # exact for the team models: nothing pruned, no estimate above the cost, every hand-over point kept
    exact = heuristics.exact(options.heuristics) and all(t.decomposition_exact for t in hierarchy.specs)
    common.update(expanded=found.expanded, generated=found.generated,
                  lower_bound=found.lower_bound if exact else None)
    if found.status != "solved":
        return PlanResult(found.status, None, runtime_s=clock.elapsed(),
                          message=_why(found, options, clock.elapsed()), **common)
    common.update(search_cost=objective_value(found.costs, options.objective, options.omega), optimal=exact)
    return _laid_out(problem, task, found, clock, common)


def _compile(problem: Problem, options: PlanOptions, clock: Budget, to_dfa, diagrams):
    from hltl.planner.automata import ltlf_to_dfa
    from hltl.planner.automata.construction import PHASE

    if to_dfa is None:  # each automaton gets what is left of the one budget
        to_dfa = partial(ltlf_to_dfa, budget=clock, diagrams=diagrams)
    clock.check(PHASE)  # cached automata cost nothing, but the caller may have given up already
    return compile_hierarchy(problem.spec, world_letters(problem.world), to_dfa, check=partial(clock.check, PHASE),
                             decomposition_seconds=options.decomposition_seconds)


def _search(task: PlanningTask, options: PlanOptions, clock: Budget, progress):
    used = options.heuristics
    weights = {"automaton": options.weight, "distance": options.distance_weight,
               "bound": 1.0 if options.objective == "sum" else 1 - options.omega}
    prunes, guide = heuristics.build(used, task, weights)
    model = TeamModel(task, prunes)
    limits = dict(budget=clock, max_expanded=options.max_expanded, progress=progress, below=options.below)
    admissible = heuristics.admissible(used)
    if options.objective != "sum" and admissible:  # exact min-max (A* with bound)
        return pareto_search(model, task.num_robots, omega=options.omega, guide=guide, **limits)
    return dijkstra_search(model, task.num_robots, objective=options.objective, omega=options.omega,
                           guide=guide, reopen=admissible, **limits)


def _laid_out(problem: Problem, task: PlanningTask, found, clock: Budget, common: dict) -> PlanResult:
    """The cheapest layout of the searched path that verifies (the most parallel among equals);
    never "solved" without one.  Waits a robot pays for (``hltl.planner.idle``) can make a layout
    dearer than the search's cost."""
    h = task.hierarchy
    problems: tuple[str, ...] = ()
    candidate = None
    for candidate in _cheapest_first(extract_plans(found.path, problem.world, problem.robots, task.systems,
                                                   task.starts, h.names, leaf_precedence(h)), common):
        problems = verify_plan(candidate, problem.world, problem.spec)
        if not problems:
            return PlanResult("solved", candidate, runtime_s=clock.elapsed(), verified=True,
                              message=_approximations(h), **common)
    if candidate is None:
        problems = ("in every layout some robot has no step it can take while it waits",)
    return PlanResult("unverified", candidate, runtime_s=clock.elapsed(), verified=False, problems=problems,
                      message="the plan failed verification (a planner bug)", **common)


def _cheapest_first(layouts, common: dict):
    """Layouts cheapest first, the most parallel among equals.  No layout costs less than the
    search (waits cost nothing or more), so one that costs just that comes first at once, and
    the others are laid out only if it fails."""
    def cost(plan_):
        return plan_.cost(common["objective"], common["omega"])

    waiting = []
    for _, laid in layouts:
        if not waiting and cost(laid) <= common["search_cost"]:
            yield laid
        else:
            waiting.append(laid)
    yield from sorted(waiting, key=cost)


def _approximations(hierarchy) -> str:
    cut = [t.name for t in hierarchy.specs if not t.decomposition_exact]
    if not cut:
        return ""
    return (f"decomposition set(s) of {', '.join(cut)} cut short by their time budget: a subset was "
            "used, so robots hand over that spec at fewer points and the plan may cost more")


def _why(found, options: PlanOptions, seconds: float) -> str:
    used = options.heuristics
    if found.status == "infeasible":
        if options.below is not None:
            return f"no plan costs less than {options.below:g}"
        pruned = sorted(heuristics.pruning(used))
        if pruned:
            return ("no plan exists in the team models pruned by the heuristic(s) "
                    f"{', '.join(pruned)}; without them the search is complete")
        return "no plan exists: the hierarchical team models have no path to the root's acceptance"
    return (f"search stopped ({found.status}) after {found.expanded} expansions, "
            f"{found.generated} generated nodes, {found.runtime_s:.2f} s of search ({seconds:.2f} s in all)")


def _automata_stopped(stop: Stopped) -> str:
    from hltl.planner.automata.construction import stopped_by

    if stop.cancelled:
        return f"cancelled while building the automata ({stop.seconds:.1f} s)"
    if stop.states_reached == 0:  # stopped in the decomposition sets, not in a construction
        return (f"the time budget ran out after {stop.seconds:.1f} s while computing decomposition "
                "sets (for an automaton too big to take all its states at once)")
    # No state limit is set here: a construction stops for time or the memory guard.
    return (f"building the automata was {stopped_by(stop.reason)} after {stop.seconds:.1f} s "
            f"({stop.states_reached} states reached)")

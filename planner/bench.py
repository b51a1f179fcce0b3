"""Planner benchmarks: bundled scenarios over seeds, medians and means (``hltl bench plan``).

Each run samples the team's start cells with its seed, as in the paper's trials,
plans with the given options and records wall time, costs, horizon, search
effort and whether the plan verified.  Faces format the rows; nothing here prints.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import asdict, dataclass

from planner.planning import PlanOptions, parse_heuristics, plan
from planner.problem import make_problem
from planner.scenario import bundled_scenarios, load_scenario

__all__ = ["BenchRun", "BenchSummary", "run_plan_benchmark", "run_scenario", "summarise", "target_results",
           "REFERENCE", "DEFAULT_SCENARIOS"]

DEFAULT_SCENARIOS = ("scenario1", "scenario2", "scenario3", "scenario12", "scenario13", "scenario23",
                     "scenario123", "scenario1or2and3")

# The reference figures, 6 robots, all heuristics: (paper's own code here: median
# seconds, costs), (paper: seconds, mean cost); None where not reported.
REFERENCE = {
    "scenario1": ((3.5, "75-78"), (4.9, 69.0)),
    "scenario2": ((10.8, "84-107"), (7.0, 88.6)),
    "scenario3": ((23.4, "91-107"), (14.5, 97.1)),
    "scenario12": ((26.0, None), (16.4, 148.8)),
    "scenario13": ((43.0, None), (47.9, 166.4)),
    "scenario23": ((36.0, None), (42.5, 175.4)),
    "scenario123": ((145.5, "249-268"), (89.6, 246.6)),
    "scenario1or2and3": ((85.0, None), (71.5, 213.1)),
    "scenario1or2or3": ((None, None), (63.4, 163.9)),
}


@dataclass(frozen=True)
class BenchRun:
    scenario: str
    seed: int
    robots: int
    status: str
    verified: bool
    runtime_s: float
    total_cost: int | None
    cost: float | None
    horizon: int | None
    expanded: int
    generated: int

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class BenchSummary:
    scenario: str
    runs: int
    solved: int
    verified: int
    median_s: float
    max_s: float
    mean_cost: float | None
    min_cost: float | None
    max_cost: float | None
    median_expanded: float

    def as_dict(self) -> dict:
        return asdict(self)


def run_plan_benchmark(names=None, *, seeds=range(5), robots: int = 6, heuristics: str = "all",
                       objective: str = "sum", omega: float = 0.9, timeout: float | None = 60.0,
                       progress=None) -> list[BenchRun]:
    """Plan every scenario in ``names`` (default: ``DEFAULT_SCENARIOS``) for every seed.

    ``progress(scenario, seed, run)`` is called after each run (for a bar).
    """
    files = bundled_scenarios()
    options = PlanOptions(heuristics=parse_heuristics(heuristics), objective=objective, omega=omega,
                          timeout=timeout)
    runs = []
    for name in names or DEFAULT_SCENARIOS:
        if name not in files:
            raise ValueError(f"no bundled scenario '{name}' (have: {', '.join(files)})")
        runs += run_scenario(name, load_scenario(files[name]), seeds=seeds, robots=robots,
                             options=options, progress=progress)
    return runs


def run_scenario(name: str, scenario, *, seeds, robots: int, options: PlanOptions,
                 progress=None) -> list[BenchRun]:
    """Plan ``scenario`` once per seed; its automata are compiled once, outside the timing."""
    warm = make_problem(scenario.world, scenario.spec, scenario.team(count=1, seed=0))
    plan(warm, PlanOptions(timeout=0.0))
    runs = []
    for seed in seeds:
        problem = make_problem(scenario.world, scenario.spec, scenario.team(count=robots, seed=seed))
        started = time.perf_counter()
        result = plan(problem, options)
        elapsed = time.perf_counter() - started
        p = result.plan
        run = BenchRun(name, seed, robots, result.status, result.verified, elapsed,
                       None if p is None else p.total_cost, result.cost,
                       None if p is None else p.horizon, result.expanded, result.generated)
        runs.append(run)
        if progress is not None:
            progress(name, seed, run)
    return runs


def summarise(runs: list[BenchRun]) -> list[BenchSummary]:
    """One row per scenario: medians of time and effort, mean and range of cost."""
    out = []
    for name in dict.fromkeys(r.scenario for r in runs):
        mine = [r for r in runs if r.scenario == name]
        costs = [r.cost for r in mine if r.cost is not None]
        times = [r.runtime_s for r in mine]
        out.append(BenchSummary(
            name, len(mine), sum(r.status == "solved" for r in mine), sum(r.verified for r in mine),
            statistics.median(times), max(times),
            statistics.mean(costs) if costs else None, min(costs, default=None), max(costs, default=None),
            statistics.median(r.expanded for r in mine)))
    return out


# --- rows for ``hltl bench plan`` (the shape hltl_tui/cli/bench.py renders) -------------

TARGETS = {("scenario1", 6): 0.05, ("scenario2", 6): 0.2, ("scenario3", 6): 0.5,
           ("scenario123", 6): 1.5, ("scenario123", 30): 10.0}


@dataclass(frozen=True)
class TargetResult:
    name: str
    median_s: float
    target_s: float | None
    ok: bool
    note: str
    states: int | None = None

    def as_dict(self) -> dict:
        return asdict(self)


def target_results(*, seeds=range(5), quick: bool = False, progress=None) -> list[TargetResult]:
    """The issue's speed targets: medians over ``seeds``, with mean costs and the paper's."""
    cases = [("scenario1", 6), ("scenario2", 6), ("scenario3", 6), ("scenario123", 6)]
    if not quick:
        cases.append(("scenario123", 30))
    out = []
    for name, robots in cases:
        runs = run_plan_benchmark([name], seeds=seeds, robots=robots, timeout=60.0)
        row = summarise(runs)[0]
        target = TARGETS.get((name, robots))
        paper = REFERENCE.get(name, (None, (None, None)))[1][1]
        note = (f"{robots} robots, {row.verified}/{row.runs} verified, mean cost "
                f"{row.mean_cost:.1f}" if row.mean_cost is not None else f"{robots} robots, unsolved")
        if paper is not None:
            note += f" (paper {paper})"
        ok = row.verified == row.runs and (target is None or row.median_s <= target)
        out.append(TargetResult(f"plan {name} x{robots}", row.median_s, target, ok, note))
        if progress is not None:
            progress(f"plan {name} x{robots}: {row.median_s:.3f} s")
    return out


# --- optimal costs, for judging the planner's (``hltl bench optimum``) -----------------

def optimal_cost(problem, *, timeout: float = 120.0) -> tuple[float | None, str]:
    """The optimal sum of costs of ``problem`` and how it was obtained (or None and why not).

    When every leaf's decomposition set is only its initial and accepting states,
    each leaf is done start to finish by one robot, so an optimal plan uses at most
    as many robots as there are leaves, and the team model of those robots alone
    reaches every way of sharing the leaves among them.  So the optimum is the
    least over such sub-teams of an A* search with the admissible bound.
    """
    from itertools import combinations

    from planner.automata import ltlf_to_dfa
    from planner.hierarchy import compile_hierarchy
    from planner.transition import world_letters

    hierarchy = compile_hierarchy(problem.spec, world_letters(problem.world), ltlf_to_dfa)
    leaves = [hierarchy.specs[i] for i in hierarchy.leaves]
    trivial = all(sum(t.decomposition) == len({t.initial} | {q for q, a in enumerate(t.accepting) if a})
                  for t in leaves)
    if not trivial:
        return None, "a leaf has decomposition states besides its initial and accepting ones"
    size = min(len(leaves), len(problem.robots))
    best = None
    for k in range(1, size + 1):  # small teams first: their optimum caps the bigger searches
        for team in combinations(problem.robots, k):
            options = PlanOptions(heuristics=frozenset({"bound"}), timeout=timeout, below=best)
            result = plan(make_problem(problem.world, problem.spec, team), options)
            if result.status not in ("solved", "infeasible"):
                return None, f"a sub-team search stopped ({result.status})"
            if result.plan is not None and (best is None or result.plan.total_cost < best):
                best = result.plan.total_cost
    return best, f"A* with the admissible bound over every sub-team of at most {size} robots"


def optimum_results(names=("scenario1",), *, seeds=range(5), robots: int = 6,
                    progress=None) -> list[TargetResult]:
    """Per scenario: the planner's mean cost (default options) against the mean optimum."""
    out = []
    files = bundled_scenarios()
    for name in names:
        scenario = load_scenario(files[name])
        ours, best, times = [], [], []
        how = ""
        for seed in seeds:
            problem = make_problem(scenario.world, scenario.spec, scenario.team(count=robots, seed=seed))
            started = time.perf_counter()
            result = plan(problem)
            times.append(time.perf_counter() - started)
            optimum, how = optimal_cost(problem)
            if optimum is None or result.plan is None:
                break
            ours.append(result.plan.total_cost)
            best.append(optimum)
            if progress is not None:
                progress(f"{name} seed {seed}: planner {result.plan.total_cost}, optimum {optimum}")
        paper = REFERENCE.get(name, (None, (None, None)))[1][1]
        if len(best) < len(seeds):
            out.append(TargetResult(f"optimum {name} x{robots}", statistics.median(times), None, False,
                                    f"no optimum: {how}"))
            continue
        mean_ours, mean_best = statistics.mean(ours), statistics.mean(best)
        note = (f"{len(best)} seeds: planner mean {mean_ours:.2f}, optimum mean {mean_best:.2f} "
                f"(+{100 * (mean_ours / mean_best - 1):.1f} %)")
        if paper is not None:
            note += f"; paper {paper} is {100 * (paper / mean_best - 1):+.1f} % from the optimum"
        out.append(TargetResult(f"optimum {name} x{robots}", statistics.median(times), None, True,
                                f"{note}; {how}"))
    return out

"""Planner benchmarks: bundled scenarios over seeds, medians and means (``hltl bench plan``).

Each run samples the team's start cells with its seed, as in the paper's trials,
plans with the given options and records wall time, costs, horizon, search
effort and whether the plan verified.  Faces format the rows; nothing here prints.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import asdict, dataclass

from hltl.planner.planning import PlanOptions, parse_heuristics, plan
from hltl.planner.problem import make_problem
from hltl.planner.scenario import bundled_scenarios, load_scenario

__all__ = ["BenchRun", "BenchSummary", "run_plan_benchmark", "run_scenario", "summarise", "target_results",
           "optimum_results", "REFERENCE", "DEFAULT_SCENARIOS", "OPTIMUM_CASES"]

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
    search_cost: float | None = None  # the team models' cost of the path (idle robots free)
    optimal: bool = False             # an exact search: search_cost is the optimum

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
        solved = result.status == "solved"
        run = BenchRun(name, seed, robots, result.status, result.verified, elapsed,
                       p.total_cost if solved else None, result.cost if solved else None,
                       p.horizon if solved else None, result.expanded, result.generated,
                       result.search_cost, result.optimal)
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
    runs: tuple[dict, ...] = ()  # per seed, where a row summarises several (bench optimum)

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


# --- proven optima, for judging the planner's (``hltl bench optimum``) ------------------

OPTIMUM_CASES = tuple((name, 2) for name in ("scenario1", "scenario1_seq", "scenario2", "scenario2_seq",
                                            "scenario3", "scenario3_seq")) + \
    tuple((name, 6) for name in ("scenario1", "scenario2", "scenario3"))


def optimum_results(cases=OPTIMUM_CASES, *, seeds=range(5), timeout: float = 60.0,
                    progress=None) -> list[TargetResult]:
    """Per scenario and team size: the optimum proven for every seed within ``timeout``
    (``hltl.planner.bench.optimum``), the planner's mean cost against it, and any gap left."""
    from hltl.planner.bench.optimum import prove_optimum

    files = bundled_scenarios()
    out = []
    for name, robots in cases:
        scenario = load_scenario(files[name])
        proofs = []
        for seed in seeds:
            problem = make_problem(scenario.world, scenario.spec, scenario.team(count=robots, seed=seed))
            proof = prove_optimum(problem, timeout=timeout)
            proofs.append(proof)
            if progress is not None:
                progress(f"{name} x{robots} seed {seed}: " + _proof_line(proof))
        out.append(_optimum_row(name, robots, proofs, timeout))
    return out


def _proof_line(proof) -> str:
    state = f"optimum {proof.optimum:g}" if proof.proven else f"lower bound {proof.lower_bound}"
    return f"{state}, best plan {proof.best}, planner {proof.planner}, proof {proof.proof_s:.2f} s"


def _optimum_row(name: str, robots: int, proofs, timeout: float) -> TargetResult:
    proven = [p for p in proofs if p.proven and p.optimum is not None]
    times = [p.proof_s for p in proofs]
    note = f"{len(proven)}/{len(proofs)} proven (slowest {max(times):.2f} s)"
    if proven:
        optimum = statistics.mean(p.optimum for p in proven)
        planned = [p.planner for p in proven if p.planner is not None]
        note += f", optimum mean {optimum:.2f}"
        if planned:
            mean = statistics.mean(planned)
            note += f", planner (all) {mean:.2f} ({100 * (mean / optimum - 1):+.1f} %)"
    gaps = [p.gap for p in proofs if p.gap]
    if gaps:
        note += f", gaps {', '.join(f'{g:g}' for g in gaps)} (best plan laid out - lower bound)"
    ok = len(proven) == len(proofs) and max(times) <= timeout
    return TargetResult(f"optimum {name} x{robots}", statistics.median(times), timeout, ok, note,
                        runs=tuple(p.as_dict() for p in proofs))

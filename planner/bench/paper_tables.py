"""The paper's experiment tables measured again here, ours beside the paper's (``hltl bench paper``).

One function per table; each returns a :class:`PaperTable` (nothing prints):

- ``heuristics``: Table "tab:heur", 2 robots, scenarios 1-3 and 1'-3', no heuristic, all, and
  each alone, plus the exact optimum (A* with the admissible bound) that "no heuristic" stands for;
- ``comparison``: Table "tab:result", 6 robots, hierarchical against flat specs: formula
  lengths, automaton sizes, plan times and costs;
- ``granularity``: Table "tab:granularity", 1∧2∧3 with more and more non-leaf specs flattened;
- ``scalability``: Fig. "fig:scalability", 10, 20 and 30 robots (the paper gives a plot only).

Times are medians over the seeds' runs, costs means over the solved runs (the paper
reports means).  A run stops at ``timeout``; a cell says how many did.  Every plan is
verified; a table with an unverified plan is not ``ok``.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace

from hltl.planner.bench.plans import BenchRun, run_scenario
from hltl.planner.planning import PlanOptions, parse_heuristics
from hltl.planner.scenario import Scenario, bundled_scenarios, load_scenario

__all__ = ["Figure", "PaperTable", "TABLES", "heuristics", "comparison", "granularity", "scalability"]

Progress = Callable[[str], None]
PaperValue = float | tuple[int, int] | str | None  # a number, a size pair, "timeout", or none given


@dataclass(frozen=True)
class Figure:
    """One cell: our value (None: see ``note``) and the paper's."""

    kind: str                                   # "s" (median time), "cost" (mean), "size", "count"
    ours: float | tuple[int, int] | None
    paper: PaperValue = None
    note: str = ""                              # "2/3 timeout", "not planned", ...


@dataclass(frozen=True)
class PaperTable:
    key: str
    title: str
    columns: tuple[str, ...]
    rows: tuple[tuple[str, tuple[Figure, ...]], ...]
    notes: tuple[str, ...]
    verified: bool  # every plan behind the table passed verification

    @property
    def ok(self) -> bool:
        return self.verified

    def as_dict(self) -> dict:
        return asdict(self)


# --- measuring -------------------------------------------------------------------------------

@dataclass(frozen=True)
class Sample:
    runs: tuple[BenchRun, ...]

    @property
    def solved(self) -> tuple[BenchRun, ...]:
        return tuple(r for r in self.runs if r.status == "solved")

    @property
    def verified(self) -> bool:
        return all(r.verified for r in self.solved)

    def _unsolved_note(self) -> str:
        stopped = len(self.runs) - len(self.solved)
        if not stopped:
            return ""
        statuses = sorted({r.status for r in self.runs if r.status != "solved"})
        return f"{stopped}/{len(self.runs)} {'/'.join(statuses)}"

    def time(self, paper: PaperValue = None) -> Figure:
        solved = self.solved
        median = statistics.median(r.runtime_s for r in solved) if solved else None
        return Figure("s", median, paper, self._unsolved_note())

    def cost(self, paper: PaperValue = None) -> Figure:
        costs = [r.total_cost for r in self.solved]
        return Figure("cost", statistics.mean(costs) if costs else None, paper, self._unsolved_note())

    def optimum(self) -> Figure:
        """The mean optimum of the team models (an exact search's cost; a lower bound for
        every plan laid out in time)."""
        costs = [r.search_cost for r in self.solved if r.optimal]
        complete = len(costs) == len(self.runs)
        return Figure("cost", statistics.mean(costs) if complete else None, None, self._unsolved_note())


def _sample(scenario: Scenario, name: str, *, seeds, robots: int, heuristics: str, timeout: float,
            progress: Progress | None) -> Sample:
    options = PlanOptions(heuristics=parse_heuristics(heuristics), timeout=timeout)
    runs = run_scenario(name, scenario, seeds=seeds, robots=robots, options=options)
    sample = Sample(tuple(runs))
    if progress is not None:
        cost = sample.cost()
        progress(f"{name} x{robots} {heuristics}: "
                 + (f"median {sample.time().ours:.3f} s, mean cost {cost.ours:.1f}" if cost.ours is not None
                    else "no plan") + (f" ({cost.note})" if cost.note else ""))
    return sample


def _scenario(name: str) -> Scenario:
    return load_scenario(bundled_scenarios()[name])


# --- Table "tab:heur": the heuristics, 2 robots ------------------------------------------------

HEURISTIC_RUNS = ("none", "all", "order", "switch", "automaton")
# The paper's means: t (s) and c for no heuristic, all, order, switch, automaton state.
HEURISTICS_PAPER = {
    "scenario1": ((242.0, 2.5, 242.0, 11.1, 41.7), (63.7, 77.4, 63.7, 66.8, 80.3)),
    "scenario1_seq": ((232.9, 2.3, 93.7, 20.8, 27.9), (81.4, 82.8, 82.1, 82.7, 82.4)),
    "scenario2": ((1036.7, 4.1, 1036.7, 46.0, 21.1), (91.5, 98.5, 91.5, 94.7, 95.4)),
    "scenario2_seq": ((859.6, 2.1, 283.2, 39.8, 289.7), (93.3, 94.4, 96.3, 95.0, 93.6)),
    "scenario3": (("timeout", 10.2, "timeout", 594.6, 69.6), (None, 120.2, None, 106.5, 116.1)),
    "scenario3_seq": (("timeout", 19.1, 1371.0, 572.5, "timeout"), (None, 120.0, 119.4, 117.6, None)),
}
PRIMED = {"scenario1": "1", "scenario1_seq": "1'", "scenario2": "2", "scenario2_seq": "2'",
          "scenario3": "3", "scenario3_seq": "3'"}


def heuristics(*, seeds=range(3), timeout: float = 20.0, robots: int = 2, names=tuple(HEURISTICS_PAPER),
               proof_timeout: float = 60.0, progress: Progress | None = None) -> PaperTable:
    """Each heuristic alone, all, none, and the exact optimum ("bound", within ``proof_timeout``),
    per scenario."""
    rows, verified, gaps = [], True, []
    for name in names:
        scenario = _scenario(name)
        samples = [_sample(scenario, name, seeds=seeds, robots=robots, heuristics=h,
                           timeout=proof_timeout if h == "bound" else timeout, progress=progress)
                   for h in (*HEURISTIC_RUNS, "bound")]
        verified &= all(s.verified for s in samples)
        paper_t, paper_c = HEURISTICS_PAPER.get(name, ((None,) * 5, (None,) * 5))
        times = [s.time(p) for s, p in zip(samples, paper_t)]
        costs = [s.cost(p) for s, p in zip(samples, paper_c)]
        rows.append((PRIMED.get(name, name), (*times, *costs, samples[-1].optimum())))
        gaps.append([_gaps(s, samples[-1]) for s in samples[:-1]])
    columns = (*(f"t {h}" for h in HEURISTIC_RUNS), *(f"c {h}" for h in HEURISTIC_RUNS), "c optimum")
    notes = (f"{robots} robots, seeds {_seeds(seeds)}, {timeout:g} s per run ({proof_timeout:g} s for the "
             "optimum); paper in parentheses (means over 20 runs, a one-hour limit).",
             "'all' is our default: order, switch, automaton and the distance estimate. 'c optimum' is "
             "the team models' optimum, proven by A* with the admissible bound ('none' stands for it; "
             "idle robots free: a lower bound for every plan laid out in time).",
             "Mean gap to the optimum (over the runs that finished): " + ", ".join(
                 f"{h} {_mean_gap([g[i] for g in gaps])}" for i, h in enumerate(HEURISTIC_RUNS)) + ".",
             "The paper's own code drops obligations (trailing X, G after a leaf accepts), so its costs "
             "are not reachable here: its 'none' cost for 1 is below the exact optimum.")
    return PaperTable("heuristics", "Heuristics (the paper's Table tab:heur)", columns, tuple(rows), notes,
                      verified)


def _gaps(sample: Sample, optimum: Sample) -> list[float]:
    """Per seed both finished: how much dearer the plan is than the optimum (a fraction)."""
    best = {r.seed: r.search_cost for r in optimum.solved if r.optimal}
    return [r.total_cost / best[r.seed] - 1 for r in sample.solved if best.get(r.seed)]


def _mean_gap(per_row: list[list[float]]) -> str:
    values = [g for row in per_row for g in row]
    return f"{100 * statistics.mean(values):+.1f} % ({len(values)} runs)" if values else "no runs"


# --- Table "tab:result": hierarchical against flat, 6 robots --------------------------------------

COMPARISON_PAPER = {  # l_std, l_hier, A_std, A_hier, t_std, t_hier, c_std, c_hier
    "scenario1": (18, 19, (17, 39), (12, 13), 14.1, 4.9, 71.0, 69.0),
    "scenario2": (24, 35, (56, 326), (20, 31), 39.6, 7.0, 90.4, 88.6),
    "scenario3": (35, 52, (180, 1749), (30, 49), "timeout", 14.5, None, 97.1),
    "scenario12": (43, 57, (868, 12654), (36, 49), "timeout", 16.4, None, 148.8),
    "scenario13": (54, 74, (2555, 69858), (46, 67), "timeout", 47.9, None, 166.4),
    "scenario23": (60, 90, (6056, 325745), (54, 85), "timeout", 42.5, None, 175.4),
    "scenario123": (79, 111, None, (70, 112), "timeout", 89.6, None, 246.6),
    "scenario1or2and3": (79, 110, None, (66, 98), "timeout", 71.5, None, 213.1),
    "scenario1or2or3": (79, 109, None, (64, 94), "timeout", 63.4, None, 163.9),
}
FLAT_OF = {"scenario1": "flat1", "scenario2": "flat2", "scenario3": "flat3", "scenario12": "flat12",
           "scenario13": "flat13", "scenario23": "flat23", "scenario123": "flat123"}
LABELS = {"scenario1": "1", "scenario2": "2", "scenario3": "3", "scenario12": "1∧2", "scenario13": "1∧3",
          "scenario23": "2∧3", "scenario123": "1∧2∧3", "scenario1or2and3": "(1∨2)∧3",
          "scenario1or2or3": "1∨2∨3"}


def comparison(*, seeds=range(3), timeout: float = 20.0, robots: int = 6, names=tuple(COMPARISON_PAPER),
               max_states: int = 50_000, progress: Progress | None = None) -> PaperTable:
    """Lengths, automaton sizes, plan times and costs of each scenario, flat and hierarchical."""
    from hltl.grammar.budget import Budget
    from hltl.planner.automata.sizes import compare

    rows, verified = [], True
    for name in names:
        hier = _scenario(name)
        sizes = compare(hier.spec, Budget(timeout, max_states))
        paper = COMPARISON_PAPER.get(name, (None,) * 8)
        hier_runs = _sample(hier, name, seeds=seeds, robots=robots, heuristics="all", timeout=timeout,
                            progress=progress)
        flat_name = FLAT_OF.get(name)
        flat_runs = None
        if flat_name is not None and sizes.standard.sizes is not None:
            flat_runs = _sample(_scenario(flat_name), flat_name, seeds=seeds, robots=robots,
                                heuristics="all", timeout=timeout, progress=progress)
        verified &= hier_runs.verified and (flat_runs is None or flat_runs.verified)
        no_automaton = _stopped(sizes.standard)
        flat_why = "no flat scenario" if flat_name is None else no_automaton
        rows.append((LABELS.get(name, name), (
            Figure("count", sizes.l_std, paper[0]), Figure("count", sizes.l_hier, paper[1]),
            _size(sizes.standard, paper[2], no_automaton), _size(sizes.hierarchical, paper[3], "stopped"),
            flat_runs.time(paper[4]) if flat_runs else Figure("s", None, paper[4], flat_why),
            hier_runs.time(paper[5]),
            flat_runs.cost(paper[6]) if flat_runs else Figure("cost", None, paper[6], flat_why),
            hier_runs.cost(paper[7]))))
    columns = ("l std", "l hier", "A std", "A hier", "t std", "t hier", "c std", "c hier")
    notes = (f"{robots} robots, all heuristics, seeds {_seeds(seeds)}, {timeout:g} s per run; paper in "
             "parentheses.",
             "A: minimal DFA states / transitions without self-loops (the paper: ltl2ba automata, nodes / "
             "edges). l: operators of our formulas (the paper counts its own spellings).",
             f"A flat automaton stops at {timeout:g} s or {max_states} states ('> N states': how far "
             "it got). t std, c std: our planner on the flat spec (the paper: its implementation of "
             "Schillinger et al.); flat 1∧2, 1∧3, 2∧3 cut their decomposition sets short at 5 s.")
    return PaperTable("comparison", "Hierarchical against flat (the paper's Table tab:result)", columns,
                      tuple(rows), notes, verified)


def _stopped(build) -> str:
    """Why a build has no sizes: the limit, and how far it got."""
    if build.sizes is not None:
        return ""
    return f"> {build.states_reached} states" if build.states_reached else "stopped at the limit"


def _size(build, paper: PaperValue, why: str) -> Figure:
    if build is None or build.sizes is None:
        return Figure("size", None, paper, why)
    return Figure("size", (build.sizes.states, build.sizes.transitions_no_loops), paper)


# --- Table "tab:granularity": flattening 1∧2∧3 step by step ----------------------------------------

GRANULARITY = (  # specs flattened (ours: phiL_i is the paper's phi_i^L), the paper's A, t, c
    ((), (70, 112), 89.6, 246.6),
    (("phi3_6",), (64, 109), 98.4, 245.4),
    (("phi3_6", "phi2_1"), (69, 135), 173.5, 247.9),
    (("phi3_6", "phi2_1", "phi2_2"), (105, 430), "309.4 s, 7/20 timeout", 237.6),
    (("phi3_6", "phi2_1", "phi2_2", "phi2_3"), (261, 2133), "timeout", None),
)


def granularity(*, seeds=range(3), timeout: float = 20.0, robots: int = 6,
                progress: Progress | None = None) -> PaperTable:
    """Scenario 1∧2∧3 planned with more and more of its non-leaf specs flattened."""
    from hltl.grammar.budget import Budget
    from hltl.grammar.flatten import flatten
    from hltl.planner.automata.sizes import spec_builds, total

    base = _scenario("scenario123")
    rows, verified = [], True
    for flattened, paper_a, paper_t, paper_c in GRANULARITY:
        spec = flatten(base.spec, flattened).spec if flattened else base.spec
        label = ", ".join(flattened) or "none"
        sizes = total(spec_builds(spec, Budget(timeout)).values())
        if sizes is None:
            why = f"no automaton within {timeout:g} s"
            rows.append((label, (Figure("size", None, paper_a, why), Figure("s", None, paper_t, why),
                                 Figure("cost", None, paper_c, why))))
            continue
        name = f"1∧2∧3, {label} flat" if flattened else "1∧2∧3"
        sample = _sample(replace(base, spec=spec), name, seeds=seeds, robots=robots, heuristics="all",
                         timeout=timeout, progress=progress)
        verified &= sample.verified
        rows.append((label, (_size(sizes, paper_a, ""), sample.time(paper_t), sample.cost(paper_c))))
    notes = (f"{robots} robots, all heuristics, seeds {_seeds(seeds)}, {timeout:g} s per run; paper in "
             "parentheses. Our phiL_i is the paper's phi_i^L.",
             "Flattening a spec merges its subtree into one leaf; a decomposition set that cannot be "
             "computed at once is cut short at 5 s (a sound subset).")
    return PaperTable("granularity", "Granularity of the hierarchy (the paper's Table tab:granularity)",
                      ("A hier", "t hier", "c hier"), tuple(rows), notes, verified)


# --- Fig. "fig:scalability": 10 to 30 robots --------------------------------------------------------

SCALABILITY_NAMES = ("scenario1", "scenario2", "scenario3", "scenario12", "scenario13", "scenario23",
                     "scenario123")
TEAM_SIZES = (10, 20, 30)


def scalability(*, seeds=range(3), timeout: float = 20.0, names=SCALABILITY_NAMES, team_sizes=TEAM_SIZES,
                progress: Progress | None = None) -> PaperTable:
    """Median time and mean cost per scenario and team size (the paper: about 200 s for 1∧2∧3 at 30)."""
    rows, verified = [], True
    for name in names:
        scenario = _scenario(name)
        samples = [_sample(scenario, name, seeds=seeds, robots=n, heuristics="all", timeout=timeout,
                           progress=progress) for n in team_sizes]
        verified &= all(s.verified for s in samples)
        paper_t = ["about 200 s" if (name, n) == ("scenario123", 30) else None for n in team_sizes]
        rows.append((LABELS.get(name, name), (*(s.time(p) for s, p in zip(samples, paper_t)),
                                              *(s.cost() for s in samples))))
    columns = (*(f"t x{n}" for n in team_sizes), *(f"c x{n}" for n in team_sizes))
    notes = (f"All heuristics, seeds {_seeds(seeds)}, {timeout:g} s per run. The paper plots these; the one "
             "figure it states is about 200 s for the most complex task with 30 robots.",)
    return PaperTable("scalability", "Scalability (the paper's Fig. fig:scalability)", columns, tuple(rows),
                      notes, verified)


def _seeds(seeds) -> str:
    seeds = list(seeds)
    return f"{seeds[0]}-{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])


TABLES = {"heuristics": heuristics, "comparison": comparison, "granularity": granularity,
          "scalability": scalability}

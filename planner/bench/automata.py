"""Automata benchmarks: medians of cold builds over the bundled sample specs.

Measured against the engine's speed targets (what keeps the editor's live checks
and the planner's start interactive): every formula of a hierarchical sample spec
under 20 ms, all formulas of scenario 1∧2∧3 together under 200 ms, flat scenarios
1/2 under 1 s, 3 under 5 s, 1∧2 / 1∧3 / 2∧3 under 10 / 30 / 60 s, flat 1∧2∧3 built
(126,480 states, under 10 minutes: the largest sample must finish) or stopped
cleanly at the limit.  Each repeat starts cold (``clear_cache``).  Returns data;
the CLI renders it.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from importlib import resources

from hltl.grammar import load_spec
from hltl.grammar.budget import Budget, Stopped
from hltl.grammar.flatten import flatten
from hltl.planner.automata.compile import clear_cache, ltlf_to_dfa
from hltl.planner.automata.construction import stopped_by

__all__ = ["Result", "run", "sample_specs"]

FLAT_TARGETS = {"scenario1": 1.0, "scenario2": 1.0, "scenario3": 5.0, "scenario12": 10.0,
                "scenario13": 30.0, "scenario23": 60.0}
REFERENCE_STATES = {"scenario1": 20, "scenario2": 53, "scenario3": 200, "scenario12": 868,
                    "scenario13": 4000, "scenario23": 7680, "scenario123": 126_480}


@dataclass(frozen=True)
class Result:
    name: str
    median_s: float
    target_s: float | None
    states: int | None  # None: stopped at the limit
    note: str = ""

    @property
    def ok(self) -> bool:
        return self.target_s is None or self.median_s < self.target_s

    def as_dict(self) -> dict:
        return asdict(self) | {"ok": self.ok}


def sample_specs() -> dict:
    """Name -> Spec of every bundled sample (read through importlib.resources)."""
    folder = resources.files("hltl.samples") / "specs"
    out = {}
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if entry.name.endswith(".hltl"):
            out[entry.name[:-5]] = load_spec(entry.read_text(encoding="utf-8"), filename=entry.name)
    return out


def _median_time(work: Callable[[], object], repeat: int) -> tuple[float, object]:
    times, value = [], None
    for _ in range(repeat):
        clear_cache()
        started = time.perf_counter()
        value = work()
        times.append(time.perf_counter() - started)
    return statistics.median(times), value


def _hierarchical(specs: dict, repeat: int) -> list[Result]:
    """Slowest single formula over the hierarchical samples, and the editor's full recompute."""
    worst = {True: (0.0, "", 0), False: (0.0, "", 0)}  # hierarchical spec or standard formula
    for spec_name, spec in specs.items():
        if spec_name.startswith("flat"):  # the flat scenarios are measured below
            continue
        standard = spec_name.endswith("_standard")
        for name in spec.names:
            seconds, dfa = _median_time(lambda: ltlf_to_dfa(spec.formula(name)), repeat)
            worst[standard] = max(worst[standard], (seconds, f"{spec_name}:{name}", dfa.num_states))
    seconds, label, states = worst[False]
    results = [Result("slowest sample formula", seconds, 0.020, states, label)]
    seconds, label, states = worst[True]
    if label:
        results.append(Result("slowest standard formula", seconds, None, states, label))
    if "scenario123" in specs:
        spec = specs["scenario123"]
        seconds, dfas = _median_time(lambda: [ltlf_to_dfa(spec.formula(n)) for n in spec.names], repeat)
        results.append(Result("all formulas, scenario 1∧2∧3", seconds, 0.200,
                              sum(d.num_states for d in dfas), f"{len(dfas)} formulas"))
    return results


def _flat(specs: dict, repeat: int, big_repeat: int, limit_s: float, max_states: int,
          progress: Callable[[str], None]) -> list[Result]:
    results = []
    for name, target in FLAT_TARGETS.items():
        if name not in specs:
            continue
        progress(f"flat {name}")
        formula = flatten(specs[name]).formula
        runs = repeat if target <= 5 else big_repeat
        seconds, dfa = _median_time(lambda: ltlf_to_dfa(formula), runs)
        note = _reference_note(name, dfa.num_states)
        results.append(Result(f"flat {name}", seconds, target, dfa.num_states, f"{note}, {runs} runs"))
    if "scenario123" in specs:
        progress("flat scenario123 (limit)")
        formula = flatten(specs["scenario123"]).formula
        clear_cache()
        started = time.perf_counter()
        try:
            dfa = ltlf_to_dfa(formula, Budget(limit_s, max_states))
            results.append(Result("flat scenario123", time.perf_counter() - started, limit_s,
                                  dfa.num_states, _reference_note("scenario123", dfa.num_states)))
        except Stopped as stop:
            results.append(Result("flat scenario123", stop.seconds, None, None,
                                  f"> {stop.states_reached} states, {stopped_by(stop.reason)}"))
    return results


def _reference_note(name: str, states: int) -> str:
    ref = REFERENCE_STATES[name]
    return "= reference" if states == ref else f"reference {ref}!"


def run(*, repeat: int = 5, big_repeat: int = 3, flat: bool = True, limit_s: float = 600.0,
        max_states: int = 1_000_000, progress: Callable[[str], None] | None = None) -> list[Result]:
    """All automata benchmarks; ``flat=False`` skips the flat formulas (seconds instead of minutes)."""
    progress = progress or (lambda message: None)
    specs = sample_specs()
    progress("sample formulas")
    results = _hierarchical(specs, repeat)
    if flat:
        results += _flat(specs, repeat, big_repeat, limit_s, max_states, progress)
    clear_cache()
    return results

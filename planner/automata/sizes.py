"""Automaton sizes of a hierarchical spec and of its flattened standard formula (Table 2)."""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import partial

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.planner.automata.compile import clear_cache, ltlf_to_dfa
from hltl.planner.automata.dfa import Sizes
from hltl.planner.automata.construction import PHASE
from hltl.planner.automata.mtbdd import Tick

__all__ = ["Build", "build", "spec_builds", "total", "Comparison", "compare"]


@dataclass(frozen=True)
class Build:
    """One formula's automaton size and build time; ``sizes`` None when stopped at a limit."""

    formula: f.Formula
    sizes: Sizes | None
    seconds: float
    states_reached: int = 0  # at the limit, how far it got (a lower bound of the size)
    limit: str = ""  # which limit stopped it (``Stopped.reason``: time, states, nodes)

    @property
    def stopped(self) -> bool:
        return self.sizes is None


def build(formula: f.Formula, budget: Budget = Budget()) -> Build:
    """Compile ``formula`` within ``budget`` and measure it; a limit gives a stopped Build
    instead of raising.

    A finished automaton is always counted in full (a second at most, on the biggest): its
    sizes are exact or absent, never "> N" for an automaton that exists.  Counting still
    stops when the budget's ``cancel`` fires.  ``seconds`` is the build's time.

    A ``cancel`` hook that fires raises :class:`~hltl.grammar.budget.Stopped` (``cancelled``):
    the caller asked to stop, so there is no measurement to report.
    """
    started = time.perf_counter()
    try:
        dfa = ltlf_to_dfa(formula, budget)
        seconds = time.perf_counter() - started
        sizes = dfa.sizes(_cancellable(budget, dfa.num_states))
    except Stopped as stop:
        if stop.cancelled:
            raise
        return Build(formula, None, time.perf_counter() - started, stop.states_reached, stop.reason)
    return Build(formula, sizes, seconds)


def _cancellable(budget: Budget, states: int) -> Tick:
    """A ``tick`` that lets a caller who no longer wants the answer stop the counting (one
    more pass over a big automaton's diagrams)."""
    return partial(Budget(cancel=budget.cancel).check, PHASE, states)


def spec_builds(spec, budget: Budget = Budget()) -> dict[str, Build]:
    """A Build per spec name (each formula over atoms or child names), in spec order; each
    formula gets ``budget`` afresh (its seconds counted from its own start)."""
    return {name: build(spec.formula(name), budget.again()) for name in spec.names}


def total(builds) -> Build | None:
    """Sum of sizes and times (None if any build stopped)."""
    builds = list(builds)
    if any(b.stopped for b in builds):
        return None
    sizes = sum((b.sizes for b in builds), Sizes(0, 0, 0))
    return Build(f.TRUE, sizes, sum(b.seconds for b in builds))


@dataclass(frozen=True)
class Comparison:
    """The paper's Table 2 row for one spec: lengths, sizes and times, hierarchical vs flat."""

    l_std: int
    l_hier: int
    hierarchical: Build | None  # None when a formula of the spec stopped at a limit
    standard: Build
    flat_exact: bool
    notes: tuple[str, ...]


def compare(spec, budget: Budget = Budget(), *, cold: bool = False, builds: dict | None = None) -> Comparison:
    """Build every formula of ``spec`` and its flattened standard formula; ``budget`` bounds the
    flat one (counted from its start), its ``cancel`` hook both sides.

    ``cold`` empties the automaton cache before each side, so neither side's time
    profits from automata the other (or an earlier call) built: what a benchmark wants.
    ``builds`` (name -> Build, from :func:`spec_builds` under the caller's limits) is
    used for the hierarchical side instead of building it again without limits.
    """
    from hltl.grammar.flatten import flatten
    from hltl.grammar.printer import length

    flat = flatten(spec)
    if cold:
        clear_cache()
    hier = total((builds if builds is not None else spec_builds(spec, Budget(cancel=budget.cancel))).values())
    if cold:
        clear_cache()
    std = build(flat.formula, budget.again())
    return Comparison(
        l_std=length(flat.formula),
        l_hier=sum(length(spec.formula(name)) for name in spec.names),
        hierarchical=hier, standard=std, flat_exact=flat.exact, notes=flat.notes)

"""What the editor recomputes while a person types, without any UI.

Three steps, each cheap enough to redo on every pause in typing and each
reported as soon as it is done: check the text (:func:`check`), size the
automaton of every formula (:func:`measure`), and compare with the flattened
standard formula under tight limits (:func:`compare_flat`).  The screen runs
them in a worker thread; everything here is immutable and UI-free, so tests
call it directly.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

__all__ = ["Limits", "LIVE", "THOROUGH", "worst_case_seconds", "Row", "Measured", "check", "measure", "compare_flat",
           "hierarchy_rows", "world_vocabulary", "STARTER"]

STARTER = """\
# A hierarchical H-LTL_f spec: named LTL_f formulas in levels; a parent names its children.
# Live checking runs as you type; F8 jumps to the next problem, ctrl+s saves, F5 plans it.
L1: root = F task1 & F task2
L2: task1 = F (d5 & X (carrybin U dispose))
    task2 = F (g & X emptybin)
"""


@dataclass(frozen=True)
class Limits:
    """How far a live build may go before it reports "> N states" instead of a size."""

    seconds_per_formula: float
    flat_seconds: float
    flat_states: int


LIVE = Limits(seconds_per_formula=2.0, flat_seconds=3.0, flat_states=50_000)
THOROUGH = Limits(seconds_per_formula=60.0, flat_seconds=120.0, flat_states=1_000_000)


def worst_case_seconds(spec, limits: Limits) -> float:
    """How long building ``spec`` under ``limits`` can take at most (every formula, then the flat one)."""
    return limits.seconds_per_formula * len(spec.names) + limits.flat_seconds


@dataclass(frozen=True)
class Row:
    """One spec of the hierarchy as the tree shows it."""

    name: str
    level: int
    leaf: bool
    length: int
    line: int
    children: tuple[str, ...]


@dataclass(frozen=True)
class Measured:
    """Every formula's automaton (name -> Build), and how long measuring took."""

    builds: dict
    seconds: float

    @property
    def total(self):
        from planner.automata.sizes import total

        return total(self.builds.values())


def world_vocabulary(name: str) -> frozenset[str]:
    """The propositions of a bundled world (``office``) or a world file."""
    from planner.world_format import find_world

    return frozenset(find_world(name).propositions)


def check(text: str, filename: str, vocabulary=None):
    """The analysis of ``text`` (the spec when valid, and every diagnostic)."""
    from grammar import analyse

    return analyse(text, filename, vocabulary)


def hierarchy_rows(spec) -> tuple[Row, ...]:
    """The spec's names from the root down, as the hierarchy tree lists them."""
    from grammar import length

    return tuple(Row(name, spec.level(name), spec.is_leaf(name), length(spec.formula(name)),
                     spec.definition(name).line, tuple(spec.children(name)))
                 for name in spec.names)


_STOPPED: dict = {}  # (formula, seconds) -> the Build that stopped at that limit
_STOPPED_KEPT = 64


def measure(spec, limits: Limits = LIVE, cancel=None) -> Measured:
    """A Build per formula of ``spec``; a formula over its time limit shows how far it got.

    Finished automata are cached by the engine; a formula that ran out of time is
    remembered here, so typing elsewhere in a spec does not pay its limit again.
    """
    from planner.automata.sizes import build

    started = time.perf_counter()
    builds = {}
    for name in spec.names:
        formula = spec.formula(name)
        key = (formula, limits.seconds_per_formula)
        found = _STOPPED.get(key)
        if found is None:
            found = build(formula, timeout=limits.seconds_per_formula, cancel=cancel)
            if found.stopped:
                if len(_STOPPED) >= _STOPPED_KEPT:
                    _STOPPED.pop(next(iter(_STOPPED)))
                _STOPPED[key] = found
        builds[name] = found
    return Measured(builds, time.perf_counter() - started)


def compare_flat(spec, limits: Limits = LIVE, cancel=None, measured: Measured | None = None):
    """The Table 2 comparison of ``spec`` with its flat formula, both sides within ``limits``.

    The hierarchical side is ``measured`` (the sizes just shown) or measured now.
    """
    from planner.automata.sizes import compare

    measured = measured or measure(spec, limits, cancel)
    return compare(spec, max_states=limits.flat_states, timeout=limits.flat_seconds, cancel=cancel,
                   builds=measured.builds)


def describe_build(build) -> str:
    """``15 / 43`` states / transitions, or ``> 1200 states (2.0 s, stopped by the time
    limit)`` when it stopped."""
    if build is None:
        return "— (a formula stopped at its limit)"
    if build.stopped:
        from planner.automata.limits import stopped_by

        return f"> {build.states_reached} states ({build.seconds:.1f} s, {stopped_by(build.limit)})"
    return f"{build.sizes.states} / {build.sizes.transitions}"

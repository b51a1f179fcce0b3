"""What the editor recomputes while a person types, without any UI.

Five steps, each cheap enough to redo on every pause in typing and each
reported as soon as it is done: check the text (:func:`check`), size the
automaton of every formula (:func:`measure`), the semantic warnings
(:func:`warnings`), example runs and counter-examples of the specs
(:func:`examples`, the one under the cursor first), and compare with the
flattened standard formula under tight limits (:func:`compare_flat`, the
slowest, last).  The screen runs them in a worker thread; everything here is
immutable and UI-free, so tests call it directly.

Every step runs under a ``hltl.grammar.budget.Budget`` whose cancel hook is the worker's:
typing stops the work nobody wants any more (it raises ``Stopped``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from hltl.grammar.budget import Budget

__all__ = ["LiveBudgets", "LIVE", "THOROUGH", "worst_case_seconds", "Row", "Measured", "check", "measure",
           "compare_flat",
           "hierarchy_rows", "readings", "part_at", "app_world", "STARTER", "DEFAULT_WORLD", "describe_build",
           "comparison_status", "warnings", "notes", "example_of", "examples", "EXAMPLE_SECONDS", "EXAMPLES_SECONDS",
           "flat_formula", "flat_meaning", "REASONING_SECONDS"]

DEFAULT_WORLD = "office"  # the world of a new file when the app was given none

STARTER = """\
# A hierarchical H-LTL_f spec: named LTL_f formulas in levels; a parent names its children.
# Live checking runs as you type; F8 jumps to the next problem, ctrl+s saves, F5 plans it.
L1: root = F task1 & F task2
L2: task1 = F (d5 & X (carrybin U dispose))
    task2 = F (g & X emptybin)
"""


@dataclass(frozen=True)
class LiveBudgets:
    """How far the editor's builds may go before they report "> N states" instead of a size:
    the budget of each formula's build and the flat formula's (each build gets its own
    afresh, with the worker's cancel hook)."""

    per_formula: Budget
    flat: Budget


LIVE = LiveBudgets(per_formula=Budget(2.0), flat=Budget(3.0, 50_000))
THOROUGH = LiveBudgets(per_formula=Budget(60.0), flat=Budget(120.0, 1_000_000))


def worst_case_seconds(spec, limits: LiveBudgets) -> float:
    """How long building ``spec`` under ``limits`` can take at most (every formula, then the flat one)."""
    return limits.per_formula.seconds * len(spec.names) + limits.flat.seconds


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
        from hltl.planner.automata.sizes import total

        return total(self.builds.values())


def app_world(chosen: str | None, new_file: bool) -> str | None:
    """The world the app checks a file against when the file has no ``@world`` line:
    the one chosen (``hltl-tui --world``, the palette), else the office for a new file."""
    if chosen is not None:
        return chosen
    return DEFAULT_WORLD if new_file else None


def check(text: str, filename: str, world: str | None = None):
    """``text`` checked against its ``@world``, else ``world`` (``hltl.planner.world_check.Checked``).

    The plan screen checks the text it is handed with the same call, so what the
    editor accepts can be planned, and the other way round.
    """
    from hltl.planner.world_check import check_spec_text

    return check_spec_text(text, filename, fallback=world)


def readings(checked, text: str | None = None) -> dict:
    """The English of every spec of a text that checks (name -> ``Reading``), names read in its
    world; with the ``text`` checked, every line of a reading has the span it reads."""
    if not checked.ok:
        return {}
    from hltl.grammar.authoring.english import read_spec

    return {r.spec: r for r in read_spec(checked.analysis.spec, checked.choice.vocabulary, text)}


def part_at(reading, line: int, column: int) -> int | None:
    """The index of the line of ``reading`` that reads what is written at ``line``, ``column``
    (1-based; the place just after a formula counts as in it): the innermost such line, None
    when the place is in none (a comment, a spec's name)."""
    inside = [(part.span.end - part.span.start, i) for i, part in enumerate(reading.parts)
              if part.span is not None
              and (part.span.line, part.span.column) <= (line, column) <= (part.span.end_line, part.span.end_column)]
    return min(inside)[1] if inside else None


def hierarchy_rows(spec) -> tuple[Row, ...]:
    """The spec's names from the root down, as the hierarchy tree lists them."""
    from hltl.grammar import length

    return tuple(Row(name, spec.level(name), spec.is_leaf(name), length(spec.formula(name)),
                     spec.definition(name).line, tuple(spec.children(name)))
                 for name in spec.names)


_STOPPED: dict = {}  # (formula, seconds) -> the Build that stopped at that limit
_STOPPED_KEPT = 64


def measure(spec, limits: LiveBudgets = LIVE, cancel=None) -> Measured:
    """A Build per formula of ``spec``; a formula over its time limit shows how far it got.

    Finished automata are cached by the engine; a formula that ran out of time is
    remembered here, so typing elsewhere in a spec does not pay its limit again.
    """
    from hltl.planner.automata.sizes import build

    started = time.perf_counter()
    builds = {}
    for name in spec.names:
        formula = spec.formula(name)
        key = (formula, limits.per_formula.seconds)
        found = _STOPPED.get(key)
        if found is None:
            found = build(formula, limits.per_formula.again(cancel=cancel))
            if found.stopped:
                if len(_STOPPED) >= _STOPPED_KEPT:
                    _STOPPED.pop(next(iter(_STOPPED)))
                _STOPPED[key] = found
        builds[name] = found
    return Measured(builds, time.perf_counter() - started)


def compare_flat(spec, limits: LiveBudgets = LIVE, cancel=None, measured: Measured | None = None):
    """The Table 2 comparison of ``spec`` with its flat formula, both sides within ``limits``.

    The hierarchical side is ``measured`` (the sizes just shown) or measured now.
    """
    from hltl.planner.automata.sizes import compare

    measured = measured or measure(spec, limits, cancel)
    return compare(spec, limits.flat.again(cancel=cancel), builds=measured.builds)


def flat_meaning(spec, limits: LiveBudgets = LIVE, cancel=None):
    """Whether ``spec`` (Alg. 1) means what its flat formula means, as ``hltl compare`` says it
    (``(spec, Equivalence)``, for ``equivalence.flat_words``), within the flat side's budget."""
    from hltl.planner.reasoning.equivalence import against_flattening

    return spec, against_flattening(spec, budget=limits.flat.again(cancel=cancel))


# --- reasoning: warnings and example runs (planner.reasoning) ---------------------------

EXAMPLE_SECONDS = 1.0  # one example run or counter-example (lint's budget per check)
EXAMPLES_SECONDS = 1.0  # all of a text's examples while it is checked; the rest come on demand
REASONING_SECONDS = 5.0  # an equivalence or a hierarchy asked for from the palette


def warnings(checked, text: str, cancel=None) -> tuple:
    """The semantic warnings of a text that checks, on its world, under lint's limits per check
    (a check that does not finish is a warning of kind ``skipped`` that names the limit)."""
    from dataclasses import replace

    from hltl.planner.reasoning.lint import LINT_BUDGET, lint

    budget = replace(LINT_BUDGET, cancel=cancel)
    return lint(checked.analysis.spec, world=checked.choice.world, budget=budget, source=text)


def notes(checked, text: str) -> tuple:
    """Lint's information notes of a text that checks (``ends-with-leaf``: a safety conjunct that
    binds only until its leaf completes), as ``hltl check --json`` lists them under ``notes``."""
    from hltl.planner.reasoning.lint import notes as lint_notes

    return lint_notes(checked.analysis.spec, text)


def example_of(spec, name: str, world=None, violating: bool = False, seconds: float = EXAMPLE_SECONDS,
               cancel=None):
    """An example run (``violating``: a counter-example) of the spec ``name``, as ``hltl example
    FILE --spec name`` finds it: the shortest trace on which the hierarchy under ``name`` is
    satisfied as ``hltl eval`` says (``hltl.planner.reasoning.spec_example``)."""
    from hltl.planner.reasoning import spec_example, subtree

    budget = Budget(seconds=seconds, max_states=50_000, cancel=cancel)
    return spec_example(subtree(spec, name), violating=violating, world=world, budget=budget)


def examples(spec, first: str | None, world=None, cancel=None, seconds: float = EXAMPLES_SECONDS):
    """``(name, violating, Example)`` for the specs of ``spec``, ``first``'s two first, then every
    example run, then every counter-example, until ``seconds`` are spent (the rest: on demand)."""
    started = time.perf_counter()
    names = sorted(spec.names, key=lambda name: name != first)
    wanted = [(names[0], False), (names[0], True), *((n, False) for n in names[1:]),
              *((n, True) for n in names[1:])]
    for name, violating in wanted:
        left = round(min(seconds - (time.perf_counter() - started), EXAMPLE_SECONDS), 1)
        if left <= 0:
            return  # a budget in tenths: an undecided one names its limit as "(0.4 s)", not "(0.399982 s)"
        yield name, violating, example_of(spec, name, world, violating, left, cancel)


def flat_formula(spec):
    """The standard formula a spec stands for (its flattening), as ``hltl equiv`` compares files."""
    from hltl.grammar.flatten import flatten

    return flatten(spec).formula


LIMIT_WORDS = {"time": "time limit", "states": "state limit", "nodes": "memory limit", "cancelled": "cancellation"}


def describe_build(build) -> str:
    """``15 / 43`` states / transitions; a build that stopped says which limit stopped it and
    gives how far it got as a lower bound: ``≥ 5,915 states (time limit)``.

    A time limit stops at a different count on each run (the machine's load decides how
    far it gets), so only the bound is a fact, never the number.
    """
    from hltl.tui import durations

    if build is None:
        return "— (a formula stopped at its limit)"
    if build.stopped:
        bound = ">" if build.limit == "states" else "≥"
        reached = f"{build.states_reached:,}"
        if build.limit != "states" and durations.MASKED:
            reached = "#,###"  # how far a time limit got is a live timing too
        return f"{bound} {reached} states ({LIMIT_WORDS.get(build.limit, 'limit')})"
    return f"{build.sizes.states} / {build.sizes.transitions}"


def comparison_status(found) -> str:
    """The editor's status once the flat comparison is in: up to date, or what stopped where."""
    if found.hierarchical is None:
        return "ok · up to date · a formula stopped at its live limit, so no exact sizes (ctrl+r: long limits)"
    if not found.standard.stopped:
        return "ok · sizes and flat comparison up to date"
    limit = LIMIT_WORDS.get(found.standard.limit, "limit")
    return (f"ok · up to date · the flat automaton stopped at its {limit}: "
            f"{describe_build(found.standard).split(' (')[0]} is a lower bound (ctrl+r: long limits)")

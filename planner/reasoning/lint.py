"""Semantic warnings: what a spec means that its author probably did not intend.

Each warning is a ``hltl.grammar.errors.Diagnostic`` with severity "warning", the spec's name and
a kind, at the line and column of the spec or of the top-level conjunct concerned.  A spec
gets the most basic kind that applies, in this order, and then no other:

``unsatisfiable``           no trace satisfies it;
``unsatisfiable-in-world``  none the world can produce (one robot's step: the regions of a
                            cell and one action allowed where the step starts);
``unreachable-by-team``     the world could, but it needs an action no robot group has;
``valid``                   every trace satisfies it: it constrains nothing.

Otherwise each top-level conjunct may get one of

``redundant-conjunct``      implied by the other conjuncts (they are named);
``vacuous``                 an implication whose premise never holds (in the world).

World kinds concern leaves: a non-leaf's propositions are its children.  Every check runs
under its own :class:`~hltl.grammar.budget.Budget` (the one given, afresh); one that does not finish is
reported as kind ``skipped`` with the limit it met, and the spec's remaining checks are
left out, so a spec costs a few budgets at most.  Deciding that something is fine only
needs a trace (found greedily over the conjuncts' small automata); only a warning needs a
search to the end.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.grammar.errors import Diagnostic
from hltl.grammar.printer import to_ascii
from hltl.grammar.spec import Spec
from hltl.planner.reasoning.alphabet import physical_letters, team_letters
from hltl.planner.reasoning.checking import automaton, limit_met
from hltl.planner.reasoning.traces import Part, any_trace, satisfiable
from hltl.planner.world import World

__all__ = ["lint", "KINDS", "LINT_BUDGET"]

KINDS = ("unsatisfiable", "unsatisfiable-in-world", "unreachable-by-team", "valid",
         "redundant-conjunct", "vacuous", "skipped")
# Per check.  `make run` lints every bundled spec: 0.3 s for all of them, the slowest (flat
# 1∧2∧3, 13 conjuncts) 0.1 s; a check that needs a search to the end stops within a second.
LINT_BUDGET = Budget(seconds=1.0, max_states=50_000)


def lint(spec: Spec, *, world: World | None = None, budget: Budget = LINT_BUDGET,
         source: str | None = None) -> tuple[Diagnostic, ...]:
    """Every semantic warning of ``spec``, in file order (``source``: its text, for carets).

    >>> from hltl.grammar import load_spec
    >>> spec = load_spec("r = F a & F b\\na = F x & G (x | !x)\\nb = F (y & !y)")
    >>> [(w.spec, w.kind, w.line, w.column) for w in lint(spec)]
    [('a', 'redundant-conjunct', 2, 11), ('b', 'unsatisfiable', 3, 1)]
    """
    lines = source.splitlines() if source else []
    found: list[Diagnostic] = []
    for name in spec.names:
        found.extend(_SpecLint(spec, name, world if spec.is_leaf(name) else None, budget, lines).run())
    return tuple(found)


class _Skip(Exception):
    """A check met its limit: the spec's remaining checks are left out."""


class _SpecLint:
    """The checks of one spec, in the order of how basic their findings are."""

    def __init__(self, spec: Spec, name: str, world: World | None, budget: Budget, lines: list[str]):
        self.spec, self.name, self.world, self.budget, self.lines = spec, name, world, budget, lines
        self.definition = spec.definition(name)
        self.formula = spec.formula(name)
        self.written = f.conjuncts(self.definition.formula)
        self.conjuncts = tuple(spec.expand(c) for c in self.written)
        self.found: list[Diagnostic] = []

    def run(self) -> list[Diagnostic]:
        try:
            if not self._basic():
                self._per_conjunct()
        except _Skip:
            pass
        return sorted(self.found, key=lambda w: (w.line, w.column))

    # --- reporting --------------------------------------------------------------------
    def warn(self, kind: str, message: str, conjunct: int | None = None) -> None:
        line, column = (self.definition.line, self.definition.column) if conjunct is None \
            else self.definition.conjunct_position(conjunct)
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
        self.found.append(Diagnostic(message, self.spec.filename, line, column, source,
                                     severity="warning", spec=self.name, kind=kind))

    def decide(self, question: str, answer: Callable[[Budget], bool], conjunct: int | None = None) -> bool:
        """``answer`` under a fresh budget; at its limit, a ``skipped`` warning and no more checks."""
        budget = self.budget.again()
        try:
            return answer(budget)
        except Stopped as stop:
            self.warn("skipped", f"could not decide whether {question} within {limit_met(stop, budget)}; "
                      f"further checks of '{self.name}' left out", conjunct)
            raise _Skip from None

    # --- the spec as a whole ----------------------------------------------------------
    def _basic(self) -> bool:
        """The spec-level kinds; True when one applied."""
        name, formula = self.name, self.formula
        if not self.decide(f"'{name}' is satisfiable", lambda c: satisfiable(formula, None, c)):
            self.warn("unsatisfiable", f"no trace satisfies '{name}'")
            return True
        if self.world is not None and self._world_kinds():
            return True
        if self.decide(f"'{name}' is valid", self._valid):
            self.warn("valid", f"every trace satisfies '{name}': it constrains nothing")
            return True
        return False

    def _valid(self, budget: Budget) -> bool:
        return all(any_trace([Part(automaton(c, budget), negated=True)], None, budget) is None
                   for c in self.conjuncts)

    def _world_kinds(self) -> bool:
        world, name, formula = self.world, self.name, self.formula
        physical = physical_letters(world)
        question = f"the world '{world.name}' can produce a trace satisfying '{name}'"
        if not self.decide(question, lambda c: satisfiable(formula, physical, c)):
            self.warn("unsatisfiable-in-world", f"no trace the world '{world.name}' can produce "
                      f"satisfies '{name}' (one robot's step is the regions of one cell and one action "
                      "allowed where the step starts)")
            return True
        team = team_letters(world)
        if team == physical or self.decide(f"the robot groups can satisfy '{name}'",
                                           lambda c: satisfiable(formula, team, c)):
            return False
        missing = _missing_actions(world)
        named = sorted(missing & f.atoms(formula)) or sorted(missing)
        self.warn("unreachable-by-team", f"no robot group can satisfy '{name}': it needs "
                  f"{_quoted(named)}, which no group of '{world.name}' has")
        return True

    # --- conjunct by conjunct ---------------------------------------------------------
    def _per_conjunct(self) -> None:
        redundant = self._redundant() if len(self.conjuncts) > 1 else set()
        for i, conjunct in enumerate(self.conjuncts):
            if i not in redundant:
                self._vacuous(i, conjunct)

    def _redundant(self) -> set[int]:
        """Conjuncts implied by the others still kept, last first (a repeat is the later one)."""
        kept = list(range(len(self.conjuncts)))
        for i in reversed(range(len(self.conjuncts))):
            others = [j for j in kept if j != i]
            if self.decide(f"conjunct {i + 1} is implied by the others",
                           lambda c: self._implied(others, i, c), i):
                kept.remove(i)
                self.warn("redundant-conjunct", f"conjunct {i + 1} '{to_ascii(self.written[i])}' is "
                          f"implied by {self._named(self._fewest(others, i))}; without it "
                          f"'{self.name}' means the same", i)
        return set(range(len(self.conjuncts))) - set(kept)

    def _implied(self, others: Sequence[int], i: int, budget: Budget) -> bool:
        parts = [Part(automaton(self.conjuncts[j], budget)) for j in others]
        return any_trace(parts + [Part(automaton(self.conjuncts[i], budget), negated=True)], None, budget) is None

    def _fewest(self, others: list[int], i: int) -> list[int]:
        """Drop the others not needed to imply conjunct ``i`` (as far as the budget allows)."""
        needed = list(others)
        for j in others:
            trial = [k for k in needed if k != j]
            try:
                if trial and self._implied(trial, i, self.budget.again()):
                    needed = trial
            except Stopped as stop:
                limit_met(stop, self.budget)  # raised again when cancelled
                break
        return needed

    def _named(self, indices: list[int]) -> str:
        quoted = [f"{j + 1} '{to_ascii(self.written[j])}'" for j in indices]
        return ("conjunct " if len(quoted) == 1 else "conjuncts ") + " and ".join(quoted)

    def _vacuous(self, i: int, conjunct: f.Formula) -> None:
        letters = None if self.world is None else team_letters(self.world)
        where = "" if self.world is None else f" in the world '{self.world.name}'"
        for node in dict.fromkeys(n for n in f.subformulas(conjunct) if isinstance(n, f.Implies)):
            premise = f.Eventually(node.left)
            if not self.decide(f"the premise of '{to_ascii(node)}' can hold",
                               lambda c: satisfiable(premise, letters, c), i):
                self.warn("vacuous", f"the premise '{to_ascii(node.left)}' of '{to_ascii(node)}' never "
                          f"holds{where}: the implication is vacuously true", i)
                return


def _missing_actions(world: World) -> set[str]:
    everything = world.actions.actions | {world.actions.default}
    return set(everything) - set().union(*(g.actions for g in world.groups))


def _quoted(names: list[str]) -> str:
    return ", ".join(f"'{n}'" for n in names)

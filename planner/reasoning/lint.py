"""Semantic warnings: what a spec means that its author probably did not intend.

Each warning is a ``hltl.grammar.errors.Diagnostic`` with severity "warning", the spec's name and
a kind, at the line and column of the spec or of the top-level conjunct concerned.  A spec
gets the most basic kind that applies, in this order, and then no other:

``unsatisfiable``           no trace satisfies it;
``unsatisfiable-in-world``  no run the world allows, as ``hltl plan`` plays a leaf: letter by
                            letter first (one robot's step is the regions of a cell and one
                            action allowed where the step starts), then on the world's moves
                            (``moves``: one cell per instant, actions as the modes allow);
                            the message names the first thing the world forbids;
``unreachable-by-team``     the world could, but no run of the robot groups does (an action no
                            group has, or a run one group alone would have to make);
``valid``                   every trace satisfies it: it constrains nothing;
``completes-immediately``   a leaf satisfied by one letter where none of its propositions
                            holds (one the world allows): it completes at the first instant
                            where nothing it names happens (Alg. 1), so it enforces nothing.

Otherwise each top-level conjunct may get one of

``valid``                   the conjunct alone is satisfied by every trace;
``redundant-conjunct``      implied by the other conjuncts (they are named);
``vacuous``                 an implication whose premise never holds (in the world: on its
                            letters, then on its moves): ``a -> b``, and ``!a | b``
                            (``!(a & b) | F c``: premise ``a & b``).

:func:`notes` are information, not warnings (the paper's scenarios do it on purpose):
``ends-with-leaf``          a safety conjunct in a leaf with siblings binds only until that
                            leaf completes, while its siblings go on.

World kinds concern leaves: a non-leaf's propositions are its children.  Every check runs
under its own :class:`~hltl.grammar.budget.Budget` (the one given, afresh); one that does not finish is
reported as kind ``skipped`` with the limit it met, and the spec's remaining checks are
left out, so a spec costs a few budgets at most; only the check on the world's moves says
nothing at its limit (the letter-by-letter checks have passed; the flat files 1∧3, 2∧3 and
1∧2∧3 have automata out of its reach).  Deciding that something is fine only
needs a trace (found greedily over the conjuncts' small automata); only a warning needs a
search to the end.

A spec's findings are remembered (by its name, formulas, world and the limits; a check stopped by
its cancel hook leaves nothing behind): an editor or language server lints the same specs again
on every keystroke.  A check that met its limit is not tried again under the same limits.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import lru_cache

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.grammar.errors import Diagnostic
from hltl.grammar.printer import to_ascii
from hltl.grammar.semantics import holds
from hltl.grammar.spec import Spec
from hltl.planner.reasoning.alphabet import physical_letters, team_letters
from hltl.planner.reasoning.checking import automaton, limit_met
from hltl.planner.reasoning.forbidden import first_forbidden
from hltl.planner.reasoning.moves import (any_robots, leaf_run, load_once, team_robots, unrestricted_team,
                                          world_actions)
from hltl.planner.reasoning.traces import Part, any_trace, satisfiable
from hltl.planner.world import World

__all__ = ["lint", "notes", "KINDS", "NOTE_KINDS", "LINT_BUDGET"]

KINDS = ("unsatisfiable", "unsatisfiable-in-world", "unreachable-by-team", "valid",
         "completes-immediately", "redundant-conjunct", "vacuous", "skipped")
NOTE_KINDS = ("ends-with-leaf",)
# Per check.  `make run` lints every bundled spec: 0.3 s for all of them, the slowest (flat
# 1∧2∧3, 13 conjuncts) 0.1 s; a check that needs a search to the end stops within a second.
LINT_BUDGET = Budget(seconds=1.0, max_states=50_000)
# The check on the world's moves, of that: 25 ms at most for a bundled leaf on the office; a
# leaf whose automaton takes longer to build (the flat files 1∧3, 2∧3, 1∧2∧3) is not reported.
MOVES_SECONDS = 0.3


def lint(spec: Spec, *, world: World | None = None, budget: Budget = LINT_BUDGET,
         source: str | None = None) -> tuple[Diagnostic, ...]:
    """Every semantic warning of ``spec``, in file order (``source``: its text, for carets).

    >>> from hltl.grammar import load_spec
    >>> spec = load_spec("r = F a & F b\\na = F x & G (x | !x)\\nb = F (y & !y)")
    >>> [(w.spec, w.kind, w.line, w.column) for w in lint(spec)]
    [('a', 'valid', 2, 11), ('b', 'unsatisfiable', 3, 1)]
    """
    lines = source.splitlines() if source else []
    found: list[Diagnostic] = []
    for name in spec.names:
        checks = _SpecLint(spec, name, world if spec.is_leaf(name) else None, budget)
        found.extend(sorted((_placed(spec, name, finding, lines) for finding in _remembered(checks)),
                            key=lambda w: (w.line, w.column)))
    return tuple(found)


@dataclass(frozen=True)
class _Finding:
    """A warning before it is placed in the text (``conjunct``: the top-level conjunct, or None)."""

    kind: str
    message: str
    conjunct: int | None = None


def _placed(spec: Spec, name: str, finding: _Finding, lines: list[str]) -> Diagnostic:
    definition = spec.definition(name)
    line, column = (definition.line, definition.column) if finding.conjunct is None \
        else definition.conjunct_position(finding.conjunct)
    source = lines[line - 1] if 0 < line <= len(lines) else ""
    return Diagnostic(finding.message, spec.filename, line, column, source,
                      severity="warning", spec=name, kind=finding.kind)


@lru_cache(maxsize=4096)
def _remembered(checks: "_SpecLint") -> tuple[_Finding, ...]:
    """The findings of ``checks``, or of earlier checks with the same key (``_SpecLint`` is
    equal by it); ``Stopped`` by the cancel hook goes through, and is not remembered."""
    return checks.run()


class _Skip(Exception):
    """A check met its limit: the spec's remaining checks are left out."""


class _SpecLint:
    """The checks of one spec, in the order of how basic their findings are."""

    def __init__(self, spec: Spec, name: str, world: World | None, budget: Budget):
        self.spec, self.name, self.world, self.budget = spec, name, world, budget
        self.formula = spec.formula(name)
        self.written = f.conjuncts(spec.definition(name).formula)
        self.conjuncts = tuple(spec.expand(c) for c in self.written)
        self.found: list[_Finding] = []

    @property
    def key(self) -> tuple:
        """Everything the findings depend on."""
        return (self.name, self.spec.is_leaf(self.name), self.alone, self.formula, self.written, self.conjuncts,
                self.world, self.budget.seconds, self.budget.max_states)

    def __eq__(self, other) -> bool:
        return isinstance(other, _SpecLint) and self.key == other.key

    def __hash__(self) -> int:
        return hash(self.key)

    def run(self) -> tuple[_Finding, ...]:
        try:
            if not self._basic():
                self._per_conjunct()
        except _Skip:
            pass
        return tuple(self.found)

    # --- reporting --------------------------------------------------------------------
    def warn(self, kind: str, message: str, conjunct: int | None = None) -> None:
        self.found.append(_Finding(kind, message, conjunct))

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
        if self.spec.is_leaf(name) and self._completes_immediately():
            where = "" if self.world is None else f" the world '{self.world.name}' allows"
            self.warn("completes-immediately", f"'{name}' is satisfied by one instant{where} where none of "
                      f"{_quoted(sorted(f.atoms(formula)))} holds: it completes at the first such instant "
                      "(Alg. 1), so its constraints are never enforced")
            return True
        return False

    def _completes_immediately(self) -> bool:
        """One letter naming none of the leaf's propositions (a world's, under a world) satisfies it."""
        atoms = f.atoms(self.formula)
        if self.world is not None and not any(not (letter & atoms) for letter in team_letters(self.world)):
            return False
        return holds(self.formula, [frozenset()])

    def _valid(self, budget: Budget) -> bool:
        return all(any_trace([Part(automaton(c, budget), negated=True)], None, budget) is None
                   for c in self.conjuncts)

    def _world_kinds(self) -> bool:
        """Letter by letter first (cheap, and its message is plainer), then on the world's moves."""
        world, name, formula = self.world, self.name, self.formula
        question = f"the world '{world.name}' can produce a trace satisfying '{name}'"
        if not self.decide(question, lambda c: satisfiable(formula, physical_letters(world), c)):
            self.warn("unsatisfiable-in-world", f"no trace the world '{world.name}' can produce "
                      f"satisfies '{name}' (one robot's step is the regions of one cell and one action "
                      "allowed where the step starts)")
            return True
        if not self._has_a_run(any_robots(world)):
            reason = self.decide(f"what the world '{world.name}' forbids '{name}'",
                                 lambda c: first_forbidden(automaton(formula, c), any_robots(world),
                                                           alone=self.alone, budget=c))
            self.warn("unsatisfiable-in-world", f"no run the world '{world.name}' allows satisfies "
                      f"'{name}': {reason}")
            return True
        if unrestricted_team(world):
            return False
        if not self.decide(f"the robot groups can satisfy '{name}'",
                           lambda c: satisfiable(formula, team_letters(world), c)):
            missing = _missing_actions(world)
            named = sorted(missing & f.atoms(formula)) or sorted(missing)
            self.warn("unreachable-by-team", f"no robot group can satisfy '{name}': it needs "
                      f"{_quoted(named)}, which no group of '{world.name}' has")
            return True
        if not self._has_a_run(team_robots(world)):
            self.warn("unreachable-by-team", f"no run of the robot groups of '{world.name}' satisfies "
                      f"'{name}': {self._what_groups_lack()}")
            return True
        return False

    @property
    def alone(self) -> bool:
        """The file's only leaf: no other leaf's work comes between its instants."""
        return len(self.spec.leaves) == 1

    def _has_a_run(self, robots, formula: f.Formula | None = None) -> bool:
        """Whether the robots' moves allow a run of the leaf satisfying ``formula`` (the leaf's
        own by default); True when that is not decided within the budget (the letter-by-letter
        checks have passed: a big flat leaf whose automaton is out of reach is not reported
        for want of time)."""
        load_once()
        budget = self.budget.again()
        budget = replace(budget, seconds=min(budget.seconds or MOVES_SECONDS, MOVES_SECONDS))
        formula = self.formula if formula is None else formula
        try:
            return leaf_run(automaton(formula, budget), robots, alone=self.alone, budget=budget) is not None
        except Stopped as stop:
            limit_met(stop, budget)  # raised again when cancelled
            return True

    def _what_groups_lack(self) -> str:
        """The actions each group lacks of those the leaf names; else what their moves forbid."""
        world, named = self.world, f.atoms(self.formula) & world_actions(self.world)
        lacks = [(g.name, sorted(named - g.actions)) for g in world.groups]
        if all(missing for _, missing in lacks):
            said = "; ".join(f"'{group}' lacks {_quoted(missing)}" for group, missing in lacks)
            return f"{said}, and a robot takes over from another only at a decomposition state"
        return self.decide(f"what the groups of '{world.name}' cannot do for '{self.name}'",
                           lambda c: first_forbidden(automaton(self.formula, c), team_robots(world),
                                                     alone=self.alone, budget=c))

    # --- conjunct by conjunct ---------------------------------------------------------
    def _per_conjunct(self) -> None:
        valid = self._valid_conjuncts() if len(self.conjuncts) > 1 else set()
        redundant = self._redundant(valid) if len(self.conjuncts) - len(valid) > 1 else set()
        for i, conjunct in enumerate(self.conjuncts):
            if i not in redundant | valid:
                self._vacuous(i, conjunct)

    def _valid_conjuncts(self) -> set[int]:
        """Conjuncts every trace satisfies, each a ``valid`` warning (not "implied by another")."""
        found = set()
        for i, conjunct in enumerate(self.conjuncts):
            if self.decide(f"conjunct {i + 1} is valid", lambda budget, c=conjunct: self._valid_alone(c, budget), i):
                found.add(i)
                self.warn("valid", f"conjunct {i + 1} '{to_ascii(self.written[i])}' is satisfied by every "
                          "trace: it constrains nothing", i)
        return found

    @staticmethod
    def _valid_alone(conjunct: f.Formula, budget: Budget) -> bool:
        return any_trace([Part(automaton(conjunct, budget), negated=True)], None, budget) is None

    def _redundant(self, valid: set[int]) -> set[int]:
        """Conjuncts implied by the others still kept, last first (a repeat is the later one);
        the ``valid`` ones are left out on both sides."""
        kept = [i for i in range(len(self.conjuncts)) if i not in valid]
        for i in reversed(list(kept)):
            others = [j for j in kept if j != i]
            if self.decide(f"conjunct {i + 1} is implied by the others",
                           lambda c: self._implied(others, i, c), i):
                kept.remove(i)
                self.warn("redundant-conjunct", f"conjunct {i + 1} '{to_ascii(self.written[i])}' is "
                          f"implied by {self._named(self._fewest(others, i))}; without it "
                          f"'{self.name}' means the same", i)
        return set(range(len(self.conjuncts))) - set(kept) - valid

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
        for node, premise in _implications(conjunct):
            eventually = f.Eventually(premise)
            if not self.decide(f"the premise of '{to_ascii(node)}' can hold",
                               lambda c: satisfiable(eventually, letters, c), i) \
                    or self.world is not None and not self._has_a_run(team_robots(self.world), eventually):
                self.warn("vacuous", f"the premise '{to_ascii(premise)}' of '{to_ascii(node)}' never "
                          f"holds{where}: the implication is vacuously true", i)
                return


def _implications(formula: f.Formula):
    """(node, premise) of every implication-shaped node: ``p -> q``, and ``!p | q`` (``!p1 |
    !p2 | q``: premise ``p1 & p2``), each once."""
    for node in dict.fromkeys(f.subformulas(formula)):
        if isinstance(node, f.Implies):
            yield node, node.left
        elif isinstance(node, f.Or):
            negated = [op.operand for op in node.operands if isinstance(op, f.Not)]
            if negated and len(negated) < len(node.operands):
                yield node, f.conjoin(tuple(negated))


def notes(spec: Spec, source: str | None = None) -> tuple[Diagnostic, ...]:
    """``ends-with-leaf`` notes (severity "note"): each safety conjunct (``G ...``) of a leaf
    that has siblings, which binds only until that leaf completes while they go on (Alg. 1).

    >>> from hltl.grammar import load_spec
    >>> [(n.spec, n.kind, n.severity) for n in notes(load_spec("r = F a & F b\\na = F x & G !y\\nb = F y"))]
    [('a', 'ends-with-leaf', 'note')]
    """
    lines = source.splitlines() if source else []
    parents = {kid: name for name in spec.names for kid in spec.children(name)}
    found = []
    for leaf in spec.leaves:
        siblings = [k for k in spec.children(parents[leaf]) if k != leaf] if leaf in parents else []
        if not siblings:
            continue
        d = spec.definition(leaf)
        for i, written in enumerate(f.conjuncts(d.formula)):
            if isinstance(spec.expand(written), f.Always):
                line, column = d.conjunct_position(i)
                text = lines[line - 1] if 0 < line <= len(lines) else ""
                found.append(Diagnostic(
                    f"'{to_ascii(written)}' binds only until '{leaf}' completes (Alg. 1), not while "
                    f"{_quoted(siblings)} go{'es' * (len(siblings) == 1)} on", spec.filename, line, column, text, severity="note",
                    spec=leaf, kind="ends-with-leaf"))
    return tuple(found)


def _missing_actions(world: World) -> set[str]:
    return set(world_actions(world)) - set().union(*(g.actions for g in world.groups))


def _quoted(names: list[str]) -> str:
    return ", ".join(f"'{n}'" for n in names)

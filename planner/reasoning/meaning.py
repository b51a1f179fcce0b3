"""What an operand means: one rule for every aid that compares or exemplifies.

* A spec file means what ``hltl eval`` says of it on a plain trace (Alg. 1): it is satisfied
  once its root completes, whatever follows; a one-spec file too, so it is satisfied once
  some prefix satisfies its formula.  Decided on the hierarchy's own automaton
  (``planner.automata.cascade``).
* A formula means the LTL_f formula on the whole trace.
* ``--flattened`` reads a file as its flattening, a formula on whole traces.

Each meaning has its automaton (for deciding) and its evaluator (for checking a witness
before anybody is shown it): ``grammar.semantics`` is the oracle of both.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget
from hltl.grammar.semantics import StateSpec, holds, output_words
from hltl.grammar.spec import Definition, Spec
from hltl.planner.automata import DFA
from hltl.planner.automata.cascade import hierarchy_dfa, spec_hierarchy
from hltl.planner.reasoning.checking import PHASE, automaton

__all__ = ["RULE", "Meaning", "Hierarchy", "WholeTrace", "meaning_of", "spec_satisfied",
           "one_spec_file", "completions"]

RULE = ("a spec file means what `hltl eval` says of it (Alg. 1: satisfied once its root completes, "
        "whatever follows; a one-spec file once some prefix satisfies its formula); a formula means "
        "the LTL_f formula on the whole trace; --flattened reads files as their flattenings, formulas")


class Meaning:
    """A language of non-empty plain traces: an automaton to decide on, an evaluator to check."""

    def dfa(self, budget: Budget) -> DFA:
        """Its automaton within what is left of ``budget`` (``Stopped`` at a limit)."""
        raise NotImplementedError

    def satisfied(self, trace: Sequence[Collection[str]]) -> bool:
        raise NotImplementedError

    @property
    def reading(self) -> str:
        """How it is read, in words for a header."""
        raise NotImplementedError


@dataclass(frozen=True)
class WholeTrace(Meaning):
    """An LTL_f formula on the whole trace."""

    formula: f.Formula

    def dfa(self, budget: Budget) -> DFA:
        return automaton(self.formula, budget)

    def satisfied(self, trace) -> bool:
        return holds(self.formula, trace)

    @property
    def reading(self) -> str:
        return "the formula on the whole trace"


@dataclass(frozen=True)
class Hierarchy(Meaning):
    """A spec under Alg. 1 on plain traces (every leaf reads the whole trace)."""

    spec: Spec

    def dfa(self, budget: Budget) -> DFA:
        spec = self.spec
        order = spec.post_order()
        shape = spec_hierarchy(order, {name: spec.children(name) for name in order},
                               {name: spec.formula(name) for name in order},
                               lambda formula: automaton(formula, budget))
        budget.check(PHASE)
        return hierarchy_dfa(shape, budget)

    def satisfied(self, trace) -> bool:
        return spec_satisfied(self.spec, trace)

    @property
    def reading(self) -> str:
        if len(self.spec.names) == 1:
            return "a spec file (Alg. 1: once some prefix satisfies it)"
        return "a hierarchy (Alg. 1: once its root completes)"


def meaning_of(operand: "Meaning | f.Formula | Spec") -> Meaning:
    """A formula is read on whole traces, a spec as a hierarchy; a meaning stays itself."""
    if isinstance(operand, Meaning):
        return operand
    if isinstance(operand, Spec):
        return Hierarchy(operand)
    return WholeTrace(operand)


def spec_satisfied(spec: Spec, trace: Sequence[Collection[str]]) -> bool:
    """What ``hltl eval`` says of a plain trace: every leaf reads every letter (Alg. 1)."""
    return any(completions(spec, trace)[spec.root])


def completions(spec: Spec, trace: Sequence[Collection[str]]) -> dict[str, list[bool]]:
    """Each spec's output word on a plain trace (Alg. 1): whether it completes at each instant."""
    order = spec.post_order()
    leaves = [name for name in order if spec.is_leaf(name)]
    sequence = [[StateSpec(frozenset(letter), leaf) for leaf in leaves] for letter in trace]
    return output_words({name: spec.formula(name) for name in order},
                        {name: spec.children(name) for name in order}, spec.root, sequence)


def one_spec_file(formula: f.Formula, name: str = "phi") -> Spec:
    """``formula`` written as a file of one spec: what it means read as a spec file."""
    return Spec((Definition(name, formula),))

"""The exact minimal size of a formula: explicit products while they fit, symbolic past them.

``ltlf_to_dfa`` builds every automaton explicitly (the planner and the exports need its
states and guards).  A size alone — the benchmarks', a spec's totals — need not: for a
top-level conjunction, each conjunct's minimal DFA is built, the products are taken in
``compose.ORDER`` and minimised as they go while a product's pairs stay within
``SYMBOLIC_FROM``, and what is left is intersected symbolically (``symbolic``, CUDD through
``dd``), which counts the minimal states exactly without numbering them.  Without ``dd`` the
explicit products go on to the end, as in ``ltlf_to_dfa``.
"""

from __future__ import annotations

from dataclasses import dataclass

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget
from hltl.planner.automata import compose, symbolic
from hltl.planner.automata import terms as t
from hltl.planner.automata.compile import building, ltlf_to_dfa
from hltl.planner.automata.construction import PRODUCT, Construction
from hltl.planner.automata.dfa import DFA
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.mtbdd import Manager
from hltl.planner.automata.progression import explore

__all__ = ["MinimalSize", "minimal_size", "SYMBOLIC_FROM"]

# Pairs of an explicit product past which the rest goes symbolic (measured on the families:
# docs/automata.md, "Symbolic products").
SYMBOLIC_FROM = 1 << 10


@dataclass(frozen=True)
class MinimalSize:
    states: int  # the minimal trimmed DFA's states (sink left out), as DFA.num_states
    complete: int  # the minimal complete DFA's (sink included), as MONA counts
    method: str  # explicit | symbolic
    parts: int = 1  # automata intersected symbolically (1: none)


def minimal_size(formula: f.Formula, budget: Budget = Budget(), *, order: str = compose.ORDER,
                 symbolic_from: int | None = SYMBOLIC_FROM, diagrams: Manager | None = None) -> MinimalSize:
    """The minimal DFA's size of ``formula``, exactly; ``budget`` as for ``ltlf_to_dfa`` (read
    between the symbolic fixpoint's rounds too).  ``symbolic_from=None``: explicit to the end."""
    term = t.nnf(formula)
    if term.op != t.OP_AND or symbolic_from is None or not symbolic.available():
        return _explicit(ltlf_to_dfa(formula, budget, diagrams=diagrams))
    diagrams = Manager() if diagrams is None else diagrams  # its own: the symbolic parts stay out of SHARED
    with building(diagrams, budget):
        work = Construction(diagrams, budget)
        parts = [minimise(explore(conjunct, work), work) for conjunct in term.args]
        left = compose.fold_within(parts, work, order, bound=symbolic_from)
        if len(left) == 1:
            return _explicit(DFA(formula, left[0], diagrams))
        # the conjuncts themselves, not the products so far: a part of a thousand states costs
        # the fixpoints ten times what its small factors do (GF(16): 8 s against 0.8 s)
        size = symbolic.minimal_size(diagrams, parts, tick=work.step(PRODUCT).poll)
    return MinimalSize(size.states, size.complete, "symbolic", len(parts))


def _explicit(dfa: DFA) -> MinimalSize:
    return MinimalSize(dfa.num_states, dfa.complete()[0], "explicit")

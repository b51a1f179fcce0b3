"""Answers from automata that a person can check by eye: examples, warnings, equivalence, hierarchies.

One module per aid, each a pure function returning frozen dataclasses, never printing, every
check under a budget (:class:`Limits`: seconds, states, a cancel hook) so that the editor can
ask from a worker thread while a person types:

``examples``      the shortest trace satisfying (violating) a formula, or a spec as eval reads it;
``runs``          an example run of a whole hierarchy (a state-specification sequence);
``lint``          semantic warnings: unsatisfiable, valid, redundant conjuncts, vacuity, ...;
``equivalence``   equivalence decided exactly, with the shortest distinguishing trace;
``hierarchize``   a hierarchical spec proposed for a flat formula.

Shared pieces: ``limits`` (budgets, :class:`Undecided`, :class:`Cancelled`), ``alphabet``
(letter order, letters of a world), ``traces`` (searching products of automata on the fly),
``bound`` (how many instants a hierarchy's root still needs, to guide runs).
"""

from hltl.planner.reasoning.equivalence import Equivalence, equivalence
from hltl.planner.reasoning.examples import Example, Step, example, spec_example
from hltl.planner.reasoning.limits import Cancelled, Limits, Undecided
from hltl.planner.reasoning.runs import hierarchy_example, subtree

__all__ = ["Limits", "Undecided", "Cancelled", "Example", "Step", "example", "spec_example", "hierarchy_example",
           "subtree", "Equivalence", "equivalence"]

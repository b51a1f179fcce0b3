"""The planner's heuristics, one module each over one interface (``base``).

=============  ========  =====================================================
name           kind      what it does
=============  ========  =====================================================
``order``      pruning   temporal order between leaves (paper, heuristic 1)
``switch``     pruning   essential switch transitions (paper, heuristic 2)
``automaton``  estimate  progress of the leaves' automata (paper, heuristic 3)
``distance``   estimate  relaxed cost still to pay (ours)
``bound``      estimate  admissible, consistent A* bound (ours; not in ``all``)
=============  ========  =====================================================

:data:`REGISTRY` maps names to classes; :func:`parse_heuristics` reads the
``--heuristics`` option; :func:`build` makes the pruning heuristics and the
guide (``node -> sum of weight * estimate``) the search uses (all in ``registry``).
Importing this package imports none of them until a name is used.
"""

from hltl.grammar.lazy import export_lazily

__all__ = ["REGISTRY", "DEFAULT", "Heuristic", "Pruning", "Estimate", "parse_heuristics", "build",
           "usage", "admissible", "pruning", "exact"]
export_lazily(__name__, {
    "registry": ("REGISTRY", "DEFAULT", "parse_heuristics", "build", "usage", "admissible", "pruning", "exact"),
    "base": ("Heuristic", "Pruning", "Estimate"),
})

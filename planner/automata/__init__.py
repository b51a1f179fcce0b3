"""LTL_f -> minimal DFA, in process: the engine under sizes, comparisons and the planner.

>>> from hltl.grammar.parser import parse_formula
>>> from hltl.planner.automata import ltlf_to_dfa
>>> dfa = ltlf_to_dfa(parse_formula("F a & G !b"))
>>> dfa.num_states, dfa.sizes().transitions
(2, 3)
>>> ldfa = dfa.over_letters([frozenset(), frozenset({"a"}), frozenset({"b"})])
>>> ldfa.delta[0], ldfa.sink
((0, 1, 2), 2)

Modules, one job each: ``terms`` (state formulas), ``mtbdd`` (symbolic
transitions, their ``Manager``), ``construction`` (one build's manager, budget and
memory guard), ``progression`` (formula -> DFA), ``minimise``, ``product``,
``compile`` (entry point, compositional path), ``dfa`` (the symbolic DFA),
``letters`` and ``decompose`` (explicit alphabet, decomposition sets, progress),
``guards`` and ``export`` (JSON, DOT, HOA), ``sizes`` (spec totals); its benchmark is
``hltl.planner.bench.automata``.  The names above are imported when first used.
"""

from hltl.grammar.lazy import export_lazily

__all__ = ["ltlf_to_dfa", "clear_cache", "SHARED", "Manager", "DFA", "LetterDFA", "Sizes", "SINK"]
export_lazily(__name__, {
    "compile": ("ltlf_to_dfa", "clear_cache", "SHARED"),
    "mtbdd": ("Manager",),
    "dfa": ("DFA", "Sizes", "SINK"),
    "letters": ("LetterDFA",),
})

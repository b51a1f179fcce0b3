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
``guards`` and ``export`` (JSON, DOT, HOA), ``sizes`` (spec totals), ``bench``.
"""

from hltl.planner.automata.compile import SHARED, clear_cache, ltlf_to_dfa
from hltl.planner.automata.dfa import DFA, SINK, Sizes
from hltl.planner.automata.letters import LetterDFA
from hltl.planner.automata.mtbdd import Manager

__all__ = ["ltlf_to_dfa", "clear_cache", "SHARED", "Manager", "DFA", "LetterDFA", "Sizes", "SINK"]

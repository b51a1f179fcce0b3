"""``ltlf_to_dfa``: the engine's entry point, with the compositional path for conjunctions.

A formula whose negation normal form is a conjunction is compiled conjunct by
conjunct; each part is minimised, then parts are intersected smallest first
and minimised after every product.  Flat specs are big conjunctions of task
formulas, and products of minimal parts stay far smaller than what
progression of the whole formula would reach; the left fold multiplies by one
small factor per step, so intermediate automata stay near the final size.  Other formulas go through
progression and minimisation directly.
"""

from __future__ import annotations

import gc
import threading
from collections import OrderedDict
from contextlib import contextmanager
from collections.abc import Callable

from hltl.grammar import formula as f
from hltl.planner.automata import mtbdd
from hltl.planner.automata import terms as t
from hltl.planner.automata.dfa import DFA
from hltl.planner.automata.limits import Budget
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.product import intersect
from hltl.planner.automata import progression
from hltl.planner.automata.progression import explore
from hltl.planner.automata.raw import Raw

__all__ = ["ltlf_to_dfa", "clear_cache"]

_CACHE: "OrderedDict[f.Formula, DFA]" = OrderedDict()
_PARTS: "OrderedDict[t.Term, Raw]" = OrderedDict()
_CACHE_SIZE = 512
_MANY_YOUNG = 100_000  # objects allocated and kept since the last collection
_LOCK = threading.RLock()


def ltlf_to_dfa(
    formula: f.Formula,
    *,
    max_states: int | None = None,
    timeout: float | None = None,
    progress: Callable[[int], None] | None = None,
    cancel: Callable[[], bool] | None = None,
) -> DFA:
    """The minimal trimmed DFA of an LTL_f formula, with symbolic guards.

    Parameters
    ----------
    formula : grammar.formula.Formula
    max_states : int, optional
        Stop when a construction step (progression or one product) reaches
        more states than this, before minimisation.
    timeout : float, optional
        Seconds; checked while states are created and every few thousand
        diagram nodes of each minimisation pass.
    progress : callable, optional
        Called now and then with the number of states of the current step.
    cancel : callable, optional
        Polled now and then; returning True stops the construction.

    Raises
    ------
    AutomatonTooLarge
        At a limit (``states_reached``, ``seconds`` say how far it got).

    Results are cached per formula (and shared by later calls whatever their
    limits).  The empty word is accepted exactly when ``hltl.grammar.semantics``
    says the formula holds on the empty trace.

    Examples
    --------
    >>> from hltl.grammar.parser import parse_formula
    >>> dfa = ltlf_to_dfa(parse_formula("F a & F b"))
    >>> dfa.num_states, dfa.initial, sorted(dfa.accepting)
    (4, 0, [3])
    >>> dfa.accepts([{"b"}, {"a"}])
    True
    """
    found = _CACHE.get(formula)
    if found is not None:
        _CACHE.move_to_end(formula)
        return found
    with _LOCK, _no_gc():  # the memos are shared: one construction at a time
        budget = Budget(max_states, timeout, progress, cancel)
        dfa = DFA(formula, _compile(t.nnf(formula), budget))
        _remember(_CACHE, formula, dfa)
    return dfa


@contextmanager
def _no_gc():
    """Pause the cyclic garbage collector: construction allocates millions of small tuples
    (no cycles), and collections over the growing heap took 60% of the time of big builds."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            _age_young_objects()
            gc.enable()


def _age_young_objects() -> None:
    """After a big construction, count its survivors as old: the first collection would
    otherwise scan them all (half a second past a time limit on flat 1∧2∧3)."""
    if gc.get_count()[0] > _MANY_YOUNG:
        gc.freeze()  # every tracked object to the permanent generation, then to the oldest
        gc.unfreeze()


def clear_cache() -> None:
    """Forget compiled automata and construction memos (benchmarks time cold builds so).

    DFAs already handed out stay valid: their diagram nodes are never freed.
    """
    with _LOCK:
        _CACHE.clear()
        _PARTS.clear()
        progression.clear_memos()
        t.clear_memos()


def _remember(cache: OrderedDict, key, value) -> None:
    cache[key] = value
    if len(cache) > _CACHE_SIZE:
        cache.popitem(last=False)


def _compile(term: t.Term, budget: Budget) -> Raw:
    if term.op != t.OP_AND:
        return _part(term, budget)
    parts = sorted((_part(conjunct, budget) for conjunct in term.args), key=lambda raw: raw.size)
    result = parts[0]
    for part in parts[1:]:  # a left fold, smallest first: every step adds one small factor
        result = _step(result, part, budget)
    return result


def _step(result: Raw, part: Raw, budget: Budget) -> Raw:
    """The product of ``result`` and ``part``, minimised; the product's own nodes are given
    back to the store (a big product has millions, its minimal automaton far fewer)."""
    mark = mtbdd.node_count()
    try:
        return minimise(intersect(result, part, budget), budget, drop_from=mark)
    except BaseException:  # stopped at a limit: nothing is kept
        mtbdd.keep_only(mark, [])
        raise


def _part(term: t.Term, budget: Budget) -> Raw:
    found = _PARTS.get(term)
    if found is None:
        found = minimise(explore(term, budget), budget)
        _remember(_PARTS, term, found)
    return found

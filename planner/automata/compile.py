"""``ltlf_to_dfa``: the engine's entry point, with the compositional path for conjunctions.

A formula whose negation normal form is a conjunction is compiled conjunct by
conjunct; each part is minimised, then parts are intersected in ``compose.ORDER``
(pairwise, the two smallest first: measured fastest) and minimised after every product.
Flat specs are big conjunctions of task formulas, and products of minimal parts stay far
smaller than what progression of the whole formula would reach.  Other formulas go through
progression and minimisation directly.
"""

from __future__ import annotations

import gc
import threading
from collections import OrderedDict
from collections.abc import Callable
from contextlib import contextmanager, suppress

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget
from hltl.planner.automata import terms as t
from hltl.planner.automata.compose import fold
from hltl.planner.automata.construction import NORMAL_FORM, PHASE, Construction
from hltl.planner.automata.dfa import DFA
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.mtbdd import Manager
from hltl.planner.automata.progression import explore
from hltl.planner.automata.raw import Raw

__all__ = ["ltlf_to_dfa", "clear_cache", "SHARED", "building"]

# The diagrams of every caller that brings no manager of its own: its memos cache the
# automata compiled there, so the editor, the planner and the reasoning aids share them.
SHARED = Manager()
_CACHE_SIZE = 512
_MANY_YOUNG = 100_000  # objects allocated and kept since the last collection
_WAIT = 0.05  # seconds between two readings of the budget while another construction runs
_UNLIMITED = Budget()


def ltlf_to_dfa(
    formula: f.Formula,
    budget: Budget = _UNLIMITED,
    *,
    progress: Callable[[int], None] | None = None,
    diagrams: Manager | None = None,
) -> DFA:
    """The minimal trimmed DFA of an LTL_f formula, with symbolic guards.

    Parameters
    ----------
    formula : grammar.formula.Formula
    budget : hltl.grammar.budget.Budget, optional
        ``max_states`` stops a construction step (progression or one product) that
        reaches more states, before minimisation; ``seconds`` (from the budget's start)
        is read while states are created and every few thousand diagram nodes of each
        minimisation pass, and so is ``cancel``, also while waiting for another thread's
        construction in the same manager.
    progress : callable, optional
        Called now and then with the number of states of the current step.
    diagrams : mtbdd.Manager, optional
        Where to build (default ``SHARED``).  One construction at a time builds in a
        manager; constructions in two managers run side by side.

    Raises
    ------
    hltl.grammar.budget.Stopped
        At a limit (``reason``; ``states_reached``, ``seconds`` say how far it got).

    Results are cached per formula in the manager (and shared by later calls whatever
    their budget).  The empty word is accepted exactly when ``hltl.grammar.semantics``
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
    diagrams = SHARED if diagrams is None else diagrams
    cache = diagrams.memo("automata", OrderedDict)
    found = cache.get(formula)
    if found is not None:
        with suppress(KeyError):  # dropped meanwhile by another thread's construction
            cache.move_to_end(formula)
        return found
    with building(diagrams, budget):
        found = cache.get(formula)  # built meanwhile by the construction waited for
        if found is None:
            work = Construction(diagrams, budget, progress)
            with diagrams.polled_by(work.poll):
                term = t.nnf(formula, poll=work.step(NORMAL_FORM).poll)
                found = DFA(formula, _compile(term, work), diagrams)
            _remember(cache, formula, found)
        else:
            cache.move_to_end(formula)
    return found


@contextmanager
def building(diagrams: Manager, budget: Budget):
    """One construction's hold on ``diagrams``: the manager's lock (waited for under
    ``budget``) with the collector paused.  Every construction in a manager (this module's,
    a hierarchy's cascade) makes its nodes under it."""
    with _holding(diagrams, budget), _collector_paused():
        yield


@contextmanager
def _holding(diagrams: Manager, budget: Budget):
    """The manager's lock for one construction; waiting for it, the budget still counts
    (a worker that is cancelled meanwhile stops waiting)."""
    lock = diagrams.lock
    if not lock.acquire(blocking=False):
        while not lock.acquire(timeout=_WAIT):
            budget.check(PHASE)
    try:
        yield
    finally:
        lock.release()


_PAUSES = [0]  # constructions running with the collector paused
_PAUSES_LOCK = threading.Lock()


@contextmanager
def _collector_paused():
    """Pause the cyclic garbage collector while any construction runs: construction allocates
    millions of small tuples (no cycles), and collections over the growing heap took 60% of
    the time of big builds.  The collector is the process's, so the last one out resumes it."""
    with _PAUSES_LOCK:
        if not _PAUSES[0]:
            _PAUSES.append(gc.isenabled())
            gc.disable()
        _PAUSES[0] += 1
    try:
        yield
    finally:
        with _PAUSES_LOCK:
            _PAUSES[0] -= 1
            if not _PAUSES[0] and _PAUSES.pop():
                _age_young_objects()
                gc.enable()


def _age_young_objects() -> None:
    """After a big construction, count its survivors as old: the first collection would
    otherwise scan them all (half a second past a time limit on flat 1∧2∧3)."""
    if gc.get_count()[0] > _MANY_YOUNG:
        gc.freeze()  # every tracked object to the permanent generation, then to the oldest
        gc.unfreeze()


def clear_cache(diagrams: Manager | None = None) -> None:
    """Forget compiled automata and construction memos (benchmarks time cold builds so).

    DFAs already handed out stay valid: their diagram nodes are never freed.
    """
    (SHARED if diagrams is None else diagrams).clear_memos()
    t.clear_memos()


def _remember(cache: OrderedDict, key, value) -> None:
    cache[key] = value
    if len(cache) > _CACHE_SIZE:
        cache.popitem(last=False)


def _compile(term: t.Term, work: Construction) -> Raw:
    if term.op != t.OP_AND:
        return _part(term, work)
    return fold([_part(conjunct, work) for conjunct in term.args], work)  # in compose.ORDER


def _part(term: t.Term, work: Construction) -> Raw:
    parts = work.diagrams.memo("parts", OrderedDict)
    found = parts.get(term)
    if found is None:
        found = minimise(explore(term, work), work)
        _remember(parts, term, found)
    return found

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
from hltl.grammar.budget import Budget, Stopped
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
        size = _symbolic_within(diagrams, parts, work, budget)
    return MinimalSize(size.states, size.complete, "symbolic", len(parts))


_GRACE = 0.2  # seconds past the time limit before a symbolic count that did not stop is killed


def _symbolic_within(diagrams: Manager, parts, work: Construction, budget: Budget):
    """``symbolic.minimal_size`` within the budget's time limit, to a fraction of a second.

    The count reads the budget between CUDD operations, but one operation (an ``and_exists`` of
    the equivalence's refinement) can run for many seconds: a Lydia random conjunction of nine
    bounded responses came back 3.7 s past a 60 s limit and 14 s past a 10 s one.  So with a time
    limit, on POSIX, and when this process runs no other thread (a fork copies only the caller's),
    the count runs in a forked child that is killed 0.2 s past the limit; its peak memory is then
    the child's (``RUSAGE_CHILDREN``).  A cancel callback needs another thread to fire, so it runs
    in-process as before."""
    import os
    import threading

    tick = work.step(PRODUCT).poll
    remaining = budget.remaining()
    if remaining is None or not hasattr(os, "fork") or threading.active_count() > 1:
        return symbolic.minimal_size(diagrams, parts, tick=tick)
    import pickle
    import select
    import signal

    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: count, send the answer, leave without running the parent's cleanup
        try:
            os.close(read)
            try:
                message = ("size", symbolic.minimal_size(diagrams, parts, tick=tick))
            except Stopped as stop:
                message = ("stopped", (stop.reason, stop.phase, stop.states_reached, stop.seconds))
            except MemoryError:
                message = ("memory", "")
            except BaseException as error:  # noqa: BLE001 — carried to the parent, raised there
                message = ("error", f"{type(error).__name__}: {error}")
            with os.fdopen(write, "wb") as out:
                out.write(pickle.dumps(message))
        finally:
            os._exit(0)
    os.close(write)
    try:
        with os.fdopen(read, "rb") as pipe:
            if not select.select([pipe], [], [], remaining + _GRACE)[0]:
                os.kill(pid, signal.SIGKILL)
                raise Stopped("time", PRODUCT, seconds=budget.elapsed())
            data = pipe.read()
    finally:
        os.waitpid(pid, 0)
    if not data:
        raise MemoryError("the symbolic count's process died (out of memory?)")
    kind, value = pickle.loads(data)
    if kind == "size":
        return value
    if kind == "stopped":
        reason, phase, states, seconds = value
        raise Stopped(reason, phase, states_reached=states, seconds=seconds)
    if kind == "memory":
        raise MemoryError("out of memory in the symbolic count")
    raise RuntimeError(f"the symbolic count failed: {value}")


def _explicit(dfa: DFA) -> MinimalSize:
    return MinimalSize(dfa.num_states, dfa.complete()[0], "explicit")

"""A hierarchy's own automaton: Alg. 1 on plain traces, as a cascade of the specs' DFAs.

What ``hltl eval`` computes on a plain trace (every leaf reads the whole trace) is a
cascade of transducers.  Each spec runs its own minimal DFA and *emits its name* at instant
``j`` when the segment since the instant after its last emission up to ``j`` satisfies its
formula (the paper's output words): its DFA reaches acceptance, and it starts afresh from
its initial state.  A parent reads the set of its children emitting at an instant as its
letter, at every instant (the empty set too).  The hierarchy is satisfied once its root
emits, whatever follows.  So the cascade is a DFA too:

* a state is one DFA state per spec (children before parents), or ``DONE`` once the root
  has emitted (accepting, and it stays);
* a transition reads the letter through the leaves' decision diagrams only (the parents
  read their children's emissions, which are a function of the leaves' successors): the
  leaves' diagrams are combined with ``Manager.apply`` into one whose terminals are the
  leaves' successor tuples, and ``Manager.map_leaves`` turns each tuple into the successor
  cascade state, so the work scales with the atoms the leaves test, never with ``2^|AP|``;
* a state whose root DFA can no longer accept is the rejecting sink at once.

States are numbered as a breadth-first exploration reaches them, and the result is
minimised like any product of the engine (``minimise``), so the figure is the size of the
minimal DFA of the hierarchy's language over plain traces.

The cascade is built in the manager of the specs' DFAs (one for all of them), under its
lock like any construction there, and cached in that manager's memos.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget
from hltl.planner.automata.compile import building
from hltl.planner.automata.construction import PRODUCT, Construction
from hltl.planner.automata.dfa import DFA
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.mtbdd import Manager
from hltl.planner.automata.relevance import Relevance, relevance
from hltl.planner.automata.raw import SINK, Numbering, Raw

__all__ = ["Hierarchy", "HierarchyDFA", "hierarchy_dfa"]

DONE = "done"  # the cascade state after the root emitted: accepting, for every letter after


@dataclass(frozen=True)
class Hierarchy:
    """What the cascade needs of a spec: its specs children first, their DFAs, the tree."""

    order: tuple[str, ...]  # post-order: every child before its parent, the root last
    children: Mapping[str, tuple[str, ...]]
    dfas: Mapping[str, DFA]  # a leaf's over propositions, a parent's over its children's names

    @property
    def root(self) -> str:
        return self.order[-1]

    def key(self) -> tuple:
        """Equal for hierarchies with the same tree and formulas (a cache key)."""
        return tuple((name, self.children.get(name, ()), self.dfas[name].formula) for name in self.order)


class HierarchyDFA(DFA):
    """The minimal DFA of a hierarchy's language over plain traces (read on the leaves' atoms).

    ``formula`` is the root's (over its children's names), for labels only; ``atoms`` are
    the leaves' atoms, the only ones a letter is read on.
    """

    __slots__ = ("hierarchy",)

    def __init__(self, hierarchy: Hierarchy, raw: Raw, diagrams: Manager):
        super().__init__(hierarchy.dfas[hierarchy.root].formula, raw, diagrams)
        atoms = frozenset().union(*(hierarchy.dfas[name].atoms for name in hierarchy.order
                                    if not hierarchy.children.get(name)))
        object.__setattr__(self, "atoms", tuple(sorted(atoms)))
        object.__setattr__(self, "_atom_set", atoms)
        object.__setattr__(self, "hierarchy", hierarchy)

    def __repr__(self) -> str:
        return f"<HierarchyDFA {self.num_states} states over {len(self.atoms)} atoms>"


_CACHE_SIZE = 64


def hierarchy_dfa(hierarchy: Hierarchy, budget: Budget | None = None) -> HierarchyDFA:
    """The minimal DFA accepting exactly the plain traces that satisfy ``hierarchy`` (Alg. 1).

    ``budget`` counts the cascade states explored and the minimisation's passes (it raises
    ``hltl.grammar.budget.Stopped`` at a limit).  Results are cached per tree and formulas
    in the manager of the specs' DFAs.

    >>> from hltl.grammar.parser import parse_formula
    >>> from hltl.planner.automata import ltlf_to_dfa
    >>> dfas = {"a": ltlf_to_dfa(parse_formula("F x & G !y")), "r": ltlf_to_dfa(parse_formula("F a"))}
    >>> h = hierarchy_dfa(Hierarchy(("a", "r"), {"r": ("a",)}, dfas))
    >>> h.accepts([{"x"}, {"y"}]), h.accepts([{"y"}, {"x"}])   # G !y binds until a completes
    (True, False)
    """
    diagrams = _manager_of(hierarchy)
    cache = diagrams.memo("hierarchies", OrderedDict)
    key = hierarchy.key()
    found = cache.get(key)
    if found is not None:
        return found
    budget = budget or Budget()
    with building(diagrams, budget):
        found = cache.get(key)  # built meanwhile by the construction waited for
        if found is None:
            work = Construction(diagrams, budget)
            mark = diagrams.node_count()
            try:
                with diagrams.polled_by(work.poll):
                    raw = minimise(_explore(hierarchy, work), work, drop_from=mark)
            except BaseException:  # stopped at a limit: nothing is kept
                diagrams.keep_only(mark, [])
                raise
            found = cache[key] = HierarchyDFA(hierarchy, raw, diagrams)
            if len(cache) > _CACHE_SIZE:
                cache.popitem(last=False)
    return found


def _manager_of(hierarchy: Hierarchy) -> Manager:
    """The one manager whose nodes every spec's DFA is made of (the cascade combines them)."""
    managers = {id(dfa.diagrams): dfa.diagrams for dfa in hierarchy.dfas.values()}
    if len(managers) != 1:
        raise ValueError("a hierarchy's DFAs must all be built in one manager")
    return next(iter(managers.values()))


# What follows a spec's completion, as the spec above it sees it (``relevance``):
RESTARTS = "restarts"  # it starts afresh and is read again
STOPS = "stops"  # nothing reads it any more: it may as well never complete again (SINK)
STAYS = "stays"  # the root: the hierarchy is satisfied, whatever follows (DONE, accepting)


def _explore(hierarchy: Hierarchy, work: Construction) -> Raw:
    """The root's machine, built bottom-up: each subtree minimised before its parent reads it,
    each built for what its parent reads of it (``_contexts``)."""
    after, reads = _contexts(hierarchy, work.poll)
    machines: dict[str, Raw] = {}
    for name in hierarchy.order:
        kids = hierarchy.children.get(name, ())
        dfa = hierarchy.dfas[name]
        if not kids:
            machine = _leaf_machine(dfa, after[name], work)
        else:
            parts = [machines.pop(kid) for kid in kids]
            machine = _node_machine(kids, parts, dfa, after[name], reads[name], work.step(PRODUCT))
        machines[name] = machine if name == hierarchy.root else minimise(machine, work)
    return machines[hierarchy.root]


def _contexts(hierarchy: Hierarchy, tick) -> tuple[dict[str, str], dict[str, Relevance]]:
    """Top-down: what follows each spec's completion (RESTARTS, STOPS, STAYS for the root),
    and what each parent reads of its children."""
    after = {hierarchy.root: STAYS}
    reads: dict[str, Relevance] = {}
    for name in reversed(hierarchy.order):  # every parent before its children
        kids = hierarchy.children.get(name, ())
        if kids:
            reads[name] = found = relevance(hierarchy.dfas[name], kids, after[name] == RESTARTS, tick)
            after.update((kid, STOPS if kid in found.once else RESTARTS) for kid in kids)
    return after, reads


def _leaf_machine(dfa: DFA, after: str, work: Construction) -> Raw:
    """A spec as a Moore machine: a state is accepting when the spec completes on entering it;
    from there on it reads as its initial state (the segment starts afresh), or as ``after`` says."""
    if dfa.initial == SINK:
        return Raw([], [], SINK)
    restart = dfa.diagram(dfa.initial)
    trans = [restart if q in dfa.accepting else dfa.diagram(q) for q in range(dfa.num_states)]
    machine = Raw(trans, [q in dfa.accepting for q in range(dfa.num_states)], dfa.initial)
    return machine if after == RESTARTS else _completing(machine, after, work)


def _completing(machine: Raw, after: str, work: Construction) -> Raw:
    """``machine`` with every completion leading to one state, DONE, and then ``after``: DONE
    for good (STAYS) or nothing (STOPS).  The initial state is no completion, even when it is
    accepting (the empty segment)."""
    diagrams = work.diagrams
    numbering = Numbering(machine.initial, work.step(PRODUCT))
    later = lambda s: SINK if s == SINK else numbering(DONE if machine.accepting[s] else s)  # noqa: E731
    memo: dict = {}
    trans: list[int] = []
    states = numbering.keys
    while len(trans) < len(states):
        state = states[len(trans)]
        if state == DONE:
            trans.append(diagrams.leaf(numbering(DONE) if after == STAYS else SINK))
        else:
            trans.append(diagrams.map_leaves(machine.trans[state], later, memo))
    return Raw(trans, [key == DONE for key in states])


def _node_machine(kids: Sequence[str], parts: Sequence[Raw], dfa: DFA, after: str, reads: Relevance,
                  work: Construction) -> Raw:
    """A parent over its children's machines: its letter at an instant is the set of children
    completing then.  As a Moore machine that restarts (``after`` RESTARTS), or one whose
    completions lead to DONE and then ``after``.  A child the parent no longer reads is
    forgotten (SINK in the state: ``reads``)."""
    if dfa.initial == SINK:
        return Raw([], [], SINK)
    keep = reads.keeps(None, kids)
    initial = tuple(part.initial if k else SINK for part, k in zip(parts, keep)) + (dfa.initial,)
    diagrams = work.diagrams
    numbering = Numbering(initial, work)
    sink = diagrams.leaf(SINK)
    keeps = [reads.keeps(q, kids) for q in range(dfa.num_states)]
    successors: dict[int, _Successor] = {}  # per parent state: children's successors -> state
    fold_memo: dict = {}
    trans: list[int] = []
    states = numbering.keys
    while len(trans) < len(states):
        state = states[len(trans)]
        if state == DONE:
            trans.append(diagrams.leaf(numbering(DONE)) if after == STAYS else sink)
            continue
        q = state[-1]
        successor = successors.get(q)
        if successor is None:
            successor = successors[q] = _Successor(kids, parts, dfa, q, after, keeps, numbering, diagrams)
        trans.append(successor.diagram(tuple(sink if c == SINK else part.trans[c]
                                             for part, c in zip(parts, state)), fold_memo))
    if after == RESTARTS:
        return Raw(trans, [dfa.accepting.__contains__(key[-1]) for key in states])
    return Raw(trans, [key == DONE for key in states])


def _append(values: tuple, value: int) -> tuple:
    return values + (value,)


class _Successor:
    """For one parent state, from the children's successors to the next state's number."""

    __slots__ = ("kids", "parts", "dfa", "state", "completes", "keep", "numbering", "diagrams", "memo")

    def __init__(self, kids, parts, dfa: DFA, q: int, after: str, keeps: Sequence[tuple[bool, ...]],
                 numbering: Numbering, diagrams: Manager):
        self.kids, self.parts, self.dfa, self.numbering = kids, parts, dfa, numbering
        self.diagrams = diagrams
        self.state = dfa.initial if q in dfa.accepting else q  # completed: it starts afresh
        self.completes = after != RESTARTS  # a completion leads to DONE
        self.keep = keeps  # per parent state: which children it may still read
        self.memo: dict[int, int] = {}

    def diagram(self, nodes: tuple[int, ...], fold_memo: dict) -> int:
        """The transition diagram from the children's diagrams ``nodes``: combined with
        ``Manager.apply`` into one whose terminals are the children's successors (``fold_memo``
        shared by every state), each terminal tuple then mapped by ``self``."""
        combined = self.diagrams.leaf(())
        for n in nodes:
            combined = self.diagrams.apply(_append, combined, n, fold_memo)
        return self.diagrams.map_leaves(combined, self, self.memo)

    def __call__(self, children: tuple) -> int:
        letter = frozenset(kid for kid, part, s in zip(self.kids, self.parts, children)
                           if s != SINK and part.accepting[s])
        q = self.dfa.step(self.state, letter)
        if q == SINK:
            return SINK
        if self.completes and q in self.dfa.accepting:
            return self.numbering(DONE)
        kept = tuple(s if k else SINK for s, k in zip(children, self.keep[q]))
        return self.numbering(kept + (q,))


def spec_hierarchy(order: Sequence[str], children: Mapping[str, Sequence[str]],
                   formulas: Mapping[str, f.Formula], dfa_of) -> Hierarchy:
    """A :class:`Hierarchy` from formulas, each compiled by ``dfa_of`` (a caller's budget)."""
    return Hierarchy(tuple(order), {name: tuple(children.get(name, ())) for name in order},
                     {name: dfa_of(formulas[name]) for name in order})

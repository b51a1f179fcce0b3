"""Hierarchize: a hierarchical spec proposed for a standard (flat) formula.

The paper names this an open challenge; this is a first answer, checked rather than trusted:

* the formula's top-level conjuncts are sorted into *tasks* (eventualities ``F ...``),
  *safety* constraints (``G ...``), *orderings* (``!x U y``) and the rest;
* every task becomes a leaf; a conjunct of the rest joins the leaves whose propositions it
  shares (they become one leaf), or is a leaf of its own;
* a safety constraint goes with every leaf that uses one of its propositions (with every
  leaf when none does); leaves that carry the same constraints are gathered under one node;
* an ordering ``!x U y`` between the leaf with ``y`` and the leaf with ``x`` becomes
  sequencing in the root, ``F (a & F b)``, when the flattening of that proposal is
  equivalent to the input; otherwise the two leaves become one, the ordering inside.

The proposal's flattening (``hltl.grammar.flatten``) is then compared with the input
(``equivalence``): the verdict is yes, no or undecided, never claimed without deciding.  So
is what the proposal *means* (Alg. 1, on its cascade automaton) against the formula read two
ways (``meaning.RULE``): as a one-spec file (satisfied once some prefix satisfies it) and on
the whole trace.  A hierarchy is satisfied once its root completes, so a safety constraint
put in a leaf binds only until that leaf completes; each such constraint is named.
Automaton sizes before (the input's minimal DFA) and after (summed over the proposal's
formulas) say what the hierarchy saves.

Where a safety constraint sits in some leaves only, a second proposal follows, as comments
under the first (so the output stays one file): the same hierarchy with every safety
conjunct in every leaf, so it binds until the root completes, with the same three relations
(what remains different: nothing binds after the root completes).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

from hltl.grammar import formula as f
from hltl.grammar.budget import Budget, Stopped
from hltl.grammar.flatten import flatten
from hltl.grammar.operators import word_spellings
from hltl.grammar.printer import to_ascii
from hltl.grammar.spec import Definition, Spec
from hltl.planner.reasoning.equivalence import Equivalence, equivalence
from hltl.planner.reasoning.checking import automaton, default_budget, limit_met
from hltl.planner.reasoning.meaning import WholeTrace, one_spec_file
from hltl.planner.world import World

__all__ = ["Proposal", "hierarchize", "yes_no", "RELATIONS"]


@dataclass(frozen=True)
class Proposal:
    """A proposed spec, its sizes against the input's, and whether its flattening is equivalent.

    ``states_before`` is None when the input's automaton met the limits (``before_limit``
    says which); ``notes`` record the choices made (an ordering kept inside a leaf, ...).
    """

    spec: Spec
    text: str
    states_before: int | None
    states_after: int | None
    equivalence: Equivalence
    as_spec_file: Equivalence  # the proposal (Alg. 1) against the formula as a one-spec file
    on_whole_traces: Equivalence  # the proposal (Alg. 1) against the formula on whole traces
    bindings: tuple[str, ...] = ()  # each safety constraint that now ends with leaves
    notes: tuple[str, ...] = ()
    before_limit: str | None = None
    binding: "Proposal | None" = None  # the second proposal: safety constraints in every leaf
    seconds: float = field(default=0.0, compare=False)

    @property
    def verdict(self) -> str:
        """``yes``, ``no`` or ``undecided``: is the flattening equivalent to the input?"""
        return yes_no(self.equivalence)


def yes_no(found: Equivalence) -> str:
    return {True: "yes", False: "no", None: "undecided"}[found.equivalent]


def hierarchize(formula: f.Formula, *, macros: tuple[Definition, ...] = (), world: World | None = None,
                budget: Budget | None = None, source: str = "the input") -> Proposal:
    """A hierarchical spec for ``formula`` (as written: macro references kept, ``macros`` given).

    >>> from hltl.grammar.parser import parse_formula
    >>> found = hierarchize(parse_formula("F (p & X d1) & F (p & X d2) & G (p -> !q)"))
    >>> found.spec.root, found.spec.leaves, found.verdict
    ('mission', ('p_d1', 'p_d2'), 'yes')
    """
    started = time.perf_counter()
    budget = budget or default_budget()  # each check below gets it afresh
    expand = Spec((), macros).expand
    shape = _Shape(formula, expand)
    spec, notes = _propose(shape, macros, world, budget)
    whole = expand(formula)
    if world is not None:
        notes.insert(0, f"equivalence decided on the traces the world '{world.name}' can produce")
    before, before_limit = _states([whole], budget.again())
    first = _judged(spec, shape, whole, world, budget, source, (before, before_limit), tuple(notes))
    binding = _binding_spec(shape, spec)
    if binding is None:
        return replace(first, seconds=time.perf_counter() - started)
    second = _judged(binding, shape, whole, world, budget, source, (before, before_limit), tuple(notes) + (
        "every leaf keeps the safety constraints, so each binds until the root completes "
        "(Def. 1 allows no propositions in a composite); after the root completes nothing binds",))
    text = first.text + "\n" + _commented(second.text)
    return replace(first, text=text, binding=second, seconds=time.perf_counter() - started)


def _judged(spec: Spec, shape: "_Shape", whole: f.Formula, world, budget: Budget, source: str,
            before_sizes, notes: tuple[str, ...]) -> Proposal:
    """``spec`` as a proposal for ``whole``: its sizes and its three relations to the input
    (each decided under ``budget`` afresh)."""
    verdict = equivalence(flatten(spec).formula, whole, world=world, budget=budget.again())
    as_file = equivalence(spec, one_spec_file(whole), world=world, budget=budget.again())
    on_traces = equivalence(spec, WholeTrace(whole), world=world, budget=budget.again())
    bindings = _bindings(shape, spec)
    before, before_limit = before_sizes
    after, _ = _states([spec.formula(n) for n in spec.names], budget.again())
    text = _text(spec, source, before, before_limit, after, (verdict, as_file, on_traces), bindings + notes)
    return Proposal(spec, text, before, after, verdict, as_file, on_traces, bindings, notes, before_limit)


def _binding_spec(shape: "_Shape", spec: Spec) -> Spec | None:
    """The proposal with every safety conjunct of the input in every leaf, or None when that
    changes nothing (no safety conjunct, one leaf, or each already everywhere)."""
    safety = [c for c, kind in zip(shape.written, shape.kind) if kind == "safety"]
    if not safety or len(spec.leaves) < 2:
        return None
    definitions = []
    for d in spec.definitions:
        mine = f.conjuncts(d.formula)
        missing = tuple(c for c in safety if c not in mine) if spec.is_leaf(d.name) else ()
        definitions.append(replace(d, formula=f.conjoin(mine + missing)) if missing else d)
    if all(a is b for a, b in zip(definitions, spec.definitions)):
        return None
    return Spec(tuple(definitions), spec.macros)


def _commented(text: str) -> str:
    """The second proposal as comments, so the output stays one valid file (the first)."""
    lines = ["# --- a second proposal: the safety constraints bind as long as the hierarchy runs ---"]
    lines += [line if line.startswith("#") else f"# {line}" if line else "#" for line in text.splitlines()]
    return "\n".join(lines) + "\n"


def _bindings(shape: "_Shape", spec: Spec) -> tuple[str, ...]:
    """"`G !c` binds until a and b complete": each safety conjunct of the input that sits in
    leaves of a hierarchy (it binds until each of those leaves completes, not to the end)."""
    if len(spec.names) == 1:
        return ()
    found = []
    for written, kind in zip(shape.written, shape.kind):
        if kind != "safety":
            continue
        holders = [leaf for leaf in spec.leaves if written in f.conjuncts(spec.definition(leaf).formula)]
        if holders:
            names = " and ".join(holders) if len(holders) < 3 else ", ".join(holders[:-1]) + " and " + holders[-1]
            found.append(f"`{to_ascii(written)}` binds until {names} complete{'s' * (len(holders) == 1)}, "
                         "not to the end of the trace")
    return tuple(found)


class _Shape:
    """The conjuncts sorted by kind, and the leaves (groups of conjuncts) they make."""

    def __init__(self, formula: f.Formula, expand):
        written = tuple(dict.fromkeys(f.conjuncts(formula)))  # a repeated conjunct counts once
        self.written = written
        self.expanded = tuple(expand(c) for c in written)
        self.atoms = [f.atoms(c) for c in self.expanded]
        self.kind = [_kind(c) for c in self.expanded]
        self.groups: list[list[int]] = [[i] for i, k in enumerate(self.kind) if k == "task"]
        for i, k in enumerate(self.kind):
            if k == "other":
                self.join(i)
        self.orderings: list[int] = []
        for i, k in enumerate(self.kind):
            if k == "order" and self._ordering_between_groups(i):
                self.orderings.append(i)
            elif k == "order":
                self.join(i)
        if not self.groups:  # only safety constraints: one leaf of them all
            self.groups = [list(range(len(written)))]

    def group_atoms(self, group: list[int]) -> frozenset[str]:
        return frozenset().union(*(self.atoms[i] for i in group))

    def group_of(self, atoms: frozenset[str]) -> int | None:
        found = [g for g, group in enumerate(self.groups) if self.group_atoms(group) & atoms]
        return found[0] if len(found) == 1 else None

    def ordering(self, i: int) -> tuple[int, int]:
        """(group that must finish first, group that must wait) of ordering conjunct ``i``."""
        until = self.expanded[i]
        return self.group_of(f.atoms(until.right)), self.group_of(f.atoms(until.left))

    def _ordering_between_groups(self, i: int) -> bool:
        first, then = self.ordering(i)
        return first is not None and then is not None and first != then

    def join(self, i: int) -> None:
        """Conjunct ``i`` joins (and merges) the groups sharing its propositions, or is one."""
        sharing = [g for g in self.groups if self.group_atoms(g) & self.atoms[i]]
        merged = sorted([i] + [j for g in sharing for j in g])
        self.groups = [g for g in self.groups if g not in sharing] + [merged]
        self.groups.sort(key=min)

    def safeties(self, group: list[int]) -> list[int]:
        """The safety conjuncts that go with ``group`` (sharing a proposition with it, or with
        no group at all), those already in it left out."""
        mine = self.group_atoms(group)
        return [i for i, k in enumerate(self.kind) if k == "safety" and i not in group and (
            self.atoms[i] & mine or not any(self.atoms[i] & self.group_atoms(g) for g in self.groups))]


def _kind(conjunct: f.Formula) -> str:
    if isinstance(conjunct, f.Eventually):
        return "task"
    if isinstance(conjunct, f.Always):
        return "safety"
    if isinstance(conjunct, f.Until) and isinstance(conjunct.left, f.Not):
        return "order"
    return "other"


def _propose(shape: _Shape, macros, world, budget: Budget) -> tuple[Spec, list[str]]:
    """The spec with the orderings as sequencing, if its flattening is equivalent; else merged."""
    notes: list[str] = []
    if shape.orderings:
        chains = _chains(shape)
        if chains is None:
            notes.append(f"{_orderings(shape)}: kept inside the leaf of the conjuncts they order "
                         "(they do not form sequences)")
        else:
            candidate = _build(shape, macros, chains)
            checked = equivalence(flatten(candidate).formula,
                                  f.conjoin(shape.expanded), world=world, budget=budget.again())
            if checked.equivalent:
                return candidate, notes
            notes.append(_why_not_sequenced(shape, checked))
        for i in shape.orderings:
            shape.join(i)
        shape.orderings = []
    return _build(shape, macros, [[g] for g in range(len(shape.groups))]), notes


def _orderings(shape: _Shape) -> str:
    return ", ".join(f"'{to_ascii(shape.written[i])}'" for i in shape.orderings)


def _why_not_sequenced(shape: _Shape, checked: Equivalence) -> str:
    kept = f"{_orderings(shape)}: kept inside the leaf of the conjuncts they order"
    if checked.equivalent is None:
        return f"{kept}; sequencing in the root could not be checked within {checked.limit}"
    return (f"{kept}; as sequencing in the root (F (a & F b)) the flattening would differ from "
            f"the input on {_trace_text(checked.witness)}")


def _trace_text(trace) -> str:
    return " ".join("{" + ", ".join(sorted(letter)) + "}" for letter in trace)


def _chains(shape: _Shape) -> list[list[int]] | None:
    """Groups in sequences (each at most once, one successor each), or None if not paths."""
    after: dict[int, int] = {}
    before: dict[int, int] = {}
    for i in shape.orderings:
        first, then = shape.ordering(i)
        if after.get(first, then) != then or before.get(then, first) != first:
            return None
        after[first], before[then] = then, first
    chains = []
    for start in (g for g in range(len(shape.groups)) if g not in before):
        chain = [start]
        while chain[-1] in after and len(chain) <= len(shape.groups):
            chain.append(after[chain[-1]])
        chains.append(chain)
    return chains if sum(map(len, chains)) == len(shape.groups) else None  # a cycle is left out


def _build(shape: _Shape, macros, chains: list[list[int]]) -> Spec:
    """The spec: one leaf per group, shared constraints gathered under a node, the root."""
    names = _Names(shape, macros)
    leaves = [names.leaf(sorted(g) + shape.safeties(g)) for g in shape.groups]
    definitions = [Definition(name, formula) for name, formula in leaves]
    children = [[leaves[g][0] for g in chain] for chain in chains]
    if len(chains) == len(shape.groups):  # no sequencing: gather leaves sharing constraints
        children, nodes = _gather(shape, names, [c[0] for c in children])
        definitions = nodes + definitions
    if len(definitions) == 1:
        return Spec(tuple(definitions), macros)
    root = Definition(names.fresh("mission"), f.conjoin(tuple(_sequence(chain) for chain in children)))
    return Spec((root, *definitions), macros)


def _gather(shape: _Shape, names: "_Names", leaves: list[str]):
    """Leaves with the same (non-empty) safety constraints under one node, when 2 or more and not all."""
    by_constraints: dict[tuple[int, ...], list[int]] = {}
    for g, group in enumerate(shape.groups):
        by_constraints.setdefault(tuple(shape.safeties(group)), []).append(g)
    children, nodes = [], []
    for constraints, members in by_constraints.items():
        if constraints and 1 < len(members) < len(shape.groups):
            node = names.fresh("_".join(names.ordered_atoms(shape.written[constraints[0]])[:2]) + "_tasks")
            nodes.append(Definition(node, _sequence_all([leaves[g] for g in members])))
            children.append([node])
        else:
            children.extend([leaves[g]] for g in members)
    return sorted(children, key=lambda c: _first_leaf(c[0], nodes, leaves)), nodes


def _first_leaf(name: str, nodes, leaves: list[str]) -> int:
    for node in nodes:
        if node.name == name:
            return min(leaves.index(a) for a in f.atoms(node.formula))
    return leaves.index(name)


def _sequence(chain: list[str]) -> f.Formula:
    """``F (a & F (b & F c))`` for the chain a, b, c; ``F a`` for one."""
    formula = f.Eventually(f.Atom(chain[-1]))
    for name in reversed(chain[:-1]):
        formula = f.Eventually(f.And((f.Atom(name), formula)))
    return formula


def _sequence_all(names: list[str]) -> f.Formula:
    return f.conjoin(tuple(f.Eventually(f.Atom(n)) for n in names))


class _Names:
    """Spec names from the leaves' content, clear of propositions, macros and operators."""

    def __init__(self, shape: _Shape, macros):
        self.shape = shape
        self.taken = set().union(*shape.atoms) | {m.name for m in macros} | set(word_spellings())
        self.taken |= {"true", "false", "last"}

    def ordered_atoms(self, formula: f.Formula) -> list[str]:
        return list(dict.fromkeys(n.name for n in f.subformulas(formula) if isinstance(n, f.Atom)))

    def leaf(self, members: list[int]) -> tuple[str, f.Formula]:
        tasks = [i for i in members if self.shape.kind[i] != "safety"] or members
        words = list(dict.fromkeys(a for i in tasks for a in self.ordered_atoms(self.shape.written[i])))
        return self.fresh("_".join(words[:3]) or "task"), f.conjoin(tuple(self.shape.written[i] for i in members))

    def fresh(self, name: str) -> str:
        candidate = name if name not in self.taken else f"{name}_task"
        number = 2
        while candidate in self.taken:
            candidate, number = f"{name}_{number}", number + 1
        self.taken.add(candidate)
        return candidate


def _states(formulas, budget: Budget) -> tuple[int | None, str | None]:
    """Summed states of the formulas' minimal DFAs, or (None, the limit met)."""
    try:
        return sum(automaton(x, budget).num_states for x in formulas), None
    except Stopped as stop:
        return None, limit_met(stop, budget)


RELATIONS = ("flattening equivalent to the input",
             "same as the formula read as a spec file (Alg. 1)",
             "same as the formula on whole traces")


def _text(spec: Spec, source: str, before, before_limit, after, verdicts, notes) -> str:
    count = len(spec.names)
    before_text = f"{before}" if before is not None else f"not built ({before_limit})"
    after_text = f"{after}" if after is not None else "not built"
    lines = [f"# Proposed by hltl hierarchize for {source}.",
             f"# automaton states: input {before_text}; proposal {after_text} "
             f"(summed over its {count} formula{'s' * (count != 1)})",
             "# the proposal means what `hltl eval` says of it (Alg. 1: satisfied once its root completes)"]
    sides = (("flattening", "input"), ("proposal", "formula as a spec file"), ("proposal", "formula"))
    for relation, verdict, (mine, theirs) in zip(RELATIONS, verdicts, sides):
        lines.append(f"# {relation}: {yes_no(verdict)}")
        if verdict.equivalent is False:
            lines.append(f"#   they differ on {_trace_text(verdict.witness)} (satisfied by the "
                         f"{theirs if verdict.satisfied_by == 'second' else mine} only)")
        elif verdict.equivalent is None:
            lines.append(f"#   (not decided within {verdict.limit})")
    lines += [f"# {note}" for note in notes]
    return "\n".join(lines) + "\n\n" + spec.to_text()

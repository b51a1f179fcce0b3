"""Symbolic products: the exact minimal size of a conjunction whose explicit product is too big.

The explicit path (``compose``) numbers every reachable pair of a product and gives it a
diagram; ``G p1 & F p2 & … & F pn`` has 2^(n-1) minimal states, so past n = 16 that is
millions of states and tens of millions of diagram nodes.  Here, as in Lydia, each part's
states are encoded in BDD variables (CUDD, through ``dd.cudd``): ``x`` (the current state),
``u`` (the next one) and a copy ``y``/``v`` for pairs, interleaved bit by bit, the atoms
first.  Part ``i``'s transition relation ``T_i(x_i, atoms, u_i)`` comes from its transition
diagrams (the sink: no successor); the product's is their conjunction.

* reachable states: a forward fixpoint of images from the initial state (each part's ``x``
  quantified as soon as its ``T_i`` is conjoined);
* live states (trimming): a backward fixpoint from the accepting ones within the reachable;
* language equivalence (Moore, as ``minimise``): the greatest relation ``E(x, y)`` over live
  states that agrees on acceptance, on which letters lead to a live state, and on the
  classes of the successors;
* minimal states: the live states with no smaller equivalent one (lexicographic order of
  the codes), counted by ``count``.

So the count is exact: the states of the minimal trimmed DFA, the same number the explicit
path gives.  ``dd`` is optional (``pip install 'hltl-tui[symbolic]'``): :func:`available`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from hltl.planner.automata.mtbdd import Manager
from hltl.planner.automata.raw import SINK, Raw

__all__ = ["available", "SymbolicSize", "minimal_size"]


def available() -> bool:
    """Whether ``dd.cudd`` is installed, found without importing ``dd`` (which takes 0.2 s)."""
    import importlib.machinery
    import importlib.util
    from pathlib import Path

    spec = importlib.util.find_spec("dd")
    folders = [] if spec is None else (spec.submodule_search_locations or [])
    return any((Path(folder) / f"cudd{suffix}").exists() for folder in folders
               for suffix in importlib.machinery.EXTENSION_SUFFIXES)


@dataclass(frozen=True)
class SymbolicSize:
    states: int  # the minimal trimmed DFA's states (the rejecting sink left out)
    needs_sink: bool  # whether some letter leads a live state to the sink
    reachable: int  # reachable product states, dead ones included
    bdd_nodes: int  # CUDD's live nodes at the end (a gauge of the work)

    @property
    def complete(self) -> int:
        """States of the minimal complete DFA (MONA's count)."""
        return self.states + self.needs_sink


class _Encoding:
    """The BDD variables of the parts' states and of the atoms, and their cubes."""

    def __init__(self, bdd, parts: Sequence[Raw], atoms: Sequence[str]):
        self.bdd = bdd
        self.bits = [max(1, (p.size - 1).bit_length()) for p in parts]
        self.atom = {name: f"a_{name}" for name in atoms}
        names = list(self.atom.values())
        for i, bits in enumerate(self.bits):
            for j in range(bits):
                names += [f"x{i}_{j}", f"u{i}_{j}", f"y{i}_{j}", f"v{i}_{j}"]
        bdd.declare(*names)

    def names(self, copy: str, part: int | None = None) -> list[str]:
        parts = range(len(self.bits)) if part is None else (part,)
        return [f"{copy}{i}_{j}" for i in parts for j in range(self.bits[i])]

    def code(self, copy: str, part: int, value: int):
        """The cube ``copy_part = value``."""
        return self.bdd.cube({f"{copy}{part}_{j}": bool(value >> j & 1) for j in range(self.bits[part])})

    def rename(self, node, pairs: dict[str, str]):
        return self.bdd.let(pairs, node)

    def pairs(self, source: str, target: str) -> dict[str, str]:
        return dict(zip(self.names(source), self.names(target)))


def minimal_size(diagrams: Manager, parts: Sequence[Raw], tick: Callable[[], None] | None = None,
                 reorder: bool = True) -> SymbolicSize:
    """The size of the minimal trimmed DFA of the intersection of ``parts`` (trimmed DFAs whose
    diagrams live in ``diagrams``), without building the product explicitly.

    ``tick`` is called between two CUDD operations of the fixpoints (it raises to stop; one
    operation runs to its end, seconds on the biggest conjunctions).  Needs ``dd.cudd``.
    """
    from dd import cudd

    tick = tick or (lambda: None)
    if any(p.initial == SINK for p in parts):
        return SymbolicSize(0, True, 0, 0)  # the complete DFA of the empty language: the sink
    bdd = cudd.BDD()
    bdd.configure(reordering=False)
    atoms = sorted({diagrams.atom(n) for p in parts for n in diagrams.post_order(p.trans)
                    if not diagrams.is_leaf(n)})
    enc = _Encoding(bdd, parts, atoms)
    if reorder:
        bdd.configure(reordering=True)
    relations = [_relation(diagrams, enc, i, p) for i, p in enumerate(parts)]
    accepting = _conjoin(bdd, (_set(enc, i, [q for q in range(p.size) if p.accepting[q]])
                               for i, p in enumerate(parts)))
    initial = _conjoin(bdd, (enc.code("x", i, p.initial) for i, p in enumerate(parts)))
    atom_names = list(enc.atom.values())

    def image(states):
        now = states
        for i, relation in enumerate(relations):
            tick()  # between two CUDD operations: one of them is not interrupted
            now = cudd.and_exists(now, relation, enc.names("x", i))
        return enc.rename(bdd.exist(atom_names, now), enc.pairs("u", "x"))

    def preimage(states):
        now = enc.rename(states, enc.pairs("x", "u"))
        for i, relation in enumerate(relations):
            tick()
            now = cudd.and_exists(now, relation, enc.names("u", i))
        return bdd.exist(atom_names, now)

    reach = _fixpoint(initial, image, tick)
    live = _fixpoint(accepting & reach, lambda s: preimage(s) & reach, tick)
    x_names = enc.names("x")
    reachable = int(bdd.count(reach, nvars=len(x_names)))
    if live & initial == bdd.false:
        return SymbolicSize(0, True, reachable, len(bdd))
    step = _conjoin(bdd, relations, tick) & live & enc.rename(live, enc.pairs("x", "u"))  # TL(x, a, u)
    enabled = bdd.exist(enc.names("u"), step)  # (x, a): a leads x to a live state
    needs_sink = bdd.exist(x_names + atom_names, live & ~enabled) != bdd.false
    classes = _classes(bdd, enc, live, accepting, step, enabled, atom_names, tick)
    smaller = _less_than(bdd, enc)  # y < x
    first = live & ~bdd.exist(enc.names("y"), classes & smaller)
    return SymbolicSize(int(bdd.count(first, nvars=len(x_names))), needs_sink, reachable, len(bdd))


def _classes(bdd, enc: _Encoding, live, accepting, step, enabled, atom_names, tick):
    """Language equivalence E(x, y) on the live states: the greatest fixpoint."""
    from dd import cudd

    to_y = enc.pairs("x", "y") | enc.pairs("u", "v")
    to_uv = enc.pairs("x", "u") | enc.pairs("y", "v")
    step_y = enc.rename(step, to_y)
    enabled_y = enc.rename(enabled, to_y)
    same_letters = ~bdd.exist(atom_names, bdd.apply('xor', enabled, enabled_y))
    accepting_y = enc.rename(accepting, to_y)
    equal = live & enc.rename(live, to_y) & bdd.apply('<=>', accepting, accepting_y) & same_letters
    u_names, v_names = enc.names("u"), enc.names("v")
    while True:
        tick()
        apart = ~enc.rename(equal, to_uv)  # successors (u, v) not equivalent
        # some letter leads x and y to successors not equivalent
        via_x = cudd.and_exists(step, apart, u_names)  # (x, a, v)
        split = cudd.and_exists(via_x, step_y, v_names + atom_names)  # (x, y)
        refined = equal & ~split
        if refined == equal:
            return equal
        equal = refined


def _less_than(bdd, enc: _Encoding):
    """y < x as numbers (the parts' codes concatenated, the last part's top bit highest)."""
    less = bdd.false
    for x, y in zip(enc.names("x"), enc.names("y")):  # least significant first
        bx, by = bdd.var(x), bdd.var(y)
        less = (~by & bx) | (bdd.apply('<=>', bx, by) & less)
    return less


def _fixpoint(start, grow, tick):
    found, frontier = start, start
    while frontier != frontier.bdd.false:
        tick()
        new = grow(frontier) & ~found
        found, frontier = found | new, new
    return found


def _conjoin(bdd, nodes, tick=None):
    out = bdd.true
    for node in nodes:
        if tick is not None:
            tick()
        out &= node
    return out


def _set(enc: _Encoding, part: int, states: Sequence[int]):
    out = enc.bdd.false
    for q in states:
        out |= enc.code("x", part, q)
    return out


def _relation(diagrams: Manager, enc: _Encoding, part: int, raw: Raw):
    """T_part(x, atoms, u) from the part's transition diagrams (SINK: no successor)."""
    bdd, memo = enc.bdd, {}

    def translate(n: int):
        found = memo.get(n)
        if found is None:
            if diagrams.is_leaf(n):
                value = diagrams.value(n)
                found = bdd.false if value == SINK else enc.code("u", part, value)
            else:
                found = bdd.ite(bdd.var(enc.atom[diagrams.atom(n)]), translate(diagrams.high(n)),
                                translate(diagrams.low(n)))
            memo[n] = found
        return found

    out = bdd.false
    for q in range(raw.size):
        out |= enc.code("x", part, q) & translate(raw.trans[q])
    return out

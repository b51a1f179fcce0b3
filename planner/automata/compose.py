"""Compositional conjunctions: minimal parts, then products minimised as they go, in an order.

The language of a conjunction is the intersection of its conjuncts', so its minimal DFA
is the minimal quotient of the product of theirs, whatever order the products are taken in;
the order only decides how big the intermediate products get.  Three orders:

* ``smallest-first``: a left fold over the parts sorted by size (the engine's first order);
* ``shared-variables-first``: from the smallest part, next the part sharing the most atoms
  with what is built so far (ties: the smaller).  Parts over the same atoms constrain each
  other and their product shrinks when minimised; a part over new atoms multiplies the size
  by its own, so it is best taken late, when nothing is left that could shrink first;
* ``pairwise``: the two smallest automata built so far, again and again (a Huffman tree):
  balanced products, each minimised.

Measured on the benchmark families (docs/automata.md, "Compositional conjunctions"): the
default is :data:`ORDER`.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence

from hltl.planner.automata.construction import Construction
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.product import intersect
from hltl.planner.automata.raw import SINK, Raw

__all__ = ["ORDERS", "ORDER", "fold", "fold_within", "atoms_of", "step"]

ORDERS = ("smallest-first", "shared-variables-first", "pairwise")
ORDER = "pairwise"


def atoms_of(work: Construction, raw: Raw) -> frozenset[str]:
    """The atoms ``raw``'s transition diagrams test."""
    d = work.diagrams
    return frozenset(d.atom(n) for n in d.post_order(raw.trans) if not d.is_leaf(n))


def step(result: Raw, part: Raw, work: Construction) -> Raw:
    """The product of ``result`` and ``part``, minimised; the product's own nodes are given
    back to the manager (a big product has millions, its minimal automaton far fewer)."""
    mark = work.diagrams.node_count()
    try:
        return minimise(intersect(result, part, work), work, drop_from=mark)
    except BaseException:  # stopped at a limit: nothing is kept
        work.diagrams.keep_only(mark, [])
        raise


def fold(parts: Sequence[Raw], work: Construction, order: str = ORDER,
         seen: Callable[[Raw], None] | None = None) -> Raw:
    """The minimal DFA of the intersection of ``parts`` (each minimal), multiplied in ``order``.

    ``seen`` is called with every intermediate minimal automaton (for measurements).
    """
    return fold_within(parts, work, order, seen=seen)[0]


def fold_within(parts: Sequence[Raw], work: Construction, order: str = ORDER, *, bound: int | None = None,
                seen: Callable[[Raw], None] | None = None) -> list[Raw]:
    """:func:`fold`, stopped before a product whose pairs could pass ``bound`` (the product of
    the two sizes): the automata left to intersect, one when all are multiplied."""
    if not parts:
        raise ValueError("fold: no parts")
    if any(p.initial == SINK for p in parts):
        return [Raw([], [], SINK)]
    if order not in ORDERS:
        raise ValueError(f"fold: unknown order {order!r}: one of {', '.join(ORDERS)}")
    seen = seen or (lambda raw: None)
    fits = (lambda a, b: True) if bound is None else (lambda a, b: a.size * b.size <= bound)
    if order == "pairwise":
        return _pairwise(list(parts), work, seen, fits)
    return _left_fold(list(parts), work, seen, fits, order == "shared-variables-first")


def _left_fold(parts: list[Raw], work: Construction, seen, fits, by_atoms: bool) -> list[Raw]:
    """Smallest first; with ``by_atoms``, next the part sharing most atoms with the result so far."""
    atoms = [atoms_of(work, p) for p in parts] if by_atoms else [frozenset()] * len(parts)
    first = min(range(len(parts)), key=lambda i: (parts[i].size, i))
    result, known = parts[first], set(atoms[first])
    left = [i for i in range(len(parts)) if i != first]
    while left:
        best = min(left, key=lambda i: (-len(atoms[i] & known), parts[i].size, i))
        if not fits(result, parts[best]):
            return [result, *(parts[i] for i in left)]
        left.remove(best)
        result = step(result, parts[best], work)
        known |= atoms[best]
        seen(result)
        if result.initial == SINK:
            return [result]
    return [result]


def _pairwise(parts: list[Raw], work: Construction, seen, fits) -> list[Raw]:
    heap = [(p.size, i, p) for i, p in enumerate(parts)]
    heapq.heapify(heap)
    count = len(parts)
    while len(heap) > 1:
        if not fits(heap[0][2], heapq.nsmallest(2, heap)[1][2]):
            return [p for _, _, p in sorted(heap)]
        _, _, a = heapq.heappop(heap)
        _, _, b = heapq.heappop(heap)
        product = step(a, b, work)
        seen(product)
        if product.initial == SINK:
            return [product]
        heapq.heappush(heap, (product.size, count, product))
        count += 1
    return [heap[0][2]]

"""Syntactic implication between terms, so canonical states absorb implied disjuncts.

Without it, progression of ``p1 U (p2 U (… U pn))`` reaches every disjunction of the
nested untils — 2^(n-1) states before minimisation, 13 after it for n = 12 (15 s) — because
``φ2 | (p1 U φ2)`` is left as it is.  A clause of a canonical state's DNF is dropped when
another clause implies it... the other way round: a clause is dropped when it implies a kept
one (``x | y`` is ``y`` when ``x -> y``).  The rules are sound on every suffix, the empty one
included (a term true on the empty suffix implies only terms true there), and incomplete:
only the shapes progression makes are recognised.  Results are memoised per pair.
"""

from __future__ import annotations

from hltl.planner.automata import terms as t

__all__ = ["implies", "clause_implies", "clear_memos"]

_MEMO: dict[tuple[int, int], bool] = {}


def clear_memos() -> None:
    _MEMO.clear()


def clause_implies(clause: frozenset, other: frozenset) -> bool:
    """Whether the conjunction ``clause`` implies the conjunction ``other``: each term of
    ``other`` is implied by some term of ``clause``."""
    return all(d in clause or any(implies(c, d) for c in clause) for d in other)


def implies(c: t.Term, d: t.Term) -> bool:
    """A sound, incomplete check that ``c`` implies ``d`` on every suffix."""
    if c is d or d is t.TRUE or c is t.FALSE:
        return True
    if c.end and not d.end:  # on the empty suffix c holds and d does not
        return False
    key = (c.uid, d.uid)
    found = _MEMO.get(key)
    if found is None:
        found = _MEMO[key] = _implies(c, d)
    return found


def _implies(c: t.Term, d: t.Term) -> bool:
    if c.op == t.OP_OR:
        return all(implies(a, d) for a in c.args)
    if d.op == t.OP_AND:
        return all(implies(c, a) for a in d.args)
    if c.op == t.OP_AND and any(implies(a, d) for a in c.args):
        return True
    if d.op == t.OP_OR:
        return any(implies(c, a) for a in d.args)
    if d.op in (t.OP_U, t.OP_F, t.OP_W):  # the right side now is enough (c is false on the empty suffix)
        right = d.args[-1]
        if not c.end and implies(c, right):
            return True
        if d.op == t.OP_W and implies(c, t.mk_always(d.args[0])):
            return True
        if c.op in (t.OP_U, t.OP_F) or (c.op == t.OP_W and d.op == t.OP_W):
            return implies(c.args[-1], right) and (
                c.op == t.OP_F and d.op == t.OP_F or d.op == t.OP_F
                or (c.op != t.OP_F and implies(c.args[0], d.args[0])))
    if d.op in (t.OP_G, t.OP_R) and c.op == d.op:
        return implies(c.args[-1], d.args[-1]) and (d.op == t.OP_G or implies(c.args[0], d.args[0]))
    return False


def absorbing_or(x: t.Term, y: t.Term) -> t.Term:
    """``x | y`` without the disjuncts that imply another one: progression's disjunction of
    successors, so ``X φ2 | X (p1 U φ2)`` is one terminal, not one per subset of the untils."""
    if x is y:
        return x
    parts = list(dict.fromkeys((*(x.args if x.op == t.OP_OR else (x,)), *(y.args if y.op == t.OP_OR else (y,)))))
    kept: list[t.Term] = []
    for part in parts:
        if not any(implies(part, other) for other in kept):
            kept = [other for other in kept if not implies(other, part)]
            kept.append(part)
    return t.mk_or(kept)

"""Guards: the set of letters on an edge, as a propositional formula in our syntax."""

from __future__ import annotations

from grammar import formula as f
from planner.automata import mtbdd

__all__ = ["edge_diagram", "to_formula"]


def edge_diagram(transition: int, target: int) -> int:
    """0/1 diagram of the letters that ``transition`` sends to ``target``."""
    return mtbdd.map_leaves(transition, lambda s: 1 if s == target else 0, {})


def to_formula(diagram: int, memo: dict | None = None) -> f.Formula:
    """The 0/1 ``diagram`` as a formula, by if-then-else over its tests (compact, no cubes)."""
    memo = {} if memo is None else memo
    found = memo.get(diagram)
    if found is not None:
        return found
    if mtbdd.is_leaf(diagram):
        result = f.TRUE if mtbdd.value(diagram) else f.FALSE
    else:
        atom = f.Atom(mtbdd.var(diagram))
        lo, hi = to_formula(mtbdd.low(diagram), memo), to_formula(mtbdd.high(diagram), memo)
        result = _ite(atom, hi, lo)
    memo[diagram] = result
    return result


def _join(kind: type, x: f.Formula, y: f.Formula) -> f.Formula:
    """``x`` and ``y`` joined by And/Or, nested operands of the same kind flattened."""
    parts = [op for part in (x, y) for op in (part.operands if isinstance(part, kind) else (part,))]
    return kind(tuple(parts))


def _ite(atom: f.Formula, hi: f.Formula, lo: f.Formula) -> f.Formula:
    neg = f.Not(atom)
    if lo is f.FALSE:
        return atom if hi is f.TRUE else _join(f.And, atom, hi)
    if hi is f.FALSE:
        return neg if lo is f.TRUE else _join(f.And, neg, lo)
    if hi is f.TRUE:
        return _join(f.Or, atom, lo)
    if lo is f.TRUE:
        return _join(f.Or, neg, hi)
    return _join(f.Or, _join(f.And, atom, hi), _join(f.And, neg, lo))

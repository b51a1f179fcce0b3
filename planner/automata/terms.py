"""State formulas: LTL_f in negation normal form, hash-consed and simplified.

A *term* is read on the remaining suffix of a word, which may be empty.  The
empty suffix follows ``hltl.grammar.semantics``: propositions, ``X``, ``U`` and ``F``
are false there, ``N``, ``G``, ``R`` and ``W`` true, a negated proposition
true.  Two extra constants describe the suffix itself: ``END`` (it is empty)
and ``MORE`` (it is not); ``last`` becomes ``MORE & N false``.  ``term.end``
caches the value on the empty suffix, so a DFA state (a term) is accepting
exactly when ``term.end`` holds.

Constructors normalise: conjunctions and disjunctions are flattened,
deduplicated and sorted by creation number, constants are absorbed, ``p & !p``
is false, and ``END``/``MORE`` are resolved against the other operands.  This
keeps the number of distinct states progression reaches small; minimisation
does the rest.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from itertools import count

from hltl.grammar import formula as f

__all__ = [
    "Term", "TRUE", "FALSE", "END", "MORE", "lit", "mk_and", "mk_or", "mk_next",
    "mk_weak_next", "mk_until", "mk_release", "mk_weak_until", "mk_eventually",
    "mk_always", "nnf",
]

# Operator codes.
OP_TRUE, OP_FALSE, OP_END, OP_MORE, OP_LIT = 0, 1, 2, 3, 4
OP_X, OP_N, OP_U, OP_R, OP_W, OP_F, OP_G, OP_AND, OP_OR = 5, 6, 7, 8, 9, 10, 11, 12, 13

_TABLE: dict[tuple, "Term"] = {}  # interned process-wide: terms are values, like formulas
_UIDS = count()


class Term:
    """One interned node: ``op`` code, ``args`` (terms, or (name, positive) for literals)."""

    __slots__ = ("op", "args", "uid", "end")

    def __init__(self, op: int, args: tuple, end: bool):
        self.op, self.args, self.end = op, args, end
        self.uid = next(_UIDS)

    def __repr__(self) -> str:
        return f"<Term {show(self)}>"


def _make(op: int, args: tuple, end: bool) -> Term:
    key = (op, args)
    term = _TABLE.get(key)
    if term is None:  # two threads may race here: setdefault keeps one term (atomic, as is next())
        term = _TABLE.setdefault(key, Term(op, args, end))
    return term


TRUE = _make(OP_TRUE, (), True)
FALSE = _make(OP_FALSE, (), False)
END = _make(OP_END, (), True)
MORE = _make(OP_MORE, (), False)


def lit(name: str, positive: bool = True) -> Term:
    return _make(OP_LIT, (name, positive), not positive)


def _flat(op: int, parts: Iterable[Term]) -> set[Term]:
    out: set[Term] = set()
    for part in parts:
        if part.op == op:
            out.update(part.args)
        else:
            out.add(part)
    return out


def _complementary(parts: set[Term]) -> bool:
    signs: dict[str, bool] = {}
    for part in parts:
        if part.op == OP_LIT:
            name, positive = part.args
            if signs.setdefault(name, positive) != positive:
                return True
    return False


def _nary(op: int, parts: set[Term]) -> Term:
    if len(parts) == 1:
        return next(iter(parts))
    ordered = tuple(sorted(parts, key=lambda t: t.uid))
    if op == OP_AND:
        return _make(op, ordered, all(t.end for t in ordered))
    return _make(op, ordered, any(t.end for t in ordered))


def mk_and(parts: Iterable[Term]) -> Term:
    """The simplified conjunction of ``parts`` (TRUE when empty)."""
    items = _flat(OP_AND, parts)
    items.discard(TRUE)
    if FALSE in items or _complementary(items):
        return FALSE
    if not items:
        return TRUE
    if END in items:  # the suffix is empty: the rest collapses to its value there
        return END if all(t.end for t in items) else FALSE
    if MORE in items and len(items) > 1 and not all(t.end for t in items if t is not MORE):
        items.discard(MORE)  # something already fails on the empty suffix
    return _nary(OP_AND, items)


def mk_or(parts: Iterable[Term]) -> Term:
    """The simplified disjunction of ``parts`` (FALSE when empty)."""
    items = _flat(OP_OR, parts)
    items.discard(FALSE)
    if TRUE in items or _complementary(items):
        return TRUE
    if not items:
        return FALSE
    if MORE in items:  # the suffix is non-empty, or else the rest decides
        return TRUE if any(t.end for t in items) else MORE
    if END in items and len(items) > 1 and any(t.end for t in items if t is not END):
        items.discard(END)  # something already holds on the empty suffix
    return _nary(OP_OR, items)


def mk_next(operand: Term) -> Term:
    return FALSE if operand is FALSE else _make(OP_X, (operand,), False)


def mk_weak_next(operand: Term) -> Term:
    return TRUE if operand is TRUE else _make(OP_N, (operand,), True)


def mk_eventually(operand: Term) -> Term:
    if operand is FALSE or operand.op == OP_F:
        return operand
    return _make(OP_F, (operand,), False)


def mk_always(operand: Term) -> Term:
    if operand is TRUE or operand.op == OP_G:
        return operand
    return _make(OP_G, (operand,), True)


def mk_until(left: Term, right: Term) -> Term:
    """``a U false`` is false, ``true U b`` is ``F b``."""
    if right is FALSE:
        return FALSE
    return mk_eventually(right) if left is TRUE else _make(OP_U, (left, right), False)


def mk_release(left: Term, right: Term) -> Term:
    """``a R true`` is true, ``false R b`` is ``G b``."""
    if right is TRUE:
        return TRUE
    return mk_always(right) if left is FALSE else _make(OP_R, (left, right), True)


def mk_weak_until(left: Term, right: Term) -> Term:
    """``true W b`` is true, ``a W false`` is ``G a``."""
    if left is TRUE:
        return TRUE
    return mk_always(left) if right is FALSE else _make(OP_W, (left, right), True)


Poll = Callable[[], None] | None  # called now and then by long work; raises to stop it
POLL_EVERY = 1024  # sub-formulas (or clauses) between two calls of a ``poll``


def nnf(formula: f.Formula, positive: bool = True, memo: dict | None = None, poll: Poll = None) -> Term:
    """The term for ``formula`` (or its negation when not ``positive``); ``poll`` is called
    every ``POLL_EVERY`` sub-formulas (a 100 kB formula has a hundred thousand)."""
    memo = {} if memo is None else memo
    key = (formula, positive)
    found = memo.get(key)
    if found is None:
        found = memo[key] = _nnf(formula, positive, memo, poll)
        if poll is not None and not len(memo) % POLL_EVERY:
            poll()
    return found


def _nnf(node: f.Formula, pos: bool, memo: dict, poll: Poll) -> Term:
    def sub(x: f.Formula, p: bool = pos) -> Term:
        return nnf(x, p, memo, poll)

    if isinstance(node, f.Atom):
        return lit(node.name, pos)
    if isinstance(node, f.TrueF):
        return TRUE if pos else FALSE
    if isinstance(node, f.FalseF):
        return FALSE if pos else TRUE
    if isinstance(node, f.Last):  # last = MORE & N false;  !last = END | X true
        return mk_and((MORE, mk_weak_next(FALSE))) if pos else mk_or((END, mk_next(TRUE)))
    if isinstance(node, f.Not):
        return sub(node.operand, not pos)
    if isinstance(node, f.And):
        return (mk_and if pos else mk_or)(sub(op) for op in node.operands)
    if isinstance(node, f.Or):
        return (mk_or if pos else mk_and)(sub(op) for op in node.operands)
    if isinstance(node, f.Implies):  # a -> b = !a | b
        parts = (sub(node.left, not pos), sub(node.right))
        return mk_or(parts) if pos else mk_and(parts)
    if isinstance(node, f.Equiv):
        a, b = sub(node.left, True), sub(node.right, True)
        na, nb = sub(node.left, False), sub(node.right, False)
        if pos:
            return mk_and((mk_or((na, b)), mk_or((a, nb))))
        return mk_or((mk_and((a, nb)), mk_and((na, b))))
    return _temporal(node, pos, sub)


def _temporal(node: f.Formula, pos: bool, sub) -> Term:
    if isinstance(node, f.Next):
        return mk_next(sub(node.operand)) if pos else mk_weak_next(sub(node.operand))
    if isinstance(node, f.WeakNext):
        return mk_weak_next(sub(node.operand)) if pos else mk_next(sub(node.operand))
    if isinstance(node, f.Eventually):
        return mk_eventually(sub(node.operand)) if pos else mk_always(sub(node.operand))
    if isinstance(node, f.Always):
        return mk_always(sub(node.operand)) if pos else mk_eventually(sub(node.operand))
    left, right = sub(node.left), sub(node.right)
    if isinstance(node, f.Until):  # !(a U b) = !a R !b
        return mk_until(left, right) if pos else mk_release(left, right)
    if isinstance(node, f.Release):
        return mk_release(left, right) if pos else mk_until(left, right)
    if isinstance(node, f.WeakUntil):  # !(a W b) = !b U (!a & !b)
        return mk_weak_until(left, right) if pos else mk_until(right, mk_and((left, right)))
    raise TypeError(f"no automaton construction for {node!r}")


_SHOW = {OP_X: "X", OP_N: "N", OP_F: "F", OP_G: "G", OP_U: "U", OP_R: "R", OP_W: "W"}


def show(term: Term) -> str:
    """Debug text of a term (END/MORE are not in the user's syntax)."""
    op = term.op
    if op in (OP_TRUE, OP_FALSE, OP_END, OP_MORE):
        return ("true", "false", "END", "MORE")[op]
    if op == OP_LIT:
        name, positive = term.args
        return name if positive else "!" + name
    if op in (OP_AND, OP_OR):
        joiner = " & " if op == OP_AND else " | "
        return "(" + joiner.join(show(t) for t in term.args) + ")"
    if len(term.args) == 1:
        return f"{_SHOW[op]} {show(term.args[0])}"
    return f"({show(term.args[0])} {_SHOW[op]} {show(term.args[1])})"


# --- canonical state form -------------------------------------------------------------

_CANON: dict[Term, Term] = {}


def clear_memos() -> None:
    from hltl.planner.automata import implication

    _CANON.clear()
    implication.clear_memos()


def canonical(term: Term, poll: Poll = None) -> Term:
    """An equivalent term in disjunctive normal form over non-Boolean terms, clauses absorbed.

    Progression only ever builds Boolean combinations of the formula's
    temporal sub-terms and literals, so states in this form are finitely many;
    without it, equivalent states can nest ``(x | (y & (x | (y & ...))))``
    forever.  The form can be exponentially bigger than ``term``: ``poll`` is called every
    ``POLL_EVERY`` clauses made or compared.
    """
    found = _CANON.get(term)
    if found is None:
        found = _CANON[term] = _rebuild(_dnf(term, poll), poll)
    return found


def _dnf(term: Term, poll: Poll) -> list[frozenset[Term]]:
    if term is TRUE:
        return [frozenset()]
    if term is FALSE:
        return []
    if term.op == OP_OR:
        return [clause for part in term.args for clause in _dnf(part, poll)]
    if term.op != OP_AND:
        return [frozenset((term,))]
    clauses = [frozenset()]
    for part in term.args:
        clauses = _absorb([a | b for a in clauses for b in _dnf(part, poll)], poll)
    return clauses


def _absorb(clauses: list[frozenset[Term]], poll: Poll) -> list[frozenset[Term]]:
    """Drop duplicate clauses and clauses that imply another one (``implication``: those that
    contain another, and those whose terms imply its terms, as ``b`` implies ``a U b``)."""
    from hltl.planner.automata.implication import clause_implies

    unique = sorted(set(clauses), key=len)
    kept: list[frozenset[Term]] = []
    long = poll is not None and len(unique) * len(unique) > POLL_EVERY
    for number, clause in enumerate(unique):
        if long and not number % 64:
            poll()
        if not any(other <= clause or clause_implies(clause, other) for other in kept):
            kept = [other for other in kept if not clause_implies(other, clause)]
            kept.append(clause)
    return kept


def _rebuild(clauses: list[frozenset[Term]], poll: Poll) -> Term:
    return mk_or(mk_and(clause) for clause in _absorb(clauses, poll))

"""LTL_f formula nodes: immutable, hash-consed, compared by identity.

Every node is interned in one weak table keyed by its class and operands, so
building the same formula twice returns the same object.  Equality and hashing
are therefore identity-based and O(1), which the automata engine relies on when
it uses formulas as states.  The nodes keep the structure the author wrote
(``a & a`` stays a conjunction of two operands); normalisation is the job of the
modules that need it (flattening, the automata engine).

>>> from hltl.grammar.formula import Atom, And
>>> And((Atom("a"), Atom("b"))) is And((Atom("a"), Atom("b")))
True
"""

from __future__ import annotations

import threading
import weakref
from typing import Iterator

__all__ = [
    "Formula", "Constant", "TrueF", "FalseF", "Last", "Atom", "Unary", "Not",
    "Next", "WeakNext", "Eventually", "Always", "Binary", "Until", "Release",
    "WeakUntil", "Implies", "Equiv", "NAry", "And", "Or", "TRUE", "FALSE", "LAST",
    "atoms", "subformulas", "conjuncts",
]

_TABLE: "weakref.WeakValueDictionary[tuple, Formula]" = weakref.WeakValueDictionary()
_MAKING = threading.Lock()  # two threads making one formula must still get one node


class _Interned(type):
    """Metaclass that returns the one shared instance for equal operands."""

    def __call__(cls, *operands):
        key = (cls, operands)
        node = _TABLE.get(key)
        if node is None:
            with _MAKING:
                node = _TABLE.get(key)
                if node is None:
                    node = super().__call__(*operands)
                    _TABLE[key] = node
        return node


class Formula(metaclass=_Interned):
    """Base of all formula nodes; subclasses define their operands (spellings are the grammar's)."""

    __slots__ = ("__weakref__",)

    @property
    def children(self) -> tuple["Formula", ...]:
        return ()

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __repr__(self) -> str:
        from hltl.grammar.printer import to_ascii

        return f"<{type(self).__name__} {to_ascii(self)}>"

    def __reduce__(self):
        return (type(self), self._operands())

    def _operands(self) -> tuple:
        return ()


def _init(node: Formula, **fields) -> None:
    for name, value in fields.items():
        object.__setattr__(node, name, value)


class Constant(Formula):
    __slots__ = ()


class TrueF(Constant):
    __slots__ = ()


class FalseF(Constant):
    __slots__ = ()


class Last(Constant):
    """Holds exactly at the final instant of the trace."""

    __slots__ = ()


class Atom(Formula):
    """A proposition: atomic, or composite when it names a specification."""

    __slots__ = ("name",)

    def __init__(self, name: str):
        if not isinstance(name, str) or not name:
            raise TypeError("an atom needs a non-empty name")
        _init(self, name=name)

    def _operands(self) -> tuple:
        return (self.name,)


class Unary(Formula):
    __slots__ = ("operand",)

    def __init__(self, operand: Formula):
        if not isinstance(operand, Formula):
            raise TypeError(f"{type(self).__name__} needs a formula, got {operand!r}")
        _init(self, operand=operand)

    @property
    def children(self):
        return (self.operand,)

    def _operands(self):
        return (self.operand,)


class Not(Unary):
    __slots__ = ()


class Next(Unary):
    """Strong next: there is a next instant and the operand holds there."""

    __slots__ = ()


class WeakNext(Unary):
    """Weak next: if there is a next instant, the operand holds there."""

    __slots__ = ()


class Eventually(Unary):
    __slots__ = ()


class Always(Unary):
    __slots__ = ()


class Binary(Formula):
    __slots__ = ("left", "right")

    def __init__(self, left: Formula, right: Formula):
        for side in (left, right):
            if not isinstance(side, Formula):
                raise TypeError(f"{type(self).__name__} needs formulas, got {side!r}")
        _init(self, left=left, right=right)

    @property
    def children(self):
        return (self.left, self.right)

    def _operands(self):
        return (self.left, self.right)


class Until(Binary):
    __slots__ = ()


class Release(Binary):
    __slots__ = ()


class WeakUntil(Binary):
    __slots__ = ()


class Implies(Binary):
    __slots__ = ()


class Equiv(Binary):
    __slots__ = ()


class NAry(Formula):
    """Associative connective over two or more operands, in written order."""

    __slots__ = ("operands",)

    def __init__(self, operands: tuple[Formula, ...]):
        if not isinstance(operands, tuple) or len(operands) < 2:
            raise TypeError(f"{type(self).__name__} needs a tuple of two or more formulas")
        for op in operands:
            if not isinstance(op, Formula):
                raise TypeError(f"{type(self).__name__} needs formulas, got {op!r}")
        _init(self, operands=operands)

    @property
    def children(self):
        return self.operands

    def _operands(self):
        return (self.operands,)


class And(NAry):
    __slots__ = ()


class Or(NAry):
    __slots__ = ()


TRUE = TrueF()
FALSE = FalseF()
LAST = Last()


def subformulas(formula: Formula) -> Iterator[Formula]:
    """Every distinct sub-formula, children before parents (post-order)."""
    seen: set[Formula] = set()
    stack: list[tuple[Formula, bool]] = [(formula, False)]
    while stack:
        node, expanded = stack.pop()
        if node in seen:
            continue
        if expanded:
            seen.add(node)
            yield node
            continue
        stack.append((node, True))
        for child in reversed(node.children):
            if child not in seen:
                stack.append((child, False))


def atoms(formula: Formula) -> frozenset[str]:
    """Names of all propositions occurring in ``formula``."""
    return frozenset(node.name for node in subformulas(formula) if isinstance(node, Atom))


def conjuncts(formula: Formula) -> tuple[Formula, ...]:
    """The top-level conjuncts of ``formula`` (itself when it is no conjunction)."""
    if isinstance(formula, And):
        return tuple(c for op in formula.operands for c in conjuncts(op))
    return (formula,)


def conjoin(parts: tuple[Formula, ...]) -> Formula:
    """The conjunction of ``parts``: TRUE for none, the part itself for one."""
    if not parts:
        return TRUE
    if len(parts) == 1:
        return parts[0]
    return And(tuple(parts))


__all__ += ["conjoin"]


def rebuild(node: Formula, children: tuple[Formula, ...]) -> Formula:
    """A node of the same kind as ``node`` over new ``children``."""
    if isinstance(node, NAry):
        return type(node)(tuple(children))
    if not children:
        return node
    return type(node)(*children)


def substitute(formula: Formula, mapping: "dict[str, Formula]") -> Formula:
    """``formula`` with every atom named in ``mapping`` replaced by its formula (once, not recursively)."""
    done: dict[Formula, Formula] = {}
    for node in subformulas(formula):
        if isinstance(node, Atom):
            done[node] = mapping.get(node.name, node)
        else:
            done[node] = rebuild(node, tuple(done[c] for c in node.children))
    return done[formula]


__all__ += ["rebuild", "substitute"]

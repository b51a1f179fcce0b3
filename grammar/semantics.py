"""Finite-trace semantics: LTL_f satisfaction and the paper's output words (Alg. 1).

A trace is a sequence of sets of proposition names.  Satisfaction follows the
paper's Section 3 (strong ``X``, ``U`` needing its right side within the trace).
Positions at or past the end of the trace — which only the empty trace reaches
at its start — are read as "the trace has ended": propositions, ``X``, ``U``,
``F`` and ``last`` are false there, and every other operator follows from its
dual.  This makes the empty trace a well-defined input, so automata and this
evaluator can be compared on it.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from functools import singledispatch

from hltl.grammar import formula as f

__all__ = ["holds", "truth_table", "output_word", "output_words", "StateSpec", "satisfies"]

Trace = Sequence[Collection[str]]


def holds(formula: f.Formula, trace: Trace, at: int = 0) -> bool:
    """Whether ``trace, at |= formula``.

    >>> from hltl.grammar.parser import parse_formula
    >>> holds(parse_formula("F (a & X b)"), [set(), {"a"}, {"b"}])
    True
    >>> holds(parse_formula("F (a & X b)"), [{"a"}])
    False
    """
    if at < len(trace):
        return truth_table(formula, trace)[formula][at]
    return _at_end(formula)


def truth_table(formula: f.Formula, trace: Trace) -> dict[f.Formula, list[bool]]:
    """For each sub-formula, its truth value at every position of ``trace``.

    Computed bottom-up over sub-formulas and backwards over positions, so the
    cost is linear in ``|formula| * |trace|``.
    """
    table: dict[f.Formula, list[bool]] = {}
    n = len(trace)
    for node in f.subformulas(formula):
        table[node] = _values(node, trace, n, table)
    return table


@singledispatch
def _at_end(node: f.Formula) -> bool:
    raise TypeError(f"no semantics for {node!r}")


@_at_end.register
def _(node: f.TrueF) -> bool:
    return True


@_at_end.register(f.FalseF)
@_at_end.register(f.Last)
@_at_end.register(f.Atom)
@_at_end.register(f.Next)
@_at_end.register(f.Eventually)
@_at_end.register(f.Until)
def _(node) -> bool:
    return False


@_at_end.register(f.WeakNext)
@_at_end.register(f.Always)
@_at_end.register(f.Release)
@_at_end.register(f.WeakUntil)
def _(node) -> bool:
    return True


@_at_end.register
def _(node: f.Not) -> bool:
    return not _at_end(node.operand)


@_at_end.register
def _(node: f.And) -> bool:
    return all(_at_end(op) for op in node.operands)


@_at_end.register
def _(node: f.Or) -> bool:
    return any(_at_end(op) for op in node.operands)


@_at_end.register
def _(node: f.Implies) -> bool:
    return (not _at_end(node.left)) or _at_end(node.right)


@_at_end.register
def _(node: f.Equiv) -> bool:
    return _at_end(node.left) == _at_end(node.right)


def _values(node: f.Formula, trace: Trace, n: int, table) -> list[bool]:
    """Truth values of ``node`` at positions 0..n-1, its children already in ``table``."""
    if isinstance(node, f.Atom):
        return [node.name in letter for letter in trace]
    if isinstance(node, f.TrueF):
        return [True] * n
    if isinstance(node, f.FalseF):
        return [False] * n
    if isinstance(node, f.Last):
        return [i == n - 1 for i in range(n)]
    if isinstance(node, f.Not):
        return [not v for v in table[node.operand]]
    if isinstance(node, f.And):
        columns = [table[op] for op in node.operands]
        return [all(col[i] for col in columns) for i in range(n)]
    if isinstance(node, f.Or):
        columns = [table[op] for op in node.operands]
        return [any(col[i] for col in columns) for i in range(n)]
    if isinstance(node, f.Implies):
        a, b = table[node.left], table[node.right]
        return [(not a[i]) or b[i] for i in range(n)]
    if isinstance(node, f.Equiv):
        a, b = table[node.left], table[node.right]
        return [a[i] == b[i] for i in range(n)]
    if isinstance(node, (f.Next, f.WeakNext)):
        sub = table[node.operand]
        final = isinstance(node, f.WeakNext)
        return [sub[i + 1] if i + 1 < n else final for i in range(n)]
    return _temporal(node, table, n)


def _temporal(node: f.Formula, table, n: int) -> list[bool]:
    """U, R, W, F, G by one backward sweep: value(i) from value(i+1)."""
    if isinstance(node, f.Eventually):
        left, right, strong, is_release = [True] * n, table[node.operand], True, False
    elif isinstance(node, f.Always):
        left, right, strong, is_release = table[node.operand], None, False, None
    elif isinstance(node, f.Until):
        left, right, strong, is_release = table[node.left], table[node.right], True, False
    elif isinstance(node, f.WeakUntil):
        left, right, strong, is_release = table[node.left], table[node.right], False, False
    elif isinstance(node, f.Release):
        left, right, strong, is_release = table[node.left], table[node.right], False, True
    else:
        raise TypeError(f"no semantics for {node!r}")
    out = [False] * n
    later = not strong  # the value "after the end"
    for i in range(n - 1, -1, -1):
        if is_release is None:  # G a = a & X' G a
            value = left[i] and later
        elif is_release:  # a R b = b & (a | X' (a R b))
            value = right[i] and (left[i] or later)
        else:  # a U b = b | (a & X (a U b)); W: weak at the end
            value = right[i] or (left[i] and later)
        out[i] = value
        later = value
    return out


# --- the paper's output words (Alg. 1) -----------------------------------------------


def output_word(formula: f.Formula, name: str, word: Sequence[Collection[str]]) -> list[bool]:
    """Output word of spec ``name`` (true where it is satisfied) for its input ``word``.

    After each satisfaction at instant i the spec starts afresh: it is satisfied
    again at j when the segment ``word[i+1 .. j]`` satisfies it (Definition of
    output words; ``i`` starts at -1).
    """
    out: list[bool] = []
    last = -1
    for j in range(len(word)):
        if holds(formula, word[last + 1: j + 1]):
            out.append(True)
            last = j
        else:
            out.append(False)
    return out


@dataclass(frozen=True)
class StateSpec:
    """One robot at one instant: its label set and the leaf it works on (or None)."""

    labels: frozenset[str]
    leaf: str | None


def leaf_input_word(leaf: str, sequence: Sequence[Sequence[StateSpec]]) -> list[frozenset[str]]:
    """Union of the labels of the robots working on ``leaf`` at each instant."""
    return [
        frozenset().union(*(pair.labels for pair in step if pair.leaf == leaf))
        for step in sequence
    ]


def output_words(
    formulas: Mapping[str, f.Formula],
    children: Mapping[str, Sequence[str]],
    root: str,
    sequence: Sequence[Sequence[StateSpec]],
) -> dict[str, list[bool]]:
    """Output words of every spec under ``root`` for a state-specification sequence.

    ``formulas`` maps spec names to formulas over atomic propositions (leaves)
    or over child names (non-leaves); ``children`` gives each spec's children.
    Post-order, as in the paper's GenerateOutputWord.
    """
    words: dict[str, list[bool]] = {}

    def visit(name: str) -> list[bool]:
        kids = children.get(name, ())
        if not kids:
            word = leaf_input_word(name, sequence)
        else:
            child_words = {kid: visit(kid) for kid in kids}
            word = [
                frozenset(kid for kid in kids if child_words[kid][t]) for t in range(len(sequence))
            ]
        words[name] = output_word(formulas[name], name, word)
        return words[name]

    visit(root)
    return words


def satisfies(formulas, children, root, sequence) -> bool:
    """Whether the state-specification sequence satisfies the hierarchy (Def. of semantics)."""
    return any(output_words(formulas, children, root, sequence)[root])

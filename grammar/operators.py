"""The operators of the language, read off the grammar: spellings, arity, kind and meaning.

``hltl.lark`` is the one place an operator's spellings are written; this module
reads them from the loaded grammar's rules (each ``-> alias`` alternative is one
spelling), so the parser's messages, the editor's colours, completion and the
printers cannot drift from what the parser accepts.  What the grammar cannot
say -- a one-line meaning for people -- is kept here, keyed by the grammar's
alias names; a test checks both name the same operators.

>>> operators()["until"].spellings
('U', '𝒰')
>>> by_spelling("<>").name
'eventually'
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from types import MappingProxyType

__all__ = ["Operator", "operators", "by_spelling", "spellings", "word_spellings", "PUNCTUATION"]

# alias -> (kind, arity, meaning); arity 0 for constants, 2 for n-ary chains too.
_ABOUT = {
    "not_": ("boolean", 1, "not: the operand does not hold now"),
    "and_": ("boolean", 2, "and: both sides hold"),
    "or_": ("boolean", 2, "or: at least one side holds"),
    "implies": ("boolean", 2, "implies: if the left side holds, so does the right side"),
    "equiv": ("boolean", 2, "if and only if: both sides hold or neither does"),
    "eventually": ("temporal", 1, "eventually: the operand holds now or at some later instant"),
    "always": ("temporal", 1, "always: the operand holds now and at every later instant"),
    "next": ("temporal", 1, "next: there is a next instant and the operand holds there"),
    "weak_next": ("temporal", 1, "weak next: if there is a next instant, the operand holds there"),
    "until": ("temporal", 2, "until: the left side holds until the right side happens (it must happen)"),
    "release": ("temporal", 2, "release: the right side holds until and including when the left side "
                               "happens (or to the end)"),
    "weak_until": ("temporal", 2, "weak until: the left side holds until the right side happens, "
                                  "or to the end"),
    "true": ("constant", 0, "true: holds at every instant"),
    "false": ("constant", 0, "false: holds at no instant"),
    "last": ("constant", 0, "last: holds at the final instant of the trace"),
}

PUNCTUATION = frozenset({"(", ")", ":", "=", ":="})


@dataclass(frozen=True)
class Operator:
    """One operator of the language; ``spellings`` in the grammar's order (ASCII first)."""

    name: str
    kind: str
    arity: int
    spellings: tuple[str, ...]
    meaning: str

    @property
    def ascii(self) -> str:
        return self.spellings[0]

    @property
    def unicode(self) -> str:
        """The first spelling that is not ASCII (the ASCII one where the grammar has none)."""
        return next((s for s in self.spellings if not s.isascii()), self.spellings[0])


@lru_cache(maxsize=1)
def _read_grammar() -> dict[str, Operator]:
    from hltl.grammar.lark_grammar import lark_parser

    lark = lark_parser()
    expansions: dict[str, list] = {}
    for rule in lark.rules:
        expansions.setdefault(rule.origin.name, []).append(rule.expansion)
    found: dict[str, list[str]] = {}
    for rule in lark.rules:
        if rule.alias in _ABOUT:
            spellings = found.setdefault(rule.alias, [])
            for spelling in _terminals(lark, rule.expansion, expansions):
                if spelling not in spellings:
                    spellings.append(spelling)
    return {alias: Operator(alias, *_ABOUT[alias][:2], tuple(found[alias]), _ABOUT[alias][2])
            for alias in _ABOUT if alias in found}


def _terminals(lark, expansion, expansions: dict[str, list], seen: frozenset[str] = frozenset()):
    """The operator spellings in one alternative, in written order, through the helper rules
    lark makes for a repetition (``(op operand)+`` in a chain becomes ``__conj_plus_1``)."""
    for symbol in expansion:
        if symbol.is_term and symbol.name not in ("NAME", "LEVEL"):
            yield lark.get_terminal(symbol.name).pattern.value
        elif not symbol.is_term and symbol.name.startswith("__") and symbol.name not in seen:
            for inner in expansions[symbol.name]:
                yield from _terminals(lark, inner, expansions, seen | {symbol.name})


def operators() -> "MappingProxyType[str, Operator]":
    """Every operator by its grammar alias (not_, and_, ..., last), read once."""
    return MappingProxyType(_read_grammar())


def spellings(kind: str | None = None) -> frozenset[str]:
    """Every spelling of the operators of ``kind`` (``temporal``, ``boolean``, ``constant``; None: all)."""
    return frozenset(s for op in operators().values() if kind in (None, op.kind) for s in op.spellings)


def by_spelling(text: str) -> Operator | None:
    """The operator written ``text``, or None."""
    return _by_spelling().get(text)


@lru_cache(maxsize=1)
def _by_spelling() -> dict[str, Operator]:
    return {s: op for op in operators().values() for s in op.spellings}


@lru_cache(maxsize=1)
def word_spellings() -> frozenset[str]:
    """Spellings that look like names (``F``, ``WX``, ``last``): they can never name a definition."""
    return frozenset(s for s in spellings() if s.isascii() and s.isidentifier())

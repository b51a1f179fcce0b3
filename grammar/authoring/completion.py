"""Completion: what may be typed at the cursor, from the text, the cursor and the world's vocabulary.

Candidates are the world's propositions (regions with their cells, actions with
the mode changes they make), the specs and macros the text defines, and the
operators that are written as words (``F``, ``U``, ``last``...), each with its
Unicode spelling and a one-line meaning read off the grammar
(:mod:`hltl.grammar.operators`).  Asked for explicitly (``explicit``), an empty word
lists everything, the symbolic operators (``&``, ``->``...) too.  After ``@world``
the candidates are the worlds a caller names, and ``none``.

Nothing is offered where a new name is being written (before ``=``) or in a
comment, and nothing when the only candidate is the word already typed, so a
completion popup never takes a key it has nothing for.

>>> found = complete("root = F task1 & F t\\ntask1 = F x", (0, 20))
>>> found.prefix, found.start, [(c.text, c.kind) for c in found.candidates]
('t', 19, [('task1', 'spec'), ('true', 'operator')])
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from hltl.grammar.source import DIRECTIVE_NAMES, split_statements, strip_comment

__all__ = ["Candidate", "Completions", "complete", "KIND_ORDER"]

KIND_ORDER = ("spec", "macro", "region", "action", "proposition", "operator", "world", "directive")
_WORD_BEFORE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*$")
_WORD_AFTER = re.compile(r"^[A-Za-z0-9_]*")
_DEFINITION = re.compile(r"^\s*(?:L[0-9]+\s*:)?\s*([A-Za-z_][A-Za-z0-9_]*)\s*(:?=)")
_NEW_NAME = re.compile(r"^\s*(?:L[0-9]+\s*:)?\s*$")


@dataclass(frozen=True)
class Candidate:
    """One thing that may be typed: its text, its kind and a line saying what it is."""

    text: str
    kind: str
    detail: str = ""


@dataclass(frozen=True)
class Completions:
    """The word at the cursor (columns ``start``..``end`` of the cursor's line) and what may replace it."""

    start: int
    end: int
    prefix: str
    candidates: tuple[Candidate, ...] = ()


def complete(text: str, cursor: tuple[int, int], vocabulary=None, *, explicit: bool = False,
             worlds: Sequence[str] = ()) -> Completions:
    """Candidates for the word before ``cursor`` (row, column; both 0-based) of ``text``."""
    lines = text.split("\n")
    row, column = cursor
    line = lines[row] if row < len(lines) else ""
    before = line[:column]
    prefix = _WORD_BEFORE.search(before)
    prefix = prefix.group(0) if prefix else ""
    start = column - len(prefix)
    end = column + len(_WORD_AFTER.match(line[column:]).group(0))
    nothing = Completions(start, end, prefix)
    if "#" in before or (not prefix and not explicit):
        return nothing
    if before.lstrip().startswith("@"):
        found = _directive(before[:start], worlds)
    elif _naming(before[:start], line[start:], lines[:row]):
        return nothing
    else:
        found = _names(text, row, vocabulary) + _operators(explicit and not prefix)
    chosen = tuple(c for c in found if c.text.startswith(prefix))
    if len(chosen) == 1 and chosen[0].text == prefix:
        chosen = ()  # the word is already whole
    return Completions(start, end, prefix, tuple(sorted(chosen, key=_order)))


def _order(candidate: Candidate):
    """Kind first, then names in natural order (d1, d2, ..., d10)."""
    parts = tuple(int(p) if p.isdigit() else p for p in re.split(r"([0-9]+)", candidate.text))
    return KIND_ORDER.index(candidate.kind), tuple((isinstance(p, int), p) for p in parts)


def _naming(before_word: str, from_word: str, earlier: list[str]) -> bool:
    """Whether the word starts a line as a new definition's name (not a formula continued)."""
    if not _NEW_NAME.match(before_word):
        return False
    if _DEFINITION.match(before_word + from_word):
        return True
    return not _continues(earlier)


def _continues(earlier: list[str]) -> bool:
    """Whether the statement of the lines before is unfinished: a '(' open or an operator last."""
    from hltl.grammar.operators import by_spelling

    chunks = split_statements("\n".join(earlier))
    if not chunks:
        return False
    code = "\n".join(strip_comment(line) for line in chunks[-1].text.split("\n")).rstrip()
    if code.count("(") > code.count(")"):
        return True
    last = re.search(r"(\S+)$", code)
    token = last.group(1) if last else ""
    ending = re.search(r"[^A-Za-z0-9_()\s]+$", token)
    operator = by_spelling(ending.group(0) if ending else token)
    return token.endswith(("=", ":=")) or (operator is not None and operator.kind != "constant")


def _directive(before_word: str, worlds: Sequence[str]) -> tuple[Candidate, ...]:
    if before_word.strip() == "@":
        return tuple(Candidate(name, "directive", "the world this spec is checked against")
                     for name in DIRECTIVE_NAMES)
    if before_word.strip() == "@world":
        return tuple(Candidate(w, "world", "a bundled world") for w in worlds) + (
            Candidate("none", "world", "no world: propositions are not checked"),)
    return ()


def _names(text: str, row: int, vocabulary) -> tuple[Candidate, ...]:
    """The text's specs and macros (the one being defined left out), then the world's propositions."""
    found, own = [], None
    for chunk in split_statements(text):
        match = _DEFINITION.match(chunk.text)
        if match is None:
            continue
        if chunk.first_line - 1 <= row < chunk.first_line + chunk.text.count("\n"):
            own = match.group(1)
        kind = "macro" if match.group(2) == ":=" else "spec"
        found.append(Candidate(match.group(1), kind, "macro" if kind == "macro" else "spec (a sub-task)"))
    names = {c.text for c in found}
    found = [c for c in found if c.text != own]
    if vocabulary is not None:
        found += [Candidate(p.name, p.kind, p.detail) for p in vocabulary.propositions if p.name not in names]
    return tuple(found)


def _operators(everything: bool) -> tuple[Candidate, ...]:
    """Operators written as words (all of them, symbols too, when ``everything``)."""
    from hltl.grammar.operators import operators

    found = []
    for operator in operators().values():
        spelling = operator.ascii
        if everything or spelling.isidentifier():
            other = f" {operator.unicode}" if operator.unicode != spelling else ""
            found.append(Candidate(spelling, "operator", f"{spelling}{other} — {operator.meaning}"))
    return tuple(found)

"""Formulas and specs read in plain English, faithfully.

A sub-formula that *is* a library pattern filled with names is read with the
pattern's English (``F (p & carry U (d10 & X !carry))``: "Deliver from p to d10
with carry: ...").  Anything else is read compositionally, one phrase per
operator, with parentheses wherever English would otherwise be ambiguous, so the
reading never says more or less than the formula.  A conjunction at the top is
read as one sentence per conjunct (runs of conjuncts that form a pattern are read
as that pattern).  Names are read by their kind in the world: a region is a place
("visit d5", "at d5"), an action is done ("do carry", "doing carry"), a spec is a
task ("do *a*", "*a* is done"); without a world a name is a condition ("reach x").

>>> from hltl.grammar.parser import parse_formula
>>> read_formula(parse_formula("F a & G (b -> X c)"))
'Reach a. Whenever b holds, c holds at the next instant, which must exist.'
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from hltl.grammar import formula as f
from hltl.grammar.authoring.patterns import Match, recognise

__all__ = ["Reading", "Words", "read_formula", "read_spec"]


@dataclass(frozen=True)
class Reading:
    """The English of one spec (``spec`` None for a formula read on its own)."""

    spec: str | None
    english: str

    def as_dict(self) -> dict:
        return {"spec": self.spec, "english": self.english}


@dataclass(frozen=True)
class Words:
    """What the names of a formula are: specs (tasks) and a world's vocabulary (or nothing)."""

    vocabulary: object = None
    specs: frozenset[str] = frozenset()

    def kind(self, name: str) -> str | None:
        if name in self.specs:
            return "spec"
        return self.vocabulary.kind(name) if self.vocabulary is not None else None

    def noun(self, name: str) -> str:
        return f"*{name}*" if name in self.specs else name

    def verb(self, way: str, name: str) -> tuple[str, str]:
        """(the verb, the name as it follows it): ``("visit", "d5")``, ``("", "doing carry")``."""
        kind, noun = self.kind(name), self.noun(name)
        if way == "visit":
            return {"region": "visit", "action": "do", "spec": "do"}.get(kind, "reach"), noun
        return "", {"region": f"at {noun}", "action": f"doing {noun}", "spec": f"{noun} is done"}.get(kind, noun)

    def fits(self, hole, name: str) -> bool:
        """Whether ``name`` may fill ``hole`` in a reading (a spec is no region, a place no action)."""
        kind = self.kind(name)
        if hole.kind in ("region", "action"):
            return kind in (None, hole.kind)
        return hole.kind != "spec" or kind == "spec"


# --- patterns --------------------------------------------------------------------------

_MANY = re.compile(r"\{(\w+) many:([^}]*)\}")
_SLOT = re.compile(r"\{([^{}]+)\}")


def _render(match: Match, words: Words) -> str:
    """The pattern's English template with the matched names in it."""
    values = dict(match.values)
    text = _MANY.sub(lambda m: m.group(2) if len(values[m.group(1)]) > 1 else "", match.pattern.english)
    return _SLOT.sub(lambda m: _slot(m.group(1).split(), values, words), text)


def _slot(parts: list[str], values: dict, words: Words) -> str:
    way = parts[0].lower() if parts[0].lower() in ("visit", "at") else None
    rest = parts[1:] if way else parts
    hole, join = rest[0], (rest[1] if len(rest) > 1 else None)
    names = values[hole] if isinstance(values[hole], tuple) else (values[hole],)
    text = _names(names, join or "and", way, words)
    return text[0].upper() + text[1:] if way and parts[0][0].isupper() else text


def _names(names: tuple[str, ...], join: str, way: str | None, words: Words) -> str:
    """Names joined with "and" or "then", each run of one kind under one verb."""
    phrases, verb_before = [], None
    for name in names:
        verb, noun = words.verb(way, name) if way else ("", words.noun(name))
        if join == "then" or verb != verb_before:
            phrases.append(f"{verb} {noun}".strip() if verb != verb_before else noun)
        else:
            phrases[-1] += f"\0{noun}"  # another name under the same verb
        verb_before = verb
    if join == "then":
        if len(phrases) == 2:
            return f"{phrases[0]}, then (or at the same time) {phrases[1]}"
        return ", then ".join(phrases) + (" (each at the same time as the one before it, or later)"
                                           if len(phrases) > 2 else "")
    phrases = [_and(p.split("\0"), join) for p in phrases]
    return _and(phrases, join)


def _and(items: list[str], word: str = "and") -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + f" {word} " + items[-1]


# --- the compositional reading -----------------------------------------------------------

def _simple(node: f.Formula) -> bool:
    """Read without parentheses around it: a name, a constant, the negation of a name."""
    return isinstance(node, (f.Atom, f.Constant)) or (isinstance(node, f.Not) and isinstance(node.operand, f.Atom))


def _part(node: f.Formula, words: Words, nested: bool, last: bool = False) -> str:
    """The clause of ``node``, in parentheses when it is compound and more words follow it."""
    text = _clause(node, words, nested)
    names = node.operand if isinstance(node, f.Not) else node
    bare = _simple(node) or (last and isinstance(node, f.Unary)) or _one_of(names, words) is not None
    return text if bare and "," not in text else f"({text})"


def _pattern_clause(node: f.Formula, words: Words) -> str | None:
    """A pattern's reading as a clause, for patterns bigger than one operator on a name."""
    from hltl.grammar.printer import length

    if _simple(node) or length(node) < 2:
        return None
    match = recognise(node, words.fits)
    if match is None:
        return None
    text = _render(match, words).rstrip(".")
    return _lower_first(text, node)


def _clause(node: f.Formula, words: Words, nested: bool) -> str:
    """What must hold at the current instant for ``node`` to hold there (``nested``: under a
    temporal operator, so "then" refers to the instant that operator chose)."""
    found = _pattern_clause(node, words)
    if found is not None:
        return found
    if isinstance(node, f.Atom):
        return words.verb("at", node.name)[1]
    if isinstance(node, f.Constant):
        return {f.TrueF: "true", f.FalseF: "false", f.Last: "this is the last instant"}[type(node)]
    if isinstance(node, f.Not):
        return _negation(node.operand, words, nested)
    if isinstance(node, f.Unary):
        return _unary(node, words, nested)
    if isinstance(node, f.NAry):
        return _nary(node, words, nested)
    return _binary(node, words, nested)


def _one_of(node: f.Formula, words: Words) -> str | None:
    """A disjunction of places or of tasks: "at one of m1, m2 and m3", "*a* or *b* is done"."""
    if not (isinstance(node, f.Or) and all(isinstance(op, f.Atom) for op in node.operands)):
        return None
    names = [op.name for op in node.operands]
    kinds = {words.kind(n) for n in names}
    if kinds == {"region"}:
        return "at one of " + _and(names)
    if kinds == {"spec"}:
        nouns = [words.noun(n) for n in names]
        listed = " or ".join(nouns) if len(nouns) == 2 else "at least one of " + _and(nouns)
        return f"{listed} is done"
    return None


def _nary(node: f.NAry, words: Words, nested: bool) -> str:
    count = len(node.operands)
    parts = [_part(op, words, nested, last=i == count - 1) for i, op in enumerate(node.operands)]
    if isinstance(node, f.And):
        return _and(parts)
    names = _one_of(node, words)
    if names is not None:
        return names
    return f"either {parts[0]} or {parts[1]}" if count == 2 else \
        f"at least one of {', '.join(parts[:-1])} and {parts[-1]}"


def _negation(operand: f.Formula, words: Words, nested: bool) -> str:
    if isinstance(operand, f.Atom):
        kind, noun = words.kind(operand.name), words.noun(operand.name)
        return {"region": f"not at {noun}", "action": f"not doing {noun}",
                "spec": f"{noun} is not done"}.get(kind, f"not {noun}")
    names = _one_of(operand, words)
    if names is not None and names.startswith("at one of "):
        return f"at none of {names[len('at one of '):]}"
    if names is not None:
        return "none of " + _and([words.noun(op.name) for op in operand.operands]) + " is done"
    return f"not {_part(operand, words, nested)}"


def _unary(node: f.Unary, words: Words, nested: bool) -> str:
    inner = _part(node.operand, words, True, last=True)
    if isinstance(node, f.Eventually):
        return f"{'then or later' if nested else 'at some point'} {inner}"
    if isinstance(node, f.Always):
        return f"{'from then on always' if nested else 'always'} {inner}"
    if isinstance(node, f.Next):
        return f"at the next instant {inner}"
    return f"at the next instant, if there is one, {inner}"


def _binary(node: f.Binary, words: Words, nested: bool) -> str:
    left, right = _part(node.left, words, True), _part(node.right, words, True, last=True)
    if isinstance(node, f.Until):
        return f"{left} until {right}, which must come"
    if isinstance(node, f.WeakUntil):
        return f"{left} until {right}, or {left} to the end"
    if isinstance(node, f.Release):
        return f"{right} until and including when {left}, or {right} to the end"
    left, right = _part(node.left, words, nested), _part(node.right, words, nested, last=True)
    if isinstance(node, f.Implies):
        return f"if {left}, then {right}"
    return f"{left} exactly when {right}"


def _lower_first(text: str, node: f.Formula) -> str:
    """``text`` with its first letter small, unless the text starts with a name."""
    return text if _starts_with_name(text, node) else text[0].lower() + text[1:]


def _upper_first(text: str, node: f.Formula) -> str:
    return text if _starts_with_name(text, node) else text[0].upper() + text[1:]


def _starts_with_name(text: str, node: f.Formula) -> bool:
    first = re.match(r"\*?([A-Za-z0-9_]+)", text)
    return text.startswith("*") or (first is not None and first.group(1) in f.atoms(node))


# --- sentences -------------------------------------------------------------------------

def _sentence(node: f.Formula, words: Words) -> str:
    match = None if _simple(node) else recognise(node, words.fits)
    text = _render(match, words) if match is not None else _clause(node, words, False)
    text = _upper_first(text, node)
    return text if text.endswith(".") else text + "."


def _sentences(node: f.Formula, words: Words) -> list[str]:
    """A conjunction as one sentence per conjunct, runs that form a pattern as that pattern."""
    if not isinstance(node, f.And) or recognise(node, words.fits) is not None:
        return [_sentence(node, words)]
    parts, found, start = node.operands, [], 0
    while start < len(parts):
        for end in range(len(parts), start + 1, -1):
            run = f.And(tuple(parts[start:end]))
            if end - start > 1 and end - start < len(parts) and recognise(run, words.fits) is not None:
                found.append(_sentence(run, words))
                start = end
                break
        else:
            found.append(_sentence(parts[start], words))
            start += 1
    return found


def read_formula(formula: f.Formula, vocabulary=None, specs=frozenset()) -> str:
    """``formula`` in English; ``specs`` are the names that are tasks (composite propositions)."""
    return " ".join(_sentences(formula, Words(vocabulary, frozenset(specs))))


def read_spec(spec, vocabulary=None) -> tuple[Reading, ...]:
    """Every spec of the hierarchy read in English, from the root down (macros expanded)."""
    words = Words(vocabulary, frozenset(spec.names))
    order: list[str] = []

    def visit(name: str) -> None:
        order.append(name)
        for child in spec.children(name):
            visit(child)

    visit(spec.root)
    return tuple(Reading(name, " ".join(_sentences(spec.formula(name), words))) for name in order)

"""A recognised pattern said in words: its English template with the matched names in it.

A template's slots name the holes (``{l}``), with a verb (``{visit l}``: "visit desk d5",
``{at l}``: "carrying the bin") and a join for lists (``{l and}``, ``{l or}``, ``{l then}``:
"first reach a, then b").  Two things a template cannot know are decided on the filled
formula itself: whether an ordered list may be met at one instant ("(at the same instant or
later)" only when one such instant satisfies it), and whether "the next instant" it mentions
must exist (the strong ``X``: the reading says so).
"""

from __future__ import annotations

import re

from hltl.grammar import formula as f
from hltl.grammar.authoring.patterns import Match
from hltl.grammar.authoring.words import Words, and_list

__all__ = ["pattern_words"]

_MANY = re.compile(r"\{(\w+) many:([^}]*)\}")
_SLOT = re.compile(r"\{([^{}]+)\}")
_NEXT_INSTANT = re.compile(r"(the instant right after|the next instant)(?![^.;:]*(must exist|if there is one))")


def pattern_words(match: Match, formula: f.Formula, words: Words) -> str:
    """The pattern's English template with the matched names in it, saying whether a next
    instant must exist where the pattern's formula needs one (the strong ``X``)."""
    values = dict(match.values)
    text = _MANY.sub(lambda m: m.group(2) if len(values[m.group(1)]) > 1 else "", match.pattern.english)
    same_instant = _same_instant_allowed(formula, values)
    text = _SLOT.sub(lambda m: _slot(m.group(1).split(), values, words, same_instant), text)
    if any(isinstance(n, f.Next) for n in f.subformulas(formula)):
        text = _NEXT_INSTANT.sub(r"\1 (which must exist)", text, count=1)
    return text


def _same_instant_allowed(formula: f.Formula, values: dict) -> bool:
    """Whether one instant at which every listed name holds satisfies the pattern: an ordered
    list says "(at the same instant or later)" only then (a strict order does not allow it)."""
    from hltl.grammar.semantics import holds

    names = {n for v in values.values() for n in (v if isinstance(v, tuple) else (v,)) if isinstance(n, str)}
    return holds(formula, [frozenset(names)])


def _slot(parts: list[str], values: dict, words: Words, same_instant: bool) -> str:
    way = parts[0].lower() if parts[0].lower() in ("visit", "at") else None
    rest = parts[1:] if way else parts
    hole, join = rest[0], (rest[1] if len(rest) > 1 else None)
    names = tuple(str(n) for n in (values[hole] if isinstance(values[hole], tuple) else (values[hole],)))
    text = _names(names, join or "and", way, words, same_instant)
    starts_with_a_name = text.split(" ", 1)[0] == names[0]  # a name keeps its case: "a holds"
    return text[0].upper() + text[1:] if way and parts[0][0].isupper() and not starts_with_a_name else text


def _names(names: tuple[str, ...], join: str, way: str | None, words: Words, same_instant: bool) -> str:
    """Names joined with "and", "or" or "first ... then ...", each run of one kind under one verb."""
    phrases, verb_before = [], None
    for name in names:
        verb, noun = words.verb(way, name) if way else ("", name)
        if join == "then" or verb != verb_before:
            phrases.append(f"{verb} {noun}".strip() if verb != verb_before else noun)
        else:
            phrases[-1] += f"\0{noun}"  # another name under the same verb
        verb_before = verb
    if join == "then":
        text = "first " + ", then ".join(phrases)
        if not same_instant:
            return text
        return text + (" (at the same instant or later)" if len(phrases) == 2 else
                       " (each at the same instant as the one before it, or later)")
    phrases = [and_list(p.split("\0"), join) for p in phrases]
    return and_list(phrases, join)

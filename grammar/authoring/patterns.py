"""The mission-pattern library: named formula templates with typed holes, read from ``patterns.yaml``.

A pattern is data -- name, category, description, holes with their kind, a formula
template, an English template and example traces -- so a person can browse it and
the test suite can check every template against ``hltl.grammar.semantics``.  This module
fills templates (:func:`instantiate`), checks what fills them (:func:`fill`) and finds
patterns in formulas (:func:`recognise`): a pattern is recognised only when the
formula *is* the template filled with some names, so its English is the formula's.

>>> from hltl.grammar.printer import to_ascii
>>> to_ascii(instantiate(pattern("ordered_visit"), {"l": ("a", "b")}))
'F (a & F b) & (!b U a)'
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from types import MappingProxyType

from hltl.grammar import formula as f

__all__ = ["Hole", "Example", "Pattern", "NotAdapted", "patterns", "pattern", "find_pattern", "not_adapted",
           "instantiate", "template_text", "fill", "Match", "recognise", "HOLE_KINDS", "MAX_ITEMS"]

HOLE_KINDS = ("region", "action", "proposition", "spec")
MAX_ITEMS = 8  # the longest list the recogniser tries
_CONSTRUCT = re.compile(r"\[(\w+) (each|pairs|chain)(?: ([&|]))?: ([^\[\]]*)\]")
_PLACEHOLDER = "__hole_{}_{}"


@dataclass(frozen=True)
class Hole:
    """A place in a template: a name of ``kind``, or a list of them (at least ``least`` long)."""

    name: str
    kind: str
    is_list: bool = False
    least: int = 1

    @property
    def describe(self) -> str:
        """``region`` or ``region list``: what the JSON and the picker show."""
        return f"{self.kind} list" if self.is_list else self.kind


@dataclass(frozen=True)
class Example:
    """Names for the holes, and traces that must and must not satisfy the filled template."""

    holes: tuple[tuple[str, str | tuple[str, ...]], ...]
    satisfy: tuple[tuple[frozenset[str], ...], ...]
    violate: tuple[tuple[frozenset[str], ...], ...]


@dataclass(frozen=True)
class Pattern:
    name: str
    category: str
    description: str
    holes: tuple[Hole, ...]
    template: str
    english: str
    source: str = ""
    recognise: bool = True  # False: another pattern has the same formula and reads it
    example: Example | None = None

    def hole(self, name: str) -> Hole | None:
        return next((h for h in self.holes if h.name == name), None)

    def as_dict(self) -> dict:
        """The ``hltl patterns --json`` entry."""
        return {"name": self.name, "category": self.category, "description": self.description,
                "holes": [{"name": h.name, "kind": h.describe} for h in self.holes], "template": self.template,
                "english": self.english, "source": self.source}


@dataclass(frozen=True)
class NotAdapted:
    """A catalogue pattern with no finite-trace meaning, and what replaces it."""

    name: str
    source: str
    formula: str
    why: str


# --- reading the library ---------------------------------------------------------------

@lru_cache(maxsize=1)
def _library() -> tuple[dict[str, Pattern], tuple[NotAdapted, ...]]:
    import yaml

    text = resources.files("hltl.grammar.authoring").joinpath("patterns.yaml").read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    table = {entry["name"]: _pattern(entry) for entry in data["patterns"]}
    return table, tuple(NotAdapted(**entry) for entry in data.get("not_adapted", ()))


def _pattern(entry: dict) -> Pattern:
    holes = tuple(Hole(h["name"], h["kind"], bool(h.get("list", False)), int(h.get("min", 1)))
                  for h in entry["holes"])
    example = entry.get("examples")
    return Pattern(entry["name"], entry["category"], entry["description"], holes, entry["template"],
                   entry["english"], entry.get("source", ""), entry.get("recognise", True),
                   _example(example) if example else None)


def _example(entry: dict) -> Example:
    holes = tuple((k, tuple(v) if isinstance(v, list) else v) for k, v in entry["holes"].items())

    def traces(key):
        return tuple(tuple(frozenset(step) for step in trace) for trace in entry.get(key, ()))

    return Example(holes, traces("satisfy"), traces("violate"))


def patterns() -> "MappingProxyType[str, Pattern]":
    """Every pattern by name, in the library's order."""
    return MappingProxyType(_library()[0])


def pattern(name: str) -> Pattern:
    """The pattern called ``name``; KeyError for an unknown one."""
    return _library()[0][name]


def not_adapted() -> tuple[NotAdapted, ...]:
    return _library()[1]


def find_pattern(name: str) -> Pattern:
    """The pattern called ``name``; an unknown name raises HltlError with a did-you-mean."""
    from hltl.grammar.check import did_you_mean
    from hltl.grammar.errors import Diagnostic, HltlError

    if name in patterns():
        return pattern(name)
    raise HltlError(Diagnostic(f"no pattern '{name}'{did_you_mean(name, patterns())} "
                               "(hltl patterns lists them)", "<pattern>"))


def fill(chosen: Pattern, given: Mapping[str, str], vocabulary=None, specs=()) -> dict:
    """Checked values for the holes from ``HOLE=VALUE`` texts (a list as ``d5,d7``).

    Every problem -- a hole the pattern does not have, one not given, a list too short,
    a value that is no name, or (with a ``vocabulary``) a name the world does not have
    or of the wrong kind -- raises HltlError, each with a did-you-mean where one helps.
    """
    from hltl.grammar.errors import HltlError

    problems = _hole_problems(chosen, given)
    values = {}
    for hole in chosen.holes:
        if hole.name not in given:
            continue
        names = tuple(n.strip() for n in given[hole.name].split(",")) if hole.is_list else (given[hole.name].strip(),)
        problems += [_value_problem(chosen, hole, n, vocabulary, specs) for n in names]
        if hole.is_list and len(names) < hole.least:
            problems.append(f"hole '{hole.name}' needs at least {hole.least} names, separated by commas")
        values[hole.name] = names if hole.is_list else names[0]
    problems = [p for p in problems if p]
    if problems:
        from hltl.grammar.errors import Diagnostic

        raise HltlError(tuple(Diagnostic(p, f"<pattern {chosen.name}>") for p in problems))
    return values


def _hole_problems(chosen: Pattern, given) -> list[str]:
    from hltl.grammar.check import did_you_mean

    names = [h.name for h in chosen.holes]
    found = [f"pattern '{chosen.name}' has no hole '{k}'{did_you_mean(k, names)} (holes: {', '.join(names)})"
             for k in given if k not in names]
    missing = [n for n in names if n not in given]
    if missing:
        found.append(f"missing hole{'s' if len(missing) > 1 else ''}: {', '.join(missing)} "
                     f"({chosen.name}({', '.join(names)}))")
    return found


def _value_problem(chosen: Pattern, hole: Hole, name: str, vocabulary, specs) -> str | None:
    from hltl.grammar.check import did_you_mean
    from hltl.grammar.operators import word_spellings

    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) or name in word_spellings():
        return f"hole '{hole.name}' takes a name, not {name!r}"
    if vocabulary is None or name in specs:
        return None
    if name not in vocabulary:
        return vocabulary.unknown_message(name) + did_you_mean(name, vocabulary.names)
    kind = vocabulary.kind(name)
    if hole.kind in ("region", "action") and kind != hole.kind:
        return f"hole '{hole.name}' of {chosen.name} takes {_a(hole.kind)}; '{name}' is {_a(kind)}"
    return None


# --- filling templates -----------------------------------------------------------------

def template_text(template: str, values: Mapping[str, str | tuple[str, ...]]) -> str:
    """The template's text with every hole and list construct filled (names, not checked)."""
    text = template
    while (match := _CONSTRUCT.search(text)) is not None:
        text = text[:match.start()] + _construct(match, values) + text[match.end():]
    return re.sub(r"\{(\w+)\}", lambda m: str(values[m.group(1)]), text)


def _construct(match: re.Match, values) -> str:
    hole, form, joiner, body = match.groups()
    items = tuple(values[hole])
    if form == "chain":
        step, last = (part.strip() for part in body.split(";"))
        text = _fill(last, hole, items[-1])
        for item in reversed(items[:-1]):
            text = _fill(step, hole, item).replace("@", text)
        return text
    if form == "pairs":
        parts = [_fill(body, hole, a, b) for a, b in zip(items, items[1:])]
    else:
        parts = [_fill(body, hole, item) for item in items]
    return f" {joiner or '&'} ".join(_operand(p) for p in parts)


def _fill(body: str, hole: str, item: str, following: str | None = None) -> str:
    body = body.replace("{" + hole + "+}", following or "")
    return body.replace("{" + hole + "}", item)


def _operand(text: str) -> str:
    """``text`` parenthesised when it binds looser than ``&`` (so the join keeps its meaning)."""
    from hltl.grammar.parser import parse_formula

    loose = isinstance(parse_formula(text), (f.Or, f.Implies, f.Equiv))
    return f"({text})" if loose else text


def instantiate(chosen: Pattern, values: Mapping[str, str | tuple[str, ...]]) -> f.Formula:
    """The pattern's formula with ``values`` in its holes (a tuple of names for a list hole)."""
    from hltl.grammar.parser import parse_formula

    return parse_formula(template_text(chosen.template, values))


# --- recognising -----------------------------------------------------------------------

@dataclass(frozen=True)
class Match:
    """A formula that is ``pattern`` filled with ``values``."""

    pattern: Pattern
    values: tuple[tuple[str, str | tuple[str, ...]], ...]

    def value(self, hole: str):
        return dict(self.values)[hole]


@lru_cache(maxsize=512)
def _shape(name: str, items: int) -> f.Formula:
    """The pattern's formula over placeholder names, with ``items`` items in each list hole."""
    chosen = pattern(name)
    values = {h.name: tuple(_PLACEHOLDER.format(h.name, i) for i in range(items)) if h.is_list
              else _PLACEHOLDER.format(h.name, "") for h in chosen.holes}
    return instantiate(chosen, values)


def _sizes(chosen: Pattern, formula: f.Formula) -> range:
    lists = [h for h in chosen.holes if h.is_list]
    if not lists:
        return range(1, 2)
    from hltl.grammar.printer import length

    leaves = length(formula) + 1  # at least as many as the names written in the formula
    return range(max(h.least for h in lists), min(leaves, MAX_ITEMS) + 1)


def _unify(shape: f.Formula, formula: f.Formula, bound: dict[str, str]) -> bool:
    if isinstance(shape, f.Atom) and shape.name.startswith("__hole_"):
        if not isinstance(formula, f.Atom):
            return False
        return bound.setdefault(shape.name, formula.name) == formula.name
    if type(shape) is not type(formula) or len(shape.children) != len(formula.children):
        return False
    if isinstance(shape, f.Atom):
        return shape is formula
    return all(_unify(a, b, bound) for a, b in zip(shape.children, formula.children))


def _values(chosen: Pattern, items: int, bound: dict[str, str]) -> dict:
    return {h.name: tuple(bound[_PLACEHOLDER.format(h.name, i)] for i in range(items)) if h.is_list
            else bound[_PLACEHOLDER.format(h.name, "")] for h in chosen.holes}


def recognise(formula: f.Formula, fits=None) -> Match | None:
    """The first pattern (in library order) whose template, filled with names, is ``formula``.

    ``fits(hole, name)`` may refuse a name for a hole (a spec name in a region hole);
    the match is confirmed by filling the template again, so it never reads a formula
    the pattern does not produce.
    """
    for chosen in patterns().values():
        if not chosen.recognise:
            continue
        for items in _sizes(chosen, formula):
            shape = _shape(chosen.name, items)
            bound: dict[str, str] = {}
            if not _unify(shape, formula, bound):
                continue
            values = _values(chosen, items, bound)
            if fits is not None and not all(fits(h, n) for h in chosen.holes
                                            for n in (values[h.name] if h.is_list else (values[h.name],))):
                continue
            if instantiate(chosen, values) is formula:
                return Match(chosen, tuple(values.items()))
    return None


def _a(noun: str) -> str:
    """``a region``, ``an action``."""
    return f"{'an' if noun[:1] in 'aeiou' else 'a'} {noun}"

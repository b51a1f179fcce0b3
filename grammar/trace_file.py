"""Reading traces for evaluation from YAML (or JSON, which YAML reads too).

Two shapes are accepted:

* a **trace** — one robot's observations, a list of label lists, either bare
  (``[[], [s_a], [t_a]]``) or under ``trace:``.  Every leaf sees the whole
  trace, as in the paper's figure of output words;
* a **state-specification sequence** — under ``steps:``, one list per instant
  with one entry per robot: ``{labels: [...], leaf: NAME or null}`` (``spec``
  is accepted for ``leaf``, so ``hltl plan --json`` output can be evaluated).
"""

from __future__ import annotations

from dataclasses import dataclass

from hltl.grammar.check import did_you_mean
from hltl.grammar.errors import Diagnostic, HltlError
from hltl.grammar.semantics import StateSpec

__all__ = ["TraceInput", "read_trace"]


@dataclass(frozen=True)
class TraceInput:
    """A state-specification sequence; ``single`` when it came from a plain trace."""

    sequence: tuple[tuple[StateSpec, ...], ...]
    single: bool

    def observations(self) -> list[frozenset[str]]:
        """All labels seen at each instant (the 'obsv' row of the timeline)."""
        return [frozenset().union(*(pair.labels for pair in step)) for step in self.sequence]


def read_trace(text: str, filename: str, leaves: tuple[str, ...]) -> TraceInput:
    """Parse ``text``; a plain trace is given to every one of ``leaves``."""
    import yaml

    try:
        node = yaml.compose(text)
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        line, column = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        problem = getattr(error, "problem", None) or str(error)
        raise HltlError(Diagnostic(f"not valid YAML: {problem}", filename, line, column,
                                   _line(text, line))) from None
    where = _Locator(text, filename, node)
    if isinstance(data, dict):
        _known_keys(data, where, ("trace", "steps"))
        if "trace" in data and "steps" in data:
            raise where.key("trace").error("give 'trace' or 'steps', not both")
    if isinstance(data, dict) and "steps" in data:
        steps = _steps(data["steps"], where.child("steps"), leaves)
        if not steps:
            raise where.child("steps").error("the sequence is empty; LTL_f traces have at least one instant")
        return TraceInput(steps, single=False)
    letters = data.get("trace") if isinstance(data, dict) else data
    locator = where.child("trace") if isinstance(data, dict) else where
    if not isinstance(letters, list):
        raise where.error("expected a list of label lists, or a mapping with 'trace' or 'steps'")
    if not letters:
        raise locator.error("the trace is empty; LTL_f traces have at least one instant")
    steps = []
    for index, letter in enumerate(letters):
        labels = _labels(letter, locator.child(index))
        steps.append(tuple(StateSpec(labels, leaf) for leaf in leaves))
    return TraceInput(tuple(steps), single=True)


def _steps(raw, where: "_Locator", leaves: tuple[str, ...]) -> tuple[tuple[StateSpec, ...], ...]:
    if not isinstance(raw, list):
        raise where.error("'steps' must be a list (one entry per instant)")
    steps = []
    width = None
    for t, step in enumerate(raw):
        here = where.child(t)
        if not isinstance(step, list):
            raise here.error("each step is a list with one entry per robot")
        if width is not None and len(step) != width:
            raise here.error(f"step {t} has {len(step)} robots, the first step has {width}")
        width = len(step)
        pairs = []
        for r, entry in enumerate(step):
            there = here.child(r)
            if not isinstance(entry, dict):
                raise there.error("a robot entry is a mapping {labels: [...], leaf: NAME or null}")
            _known_keys(entry, there, ("labels", "leaf", "spec"))
            leaf = entry.get("leaf", entry.get("spec"))
            if leaf is not None and leaf not in leaves:
                raise there.error(f"'{leaf}' is not a leaf specification (leaves: {', '.join(leaves)})")
            pairs.append(StateSpec(_labels(entry.get("labels", []), there.child("labels")), leaf))
        steps.append(tuple(pairs))
    return tuple(steps)


def _known_keys(mapping: dict, where: "_Locator", known: tuple[str, ...]) -> None:
    """Refuse a key none of ``known``: a misspelt ``leaf`` would run as a robot with no leaf."""
    for key in mapping:
        if key not in known:
            hint = did_you_mean(str(key), known) or f" (expected {', '.join(known)})"
            raise where.key(key).error(f"unknown key '{key}'{hint}")


def _labels(raw, where: "_Locator") -> frozenset[str]:
    if raw is None:
        return frozenset()
    if isinstance(raw, str):
        raw = [raw]
    if not isinstance(raw, list) or not all(isinstance(x, str) for x in raw):
        raise where.error("labels must be a list of proposition names")
    return frozenset(raw)


def _line(text: str, line: int) -> str:
    lines = text.splitlines()
    return lines[line - 1] if 0 < line <= len(lines) else ""


class _Locator:
    """Finds the line and column of a place in the YAML document for messages."""

    def __init__(self, text: str, filename: str, node, path: tuple = ()):
        self.text, self.filename, self.node, self.path = text, filename, node, path

    def child(self, key) -> "_Locator":
        import yaml

        found = None
        if isinstance(self.node, yaml.MappingNode):
            found = next((v for k, v in self.node.value if k.value == key), None)
        elif isinstance(self.node, yaml.SequenceNode) and isinstance(key, int) and key < len(self.node.value):
            found = self.node.value[key]
        return _Locator(self.text, self.filename, found or self.node, self.path + (key,))

    def key(self, key) -> "_Locator":
        """The place of the key itself (``child`` is its value's)."""
        import yaml

        found = None
        if isinstance(self.node, yaml.MappingNode):
            found = next((k for k, _ in self.node.value if k.value == str(key)), None)
        return _Locator(self.text, self.filename, found or self.node, self.path)

    def error(self, message: str) -> HltlError:
        mark = getattr(self.node, "start_mark", None)
        line, column = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        where = "/".join(str(p) for p in self.path)
        text = f"{message} (at {where})" if where else message
        return HltlError(Diagnostic(text, self.filename, line, column, _line(self.text, line)))

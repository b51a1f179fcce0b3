"""YAML documents that remember where each value was written, read safely.

Worlds, scenarios, studies, traces and keys files are YAML a person writes (answers
files are JSON, read here too), and their loaders report mistakes at the line and
column of the offending value.  This
module turns PyYAML's node tree into plain data plus a ``path -> node`` table,
where a path is the tuple of mapping keys and list indices leading to a value.

It also refuses what PyYAML would take silently or choke on: a key given twice
in one mapping (PyYAML keeps the last), an alias that refers to the value it is
part of (a cycle), aliases that expand past :data:`ALIAS_LIMIT` values (a
"billion laughs" file), and nesting too deep for the reader.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import yaml

from hltl.grammar.errors import Diagnostic, HltlError

__all__ = ["YamlDoc", "load_yaml", "load_json", "render_path", "ALIAS_LIMIT"]

ALIAS_LIMIT = 100_000  # values that aliases may add in all; a real file needs a few hundred

Path = tuple


def render_path(path: Path) -> str:
    """``items[4].forms.hierarchical`` for ``("items", 4, "forms", "hierarchical")``."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(document)"


@dataclass(frozen=True)
class YamlDoc:
    """Plain data of one YAML document and the node of every value in it."""

    data: object
    filename: str
    lines: tuple[str, ...]
    nodes: dict = field(default_factory=dict, compare=False, repr=False)
    keys: dict = field(default_factory=dict, compare=False, repr=False)  # path -> its key's node

    def position(self, path: Path, *, key: bool = False) -> tuple[int, int]:
        """1-based line and column of ``path`` (with ``key``: of the key that names it), or of its
        nearest written ancestor (0, 0: none)."""
        for cut in range(len(path), -1, -1):
            node = (self.keys if key else self.nodes).get(tuple(path[:cut])) or self.nodes.get(tuple(path[:cut]))
            if node is not None:
                return node.start_mark.line + 1, node.start_mark.column + 1
        return 0, 0

    def diagnostic(self, path: Path, message: str, *, key: bool = False) -> Diagnostic:
        """A diagnostic at ``path`` (or the key naming it), or at its nearest written ancestor."""
        return self._at(message, *self.position(path, key=key))

    def error(self, kind: type[HltlError], path: Path, message: str, *, key: bool = False) -> HltlError:
        return kind(self.diagnostic(path, message, key=key))

    def inner_diagnostic(self, path: Path, inner: Diagnostic) -> Diagnostic:
        """``inner`` (about the text of the scalar at ``path``) moved to its place in the file."""
        node = self.nodes.get(path)
        if not isinstance(node, yaml.ScalarNode) or inner.line <= 0:
            return self.diagnostic(path, inner.message)
        return self._at(inner.message, *_place(node, self.lines, inner.line, inner.column))

    def _at(self, message: str, line: int, column: int) -> Diagnostic:
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
        return Diagnostic(message, self.filename, line, column, source)


def load_yaml(text: str, filename: str, kind: type[HltlError]) -> YamlDoc:
    """Parse ``text``; every problem becomes a ``kind`` error at its line and column."""
    lines = tuple(text.splitlines())

    def fail(message: str, mark) -> HltlError:
        line, column = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        source = lines[line - 1] if 0 < line <= len(lines) else ""
        return kind(Diagnostic(message, filename, line, column, source))

    try:
        node = yaml.compose(text, Loader=_GuardedLoader)
        nodes: dict = {}
        keys: dict = {}
        data = _convert(node, (), nodes, keys) if node is not None else None
    except _Refused as refused:
        raise fail(refused.message, refused.mark) from None
    except yaml.MarkedYAMLError as error:
        raise fail(f"not valid YAML: {error.problem or error}", error.problem_mark or error.context_mark) from None
    except yaml.YAMLError as error:
        raise kind(Diagnostic(f"not valid YAML: {error}", filename)) from None
    except RecursionError:
        raise kind(Diagnostic("the YAML nests too deeply to read (hundreds of levels); "
                              "flatten it", filename)) from None
    return YamlDoc(data, filename, lines, nodes, keys)


def load_json(text: str, filename: str, kind: type[HltlError]) -> YamlDoc:
    """A JSON document with the positions of its values, read as JSON reads it.

    The values are Python's ``json``'s (``1e5``, ``NaN`` and ``Infinity`` are numbers,
    which YAML 1.1 would read as text); the positions are YAML's, since JSON is YAML's
    flow style, and a key given twice is refused as in YAML."""
    lines = tuple(text.splitlines())
    repeated: list[str] = []
    try:
        data = json.loads(text, object_pairs_hook=lambda pairs: _remember_repeats(pairs, repeated))
    except json.JSONDecodeError as error:
        source = lines[error.lineno - 1] if 0 < error.lineno <= len(lines) else ""
        raise kind(Diagnostic(f"not valid JSON: {error.msg}", filename, error.lineno, error.colno,
                              source)) from None
    except RecursionError:
        raise kind(Diagnostic("the JSON nests too deeply to read (hundreds of levels)", filename)) from None
    try:  # a tab in JSON can only be whitespace between tokens, where YAML wants a space
        located = load_yaml(text.replace("\t", " "), filename, kind)
    except HltlError as refused:
        if repeated and "given twice" in refused.diagnostics[0].message:
            raise  # at its place
        # JSON PyYAML cannot read (a key over 1,024 characters): no positions
        if repeated:
            raise kind(Diagnostic(f"'{repeated[0]}' is given twice in one mapping; keep one", filename)) from None
        return YamlDoc(data, filename, lines)
    return YamlDoc(data, filename, lines, located.nodes, located.keys)


def _remember_repeats(pairs: list[tuple[str, object]], repeated: list[str]) -> dict:
    seen: set[str] = set()
    for key, _ in pairs:
        if key in seen:
            repeated.append(key)
        seen.add(key)
    return dict(pairs)


class _Refused(Exception):
    def __init__(self, message: str, mark):
        self.message, self.mark = message, mark


class _GuardedLoader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing cyclic aliases and counting what aliases expand to."""

    def __init__(self, stream):
        super().__init__(stream)
        self._expanded = 0
        self._sizes: dict[int, int] = {}

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            target = self.anchors.get(event.anchor)
            if target is not None and target.end_mark is None:  # still being read: the alias is inside it
                raise _Refused(f"the alias *{event.anchor} refers to a value it is part of "
                               "(a cycle); write the value out", event.start_mark)
            if target is not None:
                self._expanded += _size(target, self._sizes)
                if self._expanded > ALIAS_LIMIT:
                    raise _Refused(f"aliases in this file expand to more than {ALIAS_LIMIT:,} values "
                                   f"(here at *{event.anchor}); write the values out", event.start_mark)
        return super().compose_node(parent, index)


def _size(node: yaml.Node, sizes: dict[int, int]) -> int:
    """How many values ``node`` stands for when written out (aliases inside counted in full)."""
    found = sizes.get(id(node))
    if found is None:
        if isinstance(node, yaml.MappingNode):
            found = 1 + sum(_size(k, sizes) + _size(v, sizes) for k, v in node.value)
        elif isinstance(node, yaml.SequenceNode):
            found = 1 + sum(_size(item, sizes) for item in node.value)
        else:
            found = 1
        sizes[id(node)] = found
    return found


def _convert(node: yaml.Node, path: Path, nodes: dict, keys: dict):
    nodes[path] = node
    if isinstance(node, yaml.MappingNode):
        out, first_line = {}, {}
        for key_node, value_node in node.value:
            key = _scalar(key_node) if isinstance(key_node, yaml.ScalarNode) else str(key_node.value)
            if key in out:
                raise _Refused(f"'{key}' is given twice in one mapping (first on line {first_line[key]}); "
                               "keep one", key_node.start_mark)
            first_line[key] = key_node.start_mark.line + 1
            keys[path + (key,)] = key_node
            out[key] = _convert(value_node, path + (key,), nodes, keys)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(item, path + (i,), nodes, keys) for i, item in enumerate(node.value)]
    return _scalar(node)


_CONSTRUCTOR = yaml.SafeLoader("")


def _scalar(node: yaml.ScalarNode):
    """The value PyYAML's safe loader would give this scalar (int, str, bool, ...)."""
    return _CONSTRUCTOR.construct_object(node, deep=True)


def _place(node: yaml.ScalarNode, lines: tuple[str, ...], line: int, column: int) -> tuple[int, int]:
    """File line and column (both 1-based) of ``line:column`` inside a scalar's value."""
    start, end = node.start_mark, node.end_mark
    if node.style == "|":  # literal: one value line per file line
        body = [text for text in lines[start.line + 1:] if text.strip()]
        indent = len(body[0]) - len(body[0].lstrip(" ")) if body else 0
        return start.line + line + 1, indent + column
    # folded ('>', plain or quoted over several lines): file lines joined by spaces
    if node.style == ">":
        rows = range(start.line + 1, end.line + (1 if end.column else 0))
        segments = [(r, _indent(lines[r])) for r in rows if r < len(lines) and lines[r].strip()]
    else:
        first = start.column + (1 if node.style in ("'", '"') else 0)
        segments = [(start.line, first)] + [(r, _indent(lines[r]))
                                            for r in range(start.line + 1, min(end.line + 1, len(lines)))]
    offset = column - 1
    for row, first in segments:
        width = len(lines[row].rstrip()) - first
        if offset <= width or row == segments[-1][0]:
            return row + 1, first + offset + 1
        offset -= width + 1
    return start.line + 1, start.column + 1


def _indent(text: str) -> int:
    return len(text) - len(text.lstrip(" "))

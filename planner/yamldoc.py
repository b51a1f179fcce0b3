"""YAML documents that remember where each value was written.

The world and scenario loaders report errors at the line and column of the
offending value; PyYAML's composed node tree has those marks, so this module
turns the node tree into plain Python data plus a ``path -> (line, column)``
table.  A path is the tuple of mapping keys and list indices leading to a value.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import yaml

from grammar.errors import Diagnostic, HltlError

__all__ = ["YamlDoc", "load_yaml"]

Path = tuple


@dataclass(frozen=True)
class YamlDoc:
    """Plain data of one YAML document and the position of every value in it."""

    data: object
    filename: str
    lines: tuple[str, ...]
    marks: dict = field(default_factory=dict, compare=False)

    def diagnostic(self, path: Path, message: str) -> Diagnostic:
        """A diagnostic at ``path``, or at its nearest written ancestor."""
        for cut in range(len(path), -1, -1):
            mark = self.marks.get(tuple(path[:cut]))
            if mark is not None:
                line, column = mark
                source = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
                return Diagnostic(message, self.filename, line, column, source)
        return Diagnostic(message, self.filename)

    def error(self, kind: type[HltlError], path: Path, message: str) -> HltlError:
        return kind(self.diagnostic(path, message))


def load_yaml(text: str, filename: str, kind: type[HltlError]) -> YamlDoc:
    """Parse ``text``; syntax errors become ``kind`` errors at PyYAML's mark."""
    lines = tuple(text.splitlines())
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line, column = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        source = lines[line - 1] if 0 < line <= len(lines) else ""
        message = f"not valid YAML: {error.problem or error}"
        raise kind(Diagnostic(message, filename, line, column, source)) from None
    except yaml.YAMLError as error:
        raise kind(Diagnostic(f"not valid YAML: {error}", filename)) from None
    marks: dict = {}
    try:
        data = _convert(node, (), marks) if node is not None else None
    except _DuplicateKey as twice:
        line, column = twice.at
        source = lines[line - 1] if 0 < line <= len(lines) else ""
        message = f"'{twice.key}' is given twice in one mapping (first on line {twice.first}); keep one"
        raise kind(Diagnostic(message, filename, line, column, source)) from None
    return YamlDoc(data, filename, lines, marks)


class _DuplicateKey(Exception):
    """A mapping names one key twice: PyYAML would silently keep the last value."""

    def __init__(self, key, at: tuple[int, int], first: int):
        self.key, self.at, self.first = key, at, first


def _convert(node: yaml.Node, path: Path, marks: dict):
    marks[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
    if isinstance(node, yaml.MappingNode):
        out, first_line = {}, {}
        for key_node, value_node in node.value:
            key = _scalar(key_node) if isinstance(key_node, yaml.ScalarNode) else str(key_node.value)
            at = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
            if key in out:
                raise _DuplicateKey(key, at, first_line[key])
            first_line[key] = at[0]
            out[key] = _convert(value_node, path + (key,), marks)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(item, path + (i,), marks) for i, item in enumerate(node.value)]
    return _scalar(node)


_LOADER = yaml.SafeLoader("")


def _scalar(node: yaml.ScalarNode):
    """The value PyYAML's safe loader would give this scalar (int, str, bool, ...)."""
    return _LOADER.construct_object(node, deep=True)

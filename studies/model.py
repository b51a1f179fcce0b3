"""Study definitions: the YAML schema, its validation, and the frozen objects it yields.

A study file has six top-level keys (``docs/studies.md`` has the full format)::

    study:        {id, title, version, time_limit}
    propositions: [s_cc, t_cc, ...]
    pages:        [{id, kind: consent|instructions, title, text, examples}]
    items:        [{id, kind: preference|choice|trace|attention, ...}]
    groups:       [{id, items, shuffle, no_adjacent_same_task, counterbalance_forms}]
    flow:         [page or group ids, in the order a participant meets them]

Every problem is reported at once as a :class:`StudyError` whose diagnostics
name the file, the path in the document (``items[4].forms.hierarchical``) and,
from the YAML node marks, the line and column.  Formulas are checked with the
language core: a standard form with ``grammar.parser.parse_formula``, a
hierarchical form (an ``.hltl`` block) with ``grammar.load_spec``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from importlib import resources

import yaml

from grammar.errors import Diagnostic, HltlError

__all__ = [
    "StudyError", "Study", "Page", "Example", "Item", "Group", "load_study", "bundled_study",
    "bundled_path", "KINDS", "FORMS", "PAGE_KINDS", "TRACE_OPTIONS",
]

KINDS = ("preference", "choice", "trace", "attention")
FORMS = ("standard", "hierarchical")
PAGE_KINDS = ("consent", "instructions")
TRACE_OPTIONS = ("satisfies the formula", "does not satisfy the formula")
BUNDLED = "paper.yaml"
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present


class StudyError(HltlError):
    """A study file (or answers, or database) a user got wrong; each diagnostic names its place."""


@dataclass(frozen=True)
class Example:
    formula: str
    explanation: str


@dataclass(frozen=True)
class Page:
    id: str
    kind: str
    title: str
    text: str
    examples: tuple[Example, ...] = ()


@dataclass(frozen=True)
class Item:
    """One question a participant answers.

    ``forms`` (preference only) holds both formula texts, standard first;
    ``form``/``formula`` the one formula a choice or trace item shows.
    """

    id: str
    kind: str
    task: str | None
    prompt: str
    options: tuple[str, ...]
    correct: int | None = None
    form: str | None = None
    formula: str | None = None
    forms: tuple[tuple[str, str], ...] = ()
    trace: tuple[frozenset[str], ...] = ()
    time_limit: float | None = None

    def formula_of(self, form: str) -> str:
        return dict(self.forms)[form] if self.forms else self.formula

    def as_dict(self) -> dict:
        """The row ``hltl study items --json`` prints."""
        return {"id": self.id, "kind": self.kind, "task": self.task, "form": self.form,
                "options": list(self.options), "correct": self.correct}


@dataclass(frozen=True)
class Group:
    id: str
    items: tuple[str, ...]
    shuffle: bool = False
    no_adjacent_same_task: bool = False
    counterbalance_forms: bool = False


@dataclass(frozen=True)
class Study:
    id: str
    title: str
    version: str
    propositions: tuple[str, ...]
    pages: tuple[Page, ...]
    items: tuple[Item, ...]
    groups: tuple[Group, ...]
    flow: tuple[str, ...]
    source: str = field(default="", repr=False, compare=False)
    filename: str = "<study>"

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.source.encode("utf-8")).hexdigest()

    def item(self, item_id: str) -> Item:
        return self._index()[item_id]

    def page(self, page_id: str) -> Page:
        return self._index()[page_id]

    def group(self, group_id: str) -> Group:
        return self._index()[group_id]

    def _index(self) -> dict:
        index = self.__dict__.get("_index_cache")
        if index is None:
            index = {x.id: x for x in (*self.pages, *self.items, *self.groups)}
            object.__setattr__(self, "_index_cache", index)
        return index


def bundled_path() -> str:
    """Path of the bundled study (a replication of the paper's user study)."""
    return str(resources.files("studies").joinpath("data", BUNDLED))


def bundled_study() -> Study:
    text = resources.files("studies").joinpath("data", BUNDLED).read_text(encoding="utf-8")
    return load_study(text, filename=f"studies/data/{BUNDLED}")


def load_study(text: str, *, filename: str = "<study>") -> Study:
    """Parse and validate a study definition; raise :class:`StudyError` with every problem."""
    doc = _Document(text, filename)
    study = doc.build()
    if doc.diagnostics:
        raise StudyError(doc.diagnostics)
    return study


# --- the document and its checks --------------------------------------------------------

DocPath = tuple  # a place in the document: ("items", 3, "forms", "standard")


def render_path(path: DocPath) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(document)"


class _Document:
    """The YAML text, its node marks by path, and the diagnostics found so far."""

    def __init__(self, text: str, filename: str):
        self.text, self.filename = text, filename
        self.lines = text.splitlines()
        self.nodes: dict[DocPath, yaml.Node] = {}
        self.diagnostics: list[Diagnostic] = []

    # reporting
    def error(self, path: DocPath, message: str) -> None:
        line, column = self._position(path)
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
        self.diagnostics.append(
            Diagnostic(f"{render_path(path)}: {message}", self.filename, line, column, source))

    def _position(self, path: DocPath) -> tuple[int, int]:
        while path and path not in self.nodes:
            path = path[:-1]
        node = self.nodes.get(path)
        if node is None:
            return 0, 0
        return node.start_mark.line + 1, node.start_mark.column + 1

    def formula_error(self, path: DocPath, diagnostic: Diagnostic) -> None:
        """A diagnostic from the language core, moved from the formula text into the file."""
        node = self.nodes.get(path)
        if node is None or diagnostic.line <= 0:
            self.error(path, diagnostic.message)
            return
        row, column = self._place(node, diagnostic.line, diagnostic.column)
        source = self.lines[row] if 0 <= row < len(self.lines) else ""
        self.diagnostics.append(Diagnostic(
            f"{render_path(path)}: {diagnostic.message}", self.filename, row + 1, column, source))

    def _place(self, node: yaml.ScalarNode, line: int, column: int) -> tuple[int, int]:
        """File row (0-based) and column (1-based) of ``line:column`` in a scalar's value."""
        start, end = node.start_mark, node.end_mark
        if node.style == "|":  # literal: one value line per file line
            body = [l for l in self.lines[start.line + 1:] if l.strip()]
            indent = len(body[0]) - len(body[0].lstrip(" ")) if body else 0
            return start.line + line, indent + column
        # folded ('>', plain or quoted over several lines): file lines joined by spaces
        if node.style == ">":
            rows = range(start.line + 1, end.line + (1 if end.column else 0))
            segments = [(r, len(self.lines[r]) - len(self.lines[r].lstrip(" ")))
                        for r in rows if r < len(self.lines) and self.lines[r].strip()]
        else:
            first = start.column + (1 if node.style in ("'", '"') else 0)
            segments = [(start.line, first)] + [
                (r, len(self.lines[r]) - len(self.lines[r].lstrip(" ")))
                for r in range(start.line + 1, min(end.line + 1, len(self.lines)))]
        offset = column - 1
        for row, first in segments:
            width = len(self.lines[row].rstrip()) - first
            if offset <= width or row == segments[-1][0]:
                return row, first + offset + 1
            offset -= width + 1
        return start.line, start.column + 1

    # reading
    def build(self) -> Study | None:
        loader = _LOADER(self.text)
        try:  # one parse: the node tree (for positions), then the data built from it
            root = loader.get_single_node()
            data = loader.construct_document(root) if root is not None else None
        except yaml.YAMLError as error:
            mark = getattr(error, "problem_mark", None)
            problem = getattr(error, "problem", None) or str(error)
            line, column = (mark.line + 1, mark.column + 1) if mark else (0, 0)
            source = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
            self.diagnostics.append(
                Diagnostic(f"not valid YAML: {problem}", self.filename, line, column, source))
            return None
        finally:
            loader.dispose()
        if root is not None:
            self._record(root, ())
        from studies.schema import build_study

        return build_study(self, data)

    def _record(self, node: yaml.Node, path: DocPath) -> None:
        self.nodes[path] = node
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if isinstance(key, yaml.ScalarNode):
                    self._record(value, path + (key.value,))
        elif isinstance(node, yaml.SequenceNode):
            for index, value in enumerate(node.value):
                self._record(value, path + (index,))

"""Errors the author of a spec can cause, with file, line, column and a caret.

Faces (CLI, app) print ``Diagnostic.render()``; nothing here prints.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Edit", "Fix", "Diagnostic", "HltlError", "SpecError", "FormulaSyntaxError"]


@dataclass(frozen=True)
class Edit:
    """Replace the text from (line, column) up to, not including, (end_line, end_column) by ``text``.

    Lines and columns are 1-based, columns count characters; an empty range inserts.
    """

    line: int
    column: int
    end_line: int
    end_column: int
    text: str

    def as_dict(self) -> dict:
        return {"line": self.line, "column": self.column, "end_line": self.end_line,
                "end_column": self.end_column, "text": self.text}


@dataclass(frozen=True)
class Fix:
    """A repair a person may apply to a problem: a title and the edits (which never overlap)."""

    title: str
    edits: tuple[Edit, ...]

    def as_dict(self) -> dict:
        return {"title": self.title, "edits": [e.as_dict() for e in self.edits]}


@dataclass(frozen=True)
class Diagnostic:
    """One problem in a source text; ``line`` and ``column`` are 1-based (0: unknown).

    ``code`` names the kind of problem (``unknown-proposition``, ``second-root``...;
    empty for the rest) and ``fixes`` are the repairs that problem has, best first.
    """

    message: str
    file: str = "<string>"
    line: int = 0
    column: int = 0
    source_line: str = ""
    severity: str = "error"
    code: str = ""
    fixes: tuple[Fix, ...] = ()
    spec: str | None = None  # warnings: the specification concerned
    kind: str | None = None  # warnings: what was found ("unsatisfiable", "redundant-conjunct", ...)

    def location(self) -> str:
        if self.line <= 0:
            return self.file
        return f"{self.file}:{self.line}:{self.column}"

    def render(self) -> str:
        """``file:line:col: error: message`` plus the line and a caret under the column; a
        warning names its kind at the end, as compilers do (``... [redundant-conjunct]``)."""
        text = f"{self.location()}: {self.severity}: {self.message}"
        if self.kind is not None:
            text += f" [{self.kind}]"
        if self.source_line and self.line > 0:
            shown, at = _excerpt(self.source_line.rstrip(), max(self.column - 1, 0))
            text += f"\n    {shown}\n    {' ' * at}^"
        return text

    def as_dict(self) -> dict:
        """``line``, ``column``, ``message`` and ``fixes``; a warning adds ``spec`` and ``kind``."""
        found = {"line": self.line, "column": self.column, "message": self.message,
                 "fixes": [fix.as_dict() for fix in self.fixes]}
        if self.kind is not None:
            found.update(spec=self.spec, kind=self.kind)
        return found


EXCERPT = 100  # characters of a long source line shown around the column (a JSON file is one line)


def _excerpt(line: str, at: int) -> tuple[str, int]:
    """``line``, or the window of it around index ``at`` with '...' where it is cut; and where
    ``at`` falls in what is shown."""
    if len(line) <= EXCERPT:
        return line, at
    start = min(max(at - EXCERPT // 2, 0), len(line) - EXCERPT)
    shown = line[start:start + EXCERPT]
    before = "..." if start > 0 else ""
    after = "..." if start + EXCERPT < len(line) else ""
    return before + shown + after, at - start + len(before)


class HltlError(Exception):
    """Base of every error a user's input can cause; carries diagnostics."""

    def __init__(self, diagnostics: "list[Diagnostic] | tuple[Diagnostic, ...] | Diagnostic"):
        if isinstance(diagnostics, Diagnostic):
            diagnostics = (diagnostics,)
        self.diagnostics: tuple[Diagnostic, ...] = tuple(diagnostics)
        super().__init__(self.render())

    def render(self) -> str:
        return "\n".join(d.render() for d in self.diagnostics)


class FormulaSyntaxError(HltlError):
    """A formula or statement that does not follow the grammar."""


class SpecError(HltlError):
    """A spec file with syntax errors or broken hierarchy rules."""

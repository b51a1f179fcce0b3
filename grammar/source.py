"""Cutting a spec file into statements (one definition each).

A statement starts on a line that begins a definition (``[Lk:] NAME =`` or
``NAME :=``) and takes the following lines up to the next such line, so a
formula may continue while a parenthesis is open (or after a trailing
operator).  Cutting first, parsing second lets
the checker report every broken statement in a file, not just the first.

A line whose code starts with ``@`` is a *directive* (``@world office``), not a
formula: it belongs to no statement, so files without directives are cut, and
the lark grammar parses them, exactly as before.  :func:`directives` reads them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["Chunk", "Directive", "split_statements", "strip_comment", "directives", "is_directive",
           "DIRECTIVE_NAMES"]

_DEFINITION_START = re.compile(r"^\s*(L[0-9]+\s*:)?\s*[A-Za-z_][A-Za-z0-9_]*\s*:?=")
_DIRECTIVE = re.compile(r"^(\s*)@([A-Za-z_][A-Za-z0-9_]*)?[ \t]*(.*?)\s*$")

DIRECTIVE_NAMES = ("world",)  # the directives a spec file may give


@dataclass(frozen=True)
class Directive:
    """``@name value`` on line ``line``; columns are 1-based (``value_column`` 0: no value)."""

    name: str
    value: str
    line: int
    column: int
    value_column: int = 0


@dataclass(frozen=True)
class Chunk:
    """The text of one statement and the 1-based line it starts on."""

    text: str
    first_line: int


def strip_comment(line: str) -> str:
    index = line.find("#")
    return line if index < 0 else line[:index]


def is_directive(line: str) -> bool:
    """Whether ``line`` is a directive line (its code starts with ``@``)."""
    return strip_comment(line).lstrip().startswith("@")


def directives(text: str) -> tuple[Directive, ...]:
    """Every directive line of ``text``, in order (checked by ``hltl.grammar.check``).

    >>> directives("@world office  # the paper's\\nroot = F a")
    (Directive(name='world', value='office', line=1, column=1, value_column=8),)
    """
    found = []
    for number, line in enumerate(text.splitlines(), start=1):
        code = strip_comment(line)
        if not is_directive(code):
            continue
        match = _DIRECTIVE.match(code)
        indent, name, value = match.group(1), match.group(2) or "", match.group(3)
        value_column = code.index(value, len(indent) + 1 + len(name)) + 1 if value else 0
        found.append(Directive(name, value, number, len(indent) + 1, value_column))
    return tuple(found)


def split_statements(text: str) -> list[Chunk]:
    """The statements of ``text``; blank, comment-only and directive lines belong to none."""
    chunks: list[Chunk] = []
    current: list[str] = []
    first_line = 0

    def close() -> None:
        nonlocal current
        if current:
            chunks.append(Chunk("\n".join(current), first_line))
        current = []

    for number, line in enumerate(text.splitlines(), start=1):
        code = strip_comment(line)
        if is_directive(code):
            close()
            continue
        if not code.strip():
            if current:
                current.append(line)
            continue
        if not current or _DEFINITION_START.match(code):
            close()
            first_line = number
        current.append(line)
    close()
    return [Chunk(_trim_trailing_blank(c.text), c.first_line) for c in chunks]


def _trim_trailing_blank(text: str) -> str:
    lines = text.split("\n")
    while lines and not strip_comment(lines[-1]).strip():
        lines.pop()
    return "\n".join(lines)

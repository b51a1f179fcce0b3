"""Cutting a spec file into statements (one definition each).

A statement starts on a line that begins a definition (``[Lk:] NAME =`` or
``NAME :=``) and takes the following lines up to the next such line, so a
formula may continue while a parenthesis is open (or after a trailing
operator).  Cutting first, parsing second lets
the checker report every broken statement in a file, not just the first.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["Chunk", "split_statements", "strip_comment"]

_DEFINITION_START = re.compile(r"^\s*(L[0-9]+\s*:)?\s*[A-Za-z_][A-Za-z0-9_]*\s*:?=")


@dataclass(frozen=True)
class Chunk:
    """The text of one statement and the 1-based line it starts on."""

    text: str
    first_line: int


def strip_comment(line: str) -> str:
    index = line.find("#")
    return line if index < 0 else line[:index]


def split_statements(text: str) -> list[Chunk]:
    """The statements of ``text``; blank and comment-only lines belong to none."""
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

"""Checking a YAML (or JSON) document a person wrote: one wording per problem, all problems at once.

Every file format (worlds, scenarios, studies, traces, answers files) checks the
same few things: no unknown key, no missing key, values of the right type.  A
:class:`Problems` collects what is wrong in one :class:`~hltl.grammar.yamldoc.YamlDoc`,
each at the line and column of its value, and raises them together in file order,
so one run shows every mistake.  A message starts with the path of the value it is
about (``robots.count: ...``; nothing for the document itself), and each kind of
problem is worded once, here::

    robots: unknown key 'robot' (did you mean 'robots'?); expected one of: count, seed, group, starts
    missing key 'grid' (rows of the map, top row first)
    robots.count: must be an integer, not "six"

Why a small helper over ``YamlDoc`` and not typed models (pydantic 2): the formats
check more than shapes (cells on the grid, formulas that parse, items in one group
each), so models would replace only the first lines of each reader, while pydantic's
messages ("Extra inputs are not permitted", "Input should be a valid integer", no
did-you-mean) would need rewording and its error locations mapping back to positions;
and it is a compiled dependency of about 10 MB whose import and one model took about
as long as importing the whole world reader (0.9 s against 1.1 s, measured on a busy
machine).  What the readers share is this: a wording, a did-you-mean and a collector.
"""

from __future__ import annotations

import difflib
import json
from dataclasses import replace

from hltl.grammar.errors import Diagnostic, HltlError
from hltl.grammar.yamldoc import Path, YamlDoc, render_path

__all__ = ["Problems", "unknown_key", "unknown_name", "missing_key", "wrong_type", "shown", "suggestion", "is_a"]


def suggestion(name: str, known) -> str | None:
    """The known name closest to a misspelt ``name``, or None."""
    found = difflib.get_close_matches(str(name), [str(k) for k in known], n=1)
    return found[0] if found else None


def unknown_key(key, allowed) -> str:
    """``unknown key 'robot' (did you mean 'robots'?); expected one of: ...``"""
    hint = suggestion(key, allowed)
    return (f"unknown key '{key}'" + (f" (did you mean '{hint}'?)" if hint else "")
            + f"; expected one of: {', '.join(allowed)}")


def unknown_name(what: str, name, known) -> str:
    """``unknown region 'b' (did you mean 'a'?)``: a name that refers to nothing in the file."""
    hint = suggestion(name, known)
    return f"unknown {what} '{name}'" + (f" (did you mean '{hint}'?)" if hint else "")


def missing_key(key, what: str = "") -> str:
    """``missing key 'grid'``, with what the key holds when that helps."""
    return f"missing key '{key}'" + (f" ({what})" if what else "")


def wrong_type(what: str, value) -> str:
    """``must be an integer, not "six"``"""
    return f"must be {what}, not {shown(value)}"


def shown(value) -> str:
    """A value as JSON spells it (``"six"``, ``null``, ``[1, 2]``), cut short to keep a message one line."""
    text = json.dumps(value, ensure_ascii=False, default=str)
    return text if len(text) <= 40 else text[:37] + "..."


def is_a(value, kind) -> bool:
    """``isinstance``, except that true and false are not numbers (YAML reads ``yes`` as true)."""
    if isinstance(value, bool):
        return kind is bool or bool in (kind if isinstance(kind, tuple) else (kind,))
    return isinstance(value, kind)


class Problems:
    """Every problem found in one document so far; :meth:`raise_any` raises them as one ``kind`` error."""

    def __init__(self, doc: YamlDoc, kind: type[HltlError]):
        self.doc, self.kind = doc, kind
        self.diagnostics: list[Diagnostic] = []

    def __bool__(self) -> bool:
        return bool(self.diagnostics)

    def add(self, path: Path, message: str, *, key: bool = False) -> None:
        """``message`` about the value at ``path``; with ``key``, about the key naming it, at the
        key and led by the path of the mapping that holds it."""
        self.diagnostics.append(self.doc.diagnostic(path, _about(path[:-1] if key else path, message),
                                                    key=key))

    def add_inner(self, path: Path, inner: Diagnostic) -> None:
        """A diagnostic about the text of the scalar at ``path`` (a formula), moved into the file."""
        moved = self.doc.inner_diagnostic(path, inner)
        self.diagnostics.append(replace(moved, message=_about(path, inner.message)))

    def keys(self, mapping: dict, path: Path, allowed, *, required=(), holds: dict | None = None) -> None:
        """Report each key of ``mapping`` not ``allowed`` (at the key) and each ``required`` one
        missing (at the mapping; ``holds`` says what a key holds)."""
        for key in mapping:
            if key not in allowed:
                self.add(path + (key,), unknown_key(key, allowed), key=True)
        for key in required:
            if key not in mapping:
                self.add(path, missing_key(key, (holds or {}).get(key, "")))

    def expect(self, path: Path, value, kind, what: str) -> bool:
        """Whether ``value`` (at ``path``) is a ``kind``; if not, say it must be ``what``."""
        if is_a(value, kind):
            return True
        self.add(path, ("" if path else "the file ") + wrong_type(what, value))
        return False

    def mapping(self, path: Path, value, allowed, *, required=(), what: str = "a mapping",
                holds: dict | None = None) -> dict | None:
        """``value`` when it is a mapping (its keys checked), else None after saying so."""
        if not self.expect(path, value, dict, what):
            return None
        self.keys(value, path, allowed, required=required, holds=holds)
        return value

    def raise_any(self) -> None:
        """Raise every problem, in file order (those with no line first), if there is one."""
        if self.diagnostics:
            raise self.kind(sorted(self.diagnostics, key=lambda d: (d.line, d.column)))


def _about(path: Path, message: str) -> str:
    """``message`` led by the path of the value it is about (none for the document)."""
    return f"{render_path(path)}: {message}" if path else message

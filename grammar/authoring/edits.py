"""Edits an editor makes for its author: a formula inserted at the cursor, a new task wired in.

Pure functions of the text (and its spec); they return what to insert or a
:class:`hltl.grammar.errors.Fix`, so the editor applies them as one undoable change
and the tests check them without an app.

>>> definition_at("root = F a\\na = F (x &\\n  y)\\n", 2)
'a'
"""

from __future__ import annotations

import re

from hltl.grammar import formula as f
from hltl.grammar.authoring.fixes import code_end, fresh_name, new_root_over
from hltl.grammar.errors import Edit, Fix
from hltl.grammar.source import split_statements, strip_comment

__all__ = ["definition_at", "insertion", "new_task"]

_NAME = re.compile(r"^\s*(?:L[0-9]+\s*:)?\s*([A-Za-z_][A-Za-z0-9_]*)\s*:?=")


def definition_at(text: str, row: int) -> str | None:
    """The name defined by the statement that line ``row`` (0-based) belongs to, or None."""
    for chunk in split_statements(text):
        last = chunk.first_line - 1 + chunk.text.count("\n")
        if chunk.first_line - 1 <= row <= last:
            match = _NAME.match(chunk.text)
            return match.group(1) if match else None
    return None


def insertion(text: str, cursor: tuple[int, int], formula: f.Formula) -> str:
    """The text to insert at ``cursor`` for ``formula``: in parentheses after other formula text,
    so the operators around the cursor cannot split it."""
    from hltl.grammar.printer import to_ascii

    written = to_ascii(formula)
    row, column = cursor
    line = text.split("\n")[row] if row < len(text.split("\n")) else ""
    before = strip_comment(line[:column])
    after_equals = re.sub(r"^.*?:?=", "", before, count=1) if _NAME.match(before) else before
    loose = isinstance(formula, (f.Binary, f.NAry))
    return f"({written})" if loose and after_equals.strip() else written


def new_task(text: str, spec, row: int, formula: f.Formula, base: str = "task") -> tuple[Fix, str]:
    """A new leaf ``base_k = formula`` wired into the parent at line ``row`` as ``& F base_k``.

    The parent is the spec at ``row`` when it has children, else that spec's parent; when
    the whole spec is one leaf, a new root over it and the task.  Returns the fix and the name.
    """
    from hltl.grammar.printer import to_ascii

    taken = set(spec.names) | {m.name for m in spec.macros} | set(spec.atoms)
    name = fresh_name(base, taken)
    chunks = {c.first_line: c for c in split_statements(text)}
    here = definition_at(text, row) or spec.root
    parent = here if not spec.is_leaf(here) else spec.parent(here)
    last = max(chunks.values(), key=lambda c: c.first_line)
    last_line = last.first_line + last.text.count("\n")
    sibling = spec.definition(spec.children(parent)[-1] if parent else here)
    line = "\n" + " " * (sibling.column - 1) + f"{name} = {to_ascii(formula)}"
    insert = Edit(last_line, len(last.text.split("\n")[-1]) + 1, last_line, len(last.text.split("\n")[-1]) + 1, line)
    if parent is None:
        root = new_root_over((spec.root, name), min(chunks), _labels(text, spec), taken | {name})
        return Fix(f"Add the task '{name}' under a new root", root.edits + (insert,)), name
    wire_line, wire_column = code_end(chunks[spec.definition(parent).line])
    wire = Edit(wire_line, wire_column, wire_line, wire_column, f" & F {name}")
    edits = (Edit(wire.line, wire.column, wire.line, wire.column, wire.text + line),) \
        if (wire.line, wire.column) == (insert.line, insert.column) else (wire, insert)
    return Fix(f"Add the task '{name}' to '{parent}'", edits), name


def _labels(text: str, spec) -> tuple[tuple[int, int, int], ...]:
    """(line, column, k) of every ``Lk:`` label, as ``new_root_over`` wants them."""
    lines = text.split("\n")
    return tuple((d.line, lines[d.line - 1].index(f"L{d.level_label}") + 1, d.level_label)
                 for d in spec.definitions if d.level_label is not None)

"""Reading a spec file and checking the paper's rules of H-LTL_f.

Every statement is parsed on its own, so one broken line does not hide the
others; the structural checks then run on the statements that parsed.  All
problems found are returned together, each with file, line and column.

The rules (Def. of H-LTL_f, plus what a file format needs):

1. exactly one root (a specification used by no other);
2. a specification uses only atomic propositions (a leaf) or only composite
   ones (a non-leaf);
3. every non-root specification appears in exactly one parent, once;
4. no cycles; each name defined once; macros defined before use; an ``Lk:``
   label, when given, equals the depth;
5. with a vocabulary (a world's propositions), no unknown atomic proposition.
"""

from __future__ import annotations

import difflib
from collections.abc import Collection
from dataclasses import dataclass

from grammar import formula as f
from grammar.errors import Diagnostic, FormulaSyntaxError, SpecError
from grammar.parser import Occurrence, Statement, parse_statement
from grammar.source import split_statements
from grammar.spec import Definition, Spec

__all__ = ["Analysis", "analyse", "load_spec", "load_spec_file", "did_you_mean"]


def did_you_mean(name: str, known) -> str:
    """``"; did you mean 'x'?"`` for the closest known name, or nothing."""
    hint = difflib.get_close_matches(name, sorted(known), n=1)
    return f"; did you mean '{hint[0]}'?" if hint else ""


@dataclass(frozen=True)
class Analysis:
    """What reading a spec text found: the spec (when valid) and every diagnostic."""

    spec: Spec | None
    diagnostics: tuple[Diagnostic, ...]

    @property
    def ok(self) -> bool:
        return self.spec is not None and not self.diagnostics


def load_spec(text: str, filename: str = "<string>", vocabulary: Collection[str] | None = None) -> Spec:
    """The checked spec of ``text``; raises :class:`SpecError` listing every problem.

    >>> spec = load_spec("root = F a & F b\\na = F x\\nb = G y")
    >>> spec.root, spec.leaves
    ('root', ('a', 'b'))
    """
    analysis = analyse(text, filename, vocabulary)
    if not analysis.ok:
        raise SpecError(analysis.diagnostics or (Diagnostic("no specification", filename),))
    return analysis.spec


def load_spec_file(path, vocabulary: Collection[str] | None = None) -> Spec:
    """The checked spec in the file ``path``; raises :class:`HltlError` for a file that cannot be read."""
    from grammar.textfile import read_text

    return load_spec(read_text(path), str(path), vocabulary)


def analyse(text: str, filename: str = "<string>", vocabulary: Collection[str] | None = None) -> Analysis:
    """Parse and check ``text`` without raising; the app's live checking uses this."""
    lines = text.splitlines()
    checker = _Checker(filename, lines)
    statements = checker.parse_all(text)
    definitions, macros = checker.check_names(statements)
    if not definitions and not checker.diagnostics and not checker.broken:
        checker.report("no specification is defined (write 'NAME = formula')", 1 if lines else 0, 1)
    if definitions:
        expanded = checker.check_macros(definitions, macros)
        checker.check_tree(definitions, expanded)
        if vocabulary is not None:
            checker.check_vocabulary(definitions, macros, expanded, vocabulary)
    if checker.diagnostics or checker.broken:
        return Analysis(None, tuple(sorted(checker.diagnostics, key=lambda d: (d.line, d.column))))
    spec = Spec(tuple(_definition(s) for s in definitions), tuple(_definition(m) for m in macros), filename)
    label_errors = _check_levels(spec, definitions, checker)
    return Analysis(None if label_errors else spec, tuple(checker.diagnostics))


def _definition(statement: Statement) -> Definition:
    return Definition(statement.name, statement.formula, statement.line, statement.column,
                      statement.level, statement.uses, statement.conjuncts)


class _Checker:
    """Collects diagnostics for one file while the checks run."""

    def __init__(self, filename: str, lines: list[str]):
        self.filename = filename
        self.lines = lines
        self.diagnostics: list[Diagnostic] = []
        self.broken: set[str] = set()  # names whose definition failed to parse

    def report(self, message: str, line: int, column: int) -> None:
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
        self.diagnostics.append(Diagnostic(message, self.filename, line, column, source))

    def parse_all(self, text: str) -> list[Statement]:
        statements = []
        for chunk in split_statements(text):
            try:
                statements.append(parse_statement(chunk.text, filename=self.filename,
                                                  first_line=chunk.first_line))
            except FormulaSyntaxError as error:
                self.diagnostics.extend(error.diagnostics)
                name = _defined_name(chunk.text)
                if name:
                    self.broken.add(name)
        return statements

    def check_names(self, statements: list[Statement]) -> tuple[list[Statement], list[Statement]]:
        """Rule 4: every name defined once (specs and macros share one namespace)."""
        seen: dict[str, Statement] = {}
        definitions, macros = [], []
        for st in statements:
            if st.name in seen:
                first = seen[st.name]
                self.report(f"'{st.name}' is already defined on line {first.line}", st.line, st.column)
                continue
            seen[st.name] = st
            (definitions if st.kind == "spec" else macros).append(st)
        return definitions, macros

    def check_macros(self, definitions, macros) -> dict[str, f.Formula]:
        """Rule 4: macros defined before use, no recursion; returns expanded spec formulas."""
        macro_line = {m.name: m.line for m in macros}
        bodies: dict[str, f.Formula] = {}
        for macro in macros:
            for use in macro.uses:
                if use.name == macro.name:
                    self.report(f"macro '{macro.name}' refers to itself", use.line, use.column)
                elif use.name in macro_line and use.name not in bodies:
                    self.report(f"macro '{use.name}' is used before it is defined "
                                f"(on line {macro_line[use.name]})", use.line, use.column)
            bodies[macro.name] = f.substitute(macro.formula, bodies)
        for st in definitions:
            for use in st.uses:
                if use.name in macro_line and macro_line[use.name] > st.line:
                    self.report(f"macro '{use.name}' is used before it is defined "
                                f"(on line {macro_line[use.name]})", use.line, use.column)
        return {st.name: f.substitute(st.formula, bodies) for st in definitions}

    def check_tree(self, definitions: list[Statement], expanded: dict[str, f.Formula]) -> None:
        """Rules 1-4 on the hierarchy: kinds of propositions, one parent each, no cycle, one root."""
        names = {st.name for st in definitions} | self.broken
        parent_of: dict[str, Statement] = {}
        for st in definitions:
            uses = _uses_after_expansion(st, expanded[st.name], names)
            composite = [u for u in uses if u.name in names]
            atomic = [u for u in uses if u.name not in names]
            if composite and atomic:
                self.report(
                    f"'{st.name}' mixes atomic propositions ({_list(atomic)}) with specifications "
                    f"({_list(composite)}); a specification uses only one kind", st.line, st.column)
            counted: set[str] = set()
            for use in composite:
                if use.name == st.name:
                    self.report(f"'{st.name}' uses itself", use.line, use.column)
                elif use.name in counted:
                    self.report(f"'{use.name}' appears more than once in '{st.name}'; "
                                "each specification is used once", use.line, use.column)
                elif use.name in parent_of:
                    other = parent_of[use.name]
                    self.report(f"'{use.name}' is already used by '{other.name}' (line {other.line}); "
                                "each specification has exactly one parent", use.line, use.column)
                else:
                    parent_of[use.name] = st
                counted.add(use.name)
        self._check_cycles_and_root(definitions, parent_of)

    def _check_cycles_and_root(self, definitions, parent_of) -> None:
        reported: set[str] = set()
        for st in definitions:
            path, node = [st.name], st.name
            while node in parent_of and parent_of[node].name not in path:
                node = parent_of[node].name
                path.append(node)
            if node in parent_of and parent_of[node].name == st.name and st.name not in reported:
                cycle = path + [st.name]
                reported.update(cycle)
                self.report("cycle of specifications: " + " -> ".join(reversed(cycle)),
                            st.line, st.column)
        if self.broken:
            return  # a root may be hidden in a statement that did not parse
        roots = [st for st in definitions if st.name not in parent_of]
        if not roots and not reported:
            first = definitions[0]
            self.report("there is no root: every specification is used by another", first.line, first.column)
        for extra in roots[1:]:
            self.report(f"'{extra.name}' is a second root besides '{roots[0].name}' (line {roots[0].line}); "
                        "exactly one specification may be unused by the others", extra.line, extra.column)

    def check_vocabulary(self, definitions, macros, expanded, vocabulary: Collection[str]) -> None:
        """Rule 5: atomic propositions must be known to the world."""
        known = set(vocabulary)
        names = {st.name for st in definitions} | {m.name for m in macros} | self.broken
        for st in [*macros, *definitions]:
            for use in st.uses:
                if use.name not in names and use.name not in known:
                    self.report(f"unknown proposition '{use.name}'{did_you_mean(use.name, known)}",
                                use.line, use.column)


def _check_levels(spec: Spec, definitions: list[Statement], checker: _Checker) -> bool:
    """Rule 4: an ``Lk:`` label must equal the spec's depth; True when one does not."""
    wrong = False
    for st in definitions:
        if st.level is not None and st.level != spec.level(st.name):
            checker.report(f"'{st.name}' is labelled L{st.level} but sits at level "
                           f"L{spec.level(st.name)} of the hierarchy", st.line, st.level_column)
            wrong = True
    return wrong


def _uses_after_expansion(st: Statement, expanded: f.Formula, names: set[str]) -> list[Occurrence]:
    """Occurrences of propositions, macro uses replaced by the names their bodies bring in."""
    direct = [u for u in st.uses if u.name in f.atoms(expanded)]
    via_macros = sorted(f.atoms(expanded) - {u.name for u in direct})
    return direct + [Occurrence(name, st.line, st.column) for name in via_macros]


def _list(uses: list[Occurrence]) -> str:
    unique = list(dict.fromkeys(u.name for u in uses))
    return ", ".join(unique[:4]) + (", ..." if len(unique) > 4 else "")


def _defined_name(text: str) -> str | None:
    import re

    match = re.match(r"\s*(?:L[0-9]+\s*:)?\s*([A-Za-z_][A-Za-z0-9_]*)\s*:?=", text)
    return match.group(1) if match else None

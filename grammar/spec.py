"""The hierarchical specification: named formulas in a tree (the paper's Def. of H-LTL_f).

A :class:`Spec` is only built from definitions that passed the checks in
:mod:`hltl.grammar.check`, so its queries (root, children, levels...) can assume a
well-formed tree.  Formulas are stored as written, macro references included,
so printing keeps the author's vocabulary; :meth:`Spec.formula` expands them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from hltl.grammar import formula as f
from hltl.grammar.parser import Occurrence

__all__ = ["Definition", "Spec"]


@dataclass(frozen=True)
class Definition:
    """``name = formula`` (a specification) or ``name := formula`` (a macro), as written."""

    name: str
    formula: f.Formula
    line: int = 0
    column: int = 0
    level_label: int | None = None
    uses: tuple[Occurrence, ...] = ()
    conjuncts: tuple[tuple[int, int], ...] = ()  # (line, column) of each top-level conjunct

    def conjunct_position(self, index: int) -> tuple[int, int]:
        """Where the ``index``-th of ``formula.conjuncts(self.formula)`` starts (else the name)."""
        if index < len(self.conjuncts):
            return self.conjuncts[index]
        return self.line, self.column


@dataclass(frozen=True)
class Spec:
    """Specifications (in file order), the macros they may use, and the world the file names.

    ``world`` is the value of the file's ``@world`` directive as written (a bundled
    world's name, a path, or ``none``), None without one.
    """

    definitions: tuple[Definition, ...]
    macros: tuple[Definition, ...] = ()
    filename: str = "<string>"
    world: str | None = None

    # --- lookup ---------------------------------------------------------------------

    @cached_property
    def names(self) -> tuple[str, ...]:
        return tuple(d.name for d in self.definitions)

    @cached_property
    def _by_name(self) -> dict[str, Definition]:
        return {d.name: d for d in self.definitions}

    def definition(self, name: str) -> Definition:
        return self._by_name[name]

    @cached_property
    def _macro_bodies(self) -> dict[str, f.Formula]:
        """Macro name -> body with earlier macros already expanded."""
        bodies: dict[str, f.Formula] = {}
        for macro in self.macros:
            bodies[macro.name] = f.substitute(macro.formula, bodies)
        return bodies

    def expand(self, formula: f.Formula) -> f.Formula:
        """``formula`` with every macro reference replaced by its body."""
        return f.substitute(formula, self._macro_bodies)

    def formula(self, name: str) -> f.Formula:
        """The formula of spec ``name`` with macros expanded."""
        return self._expanded[name]

    @cached_property
    def _expanded(self) -> dict[str, f.Formula]:
        return {d.name: self.expand(d.formula) for d in self.definitions}

    # --- the hierarchy tree ---------------------------------------------------------

    @cached_property
    def _children(self) -> dict[str, tuple[str, ...]]:
        names = set(self.names)
        result = {}
        for d in self.definitions:
            props = f.atoms(self.formula(d.name))
            result[d.name] = tuple(sorted((p for p in props if p in names), key=self.names.index))
        return result

    def children(self, name: str) -> tuple[str, ...]:
        """Specs used as composite propositions by ``name``, in file order."""
        return self._children[name]

    @cached_property
    def _parents(self) -> dict[str, str | None]:
        parents: dict[str, str | None] = {n: None for n in self.names}
        for parent, kids in self._children.items():
            for kid in kids:
                parents[kid] = parent
        return parents

    def parent(self, name: str) -> str | None:
        return self._parents[name]

    @cached_property
    def root(self) -> str:
        return next(n for n in self.names if self._parents[n] is None)

    def is_leaf(self, name: str) -> bool:
        return not self._children[name]

    @cached_property
    def leaves(self) -> tuple[str, ...]:
        return tuple(n for n in self.names if self.is_leaf(n))

    @cached_property
    def non_leaves(self) -> tuple[str, ...]:
        return tuple(n for n in self.names if not self.is_leaf(n))

    def path_to_root(self, name: str) -> tuple[str, ...]:
        """``name``, its parent, ..., the root."""
        path = [name]
        while (parent := self._parents[path[-1]]) is not None:
            path.append(parent)
        return tuple(path)

    def level(self, name: str) -> int:
        """Depth in the tree, the root being level 1 (the paper's L_k)."""
        return len(self.path_to_root(name))

    @cached_property
    def depth(self) -> int:
        return max(self.level(n) for n in self.names)

    def post_order(self) -> tuple[str, ...]:
        """Children before parents: the order of the paper's GenerateOutputWord."""
        order: list[str] = []

        def visit(name: str) -> None:
            for kid in self._children[name]:
                visit(kid)
            order.append(name)

        visit(self.root)
        return tuple(order)

    def atoms_of(self, name: str) -> frozenset[str]:
        """Atomic propositions of spec ``name`` (empty for a non-leaf)."""
        return frozenset() if not self.is_leaf(name) else f.atoms(self.formula(name))

    @cached_property
    def atoms(self) -> frozenset[str]:
        """Every atomic proposition the spec mentions."""
        return frozenset().union(*(self.atoms_of(n) for n in self.leaves))

    @cached_property
    def tree(self):
        """The specification hierarchy tree as a ``networkx.DiGraph`` (parent -> child)."""
        import networkx as nx

        graph = nx.DiGraph()
        for name in self.names:
            graph.add_node(name, level=self.level(name), leaf=self.is_leaf(name))
        for parent, kids in self._children.items():
            graph.add_edges_from((parent, kid) for kid in kids)
        return graph

    def used_macros(self) -> tuple[Definition, ...]:
        """Macros the specs refer to, directly or through other macros, in file order."""
        by_name = {m.name: m for m in self.macros}
        needed: set[str] = set()
        pending = [a for d in self.definitions for a in f.atoms(d.formula) if a in by_name]
        while pending:
            name = pending.pop()
            if name not in needed:
                needed.add(name)
                pending.extend(a for a in f.atoms(by_name[name].formula) if a in by_name)
        return tuple(m for m in self.macros if m.name in needed)

    def to_text(self, notation: str = "ascii") -> str:
        """The spec in the .hltl format (macros first, then specs by level)."""
        from hltl.grammar.printer import render

        lines = [f"@world {self.world}", ""] if self.world else []
        lines += [f"{m.name} := {render(m.formula, notation)}" for m in self.used_macros()]
        if self.used_macros():
            lines.append("")
        by_level = sorted(self.names, key=lambda n: (self.level(n), self.names.index(n)))
        previous = 0
        for name in by_level:
            level = self.level(name)
            label = f"L{level}:" if level != previous else " " * len(f"L{level}:")
            previous = level
            lines.append(f"{label} {name} = {render(self.definition(name).formula, notation)}")
        return "\n".join(lines) + "\n"

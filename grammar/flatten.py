"""Flattening: turning (parts of) a hierarchical spec into standard LTL_f formulas.

The paper compares hierarchical specs with the standard formulas they stand
for.  It derives those by merging: a parent ``F c1 & F c2 & ...`` over children
becomes the conjunction of the children's formulas, duplicate conjuncts
removed.  Any other parent shape (a sequence ``F (c1 & F c2)``, a disjunction)
is flattened by substituting each child's formula for its name; the result
records that this is not equivalent in general.

Flattening a node collapses its whole subtree into one leaf; flattening the
root yields the spec's standard formula.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, replace

from hltl.grammar import formula as f
from hltl.grammar.errors import Diagnostic, HltlError
from hltl.grammar.spec import Spec

__all__ = ["FlattenResult", "flatten", "merged_children"]


@dataclass(frozen=True)
class FlattenResult:
    """The spec after flattening, its root formula expanded, and how it was derived."""

    spec: Spec
    notes: tuple[str, ...]

    @property
    def formula(self) -> f.Formula:
        """The root's formula, macros expanded (the standard formula when all was flattened)."""
        return self.spec.formula(self.spec.root)

    @property
    def exact(self) -> bool:
        """True when every flattened node was a conjunction of eventualities (the paper's merge)."""
        return not any("not equivalent" in note for note in self.notes)


def merged_children(formula: f.Formula) -> tuple[str, ...] | None:
    """Children of a parent ``F c1 & ... & F ck`` (each once), else None."""
    names = []
    for conjunct in f.conjuncts(formula):
        if not (isinstance(conjunct, f.Eventually) and isinstance(conjunct.operand, f.Atom)):
            return None
        names.append(conjunct.operand.name)
    return tuple(names) if len(set(names)) == len(names) else None


def flatten(spec: Spec, nodes: Iterable[str] | None = None) -> FlattenResult:
    """Collapse the subtrees of ``nodes`` (default: the root, i.e. everything) into leaves.

    >>> from hltl.grammar import load_spec
    >>> from hltl.grammar.printer import to_ascii
    >>> spec = load_spec("r = F a & F b\\na = F x & G safe\\nb = F y & G safe")
    >>> to_ascii(flatten(spec).formula)
    'F x & F y & G safe'
    """
    targets = [spec.root] if nodes is None else list(nodes)
    unknown = [n for n in targets if n not in spec.names]
    if unknown:
        raise HltlError(Diagnostic(f"no specification named '{unknown[0]}' (known: {', '.join(spec.names)})",
                                   spec.filename))
    leaves = [n for n in targets if spec.is_leaf(n) and nodes is not None]
    if leaves:
        raise HltlError(Diagnostic(f"'{leaves[0]}' is a leaf; only non-leaf specifications can be "
                                   f"flattened (non-leaves: {', '.join(spec.non_leaves) or 'none'})",
                                   spec.filename))
    notes: list[str] = []
    written: dict[str, f.Formula] = {}

    def collapse(name: str) -> f.Formula:
        """The formula of ``name`` over atomic propositions (macro references kept)."""
        if name in written:
            return written[name]
        formula = spec.definition(name).formula
        kids = spec.children(name)
        if kids:
            flat_kids = {kid: collapse(kid) for kid in kids}
            order = merged_children(formula)
            if order is not None:
                parts = [c for kid in order for c in f.conjuncts(flat_kids[kid])]
                formula = f.conjoin(_without_repeats(parts))
                notes.append(f"{name}: merged the conjunction of its children's formulas "
                             "(duplicate conjuncts removed), as the paper derives standard formulas")
            else:
                formula = f.substitute(formula, flat_kids)
                notes.append(f"{name}: substituted its children's formulas; "
                             "not equivalent to the hierarchical spec in general")
        written[name] = formula
        return formula

    removed: set[str] = set()
    for target in targets:
        if spec.is_leaf(target) or target in removed:
            continue
        collapse(target)
        removed.update(_descendants(spec, target))
    definitions = tuple(
        replace(d, formula=written[d.name], level_label=None, conjuncts=()) if d.name in written
        else replace(d, level_label=None)
        for d in spec.definitions if d.name not in removed
    )
    return FlattenResult(Spec(definitions, spec.macros, spec.filename, spec.world), tuple(notes))


def _without_repeats(parts: list[f.Formula]) -> tuple[f.Formula, ...]:
    """``parts`` with each repeated conjunct kept at its last place (shared constraints last)."""
    return tuple(reversed(dict.fromkeys(reversed(parts))))


def _descendants(spec: Spec, name: str) -> set[str]:
    found: set[str] = set()
    pending = list(spec.children(name))
    while pending:
        kid = pending.pop()
        found.add(kid)
        pending.extend(spec.children(kid))
    return found

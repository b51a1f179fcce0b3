"""The H-LTL_f language: grammar, formulas, hierarchical specs, checks, flattening, semantics.

This package imports none of the project's other packages, and importing it imports none of
its modules: each name below is imported when first used (:mod:`hltl.grammar.lazy`).

>>> from hltl.grammar import load_spec, parse_formula
>>> spec = load_spec("root = F (a & F b)\\na = F x\\nb = F y")
>>> spec.children("root")
('a', 'b')
"""

from hltl.grammar.lazy import export_lazily

__all__ = [
    "Analysis", "analyse", "load_spec", "Diagnostic", "FormulaSyntaxError", "HltlError",
    "SpecError", "parse_formula", "length", "to_ascii", "to_latex", "to_unicode",
    "Definition", "Spec",
]
export_lazily(__name__, {
    "check": ("Analysis", "analyse", "load_spec"),
    "errors": ("Diagnostic", "FormulaSyntaxError", "HltlError", "SpecError"),
    "parser": ("parse_formula",),
    "printer": ("length", "to_ascii", "to_latex", "to_unicode"),
    "spec": ("Definition", "Spec"),
})

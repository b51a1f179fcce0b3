"""The H-LTL_f language: grammar, formulas, hierarchical specs, checks, flattening, semantics.

This package imports none of the project's other packages.

>>> from hltl.grammar import load_spec, parse_formula
>>> spec = load_spec("root = F (a & F b)\\na = F x\\nb = F y")
>>> spec.children("root")
('a', 'b')
"""

from hltl.grammar.check import Analysis, analyse, load_spec
from hltl.grammar.errors import Diagnostic, FormulaSyntaxError, HltlError, SpecError
from hltl.grammar.parser import parse_formula
from hltl.grammar.printer import length, to_ascii, to_latex, to_unicode
from hltl.grammar.spec import Definition, Spec

__all__ = [
    "Analysis", "analyse", "load_spec", "Diagnostic", "FormulaSyntaxError", "HltlError",
    "SpecError", "parse_formula", "length", "to_ascii", "to_latex", "to_unicode",
    "Definition", "Spec",
]

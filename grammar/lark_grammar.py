"""The grammar ``hltl.lark`` loaded into lark, once: the parser reads text with it and
:mod:`hltl.grammar.operators` reads the operators' spellings off its rules.

Read through package resources, so a wheel works like a checkout.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

from lark import Lark

__all__ = ["grammar_text", "lark_parser"]


def grammar_text() -> str:
    return resources.files("hltl.grammar").joinpath("hltl.lark").read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def lark_parser() -> Lark:
    """The grammar's LALR parser, built once; its lexer is what the editor colours with."""
    return Lark(
        grammar_text(),
        parser="lalr",
        start=["start", "formula_only"],
        propagate_positions=True,
        maybe_placeholders=False,
    )

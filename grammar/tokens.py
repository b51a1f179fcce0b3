"""The words of a spec line and what kind each is: what an editor colours.

Read with the grammar's own lexer (``hltl.lark`` stays the one source of syntax),
one line at a time, so a character the language does not know is marked
``invalid`` and the rest of the line is still read.  A directive line
(``@world office``) is not a formula: its ``@world`` is a ``directive`` word and
its value a ``name``.
"""

from __future__ import annotations

from functools import lru_cache

from lark.exceptions import UnexpectedCharacters

from hltl.grammar.operators import PUNCTUATION, by_spelling

__all__ = ["KINDS", "classify"]

KINDS = ("temporal", "boolean", "name", "definition", "level", "constant", "comment", "punctuation", "invalid",
         "directive")



@lru_cache(maxsize=4096)
def classify(line: str) -> tuple[tuple[int, int, str], ...]:
    """``(start, end, kind)`` per word of ``line`` (0-based character offsets), left to right.

    Cached per line: an editor colours every line again after each key, and most lines
    did not change.

    >>> [(line[s:e], k) for line in ["L2: a = F x # note"] for s, e, k in classify(line)]
    [('L2', 'level'), (':', 'punctuation'), ('a', 'definition'), ('=', 'punctuation'), \
('F', 'temporal'), ('x', 'name'), ('# note', 'comment')]
    """
    from hltl.grammar.lark_grammar import lark_parser
    from hltl.grammar.source import is_directive

    if is_directive(line):
        return _directive(line)
    words: list[tuple[int, int, str]] = []
    start = 0
    while start < len(line):
        try:
            for token in lark_parser().lex(line[start:], dont_ignore=True):
                if token.type != "WS":
                    begin = start + token.column - 1
                    words.append((begin, begin + len(token), _kind(token.type, str(token))))
            break
        except UnexpectedCharacters as error:
            bad = start + error.column - 1
            words.append((bad, bad + 1, "invalid"))
            start = bad + 1
    return tuple(_mark_definition(words, line))


def _directive(line: str) -> tuple[tuple[int, int, str], ...]:
    """``@name`` as a directive word, each word of the value as a name, then the comment."""
    import re

    comment = line.find("#")
    code = line if comment < 0 else line[:comment]
    words = [(m.start(), m.end(), "directive" if i == 0 else "name")
             for i, m in enumerate(re.finditer(r"\S+", code))]
    if comment >= 0:
        words.append((comment, len(line), "comment"))
    return tuple(words)


def _kind(token_type: str, text: str) -> str:
    if token_type == "NAME":
        return "name"
    if token_type == "LEVEL":
        return "level"
    if token_type == "COMMENT":
        return "comment"
    if text in PUNCTUATION:
        return "punctuation"
    operator = by_spelling(text)
    return operator.kind if operator else "invalid"


def _mark_definition(words, line: str):
    """The name before ``=`` or ``:=`` is the one being defined."""
    for i in range(len(words) - 1):
        s, e, kind = words[i]
        ns, ne, _ = words[i + 1]
        if kind == "name" and line[ns:ne] in ("=", ":="):
            words[i] = (s, e, "definition")
            break
    return words

"""The two places where LTL_f tools disagree, against MONA (through ltlf2dfa): next and the empty trace.

Documented in docs/automata.md ("Conventions: next and the empty trace").  Every word of up to
three letters is tried, the empty one included; our automaton must equal our semantics
everywhere, and MONA's automaton everywhere but where the documented differences say:

* the empty trace: ltlf2dfa writes ``last`` as ``WX false`` (LTLf2DFA's ``LTLfLast``), true on the
  empty trace, where our ``last`` is false, and its ``last -> a`` negates ``last`` to
  ``X[!] true | G false``, true there too (while its ``!last`` is false there); every other
  operator reads the empty trace as ours
  (atoms, ``X``, ``U``, ``F`` false; ``N``/``WX``, ``G``, ``R``, ``W`` true, LTLf2DFA#26, #45);
* next: ltlf2dfa's and our bare ``X`` are strong, Lydia's, Spot's and TLSF's bare ``X`` weak
  (``X[!]`` strong); ``WX`` and our ``N`` are weak next in every tool (LTLf2DFA#23/#24 fixed the
  weak next inside formulas; lisa#2 is the X / X[!] confusion between tools).
"""

from __future__ import annotations

import itertools
import os
import shutil

import pytest

from hltl.grammar import formula as f
from hltl.grammar import semantics
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import ltlf_to_dfa

if shutil.which("mona") is None and os.environ.get("HLTL_REQUIRE_MONA"):
    pytest.fail("HLTL_REQUIRE_MONA is set but mona is not on PATH", pytrace=False)

pytestmark = [
    pytest.mark.mona,
    pytest.mark.skipif(shutil.which("mona") is None,
                       reason="mona not on PATH (apt-get install mona); MONA differential tests skipped"),
]

# Formulas that hit the conventions: strong and weak next, nested and negated; `last` and its
# spellings; G and F at the end of the trace; the empty trace of LTLf2DFA#45/#46.
CASES = [
    "a", "!a", "X a", "N a", "X !a", "N !a", "!X a", "!N a", "X X a", "N N a", "X N a", "N X a",
    "X true", "X false", "N true", "N false", "last", "!last", "last & a", "last -> a", "F last", "G last",
    "G !last", "F (a & last)", "G (last -> a)", "!last | a", "a -> last", "last <-> a", "X last", "N last",
    "G X true", "G N false",
    "G a", "F a", "G F a", "F G a", "G (a -> X b)", "G (a -> N b)", "a U b", "a R b", "a W b",
    "G (F a & F !a)", "!(G (!a | F b))", "true", "false",
]


def _words(atoms, longest: int = 3):
    letters = [frozenset(c) for k in range(len(atoms) + 1) for c in itertools.combinations(atoms, k)]
    for length in range(longest + 1):
        yield from (list(w) for w in itertools.product(letters, repeat=length))


def _mona(formula: f.Formula):
    from tests.planner.test_automata_mona import mona_dfa

    return mona_dfa(formula)


def _as_ltlf2dfa_reads_last(formula: f.Formula) -> f.Formula:
    """``formula`` with ``last`` read as ltlf2dfa reads it: ``WX false`` (our ``N false``); on the left
    of ``->`` and in ``<->`` (``(A & B) | (!A & !B)``) ltlf2dfa pushes the negations inwards, writing
    ``!last`` as ``X[!] true | G false`` (``LTLfLast.negate``) and ``last`` as ``WX false & F true``.
    Its plain ``!last`` is ``~(WX false)``, so ltlf2dfa itself gives ``last -> a`` and ``!last | a``
    different verdicts on the empty trace (true and false)."""
    done: dict[f.Formula, f.Formula] = {}

    def negated(node: f.Formula) -> f.Formula:  # ltlf2dfa's negate(): `last` becomes X[!] true | G false
        return f.Or((f.Next(f.TrueF()), f.Always(f.FalseF()))) if isinstance(node, f.Last) else f.Not(done[node])

    def positive(node: f.Formula) -> f.Formula:  # inside <->, ltlf2dfa writes `last` as WX false & F true
        return f.And((done[node], f.Eventually(f.TrueF()))) if isinstance(node, f.Last) else done[node]

    def implies(left: f.Formula, right: f.Formula) -> f.Formula:
        return f.Or((negated(left), done[right]))

    for node in f.subformulas(formula):
        if isinstance(node, f.Last):
            done[node] = f.WeakNext(f.FalseF())
        elif isinstance(node, f.Implies):
            done[node] = implies(node.left, node.right)
        elif isinstance(node, f.Equiv):  # ltlf2dfa: (A & B) | (!A & !B), the negations pushed inwards
            done[node] = f.Or((f.And((positive(node.left), positive(node.right))),
                               f.And((negated(node.left), negated(node.right)))))
        else:
            done[node] = f.rebuild(node, tuple(done[c] for c in node.children))
    return done[formula]


@pytest.mark.parametrize("text", CASES)
def test_ours_and_mona_agree_but_on_the_documented_empty_trace(text):
    formula = parse_formula(text)
    ours, mona = ltlf_to_dfa(formula), _mona(formula)
    for word in _words(sorted(f.atoms(formula)) or ["a"]):
        assert ours.accepts(word) == semantics.holds(formula, word), (text, word)
        if word:  # every non-empty word: the same language
            assert ours.accepts(word) == mona.accepts(word), (text, word)
    # the empty trace: MONA's verdict is ours with `last` read as `N false` (and only `last` differs)
    assert mona.accepts([]) == semantics.holds(_as_ltlf2dfa_reads_last(formula), [])
    if not any(isinstance(g, f.Last) for g in f.subformulas(formula)):
        assert mona.accepts([]) == ours.accepts([]), text


def test_last_is_the_one_empty_trace_difference():
    """Ours: `last` false and `N false` true on the empty trace (they agree on every other word);
    MONA (ltlf2dfa) accepts the empty trace for both."""
    last, weak = parse_formula("last"), parse_formula("N false")
    assert not ltlf_to_dfa(last).accepts([]) and ltlf_to_dfa(weak).accepts([])
    assert _mona(last).accepts([]) and _mona(weak).accepts([])
    for word in _words(["a"]):
        if word:
            assert ltlf_to_dfa(last).accepts(word) == ltlf_to_dfa(weak).accepts(word)


def _ltlf2dfa_own_reading(text: str):
    """MONA's DFA of ``text`` as ltlf2dfa's own parser reads it (atoms p0, p1)."""
    import fcntl
    from pathlib import Path

    import ltlf2dfa
    from ltlf2dfa.parser.ltlf import LTLfParser

    from tests.planner.test_automata_mona import MonaDFA

    with open(Path(ltlf2dfa.__file__).with_name("automa.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return MonaDFA(LTLfParser()(text).to_dfa(), {"p0": "p0", "p1": "p1"})


@pytest.mark.parametrize("text", ["G(p0 -> X(p1))", "X(p0)", "F(p0 & X(p1))", "p0 U X(p1)"])
def test_a_bare_x_is_strong_in_ltlf2dfa_and_ours_weak_in_spot_and_lydia(text):
    mona = _ltlf2dfa_own_reading(text)
    ours_default = ltlf_to_dfa(parse_formula(text))  # our syntax: bare X strong, as ltlf2dfa
    ours_spot = ltlf_to_dfa(parse_formula(text, syntax="spot"))  # Spot's, Lydia's, TLSF's: bare X weak
    weak_in_ltlf2dfa = _ltlf2dfa_own_reading(text.replace("X(", "WX("))
    differs = []
    for word in _words(["p0", "p1"]):
        assert ours_default.accepts(word) == mona.accepts(word), (text, word)
        assert ours_spot.accepts(word) == weak_in_ltlf2dfa.accepts(word), (text, word)
        if ours_spot.accepts(word) != mona.accepts(word):
            differs.append(word)
    # the readings differ, and only where a next is asked for at the last instant (or on the empty trace)
    assert differs, text
    strong_next = parse_formula(text)
    for word in differs:
        assert any(not semantics.holds(f.Next(f.TrueF()), word[i:]) for i in range(len(word) + 1)), word
        assert semantics.holds(strong_next, word) != semantics.holds(parse_formula(text, syntax="spot"), word)


def test_x_bang_is_strong_next_everywhere():
    """`X[!]` (Spot, Lydia, TLSF, the community's .ltlf files) is our `X` in both our syntaxes."""
    for syntax in ("ltlf", "spot"):
        assert parse_formula("G (a -> X[!] b)", **({} if syntax == "ltlf" else {"syntax": "spot"})) == \
            parse_formula("G (a -> X b)")


def test_end_is_an_atom_in_ours_and_ltlf2dfa():
    """Lydia's LDLf `end` is no LTL_f keyword: ours and ltlf2dfa's parser read an atom."""
    from ltlf2dfa.parser.ltlf import LTLfParser

    assert parse_formula("end") == f.Atom("end")
    assert type(LTLfParser()("end")).__name__ == "LTLfAtomic"

"""Differential tests against MONA (through ltlf2dfa): minimal sizes and sampled words agree.

ltlf2dfa writes one fixed file inside its package, so these run serially.
Needs the ``mona`` binary (Debian: ``apt-get install mona``); skipped without it, unless
``HLTL_REQUIRE_MONA`` is set (CI), which makes a missing mona an error.
"""

from __future__ import annotations

import itertools
import os
import random
import re
import shutil
from pathlib import Path

import pytest
from hypothesis import given

from hltl.grammar import formula as f
from hltl.grammar import load_spec, semantics
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import ltlf_to_dfa
from hltl.planner.bench.mona import to_ltlf2dfa
from tests.planner.formulas import formulas

if shutil.which("mona") is None and os.environ.get("HLTL_REQUIRE_MONA"):
    pytest.fail("HLTL_REQUIRE_MONA is set but mona is not on PATH", pytrace=False)

pytestmark = [
    pytest.mark.mona,
    pytest.mark.skipif(shutil.which("mona") is None,
                       reason="mona not on PATH (apt-get install mona); MONA differential tests skipped"),
]

SPECS = sorted((Path(__file__).resolve().parents[2] / "samples" / "specs").glob("*.hltl"))
class MonaDFA:
    """The DFA in ltlf2dfa's DOT output (MONA's extra state 0 already dropped by ltlf2dfa)."""

    def __init__(self, dot: str, names: dict[str, str]):
        back = {v: k for k, v in names.items()}
        accepting = re.search(r"node \[shape = doublecircle\];([^\n]*)", dot).group(1)
        self.accepting = {int(x) for x in re.findall(r"\d+", accepting)}
        self.initial = int(re.search(r"init -> (\d+);", dot).group(1))
        self.edges: dict[int, list[tuple[f.Formula, int]]] = {}
        for src, dst, label in re.findall(r"(\d+) -> (\d+) \[label=\"([^\"]*)\"\];", dot):
            text = re.sub(r"p\d+", lambda m: back[m.group(0)], label.replace("~", "!"))
            self.edges.setdefault(int(src), []).append((parse_formula(text), int(dst)))
        self.states = set(self.edges) | {d for es in self.edges.values() for _, d in es}

    def step(self, state: int, letter: frozenset[str]) -> int:
        targets = [d for guard, d in self.edges[state] if semantics.holds(guard, [letter])]
        assert len(targets) == 1, (state, letter, targets)
        return targets[0]

    def accepts(self, word) -> bool:
        state = self.initial
        for letter in word:
            state = self.step(state, letter)
        return state in self.accepting


def mona_dfa(formula: f.Formula) -> MonaDFA:
    """MONA's DFA of ``formula``.  ltlf2dfa writes every MONA program to one file in its own
    package folder, so two test processes (pytest-xdist's workers) take turns by a file lock."""
    import fcntl

    import ltlf2dfa
    from ltlf2dfa.parser.ltlf import LTLfParser

    names: dict[str, str] = {}
    text = to_ltlf2dfa(formula, names)
    with open(Path(ltlf2dfa.__file__).with_name("automa.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return MonaDFA(LTLfParser()(text).to_dfa(), names)


def minimal_states(rows: list[list[int]], accepting: set[int], initial: int) -> int:
    """States of the minimal complete DFA of an explicit table (reachable part, Moore)."""
    reach, todo = {initial}, [initial]
    while todo:
        for s in rows[todo.pop()]:
            if s not in reach:
                reach.add(s)
                todo.append(s)
    cls = {q: q in accepting for q in reach}
    while True:
        keys: dict = {}
        new = {q: keys.setdefault((cls[q], tuple(cls[s] for s in rows[q])), len(keys)) for q in reach}
        if len(keys) == len(set(cls.values())):
            return len(keys)
        cls = new


def sizes_under_mona_empty_word(formula: f.Formula, letters, mona_accepts_empty: bool) -> int:
    """Our minimal complete size for the language with the empty word decided as MONA does.

    MONA (through ltlf2dfa) and ``hltl.grammar.semantics`` may read the empty trace
    differently (e.g. ``last``); away from it the languages must be equal.
    """
    ldfa = ltlf_to_dfa(formula).over_letters(letters)
    rows = [list(row) for row in ldfa.table]
    accepting = set(ldfa.accepting)
    if (ldfa.initial in accepting) != mona_accepts_empty:  # a fresh initial state, flipped
        rows.append(list(rows[ldfa.initial]))
        if mona_accepts_empty:
            accepting.add(len(rows) - 1)
        return minimal_states(rows, accepting, len(rows) - 1)
    return ldfa.num_states


def check_against_mona(formula: f.Formula, rng: random.Random, words: int = 30) -> None:
    ours = ltlf_to_dfa(formula)
    mona = mona_dfa(formula)
    atoms = sorted(f.atoms(formula))
    letters = [frozenset(c) for n in range(len(atoms) + 1) for c in itertools.combinations(atoms, n)]
    assert sizes_under_mona_empty_word(formula, letters, mona.accepts([])) == len(mona.states), formula
    assert ours.accepts([]) == semantics.holds(formula, [])
    samples = [[rng.choice(letters) for _ in range(rng.randint(1, 8))] for _ in range(words)]
    for word in samples:
        assert ours.accepts(word) == mona.accepts(word), (formula, word)


@pytest.mark.slow  # a MONA process per example: minutes
@given(formulas(max_leaves=5))
def test_random_formulas_agree_with_mona(formula):
    check_against_mona(formula, random.Random(0))


# MONA through ltlf2dfa needs 12 s for flat1 and 153 s for study_task4_standard here;
# study_task5_standard (over 10 minutes), flat2 and the bigger flat specs take far longer, so
# only our own tests (semantics, reference sizes) cover those.
SLOW_FOR_MONA = ("flat1", "study_task4_standard")
TOO_SLOW_FOR_MONA = ("study_task5_standard",)


def _sample_formulas(slow: bool) -> list[tuple[str, f.Formula]]:
    out = {}
    for path in SPECS:
        big = path.stem.startswith("flat") or path.stem.endswith("_standard")
        if (path.stem in SLOW_FOR_MONA) != slow or path.stem in TOO_SLOW_FOR_MONA or (
                big and path.stem not in SLOW_FOR_MONA and path.stem != "example1_standard"):
            continue
        spec = load_spec(path.read_text(encoding="utf-8"), filename=str(path))
        for name in spec.names:
            out.setdefault(spec.formula(name), f"{path.stem}:{name}")
    return [(label, formula) for formula, label in out.items()]


@pytest.mark.parametrize("label,formula", _sample_formulas(slow=False),
                         ids=lambda x: x if isinstance(x, str) else "")
def test_sample_formulas_agree_with_mona(label, formula):
    check_against_mona(formula, random.Random(label), words=60)


@pytest.mark.slow
@pytest.mark.parametrize("label,formula", _sample_formulas(slow=True),
                         ids=lambda x: x if isinstance(x, str) else "")
def test_big_sample_formulas_agree_with_mona(label, formula):
    check_against_mona(formula, random.Random(label), words=60)

"""The paper's hierarchy rules, each with its own message, line and column."""

from __future__ import annotations

import pytest

from hltl.grammar import SpecError, analyse, load_spec
from tests.conftest import SPECS


def problems(text: str, vocabulary=None):
    analysis = analyse(text, "t.hltl", vocabulary)
    assert analysis.spec is None
    return [(d.line, d.column, d.message) for d in analysis.diagnostics]


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.name)
def test_every_sample_is_valid(path):
    spec = load_spec(path.read_text(encoding="utf-8"), str(path))
    assert spec.root in spec.names


OFFICE = {f"d{i}" for i in range(1, 15)} | {f"m{i}" for i in range(1, 7)} | {
    "e", "g", "p", "k", "public", "default", "carry", "guide", "carrybin", "dispose", "emptybin",
    "camera", "photo"}


@pytest.mark.parametrize("path", [p for p in SPECS if "scenario" in p.name or "flat" in p.name],
                         ids=lambda p: p.name)
def test_office_samples_use_office_propositions(path):
    load_spec(path.read_text(encoding="utf-8"), str(path), vocabulary=OFFICE)


def test_two_roots():
    found = problems("r1 = F a1\nr2 = F b1\na1 = F x\nb1 = F y\n")
    assert found == [(2, 1, "'r2' is a second root besides 'r1' (line 1); "
                            "exactly one specification may be unused by the others")]


def test_mixed_atomic_and_composite():
    found = problems("r = F a & F x\na = F y\n")
    assert found == [(1, 1, "'r' mixes atomic propositions (x) with specifications (a); "
                            "a specification uses only one kind")]


def test_a_spec_with_two_parents():
    found = problems("r = F p & F q\np = F s\nq = G s\ns = F x\n")
    assert found == [(3, 7, "'s' is already used by 'p' (line 2); each specification has exactly one parent")]


def test_a_spec_used_twice_in_its_parent():
    found = problems("r = F s & G s\ns = F x\n")
    assert found == [(1, 13, "'s' appears more than once in 'r'; each specification is used once")]


def test_cycles():
    assert problems("a = F b\nb = F a\n") == [(1, 1, "cycle of specifications: a -> b -> a")]
    # A cycle hanging below a root is a cycle too, named where it closes (issue 21, section 4),
    # not "a second parent"
    assert problems("r = F a\na = F b\nb = F a\n") == [(3, 7, "cycle of specifications: a -> b -> a")]
    assert problems("r = F a\na = F b\nb = F c\nc = F a & F b2\nb2 = F x\n") == [
        (4, 7, "cycle of specifications: a -> b -> c -> a")]


def test_self_use():
    assert (1, 7, "'r' uses itself") in problems("r = F r\n")


def test_duplicate_definition():
    found = problems("r = F a\na = F x\na = F y\n")
    assert found == [(3, 1, "'a' is already defined on line 2")]


def test_macro_used_before_definition_and_recursive_macro():
    found = problems("r = F x & m\nm := G y\n")
    assert found == [(1, 11, "macro 'm' is used before it is defined (on line 2)")]
    assert (1, 8, "macro 'm' refers to itself") in problems("m := F m\nr = F x & m\n")


def test_level_label_must_equal_depth():
    found = problems("L1: r = F a\nL3: a = F x\n")
    assert found == [(2, 1, "'a' is labelled L3 but sits at level L2 of the hierarchy")]


def test_unknown_proposition_with_suggestion():
    found = problems("r = F d55 & G !publc\n", vocabulary={"d5", "public"})
    assert found == [(1, 7, "unknown proposition 'd55'; did you mean 'd5'?"),
                     (1, 16, "unknown proposition 'publc'; did you mean 'public'?")]


def test_several_independent_errors_are_all_reported():
    text = "r = F a & F b\na = F (x &\nb = G y)\nc = F z\nc = F w\n"
    found = problems(text)
    lines = {line for line, _, _ in found}
    assert {2, 3, 5} <= lines


def test_empty_file():
    assert problems("# nothing here\n") == [(1, 1, "no specification is defined (write 'NAME = formula')")]


def test_macros_are_expanded_for_the_hierarchy():
    spec = load_spec("m := G safe\nr = F a & F b\na = F x & m\nb = F y\n")
    assert spec.formula("a").__repr__() == "<And F x & G safe>"
    assert spec.atoms == {"x", "y", "safe"}


def test_load_spec_raises_with_every_diagnostic():
    with pytest.raises(SpecError) as info:
        load_spec("r = F a &\nq = F (", "bad.hltl")
    assert len(info.value.diagnostics) == 2
    assert "bad.hltl:1:" in str(info.value) and "bad.hltl:2:" in str(info.value)

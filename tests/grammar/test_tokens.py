"""Word kinds for the editor's colours: every visible character in exactly one word, never a crash."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from hltl.grammar.tokens import KINDS, classify
from tests.conftest import ROOT


def test_kinds_of_a_spec_line():
    line = "L2: phi2_1 = F (d5 & X (carrybin U dispose)) | G !last  # note"
    got = [(line[s:e], kind) for s, e, kind in classify(line)]
    assert got[:4] == [("L2", "level"), (":", "punctuation"), ("phi2_1", "definition"), ("=", "punctuation")]
    assert ("F", "temporal") in got and ("U", "temporal") in got and ("G", "temporal") in got
    assert ("&", "boolean") in got and ("|", "boolean") in got and ("!", "boolean") in got
    assert ("last", "constant") in got and ("carrybin", "name") in got
    assert got[-1] == ("# note", "comment")


def test_unicode_operators_and_a_character_the_language_lacks():
    line = "m := □ (a → ◇ b) ∧ c $ d"
    got = {line[s:e]: kind for s, e, kind in classify(line)}
    assert got["□"] == got["◇"] == "temporal" and got["→"] == got["∧"] == "boolean"
    assert got["$"] == "invalid" and got["d"] == "name" and got["m"] == "definition"


def covered(line: str) -> list[int]:
    marks = [0] * len(line)
    for start, end, kind in classify(line):
        assert kind in KINDS and 0 <= start < end <= len(line)
        for i in range(start, end):
            marks[i] += 1
    return marks


@given(st.text(alphabet=st.sampled_from(list("aFGXU!&|()=:L1 #$□◇∧→_x\t")), max_size=40))
def test_every_visible_character_is_in_exactly_one_word(line):
    marks = covered(line)
    for ch, count in zip(line, marks):
        assert count == 1 or (count == 0 and ch in " \t"), (line, ch)  # a comment holds its spaces


def test_every_bundled_spec_line_has_no_invalid_word():
    for path in sorted((ROOT / "samples" / "specs").glob("*.hltl")):
        for line in path.read_text(encoding="utf-8").splitlines():
            assert all(kind != "invalid" for _, _, kind in classify(line)), (path.name, line)

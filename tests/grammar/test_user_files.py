"""One reader and one YAML module for every file a user writes: located errors, nothing silent."""

from __future__ import annotations

import time

import pytest

from hltl.grammar.errors import HltlError
from hltl.grammar.textfile import read_text
from hltl.grammar.yamldoc import ALIAS_LIMIT, load_yaml


def test_bytes_that_are_not_utf8_are_reported_at_their_line_and_column(tmp_path):
    path = tmp_path / "scenario.yaml"
    path.write_bytes("name: ok\nspec: caf\xe9.hltl\n".encode("latin-1"))
    with pytest.raises(HltlError) as caught:
        read_text(path)
    (found,) = caught.value.diagnostics
    assert (found.file, found.line, found.column) == (str(path), 2, 10)
    assert "byte 0xe9" in found.message and "at byte 18" in found.message
    assert found.source_line.startswith("spec: caf")


def test_missing_folder_and_unreadable_files_say_so(tmp_path):
    with pytest.raises(HltlError, match="no such file"):
        read_text(tmp_path / "nothing.hltl")
    with pytest.raises(HltlError, match="is a folder"):
        read_text(tmp_path)


def test_a_byte_order_mark_is_not_part_of_the_text(tmp_path):
    path = tmp_path / "bom.hltl"
    path.write_bytes(b"\xef\xbb\xbfroot = F a\n")
    assert read_text(path) == "root = F a\n"


def test_a_key_given_twice_is_refused_at_the_second_one():
    with pytest.raises(HltlError) as caught:
        load_yaml("item:\n  correct: 1\n  prompt: p\n  correct: 2\n", "s.yaml", HltlError)
    (found,) = caught.value.diagnostics
    assert (found.line, found.column) == (4, 3) and "first on line 2" in found.message


def test_an_alias_inside_its_own_value_is_refused_not_a_recursion_error():
    with pytest.raises(HltlError) as caught:
        load_yaml("extra: &a [*a]\n", "s.yaml", HltlError)
    (found,) = caught.value.diagnostics
    assert found.line == 1 and "cycle" in found.message


def billion_laughs(levels: int = 9) -> str:
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, levels):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]")
    return "\n".join(lines) + "\n"


def test_aliases_that_expand_past_the_limit_stop_at_once_with_their_line():
    text = billion_laughs()
    started = time.perf_counter()
    with pytest.raises(HltlError) as caught:
        load_yaml(text, "laughs.yaml", HltlError)
    assert time.perf_counter() - started < 5  # generous: the check is linear; a full expansion never ends
    (found,) = caught.value.diagnostics
    assert f"more than {ALIAS_LIMIT:,} values" in found.message
    assert 1 < found.line <= 9 and "\n" not in found.message


def test_a_few_aliases_are_fine():
    doc = load_yaml("base: &cells [[1, 1], [2, 1]]\nd1: *cells\nd2: *cells\n", "w.yaml", HltlError)
    assert doc.data["d2"] == [[1, 1], [2, 1]] and doc.position(("d2",)) == (1, 7)


def test_nesting_too_deep_is_an_error_not_a_traceback():
    with pytest.raises(HltlError, match="nests too deeply"):
        load_yaml("[" * 20000 + "]" * 20000, "deep.yaml", HltlError)


def test_a_key_can_be_pointed_at_as_well_as_its_value():
    doc = load_yaml("editor.sav:\n  ctrl+w\n", "keys.yaml", HltlError)
    assert doc.position(("editor.sav",), key=True) == (1, 1)
    assert doc.position(("editor.sav",)) == (2, 3)


def test_a_long_source_line_is_shown_around_its_column_not_whole():
    """A JSON file read as a study is one line of 900 characters: every error printed it whole
    (eight screen rows each); the excerpt is a window around the column, the caret under it."""
    from hltl.grammar.errors import Diagnostic

    line = "".join(f'"key{k}": {{"answer": 1}}, ' for k in range(40))
    column = line.index('"key30"') + 1
    head, shown, caret = Diagnostic("unknown key", "f.json", 1, column, line).render().splitlines()
    assert head == f"f.json:1:{column}: error: unknown key"
    assert len(shown) <= 4 + 110 and shown.startswith("    ...") and shown.endswith("...")
    assert shown[caret.index("^"):].startswith('"key30"')
    short = Diagnostic("bad", "f", 1, 3, "ab cd").render().splitlines()
    assert short[1:] == ["    ab cd", "      ^"]  # a short line as it was

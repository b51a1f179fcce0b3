"""Saving never loses anything: whole files, kept permissions, questions before replacing."""

from __future__ import annotations

import os
import stat

import pytest

from hltl.grammar.textfile import write_whole
from hltl.tui.spec_file import FileProblem, SpecFile


def test_write_whole_keeps_permissions_follows_links_and_leaves_no_partial_file(tmp_path):
    real = tmp_path / "real.hltl"
    real.write_text("old\n")
    os.chmod(real, 0o640)
    link = tmp_path / "link.hltl"
    link.symlink_to(real)
    write_whole(link, "new\n")
    assert link.is_symlink() and real.read_text() == "new\n"
    assert stat.S_IMODE(real.stat().st_mode) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.hltl", "real.hltl"]


def test_write_whole_into_a_missing_folder_raises_and_leaves_nothing(tmp_path):
    with pytest.raises(OSError):
        write_whole(tmp_path / "missing" / "x.hltl", "text")
    assert list(tmp_path.iterdir()) == []


def test_reading_refuses_folders_and_non_utf8_with_a_reason(tmp_path):
    with pytest.raises(FileProblem, match="is a folder"):
        SpecFile.read(tmp_path, "starter")
    latin = tmp_path / "l.hltl"
    latin.write_bytes("# café\n".encode("latin-1"))
    with pytest.raises(FileProblem, match="not a UTF-8 text file"):
        SpecFile.read(latin, "starter")
    fresh = SpecFile.read(tmp_path / "new.hltl", "starter")
    assert (fresh.text, fresh.mtime) == ("starter", None)


def test_questions_before_saving(tmp_path):
    mine = tmp_path / "mine.hltl"
    mine.write_text("root = F a\n")
    opened = SpecFile.read(mine, "")
    assert opened.question_before_saving(mine) is None
    other = tmp_path / "other.hltl"
    other.write_text("x")
    assert "already exists" in opened.question_before_saving(other)
    os.utime(mine, (mine.stat().st_atime, mine.stat().st_mtime + 5))
    assert "changed on disk" in opened.question_before_saving(mine)
    later = tmp_path / "later.hltl"
    new = SpecFile.read(later, "starter")
    later.write_text("someone else's")
    assert "created by someone else" in new.question_before_saving(later)
    with pytest.raises(FileProblem, match="is a folder"):
        opened.question_before_saving(tmp_path)
    with pytest.raises(FileProblem, match="does not exist"):
        opened.question_before_saving(tmp_path / "nope" / "x.hltl")


def test_saved_as_records_what_the_disk_now_holds(tmp_path):
    target = tmp_path / "s.hltl"
    saved = SpecFile(None, "starter").saved_as(target, "root = F a\n")
    assert (saved.path, saved.text) == (target, "root = F a\n")
    assert saved.question_before_saving(target) is None


def test_save_as_adds_the_suffix_to_a_bare_name_and_refuses_another(tmp_path):
    from hltl.tui.spec_file import save_as_path

    assert save_as_path(f"{tmp_path}/mine") == tmp_path / "mine.hltl"
    assert save_as_path(f"{tmp_path}/mine.hltl") == tmp_path / "mine.hltl"
    with pytest.raises(FileProblem, match=r"ends in \.hltl \(give mine\.hltl"):
        save_as_path(f"{tmp_path}/mine.txt")


def test_a_missing_file_is_a_question_with_the_names_it_may_have_meant(tmp_path):
    from hltl.tui.spec_file import missing_file_question

    (tmp_path / "scenario1.hltl").write_text("root = F a\n")
    assert missing_file_question(tmp_path / "scenario1.hltl") is None
    asked = missing_file_question(tmp_path / "scenari1.hltl")
    assert "no file" in asked and "Did you mean scenario1.hltl?" in asked
    assert "Did you mean" not in missing_file_question(tmp_path / "other.hltl")

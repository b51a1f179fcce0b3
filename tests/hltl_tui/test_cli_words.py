"""The command line and the app say the same words: one option name per thing, one word per
idea, and --version on both."""

from __future__ import annotations

import pytest

from hltl.tui.app import Launch, parse_args
from tests.conftest import ROOT
from tests.cli import hltl, python


@pytest.mark.parametrize("module", ["hltl.tui.cli", "hltl.tui.app"])
def test_both_commands_print_their_version(module):
    code = f"import sys; from {module} import main; sys.exit(main(['--version']))"
    done = python("-c", code)
    name = "hltl" if module == "hltl.tui.cli" else "hltl-tui"
    assert done.returncode == 0 and done.stdout.startswith(f"{name} 0."), done


def test_the_study_database_is_db_and_the_study_file_is_study_on_both():
    """The app said --store where hltl study says --db, and hltl study took the file first only."""
    assert parse_args(["--db", "r.sqlite", "--study", "s.yaml"]) == Launch(store="r.sqlite", study="s.yaml")
    assert parse_args(["--store", "old.sqlite"]).store == "old.sqlite"  # the old name still works
    study = str(ROOT / "studies" / "data" / "paper.yaml")
    by_option, first = hltl("study", "check", "--study", study), hltl("study", "check", study)
    assert by_option.returncode == first.returncode == 0 and by_option.stdout == first.stdout
    both = hltl("study", "check", study, "--study", "other.yaml", check_rc=2)
    assert "two study files" in both.stderr
    for command in ("run", "analyze", "export"):
        assert "--db DB" in hltl("study", command, "--help").stdout


def test_a_spec_with_children_is_composite_in_the_cli_as_in_the_app():
    done = hltl("check", str(ROOT / "samples" / "specs" / "scenario1.hltl"))
    assert "composite" in done.stdout and "non-leaf" not in done.stdout


@pytest.mark.parametrize("command", [("check", "x.hltl"), ("plan", "x.hltl")])
def test_world_options_say_a_bundled_name_works(command):
    said = hltl(command[0], "--help").stdout
    assert "--world WORLD " in said and "WORLD.yaml" not in said and "office" in said

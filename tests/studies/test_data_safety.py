"""Nothing a command does may damage or misreport a study's data: outputs never land on the
database, readers never write, a finished session counts, the docs say what is stored."""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import sqlite3
import tempfile
from pathlib import Path

import pytest

from hltl.studies import runner
from hltl.studies.store import Store, StoreUnavailable

from tests.cli import hltl, hltl_process
from tests.studies.fixtures import answer_all

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def finished_db(tmp_path, answers_file):
    """A database with one completed session of the bundled study (20 answers)."""
    db = tmp_path / "victim.db"
    hltl("study", "run", "--db", db, "--participant", "A", "--answers", answers_file, "--seed", 1)
    return db


def digest(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# --- 1. outputs never overwrite the database, and are written whole ----------------------------


@pytest.mark.parametrize("spelling", ["{db}", "./{name}", "{db}-wal", "{db}-shm", "link", "hard"])
def test_export_refuses_to_write_over_the_database_however_it_is_named(finished_db, spelling):
    if spelling == "link":
        (finished_db.parent / "link").symlink_to(finished_db)
    if spelling == "hard":
        os.link(finished_db, finished_db.parent / "hard")
    out = spelling.format(db=finished_db, name=finished_db.name)
    before = digest(finished_db)
    result = hltl("study", "export", "--db", finished_db, "--csv", out, "--force", check_rc=1,
                  cwd=finished_db.parent)
    assert "is the study database" in result.stderr and "Traceback" not in result.stderr
    assert digest(finished_db) == before
    with Store(finished_db, create=False) as store:
        assert len(store.answers()) == 20 and store.sessions()[0]["status"] == "completed"


def test_figures_refuse_to_write_over_the_database(tmp_path, answers_file):
    folder = tmp_path / "figs"
    folder.mkdir()
    db = folder / "preferences.png"  # a database named like a figure
    hltl("study", "run", "--db", db, "--participant", "A", "--answers", answers_file)
    before = digest(db)
    result = hltl("study", "analyze", "--db", db, "--figures", folder, "--force", check_rc=1)
    assert "is the study database" in result.stderr and digest(db) == before


def test_figures_given_a_file_for_their_folder_say_so_before_the_analysis(finished_db):
    result = hltl("study", "analyze", "--db", finished_db, "--figures", finished_db, check_rc=1)
    assert f"{finished_db}: error: is a file, not a folder" in result.stderr  # it said "File exists"
    assert "participants:" not in result.stdout


def test_outputs_never_replace_an_existing_file_without_force(finished_db, tmp_path):
    csv_file, figures = tmp_path / "answers.csv", tmp_path / "figs"
    csv_file.write_text("keep me\n")
    figures.mkdir()
    (figures / "objective.png").write_bytes(b"keep me too")
    assert "exists already; give --force" in hltl("study", "export", "--db", finished_db, "--csv",
                                                  csv_file, check_rc=1).stderr
    assert "exists already; give --force" in hltl("study", "analyze", "--db", finished_db, "--figures",
                                                  figures, check_rc=1).stderr
    assert csv_file.read_text() == "keep me\n" and (figures / "objective.png").read_bytes() == b"keep me too"
    assert not (figures / "preferences.png").exists()  # refused before anything was written
    hltl("study", "export", "--db", finished_db, "--csv", csv_file, "--force")
    hltl("study", "analyze", "--db", finished_db, "--figures", figures, "--force")
    assert csv_file.read_text().startswith("participant,status,item")
    assert (figures / "objective.png").read_bytes()[:4] == b"\x89PNG"


def test_outputs_are_written_beside_and_renamed(tmp_path, monkeypatch):
    """A write that fails half-way leaves the old file and no partial one."""
    from hltl.grammar import textfile

    target = tmp_path / "answers.csv"
    target.write_text("old\n")
    real_replace = Path.replace

    def crash(self, other):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Path, "replace", crash)
    with pytest.raises(OSError) as caught:
        textfile.write_whole(target, "new\n")
    monkeypatch.setattr(Path, "replace", real_replace)
    assert caught.value.filename == str(target)
    assert target.read_text() == "old\n" and not list(tmp_path.glob(".*.saving"))


# --- 2. readers never write ----------------------------------------------------------------------


def foreign_database(path) -> Path:
    """Another program's SQLite file: its own table, rollback journal, user_version 0."""
    with sqlite3.connect(path) as connection:
        connection.execute("CREATE TABLE orders (id INTEGER PRIMARY KEY, what TEXT)")
        connection.execute("INSERT INTO orders (what) VALUES ('paper')")
    connection.close()
    return Path(path)


def reader_commands(db, tmp_path) -> list[tuple]:
    return [("analyze", "--db", db), ("analyze", "--db", db, "--json"),
            ("export", "--db", db, "--csv", tmp_path / "out.csv")]


@pytest.mark.parametrize("kind", ["foreign", "empty"])
def test_readers_leave_a_file_that_is_not_a_study_database_untouched(tmp_path, kind):
    db = foreign_database(tmp_path / "other.db") if kind == "foreign" else tmp_path / "empty.db"
    if kind == "empty":
        db.write_bytes(b"")
    before = digest(db)
    for command in reader_commands(db, tmp_path):
        result = hltl("study", *command, check_rc=1)
        assert "not a study database" in result.stderr and "Traceback" not in result.stderr
    assert digest(db) == before and not (tmp_path / "out.csv").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == [db.name]  # no -wal, no -shm, no journal
    if kind == "foreign":
        with sqlite3.connect(db) as connection:
            assert connection.execute("PRAGMA journal_mode").fetchone()[0] == "delete"
            assert connection.execute("PRAGMA user_version").fetchone()[0] == 0
            assert [r[0] for r in connection.execute("SELECT name FROM sqlite_master")] == ["orders"]


def test_the_app_readers_leave_a_foreign_database_untouched(tmp_path):
    from hltl.tui.widgets.study_results import load_report
    from hltl.tui.widgets.study_start import unfinished_codes
    from hltl.studies.model import StudyError
    from hltl.studies.study_file import bundled_study

    db = foreign_database(tmp_path / "other.db")
    before = digest(db)
    with pytest.raises(StudyError, match="not a study database"):
        load_report(str(db))
    assert unfinished_codes(str(db), bundled_study()) == []
    assert digest(db) == before and sorted(p.name for p in tmp_path.iterdir()) == ["other.db"]


def test_a_writer_refuses_another_programs_database_too(tmp_path, answers_file):
    db = foreign_database(tmp_path / "other.db")
    before = digest(db)
    result = hltl("study", "run", "--db", db, "--participant", "A", "--answers", answers_file, check_rc=1)
    assert "not a study database" in result.stderr and "another program's tables: orders" in result.stderr
    assert digest(db) == before


@pytest.mark.parametrize("suffix", ["-wal", "-shm", "-journal"])
def test_no_database_is_made_in_the_file_sqlite_keeps_beside_another(finished_db, tmp_path, answers_file, suffix):
    """A shell completes 'victim.db' to 'victim.db-wal' too.  A run (or a copy) into that file made a
    study database there, which SQLite then overwrote or deleted as victim.db's own log: every
    answer of the run gone, after "study completed" and exit 0."""
    holder = sqlite3.connect(finished_db)  # a window has the study open: its empty log is there
    holder.execute("SELECT COUNT(*) FROM answers").fetchone()
    try:
        target = Path(f"{finished_db}{suffix}")
        before = target.read_bytes() if target.exists() else None
        for command in (("run", "--participant", "B", "--answers", answers_file), ("copy", "--from", finished_db)):
            where = ("--to",) if command[0] == "copy" else ("--db",)
            result = hltl("study", *command, *where, target, check_rc=1)
            assert f"is where SQLite keeps {finished_db.name}'s" in result.stderr, result.stderr
            assert (target.read_bytes() if target.exists() else None) == before
        fresh = hltl("study", "run", "--db", tmp_path / f"new.db{suffix}", "--participant", "C",
                     "--answers", answers_file, check_rc=1)
        assert "ends in " + suffix in fresh.stderr and not (tmp_path / f"new.db{suffix}").exists()
    finally:
        holder.close()


def test_a_reader_changes_neither_version_nor_journal_of_a_study_database(finished_db):
    with sqlite3.connect(finished_db) as connection:
        connection.execute("PRAGMA journal_mode = DELETE")  # as a copy made by another tool may be
    connection.close()
    before = digest(finished_db)
    hltl("study", "analyze", "--db", finished_db, "--json")
    with Store(finished_db, create=False) as store:
        assert store.db.one("PRAGMA journal_mode")["journal_mode"] == "delete"
        with pytest.raises(StoreUnavailable, match="readonly"):
            store.db.run("CREATE TABLE x (y)")
    assert digest(finished_db) == before


def as_nobody(job):
    """``job()``'s result (JSON-able), run in a forked child that has become the user 'nobody':
    CI runs as root, who may write anywhere.  (A new interpreter could not run as nobody: the
    Python here lives in root's home.)"""
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: drop root for good, do the job, report, and leave at once
        try:
            os.close(read)
            os.setgroups([])
            os.setgid(65534)
            os.setuid(65534)
            outcome = {"ok": job()}
        except BaseException as error:  # noqa: BLE001 - everything goes back to the test
            outcome = {"error": f"{type(error).__name__}: {error}"}
        os.write(write, json.dumps(outcome).encode())
        os._exit(0)
    os.close(write)
    with os.fdopen(read, "rb") as pipe:
        outcome = json.loads(pipe.read() or b'{"error": "the child said nothing"}')
    os.waitpid(pid, 0)
    assert "error" not in outcome, outcome["error"]
    return outcome["ok"]


def test_an_unprivileged_user_analyses_a_copy_in_a_folder_they_cannot_write(finished_db):
    from hltl.studies.analysis import analyze, frame

    folder = Path(tempfile.mkdtemp(prefix="hltl-readonly-"))
    try:
        copy = folder / "copy.db"
        with sqlite3.connect(finished_db) as source, sqlite3.connect(copy) as target:
            source.backup(target)  # a consistent copy, as a lab would hand it on (WAL mode kept)
        source.close()
        target.close()
        os.chmod(copy, 0o444)
        os.chmod(folder, 0o755)  # root's folder: others may read in it, not write

        def read_it():
            assert os.getuid() == 65534 and not os.access(folder, os.W_OK)
            with Store(copy, create=False) as store:
                return analyze(frame(store.answers()))["participants"]

        with Store(finished_db, create=False) as store:  # imports all it needs: the child cannot
            analyze(frame(store.answers()))              # read root's Python library
        before = digest(copy)
        assert as_nobody(read_it) == 1
        assert digest(copy) == before and sorted(p.name for p in folder.iterdir()) == ["copy.db"]
    finally:
        shutil.rmtree(folder)


# --- 6. the last answer completes the session ----------------------------------------------------


def typed_answers(study, seed: int) -> list[str]:
    """What a participant types at the terminal for every page and item, in the realised order."""
    from hltl.studies.randomise import realise

    lines = []
    for step in realise(study, seed):
        if step.kind == "page":
            lines.append("y" if study.page(step.id).kind == "consent" else "")
        else:
            lines.append("A" if study.item(step.id).kind == "preference" else "1")
    return lines


def test_a_participant_who_leaves_on_the_thank_you_page_is_counted(tmp_path, study):
    db = tmp_path / "s.db"
    lines = typed_answers(study, 3)[:-1]  # everything but the Enter on the last page, 'thanks'
    hltl_process("study", "run", "--db", db, "--participant", "T1", "--seed", 3, stdin="\n".join(lines) + "\n",
                 check_rc=130)  # the window closed (end of input) on the last page
    report = json.loads(hltl("study", "analyze", "--db", db, "--json").stdout)
    assert report["participants"] == 1
    with Store(db, create=False) as store:
        assert [(s["participant"], s["status"]) for s in store.sessions()] == [("T1", "completed")]
        assert store.sessions()[0]["finished_at"] is not None
    out = tmp_path / "answers.csv"
    hltl("study", "export", "--db", db, "--csv", out)
    assert {line.split(",")[1] for line in out.read_text().splitlines()[1:]} == {"completed"}


def test_the_last_answer_completes_the_session_but_not_before_a_consent_page(tmp_path):
    from hltl.studies.study_file import load_study

    from tests.studies.fixtures import MINIMAL

    late = load_study(MINIMAL.replace("flow: [consent, g]", "flow: [g, consent]"))
    with Store(tmp_path / "s.db") as store:
        record, session = runner.start(store, late, code="L1", seed=1)
        for value in ("standard", 0, 1):
            runner.give(store, record, session, value, seconds=1)
        assert store.session("L1").status == "running"  # consent is still to come
        session.continue_page(agree=False)
        runner.finish_if_done(store, record, session)
        assert store.session("L1").status == "declined"


def test_ending_a_session_the_last_answer_completed_is_fine_and_lets_the_claim_go(tmp_path, study):
    db = tmp_path / "s.db"
    with Store(db) as store:
        record, session = runner.start(store, study, code="E1", seed=1)
        answer_all(store, record, session)
        assert store.session("E1").status == "completed"
        runner.finish_if_done(store, record, session)  # nothing left to record
        store.finish(record)  # and ending it again as completed is no mistake
        assert store.session("E1").status == "completed"
    with sqlite3.connect(db) as connection:
        assert connection.execute("SELECT released FROM claims").fetchall() == [(1,)]


# --- 11. the docs say exactly what is stored -----------------------------------------------------


def test_the_docs_name_every_table_and_column_the_database_has(tmp_path):
    """What is stored about a participant and a machine is what docs/studies.md says: every
    table, every column (the claims' host name and process id included), and how many tables."""
    text = (ROOT / "docs" / "studies.md").read_text(encoding="utf-8")
    section = text.split("## The database", 1)[1].split("\n## ", 1)[0]
    with Store(tmp_path / "s.db") as store:
        tables = [row["name"] for row in store.db.all(
            "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name")]
        columns = {table: [row["name"] for row in store.db.all(f"PRAGMA table_info({table})")]
                   for table in tables}
    words = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven"}
    assert f"{words[len(tables)]} tables" in section
    documented = dict(re.findall(r"^\| `(\w+)` \| (.+) \|$", section, flags=re.MULTILINE))
    assert sorted(documented) == tables
    for table, names in columns.items():
        assert re.findall(r"`(\w+)`", documented[table]) == names, table
    for words_needed in ("host name", "process id"):
        assert words_needed in section

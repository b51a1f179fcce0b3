"""One store interface, two databases: every test here runs against an SQLite file and a real
PostgreSQL server (``store_target``), so the two implementations keep one contract."""

from __future__ import annotations

import threading
from datetime import timedelta

import pytest

from hltl.studies import runner
from hltl.studies.claims import STALE_SECONDS, SessionInUse, now
from hltl.studies.copying import checksums, copy_study
from hltl.studies.database import open_database
from hltl.studies.model import StudyError
from hltl.studies.study_file import load_study
from hltl.studies.status import status_report
from hltl.studies.store import Recruitment, Store, StoreConflict

from tests.studies.fixtures import MINIMAL, answer_all


def silence(target: str, seconds: float) -> None:
    """Every claim looks as if its window stopped renewing it ``seconds`` ago."""
    db = open_database(target)
    try:
        db.run("UPDATE claims SET seen_at = ?", ((now() - timedelta(seconds=seconds)).isoformat(),))
    finally:
        db.close()


def past_pages(session) -> None:
    while session.state == "page":
        session.continue_page()


@pytest.fixture
def minimal():
    return load_study(MINIMAL)


def test_answers_are_committed_at_once_and_never_twice(store_target, minimal):
    with Store(store_target) as store, Store(store_target, create=False) as reader:
        record, session = runner.start(store, minimal, code="P1", seed=1)
        past_pages(session)
        runner.give(store, record, session, "hierarchical", seconds=2.5)
        assert [(r["item"], r["answer"], r["seconds"], r["status"]) for r in reader.answers()] == [
            ("pref", "hierarchical", 2.5, "running")]
        _, again = runner.resume(store, minimal, "P1")
        again.position = session.position - 1  # the same item, asked twice through one store
        with pytest.raises(runner.AlreadyAnswered):
            runner.give(store, record, again, "standard", seconds=1)
        answer = again.judge("standard", seconds=1)
        with pytest.raises(StoreConflict):
            store.record(record, answer)
    with Store(store_target, create=False) as reader:
        assert len(reader.answers()) == 1


def test_an_answer_given_as_read_is_recorded_only_while_the_session_is_as_read(store_target, minimal):
    """``answers=``: what a server kept of a session (its answer count) is checked in the write
    itself: another window's answer meanwhile, or the session taken over, records nothing
    (None, the session not moved) and raises nothing; the caller reads again."""
    with Store(store_target) as first:
        record, session = runner.start(first, minimal, code="A1", seed=1)
        past_pages(session)
        position = session.position
        assert runner.give(first, record, session, "standard", seconds=1, answers=1) is None
        assert session.position == position and first.answers() == []
        assert runner.give(first, record, session, "standard", seconds=1, answers=0) is not None
        assert session.position > position and len(first.answers()) == 1
        silence(store_target, 3600)
        with Store(store_target) as second:
            runner.resume(second, minimal, "A1")  # taken over
        position = session.position
        assert runner.give(first, record, session, 0, seconds=1, answers=1) is None  # an objective item
        assert session.position == position
    with Store(store_target, create=False) as reader:
        assert len(reader.answers()) == 1


def test_a_write_that_fails_half_way_leaves_nothing_and_the_store_writes_on(store_target, minimal):
    """``Database.write`` is one transaction (PostgreSQL: one query, its values bound in the
    client): a conflict in its second statement undoes the first, the connection takes the
    next write, and values of every kind come back as given."""
    with Store(store_target) as store:
        runner.start(store, minimal, code="W1", seed=1)
        insert = "INSERT INTO participants VALUES (?, ?) RETURNING code, created_at"
        with pytest.raises(StoreConflict):
            store.db.write([(insert, ("W2", "t")), (insert, ("W1", "t"))])
        assert store.codes_like("W2") == []
        odd = "it's 50% \\ 'quoted' ? -- not a comment; DROP TABLE answers"
        rows = store.db.write([(insert, ("W3", odd)), ("SELECT count(*) AS n FROM participants WHERE code IN (?, ?)",
                                                        ("W1", "W3")), ("DELETE FROM door WHERE client = ?", (None,))])
        assert rows == [[{"code": "W3", "created_at": odd}], [{"n": 2}], []]
        assert len(store.answers()) == 0 and store.session("W1").status == "running"


def test_the_last_answer_completes_the_session(store_target, minimal):
    with Store(store_target) as store:
        record, session = runner.start(store, minimal, code="P2", seed=1)
        assert store.session_state(record.id) == ("running", 0) and store.session_state(record.id + 1) is None
        answer_all(store, record, session)
        assert store.session("P2").status == "completed"
        assert store.session_state(record.id) == ("completed", 3)  # what a server's kept session is checked by
        runner.finish_if_done(store, record, session)
    with Store(store_target, create=False) as reader:
        (row,) = reader.sessions()
        assert (row["status"], row["answers"], row["timed_out"]) == ("completed", 3, 0)
        assert row["finished_at"] is not None


def test_a_session_is_held_by_one_window_and_taken_over_only_when_it_falls_silent(store_target, minimal):
    first, second = Store(store_target), Store(store_target)
    try:
        record, mine = runner.start(first, minimal, code="P3", seed=1)
        past_pages(mine)
        assert second.held_elsewhere() == {"P3"} and first.held_elsewhere() == set()
        with pytest.raises(SessionInUse, match="open in another window on this computer"):
            runner.resume(second, minimal, "P3")
        silence(store_target, STALE_SECONDS + 1)
        _, theirs = runner.resume(second, minimal, "P3")
        past_pages(theirs)
        with pytest.raises(SessionInUse, match="taken over by another window"):
            runner.give(first, record, mine, "standard", seconds=3)
        runner.give(second, record, theirs, "hierarchical", seconds=4)
    finally:
        first.close()
        second.close()
    with Store(store_target, create=False) as reader:
        assert [(r["item"], r["answer"]) for r in reader.answers()] == [("pref", "hierarchical")]
        assert reader.held_elsewhere() == set()  # closing let go


@pytest.mark.parametrize("then", ["closes", "declines"])
def test_a_taken_over_window_stays_refused_after_the_other_window_lets_go(store_target, minimal, then):
    with Store(store_target) as first:
        record, mine = runner.start(first, minimal, code="P6", seed=1)
        past_pages(mine)
        silence(store_target, 3600)
        with Store(store_target) as second:
            theirs_record, theirs = runner.resume(second, minimal, "P6")
            if then == "declines":
                second.finish(theirs_record, "declined")
        with pytest.raises(SessionInUse, match="taken over by another window"):
            runner.give(first, record, mine, "standard", seconds=3)
        with pytest.raises(SessionInUse):
            first.finish(record)  # a declined session is never flipped to completed
        assert first.session("P6").status == ("declined" if then == "declines" else "running")
    with Store(store_target, create=False) as reader:
        assert reader.answers() == []


def test_claims_are_renewed_by_the_heartbeat(store_target, minimal, monkeypatch):
    monkeypatch.setattr(Store, "renew_seconds", 0.05)
    with Store(store_target) as store, Store(store_target, create=False) as reader:
        runner.start(store, minimal, code="P4", seed=1)
        silence(store_target, 3600)
        assert reader.held_elsewhere() == set()
        deadline = now() + timedelta(seconds=10)
        while now() < deadline and reader.held_elsewhere() != {"P4"}:
            threading.Event().wait(0.02)
        assert reader.held_elsewhere() == {"P4"}


def test_codes_are_one_participant_whatever_their_case(store_target, minimal):
    with Store(store_target) as store:
        runner.start(store, minimal, code="P-Case", seed=1)
        with pytest.raises(StudyError, match="'p-case' already exists \\(as 'P-Case'\\)"):
            runner.start(store, minimal, code="p-case")
        assert store.codes_like("P-CASE") == ["P-Case"] and store.codes_like("P-other") == []


def test_an_issued_code_starts_its_session_once_with_its_recruitment_ids(store_target, minimal):
    panel = Recruitment("5f3a9c", "st-1", "se-9")
    with Store(store_target) as store:
        store.issue("P-LINK", panel)
        assert not store.has_session("P-LINK") and store.codes_like("p-link") == ["P-LINK"]
        runner.start(store, minimal, code="P-LINK", seed=2)
        assert store.has_session("P-LINK") and store.recruitment("P-LINK") == panel
        with pytest.raises(StudyError, match="already exists"):
            store.issue("P-LINK")


def test_readers_refuse_an_empty_database_and_write_nothing(store_target):
    if store_target.startswith("postgresql"):
        with pytest.raises(StudyError, match="not a study database"):
            Store(store_target, create=False)
        db = open_database(store_target)  # a writer makes it a study database
        db.close()
    with Store(store_target) as _:
        pass
    with Store(store_target, create=False) as reader:
        with pytest.raises(StudyError):
            reader.db.run("INSERT INTO participants VALUES ('X', 'now')")
        assert reader.sessions() == []


def test_several_writers_at_once_lose_and_duplicate_nothing(store_target, minimal):
    """Eight participants in eight threads, each through its own store, all at once."""
    codes = [f"W{n}" for n in range(8)]
    failures = []

    def participant(code: str) -> None:
        try:
            with Store(store_target) as store:
                record, session = runner.start(store, minimal, code=code)
                answer_all(store, record, session)
        except Exception as error:  # noqa: BLE001 - reported below
            failures.append(f"{code}: {error!r}")

    threads = [threading.Thread(target=participant, args=(code,)) for code in codes]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)
    assert failures == []
    with Store(store_target, create=False) as reader:
        rows = reader.answers()
        assert len(rows) == 3 * len(codes) == len({(r["participant"], r["item"]) for r in rows})
        assert {s["participant"]: s["status"] for s in reader.sessions()} == dict.fromkeys(codes, "completed")


def test_status_counts_sessions_orders_and_arms(store_target):
    from hltl.studies.study_file import bundled_study

    study = bundled_study()
    with Store(store_target) as store:
        for seed, code in enumerate(("S1", "S2", "S3")):
            record, session = runner.start(store, study, code=code, seed=seed)
            if code != "S3":
                answer_all(store, record, session)
        declined, session = runner.start(store, study, code="S4", seed=9)
        session.continue_page(agree=False)
        runner.finish_if_done(store, declined, session)
    with Store(store_target, create=False) as reader:
        report = status_report(reader.sessions(), study)
    assert (report["running"], report["completed"], report["declined"]) == (1, 2, 1)
    by_code = {p["code"]: p for p in report["participants"]}
    assert by_code["S1"]["answers"] == len(study.items) and by_code["S3"]["answers"] == 0
    assert sum(o["count"] for o in report["orders"]) == 4 and sum(a["count"] for a in report["arms"]) == 4
    assert all(len(o["order"]) == 9 + 3 for o in report["orders"])  # the objective and trace groups


@pytest.mark.parametrize("other", ["sqlite", "postgresql"])
def test_a_study_is_copied_without_loss_between_any_two_kinds(store_target, other, tmp_path, minimal,
                                                              request):
    target = str(tmp_path / "copy.db") if other == "sqlite" else \
        request.getfixturevalue("postgres_cluster").new_database()
    with Store(store_target) as store:
        for code in ("C1", "C2"):
            record, session = runner.start(store, minimal, code=code, seed=3)
            answer_all(store, record, session)
        store.issue("C3", Recruitment("pid-3"))
        runner.start(store, minimal, code="C4", seed=4)
    with Store(store_target, create=False) as source, Store(target) as copy:
        before, after = copy_study(source, copy)
        assert before == after and [t.rows for t in before] == [1, 4, 3, 6, 1]
        with pytest.raises(StudyError, match="already holds sessions"):
            copy_study(source, copy)
    with Store(target) as copy:  # the copy goes on where the source stopped
        record, session = runner.resume(copy, minimal, "C4")
        answer_all(copy, record, session)
        record, session = runner.start(copy, minimal, code="C5")
        answer_all(copy, record, session)
        assert len(copy.answers()) == 12 and checksums(copy)[3].rows == 12


def test_the_door_of_a_served_study_starts_resumes_and_refuses_by_code(store_target, minimal):
    with Store(store_target) as store:
        store.issue("P-NEW1")
        entered = runner.enter(store, minimal, "p-new1")  # case does not matter
        assert entered.record.participant == "P-NEW1" and entered.session.state == "page"
        answer_all(store, entered.record, entered.session)
        finished = runner.enter(store, minimal, "P-NEW1")
        assert finished.session is None and finished.record.status == "completed"
        for code, words in (("P-NOBODY", "no participant with the code 'P-NOBODY'"),
                            ("bad code!", "not a participant code")):
            with pytest.raises(StudyError, match=words):
                runner.enter(store, minimal, code)
    with Store(store_target) as other:
        store = Store(store_target)
        try:
            store.issue("P-RUN")
            runner.enter(store, minimal, "P-RUN")
            with pytest.raises(SessionInUse, match="open in another window"):
                runner.enter(other, minimal, "P-RUN")
        finally:
            store.close()
        assert runner.enter(other, minimal, "P-RUN").session is not None  # closed: resumed here


def test_two_codes_differing_only_in_case_are_kept_and_a_link_asks_which(store_target, minimal):
    db = open_database(store_target)  # as an older database may hold them
    try:
        for code in ("P-ab", "P-AB"):
            db.run("INSERT INTO participants VALUES (?, ?)", (code, now().isoformat()))
    finally:
        db.close()
    with Store(store_target) as store:
        with pytest.raises(StudyError, match="'P-AB' and 'P-ab' differ only in case; ask the researcher"):
            runner.enter(store, minimal, "p-ab")
        assert runner.resolve_code(store, "P-ab") == "P-ab"  # the researcher's exact spelling
        with pytest.raises(StudyError, match="differ only in case"):
            runner.resolve_code(store, "p-AB")


@pytest.mark.parametrize("durable, sqlite_level, postgres_level", [(True, 2, "on"), (False, 1, "off")])
def test_a_store_that_is_not_durable_commits_without_waiting_for_the_disk(store_target, durable, sqlite_level,
                                                                         postgres_level):
    """The served study's default: each commit in the database at once (a killed server loses
    nothing), synced at SQLite's checkpoints or by PostgreSQL's WAL writer instead of per answer."""
    with Store(store_target, durable=durable) as store:
        if store.db.kind == "sqlite":
            assert store.db.one("PRAGMA synchronous")["synchronous"] == sqlite_level  # 2 FULL, 1 NORMAL
            assert store.db.one("PRAGMA journal_mode")["journal_mode"] == "wal"
        else:
            assert store.db.one("SHOW synchronous_commit")["synchronous_commit"] == postgres_level

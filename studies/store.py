"""Recording a study: studies, participants, sessions, answers, claims and recruitment ids.

One store interface over two databases (``hltl.studies.database``): an SQLite file (the
default, WAL journal, full sync) or a ``postgresql://`` URL.  Every answer is one row,
committed the moment it is given, so killing the process loses no given answer (also not
``durable``: then only a crash of the machine may lose the last answers committed).
``UNIQUE(session, item)`` makes a second answer to one item impossible, also after a
resume, and a claim (``hltl.studies.claims``) keeps a session to one window at a time.  Each
process opens its own connection.  Participants are pseudonymous codes only; a code is
one participant whatever its letters' case.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from datetime import timedelta
from pathlib import Path

from hltl.grammar.errors import Diagnostic

from hltl.studies.claims import RENEW_SECONDS, STALE_SECONDS, Claim, Heartbeat, Holder, SessionInUse, now
from hltl.studies.database import StoreConflict, StoreUnavailable, open_database, shown_target
from hltl.studies.model import Study, StudyError
from hltl.studies.randomise import Step
from hltl.studies.session import Answer

__all__ = ["Store", "SessionRecord", "Recruitment", "ANSWER_COLUMNS", "valid_code", "StoreConflict",
           "StoreUnavailable"]

ANSWER_COLUMNS = ("participant", "status", "item", "task", "kind", "form", "answer", "correct",
                  "seconds", "answered_at", "browser_ms", "option_order")
# status: the session's (database.STATUSES); seconds: the server's time, page sent -> answer received;
# browser_ms: the browser's, first paint -> click (empty without JavaScript, and before schema 4);
# option_order: the options' indices as written, in the order shown (empty before schema 4)
_CODE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,39}$")


# Inside a write: this store holds the session (its claim's token) and the session is running
# (parameters: the session's id, the token); what _check_held checks, as SQL.
_HELD = ("EXISTS (SELECT 1 FROM claims c JOIN sessions s ON s.id = c.session WHERE c.session = ? "
         "AND c.token = ? AND s.status = 'running')")


def valid_code(code: str) -> bool:
    """A pseudonymous participant code: letters, digits, '-' and '_' (at most 40)."""
    return bool(_CODE.match(code))


def order_text(order) -> str | None:
    """The shown option order as stored: the written indices, comma-separated ("2,0,1")."""
    return None if order is None else ",".join(map(str, order))


def _now() -> str:
    return now().isoformat(timespec="milliseconds")


def _cutoff(hours: float) -> str:
    """The stored time ``hours`` ago (stored times are UTC ISO text, so they compare as text)."""
    return (now() - timedelta(hours=hours)).isoformat(timespec="milliseconds")


@dataclass(frozen=True)
class SessionRecord:
    id: int
    participant: str
    study: str
    seed: int
    steps: tuple[Step, ...]
    status: str


@dataclass(frozen=True)
class Recruitment:
    """What a recruitment panel's link said about a participant (``PROLIFIC_PID``, ``STUDY_ID``,
    ``SESSION_ID``): kept with the session, nothing else about the person."""

    participant: str | None = None
    study: str | None = None
    session: str | None = None

    def __bool__(self) -> bool:
        return any((self.participant, self.study, self.session))


class Store:
    """One connection to a study database (a path: SQLite; ``postgresql://...``: PostgreSQL).

    ``create=False`` is for readers (analysis, export, status, the results screen): the
    database must exist and is opened read-only; an older schema is read as it is, and a
    file that is not a study database is refused without being touched.
    """

    renew_seconds = RENEW_SECONDS  # how often this store's claims are renewed
    stale_seconds = STALE_SECONDS  # how long another window's claim may stay silent and live

    def __init__(self, target: str | Path, *, create: bool = True, holder: Holder | None = None,
                 durable: bool = True):
        """``holder``: whose claims this store takes (default: its own); the processes of one
        web server share one, so any of them may record the answers of a session another took.
        ``durable=False``: commits do not wait for the disk (:class:`hltl.studies.database.Database`)."""
        self.path = str(target)
        self.holder = holder or Holder.here()
        self._heartbeat: Heartbeat | None = None  # started by the first claim
        self.db = open_database(self.path, create=create, durable=durable)
        self.durable = durable

    @property
    def where(self) -> str:
        """The database as messages name it (a URL without its password)."""
        return shown_target(self.path)

    def files(self) -> tuple[Path, ...]:
        """The database's files on this machine: an SQLite file with its -wal and -shm."""
        return self.db.files()

    def close(self) -> None:
        """Let go of this store's claims (other windows may resume them at once), then close."""
        if self._heartbeat is not None:
            self._heartbeat.stop()
            self._heartbeat = None
            try:
                self.db.run("UPDATE claims SET released = 1 WHERE token = ?", (self.holder.token,))
            except StudyError:
                pass  # the claims die of silence instead
        self.db.close()

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- participants -----------------------------------------------------------------------
    def codes_like(self, code: str) -> list[str]:
        """The stored codes equal to ``code`` but for the letters' case (usually one or none)."""
        rows = self.db.all("SELECT code FROM participants WHERE lower(code) = lower(?) ORDER BY code", (code,))
        return [row["code"] for row in rows]

    def issue(self, code: str, recruitment: Recruitment = Recruitment()) -> None:
        """Register a fresh code handed out by a link (its session starts when it is first used)."""
        with self.db.transaction():
            self._new_participant(code)
            self._recruited(code, recruitment)

    def recruitment(self, code: str) -> Recruitment:
        if not self.db.has_table("recruitment"):
            return Recruitment()
        row = self.db.one("SELECT * FROM recruitment WHERE participant = ?", (code,))
        return Recruitment() if row is None else Recruitment(
            row["panel_participant"], row["panel_study"], row["panel_session"])

    def code_for_panel(self, panel_participant: str, panel_study: str) -> str | None:
        """The code a recruitment panel's participant (``PROLIFIC_PID``) was first given for its
        study (``STUDY_ID``): the earliest recorded, where there are two; None: not seen yet."""
        if not self.db.has_table("recruitment"):
            return None
        row = self.db.one("SELECT participant FROM recruitment WHERE panel_participant = ? AND panel_study = ? "
                          "ORDER BY recorded_at, participant LIMIT 1", (panel_participant, panel_study))
        return None if row is None else row["participant"]

    # --- the served study's door -------------------------------------------------------------
    def admit_fresh_code(self, client: str, per_minute: int) -> bool:
        """Count one fresh code issued to ``client`` (a keyed hash of its address) this minute,
        unless it had ``per_minute`` already (False).  In the store, so every server process
        shares the count; the minutes before are deleted on the way."""
        minute = now().strftime("%Y-%m-%dT%H:%M")
        _, counted = self.db.write([  # one write (PostgreSQL: one round trip); no row: it had them all
            ("DELETE FROM door WHERE minute < ?", (minute,)),
            ("INSERT INTO door VALUES (?, ?, 1) ON CONFLICT (client, minute) DO UPDATE SET "
             "issued = door.issued + 1 WHERE door.issued < ? RETURNING issued", (client, minute, per_minute))])
        return bool(counted)

    def lapsed(self, code: str, hours: float) -> bool:
        """Whether ``code`` was issued more than ``hours`` ago and never used (no session)."""
        row = self.db.one("SELECT p.created_at FROM participants p LEFT JOIN sessions s ON s.participant = p.code "
                          "WHERE p.code = ? AND s.id IS NULL", (code,))
        return row is not None and row["created_at"] < _cutoff(hours)

    def lapse_unused_codes(self, hours: float) -> int:
        """Forget the codes issued more than ``hours`` ago and never used (no session: nobody
        consented or declined with them), with their recruitment ids; how many."""
        unused = ("SELECT p.code FROM participants p LEFT JOIN sessions s ON s.participant = p.code "
                  "WHERE s.id IS NULL AND p.created_at < ?")
        cutoff = _cutoff(hours)
        with self.db.transaction():
            codes = [row["code"] for row in self.db.all(unused, (cutoff,))]
            if self.db.has_table("recruitment"):
                self.db.run(f"DELETE FROM recruitment WHERE participant IN ({unused})", (cutoff,))
            self.db.run(f"DELETE FROM participants WHERE code IN ({unused})", (cutoff,))
        return len(codes)

    def _new_participant(self, code: str) -> None:
        taken = self.codes_like(code)
        if taken:
            row = self.db.one("SELECT status FROM sessions WHERE participant = ?", (taken[0],))
            hint = ("resume with the code " + taken[0]) if row is None or row["status"] == "running" \
                else f"the study was {row['status']}"
            spelt = "" if taken == [code] else f" (as '{taken[0]}')"
            raise StudyError(Diagnostic(f"participant '{code}' already exists{spelt}; {hint}", self.where))
        self.db.run("INSERT INTO participants VALUES (?, ?)", (code, _now()))

    def _recruited(self, code: str, recruitment: Recruitment) -> None:
        if recruitment:
            self.db.run("INSERT INTO recruitment VALUES (?, ?, ?, ?, ?) ON CONFLICT (participant) DO NOTHING",
                        (code, recruitment.participant, recruitment.study, recruitment.session, _now()))

    # --- sessions -----------------------------------------------------------------------
    def new_session(self, code: str, study: Study, seed: int, steps, *,
                    recruitment: Recruitment = Recruitment(), consented: bool = False) -> SessionRecord:
        """Register participant ``code`` (or use the code a link issued) and their session
        (``consented``: made as consent is given, which is recorded with it); StudyError if the
        code has a session already, whatever its letters' case."""
        with self.db.transaction():
            issued = self.db.one("SELECT p.code, s.id FROM participants p LEFT JOIN sessions s "
                                 "ON s.participant = p.code WHERE p.code = ?", (code,))
            if issued is None or issued["id"] is not None:
                self._new_participant(code)
            self._recruited(code, recruitment)
            self.db.run("INSERT INTO studies VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (sha256) DO NOTHING",
                        (study.sha256, study.id, study.title, study.version, study.source, _now()))
            started = _now()
            made = self.db.one(
                "INSERT INTO sessions (participant, study, seed, steps, status, started_at, consented_at) "
                "VALUES (?, ?, ?, ?, 'running', ?, ?) RETURNING id",
                (code, study.sha256, seed, json.dumps([s.as_dict() for s in steps]), started,
                 started if consented else None))
            self._take(made["id"], code)
        self._keep_claims()
        return SessionRecord(made["id"], code, study.sha256, seed, tuple(steps), "running")

    def claim(self, record: SessionRecord) -> None:
        """Hold ``record``'s session for this store; SessionInUse while another window holds it."""
        with self.db.transaction():
            self._take(record.id, record.participant)
        self._keep_claims()

    def _take(self, session_id: int, code: str) -> None:
        row = self._claim_row(session_id)
        at = now()
        if row is not None:
            other = Claim.from_row(row)
            if other.holder.token != self.holder.token and other.is_live(at, self.stale_seconds):
                raise SessionInUse(Diagnostic(
                    f"participant '{code}' is open in another window {other.holder.where()} (active "
                    f"{other.silent_for(at):.0f} s ago): continue there, or close it and try again. A "
                    f"window that crashed frees it at once on its own computer, elsewhere after "
                    f"{self.stale_seconds:.0f} s.", self.where))
        self.db.run("INSERT INTO claims VALUES (?, ?, ?, ?, ?, 0) ON CONFLICT (session) DO UPDATE SET "
                    "token = excluded.token, host = excluded.host, pid = excluded.pid, "
                    "seen_at = excluded.seen_at, released = 0",
                    (session_id, self.holder.token, self.holder.host, self.holder.pid, at.isoformat()))

    def _keep_claims(self) -> None:
        if self._heartbeat is None:
            own: list = []  # the heartbeat's connection, opened in its thread at its first beat

            def renew() -> None:
                if not own:
                    own.append(open_database(self.path, create=True, durable=self.durable))
                own[0].run("UPDATE claims SET seen_at = ? WHERE token = ? AND released = 0",
                           (now().isoformat(), self.holder.token))

            self._heartbeat = Heartbeat(renew, every=self.renew_seconds,
                                        close=lambda: own and own[0].close())

    def _check_held(self, session_id: int, code: str, *, ended: str | None = None) -> None:
        """Inside a write: refuse it unless this store holds the session and it is still running
        (or, when ending it as ``ended``, has been ended so by this store's last answer).

        A claim row stays when its window lets go (``released``), so a window whose session
        was taken over stays refused after the other window has finished or closed."""
        row = self._claim_row(session_id)
        if row is None or row["token"] != self.holder.token:
            where = "" if row is None else f" {Claim.from_row(row).holder.where()}"
            raise SessionInUse(Diagnostic(
                f"the session of '{code}' was taken over by another window{where}; this was not "
                "recorded", self.where))
        if row["status"] not in ("running", ended):
            raise SessionInUse(Diagnostic(
                f"the session of '{code}' has ended ({row['status']}) in another window; this was not "
                "recorded", self.where))

    def _claim_row(self, session_id: int):
        """The session's claim with the session's status, or None while nobody has claimed it."""
        return self.db.one("SELECT c.*, s.status FROM claims c JOIN sessions s ON s.id = c.session "
                           "WHERE c.session = ?", (session_id,))

    def session(self, code: str) -> SessionRecord:
        row = self.db.one("SELECT * FROM sessions WHERE participant = ?", (code,))
        if row is None:
            raise StudyError(Diagnostic(f"no participant '{code}' in this database", self.where))
        steps = tuple(Step.from_dict(d) for d in json.loads(row["steps"]))
        return SessionRecord(row["id"], code, row["study"], row["seed"], steps, row["status"])

    def has_session(self, code: str) -> bool:
        return self.db.one("SELECT 1 AS found FROM sessions WHERE participant = ?", (code,)) is not None

    def finish(self, record: SessionRecord, status: str = "completed") -> None:
        """Mark the session ended (if its last answer did not already) and let its claim go."""
        with self.db.transaction():
            self._check_held(record.id, record.participant, ended=status)
            self.db.run("UPDATE sessions SET status = ?, finished_at = COALESCE(finished_at, ?) "
                        "WHERE id = ?", (status, _now(), record.id))
            self.db.run("UPDATE claims SET released = 1 WHERE session = ?", (record.id,))

    def consent(self, record: SessionRecord) -> None:
        """Record that the participant gave consent now (the first time counts)."""
        with self.db.transaction():
            self._check_held(record.id, record.participant)
            self.db.run("UPDATE sessions SET consented_at = COALESCE(consented_at, ?) WHERE id = ?",
                        (_now(), record.id))

    # --- answers ------------------------------------------------------------------------
    def record(self, session: SessionRecord, answer: Answer, *, ends: str | None = None,
               answers: int | None = None) -> bool:
        """Store one answer now (its own committed transaction), unless the session was taken over.

        ``ends``: the session ends with this answer, so its status becomes ``ends``
        ("completed": its last answer; "screened_out") in the same transaction: a participant
        who closes the window on the last page counts.  An item answered already is
        :class:`StoreConflict`.  ``answers``: only while the session has that many answers (as
        the caller read it) and this store holds it running: False, nothing recorded, when not.

        One :meth:`~hltl.studies.database.Database.write` (PostgreSQL: one round trip): the answer
        inserted only while this store holds the running session, the end only with it; when
        nothing was inserted, the check runs again on its own and says why."""
        correct = None if answer.correct is None else int(answer.correct)
        values = (session.id, session.participant, answer.item, answer.kind, answer.task, answer.form,
                  answer.first, answer.position, answer.answer, correct, answer.seconds,
                  int(answer.timed_out), _now(), order_text(answer.order), answer.browser_ms)
        held, unchanged = (session.id, self.holder.token), ""
        if answers is not None:
            unchanged, held = " AND (SELECT COUNT(*) FROM answers WHERE session = ?) = ?", (*held, session.id, answers)
        statements = [("INSERT INTO answers (session, participant, item, kind, task, form, first, position, "
                       "answer, correct, seconds, timed_out, answered_at, option_order, browser_ms) "
                       f"SELECT ?,?,?,?,?,?,?,?,?,?,?,?,?,?,? WHERE {_HELD}{unchanged} RETURNING id", values + held)]
        if ends is not None:
            statements.append(("UPDATE sessions SET status = ?, finished_at = ? WHERE id = ? AND "
                               "EXISTS (SELECT 1 FROM answers WHERE session = ? AND item = ?)",
                               (ends, _now(), session.id, session.id, answer.item)))
        if self.db.write(statements)[0]:
            return True
        if answers is not None:
            return False
        with self.db.transaction():  # not recorded: why (SessionInUse), or, changed meanwhile, recorded now
            self._check_held(session.id, session.participant)
            self.db.run(statements[0][0].replace(f" WHERE {_HELD} RETURNING id", ""), values)
            if ends is not None:
                self.db.run(*statements[1])
        return True

    def session_state(self, session_id: int) -> tuple[str, int] | None:
        """The session's status and how many answers it has, in one read: what a server that
        keeps a session's answered items in memory checks them against (answers are only ever
        added, one per item, so an unchanged count is an unchanged set); None: no such session."""
        row = self.db.one("SELECT s.status, COUNT(a.id) AS answers FROM sessions s LEFT JOIN answers a "
                          "ON a.session = s.id WHERE s.id = ? GROUP BY s.id, s.status", (session_id,))
        return None if row is None else (row["status"], int(row["answers"]))

    def answered_items(self, session_id: int) -> list[str]:
        rows = self.db.all("SELECT item FROM answers WHERE session = ? ORDER BY id", (session_id,))
        return [r["item"] for r in rows]

    def attention_failures(self, session_id: int) -> int:
        """How many attention checks the session has failed (answered wrong or timed out)."""
        row = self.db.one("SELECT COUNT(*) AS failed FROM answers WHERE session = ? AND kind = 'attention' "
                          "AND (correct IS NULL OR correct = 0)", (session_id,))
        return int(row["failed"])

    def answers(self, *, completed_only: bool = False) -> list[dict]:
        """Every answer as a dict (long format), with its session's status, oldest first."""
        where = "WHERE s.status = 'completed'" if completed_only else ""
        since_4 = "a.option_order, a.browser_ms" if self.db.version >= 4 else \
            "NULL AS option_order, NULL AS browser_ms"  # an older database, read as it is
        return self.db.all(
            "SELECT a.participant, a.item, a.task, a.kind, a.form, a.first, a.position, a.answer, "
            f"a.correct, a.seconds, a.timed_out, a.answered_at, {since_4}, s.status, s.study "
            f"FROM answers a JOIN sessions s ON s.id = a.session {where} ORDER BY a.id")

    def held_elsewhere(self) -> set[str]:
        """Participants whose session another window holds now (their Resume would be refused)."""
        if not self.db.has_table("claims"):
            return set()  # an older database, read as it is: nobody claims there
        rows = self.db.all("SELECT c.*, s.participant FROM claims c JOIN sessions s ON s.id = c.session "
                           "WHERE c.released = 0 AND c.token != ?", (self.holder.token,))
        at = now()
        return {row["participant"] for row in rows if Claim.from_row(row).is_live(at, self.stale_seconds)}

    def sessions(self) -> list[dict]:
        """Every session with its answer count, timed-out count and order (oldest first)."""
        consented = "s.consented_at" if self.db.version >= 4 else "NULL"
        return self.db.all(
            "SELECT s.participant, s.study, s.seed, s.steps, s.status, s.started_at, s.finished_at, "
            f"{consented} AS consented_at, COUNT(a.id) AS answers, COALESCE(SUM(a.timed_out), 0) AS timed_out "
            "FROM sessions s LEFT JOIN answers a ON a.session = s.id "
            "GROUP BY s.id, s.participant, s.study, s.seed, s.steps, s.status, s.started_at, s.finished_at "
            "ORDER BY s.id")

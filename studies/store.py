"""Recording in SQLite (stdlib ``sqlite3``, WAL journal): studies, participants, sessions, answers.

Every answer is one row, committed the moment it is given (autocommit, full
sync), so killing the process loses no given answer.  ``UNIQUE(session, item)``
makes a second answer to one item impossible, also after a resume, and a claim
(``studies.claims``) keeps a session to one window at a time.  Each process
opens its own connection; WAL plus a busy timeout lets several participants run
against one database at once.  Participants are pseudonymous codes only.
"""

from __future__ import annotations

import json
import os
import re
import sqlite3
from dataclasses import dataclass
from pathlib import Path

from grammar.errors import Diagnostic

from studies.claims import RENEW_SECONDS, STALE_SECONDS, Claim, Heartbeat, Holder, SessionInUse, now
from studies.model import Study, StudyError
from studies.randomise import Step
from studies.session import Answer

__all__ = ["Store", "SessionRecord", "ANSWER_COLUMNS", "valid_code"]

SCHEMA_VERSION = 2  # 2: claims
_SCHEMA = """
CREATE TABLE IF NOT EXISTS studies (
    sha256 TEXT PRIMARY KEY, id TEXT NOT NULL, title TEXT NOT NULL, version TEXT NOT NULL,
    source TEXT NOT NULL, added_at TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS participants (
    code TEXT PRIMARY KEY, created_at TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sessions (
    id INTEGER PRIMARY KEY, participant TEXT NOT NULL UNIQUE REFERENCES participants(code),
    study TEXT NOT NULL REFERENCES studies(sha256), seed INTEGER NOT NULL, steps TEXT NOT NULL,
    status TEXT NOT NULL CHECK (status IN ('running', 'completed', 'declined')),
    started_at TEXT NOT NULL, finished_at TEXT);
CREATE TABLE IF NOT EXISTS answers (
    id INTEGER PRIMARY KEY, session INTEGER NOT NULL REFERENCES sessions(id),
    participant TEXT NOT NULL, item TEXT NOT NULL, kind TEXT NOT NULL, task TEXT, form TEXT,
    first TEXT, position INTEGER NOT NULL, answer TEXT, correct INTEGER, seconds REAL NOT NULL,
    timed_out INTEGER NOT NULL, answered_at TEXT NOT NULL, UNIQUE (session, item));
CREATE TABLE IF NOT EXISTS claims (
    session INTEGER PRIMARY KEY REFERENCES sessions(id), token TEXT NOT NULL, host TEXT NOT NULL,
    pid INTEGER NOT NULL, seen_at TEXT NOT NULL, released INTEGER NOT NULL DEFAULT 0);
"""
ANSWER_COLUMNS = ("participant", "status", "item", "task", "kind", "form", "answer", "correct",
                  "seconds", "answered_at")  # status: the session's (running, completed, declined)
_CODE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,39}$")


def valid_code(code: str) -> bool:
    """A pseudonymous participant code: letters, digits, '-' and '_' (at most 40)."""
    return bool(_CODE.match(code))


def _now() -> str:
    return now().isoformat(timespec="milliseconds")


@dataclass(frozen=True)
class SessionRecord:
    id: int
    participant: str
    study: str
    seed: int
    steps: tuple[Step, ...]
    status: str


class Store:
    """One connection to a study database.

    ``create=False`` is for readers (analysis, export, status, the results screen): the
    database must exist and is opened read-only; an older schema is read as it is, and a
    file that is not a study database is refused without being touched.
    """

    renew_seconds = RENEW_SECONDS  # how often this store's claims are renewed
    stale_seconds = STALE_SECONDS  # how long another window's claim may stay silent and live

    def __init__(self, path: str | Path, *, create: bool = True):
        self.path = str(path)
        self.holder = Holder.here()
        self._heartbeat: Heartbeat | None = None  # started by the first claim
        self.db = _open_writer(self.path) if create else _open_reader(self.path)
        self.db.row_factory = sqlite3.Row

    def files(self) -> tuple[Path, ...]:
        """The database's files: itself and SQLite's write-ahead log and index beside it."""
        main = Path(self.path).resolve()
        return (main, main.with_name(main.name + "-wal"), main.with_name(main.name + "-shm"))

    def _transaction(self):
        return _Immediate(self.db)

    def close(self) -> None:
        """Let go of this store's claims (other windows may resume them at once), then close."""
        if self._heartbeat is not None:
            self._heartbeat.stop()
            self._heartbeat = None
            try:
                self.db.execute("UPDATE claims SET released = 1 WHERE token = ?", (self.holder.token,))
            except sqlite3.Error:
                pass  # the claims die of silence instead
        self.db.close()

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- sessions -----------------------------------------------------------------------
    def new_session(self, code: str, study: Study, seed: int, steps) -> SessionRecord:
        """Register participant ``code`` and their session; StudyError if the code is taken."""
        with self._transaction():
            row = self.db.execute("SELECT status FROM sessions WHERE participant = ?", (code,)).fetchone()
            if row is not None:
                hint = f"resume with the code {code}" if row[0] == "running" else f"the study was {row[0]}"
                raise StudyError(Diagnostic(f"participant '{code}' already exists; {hint}", self.path))
            self.db.execute("INSERT OR IGNORE INTO studies VALUES (?, ?, ?, ?, ?, ?)",
                            (study.sha256, study.id, study.title, study.version, study.source, _now()))
            self.db.execute("INSERT INTO participants VALUES (?, ?)", (code, _now()))
            cursor = self.db.execute(
                "INSERT INTO sessions (participant, study, seed, steps, status, started_at) "
                "VALUES (?, ?, ?, ?, 'running', ?)",
                (code, study.sha256, seed, json.dumps([s.as_dict() for s in steps]), _now()))
            self._take(cursor.lastrowid, code)
        self._keep_claims()
        return SessionRecord(cursor.lastrowid, code, study.sha256, seed, tuple(steps), "running")

    def claim(self, record: SessionRecord) -> None:
        """Hold ``record``'s session for this store; SessionInUse while another window holds it."""
        with self._transaction():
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
                    f"{self.stale_seconds:.0f} s.", self.path))
        self.db.execute("INSERT OR REPLACE INTO claims VALUES (?, ?, ?, ?, ?, 0)",
                        (session_id, self.holder.token, self.holder.host, self.holder.pid, at.isoformat()))

    def _keep_claims(self) -> None:
        if self._heartbeat is None:
            self._heartbeat = Heartbeat(self.path, self.holder, every=self.renew_seconds)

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
                "recorded", self.path))
        if row["status"] not in ("running", ended):
            raise SessionInUse(Diagnostic(
                f"the session of '{code}' has ended ({row['status']}) in another window; this was not "
                "recorded", self.path))

    def _claim_row(self, session_id: int):
        """The session's claim with the session's status, or None while nobody has claimed it."""
        return self.db.execute("SELECT c.*, s.status FROM claims c JOIN sessions s ON s.id = c.session "
                               "WHERE c.session = ?", (session_id,)).fetchone()

    def session(self, code: str) -> SessionRecord:
        row = self.db.execute("SELECT * FROM sessions WHERE participant = ?", (code,)).fetchone()
        if row is None:
            raise StudyError(Diagnostic(f"no participant '{code}' in this database", self.path))
        steps = tuple(Step.from_dict(d) for d in json.loads(row["steps"]))
        return SessionRecord(row["id"], code, row["study"], row["seed"], steps, row["status"])

    def study_source(self, sha256: str) -> str:
        return self.db.execute("SELECT source FROM studies WHERE sha256 = ?", (sha256,)).fetchone()[0]

    def finish(self, record: SessionRecord, status: str = "completed") -> None:
        """Mark the session ended (if its last answer did not already) and let its claim go."""
        with self._transaction():
            self._check_held(record.id, record.participant, ended=status)
            self.db.execute("UPDATE sessions SET status = ?, finished_at = COALESCE(finished_at, ?) "
                            "WHERE id = ?", (status, _now(), record.id))
            self.db.execute("UPDATE claims SET released = 1 WHERE session = ?", (record.id,))

    # --- answers ------------------------------------------------------------------------
    def record(self, session: SessionRecord, answer: Answer, *, completes: bool = False) -> None:
        """Store one answer now (its own committed transaction), unless the session was taken over.

        ``completes``: it is the session's last answer, so the session is completed with it (in
        the same transaction): a participant who closes the window on the last page counts."""
        correct = None if answer.correct is None else int(answer.correct)
        with self._transaction():
            self._check_held(session.id, session.participant)
            self._insert_answer(session, answer, correct)
            if completes:
                self.db.execute("UPDATE sessions SET status = 'completed', finished_at = ? WHERE id = ?",
                                (_now(), session.id))

    def _insert_answer(self, session: SessionRecord, answer: Answer, correct: int | None) -> None:
        self.db.execute(
            "INSERT INTO answers (session, participant, item, kind, task, form, first, position, "
            "answer, correct, seconds, timed_out, answered_at) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)",
            (session.id, session.participant, answer.item, answer.kind, answer.task, answer.form,
             answer.first, answer.position, answer.answer, correct, answer.seconds,
             int(answer.timed_out), _now()))

    def answered_items(self, session_id: int) -> list[str]:
        rows = self.db.execute("SELECT item FROM answers WHERE session = ? ORDER BY id", (session_id,))
        return [r[0] for r in rows]

    def answers(self, *, completed_only: bool = False) -> list[dict]:
        """Every answer as a dict (long format), with its session's status, oldest first."""
        where = "WHERE s.status = 'completed'" if completed_only else ""
        rows = self.db.execute(
            "SELECT a.participant, a.item, a.task, a.kind, a.form, a.first, a.position, a.answer, "
            "a.correct, a.seconds, a.timed_out, a.answered_at, s.status, s.study "
            f"FROM answers a JOIN sessions s ON s.id = a.session {where} ORDER BY a.id")
        return [dict(r) for r in rows]

    def held_elsewhere(self) -> set[str]:
        """Participants whose session another window holds now (their Resume would be refused)."""
        if not self.db.execute("SELECT 1 FROM sqlite_master WHERE name = 'claims'").fetchone():
            return set()  # an older database, read as it is: nobody claims there
        rows = self.db.execute("SELECT c.*, s.participant FROM claims c JOIN sessions s ON s.id = c.session "
                               "WHERE NOT c.released AND c.token != ?", (self.holder.token,))
        at = now()
        return {row["participant"] for row in rows if Claim.from_row(row).is_live(at, self.stale_seconds)}

    def sessions(self) -> list[dict]:
        rows = self.db.execute("SELECT participant, study, seed, status, started_at, finished_at "
                               "FROM sessions ORDER BY id")
        return [dict(r) for r in rows]


# --- opening ----------------------------------------------------------------------------------

_TABLES = {"studies", "participants", "sessions", "answers"}  # claims came with schema 2


def _failed(path: str, error: sqlite3.Error) -> StudyError:
    """A database problem in the user's words: a wrong file, or one that cannot be used now."""
    if isinstance(error, sqlite3.OperationalError):  # read-only, locked, no room: not a wrong file
        return StudyError(Diagnostic(f"cannot open or write the database: {error}", path))
    return StudyError(Diagnostic(f"not a study database: {error}", path))


def _open_writer(path: str) -> sqlite3.Connection:
    """A connection that records: WAL, full sync, the schema created or upgraded.

    A file another program made (tables, but none of ours) is refused, never extended."""
    try:
        db = sqlite3.connect(path, timeout=30.0, isolation_level=None)
    except sqlite3.Error as error:
        raise StudyError(Diagnostic(f"cannot open the database: {error}", path)) from None
    try:
        db.execute("PRAGMA busy_timeout = 30000")
        version, tables = _schema_of(db, path)
        if version == 0 and tables:
            raise StudyError(Diagnostic("not a study database (it holds another program's tables: "
                                        f"{', '.join(sorted(tables)[:5])}); give a new file", path))
        db.execute("PRAGMA journal_mode = WAL")
        db.execute("PRAGMA synchronous = FULL")
        db.execute("PRAGMA foreign_keys = ON")
        if version < SCHEMA_VERSION:  # later schemas only add tables
            with _Immediate(db):
                for statement in _SCHEMA.split(";"):
                    if statement.strip():
                        db.execute(statement)
                db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
    except (sqlite3.Error, StudyError) as error:
        db.close()
        raise _failed(path, error) if isinstance(error, sqlite3.Error) else error from None
    return db


def _open_reader(path: str) -> sqlite3.Connection:
    """A connection that only reads: opened read-only; nothing created, upgraded or switched.

    A copy in a folder this user cannot write leaves SQLite no room for its shared-memory
    index; with no write-ahead log beside it nothing can be writing to it, so it is opened
    immutable.
    """
    file = Path(path)
    if not file.is_file():
        raise StudyError(Diagnostic("no such database (run a participant first)", path))
    wal = file.with_name(file.name + "-wal")
    quiet = not os.access(file.resolve().parent, os.W_OK) and not (wal.exists() and wal.stat().st_size)
    uri = f"{file.resolve().as_uri()}?mode=ro" + ("&immutable=1" if quiet else "")
    try:
        db = sqlite3.connect(uri, uri=True, timeout=30.0, isolation_level=None)
    except sqlite3.Error as error:
        raise StudyError(Diagnostic(f"cannot open the database: {error}", path)) from None
    try:
        db.execute("PRAGMA busy_timeout = 30000")
        version, tables = _schema_of(db, path)
        if version == 0 or not _TABLES <= tables:
            raise StudyError(Diagnostic("not a study database (it has no study tables)", path))
    except (sqlite3.Error, StudyError) as error:
        db.close()
        raise _failed(path, error) if isinstance(error, sqlite3.Error) else error from None
    return db


def _schema_of(db: sqlite3.Connection, path: str) -> tuple[int, set[str]]:
    """The schema version and table names; StudyError for a version newer than this one."""
    version = db.execute("PRAGMA user_version").fetchone()[0]
    if version > SCHEMA_VERSION:
        raise StudyError(Diagnostic(f"written by a newer version (schema {version})", path))
    tables = {row[0] for row in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    return version, tables


class _Immediate:
    """``BEGIN IMMEDIATE`` ... ``COMMIT`` (``ROLLBACK`` on error): one writer at a time."""

    def __init__(self, db: sqlite3.Connection):
        self.db = db

    def __enter__(self):
        self.db.execute("BEGIN IMMEDIATE")

    def __exit__(self, kind, value, traceback):
        self.db.execute("ROLLBACK" if kind else "COMMIT")

"""The store's two databases behind one small interface: SQLite (a file) or PostgreSQL (a URL).

:class:`hltl.studies.store.Store` speaks SQL that both understand (``?`` placeholders,
``ON CONFLICT``, ``RETURNING``) through a :class:`Database`; each kind says how it
connects, how it lets one writer in at a time, where its schema version lives and
how its errors read.  ``hltl.studies.db_sqlite`` is the default, embedded;
``hltl.studies.db_postgres`` (psycopg 3, the optional extra ``hltl-tui[postgres]``) lets
several serving machines share one database.

Errors a database raises become ours: :class:`StoreUnavailable` (locked, full, gone:
nothing was written, try again later), :class:`StoreConflict` (a unique key already
there), and :class:`~hltl.studies.model.StudyError` for a target that is not a study
database at all.
"""

from __future__ import annotations

import re
from contextlib import contextmanager
from pathlib import Path

from hltl.grammar.errors import Diagnostic

from hltl.studies.model import StudyError

__all__ = ["Database", "StoreUnavailable", "StoreConflict", "open_database", "is_url", "SCHEMA",
           "SCHEMA_VERSION", "TABLES", "STATUSES", "shown_target", "hide_password"]

SCHEMA_VERSION = 4  # 2: claims; 3: recruitment; 4: consent time, option order, browser time, door
TABLES = ("studies", "participants", "sessions", "answers")  # every version has these
STATUSES = ("running", "completed", "declined", "screened_out")  # a session's; 'screened_out': since 4
# One schema for both kinds: {id} is each kind's auto-numbered key; BIGINT and DOUBLE
# PRECISION read as SQLite's INTEGER and REAL.  Versions 2 and 3 only added tables;
# version 4 adds columns and a status (UPGRADE_TO_4 below, in one transaction).
SESSIONS = """
CREATE TABLE IF NOT EXISTS {table} (
    id {id}, participant TEXT NOT NULL UNIQUE REFERENCES participants(code),
    study TEXT NOT NULL REFERENCES studies(sha256), seed BIGINT NOT NULL, steps TEXT NOT NULL,
    status TEXT NOT NULL CHECK (status IN ('running', 'completed', 'declined', 'screened_out')),
    started_at TEXT NOT NULL, finished_at TEXT, consented_at TEXT)"""
SCHEMA = """
CREATE TABLE IF NOT EXISTS studies (
    sha256 TEXT PRIMARY KEY, id TEXT NOT NULL, title TEXT NOT NULL, version TEXT NOT NULL,
    source TEXT NOT NULL, added_at TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS participants (
    code TEXT PRIMARY KEY, created_at TEXT NOT NULL);
{sessions};
CREATE TABLE IF NOT EXISTS answers (
    id {id}, session BIGINT NOT NULL REFERENCES sessions(id),
    participant TEXT NOT NULL, item TEXT NOT NULL, kind TEXT NOT NULL, task TEXT, form TEXT,
    first TEXT, position BIGINT NOT NULL, answer TEXT, correct BIGINT,
    seconds DOUBLE PRECISION NOT NULL, timed_out BIGINT NOT NULL, answered_at TEXT NOT NULL,
    option_order TEXT, browser_ms DOUBLE PRECISION, UNIQUE (session, item));
CREATE TABLE IF NOT EXISTS claims (
    session BIGINT PRIMARY KEY REFERENCES sessions(id), token TEXT NOT NULL, host TEXT NOT NULL,
    pid BIGINT NOT NULL, seen_at TEXT NOT NULL, released BIGINT NOT NULL DEFAULT 0);
CREATE TABLE IF NOT EXISTS recruitment (
    participant TEXT PRIMARY KEY REFERENCES participants(code), panel_participant TEXT,
    panel_study TEXT, panel_session TEXT, recorded_at TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS door (
    client TEXT NOT NULL, minute TEXT NOT NULL, issued BIGINT NOT NULL, PRIMARY KEY (client, minute));
"""
# Version 3 -> 4 on both kinds: the new columns (NULL in old rows); each kind then lets the
# status CHECK admit 'screened_out' its own way (SQLite: a table rebuild).
UPGRADE_TO_4 = ("ALTER TABLE answers ADD COLUMN option_order TEXT",
                "ALTER TABLE answers ADD COLUMN browser_ms DOUBLE PRECISION",
                "ALTER TABLE sessions ADD COLUMN consented_at TEXT")
V3_SESSION_COLUMNS = "id, participant, study, seed, steps, status, started_at, finished_at"


class StoreUnavailable(StudyError):
    """The database could not do it now (locked, full, unreachable); nothing was written."""


class StoreConflict(StudyError):
    """A row with that unique key is there already (an item answered twice, a code taken)."""


def is_url(target: str) -> bool:
    return str(target).startswith(("postgresql://", "postgres://"))


def exists(target: str | Path) -> bool:
    """Whether there is a database to read at ``target`` (a URL's server is asked when opened)."""
    return is_url(str(target)) or Path(target).is_file()


def shown_target(target: str) -> str:
    """The target as messages show it: a URL without its password (also a malformed URL).

    >>> shown_target("postgresql://ann:pw@db:5432/study")
    'postgresql://ann:***@db:5432/study'
    >>> shown_target("postgresql://ann:pw@[::1/study")
    'postgresql://ann:***@[::1/study'
    """
    if not is_url(target):
        return str(target)
    return _PASSWORD.sub(r"\1:***@", str(target), count=1)


def hide_password(text: str, target: str) -> str:
    """``text`` (a driver's message, which may quote the URL) with the URL's password hidden."""
    return text.replace(str(target), shown_target(target))


# scheme://user:password@ ; the user info runs to the last '@' before the path, as urlsplit reads it
_PASSWORD = re.compile(r"^(postgres(?:ql)?://[^:/?#@]*):[^/?#]*@")


class Database:
    """One open connection; rows come back as dicts.  Subclasses connect and translate errors."""

    kind = "database"

    def __init__(self, target: str, *, create: bool, durable: bool = True):
        """``durable=False``: a commit returns once the database has it, before the disk does
        (SQLite ``synchronous = NORMAL``, PostgreSQL ``synchronous_commit = off``): safe when
        this process dies, not when the machine does (see docs/studies.md, "The database")."""
        self.target, self.create, self.durable = str(target), create, durable
        self.connection = self.connect()
        try:
            self.prepare()
        except BaseException:
            self.close()
            raise

    # --- what each kind provides ---------------------------------------------------------
    def connect(self):  # pragma: no cover - abstract
        raise NotImplementedError

    def prepare(self) -> None:  # pragma: no cover - abstract
        """Check the schema (readers) or create and upgrade it (writers)."""
        raise NotImplementedError

    def begin(self) -> None:  # pragma: no cover - abstract
        """Start a write transaction that no other writer runs beside."""
        raise NotImplementedError

    def translate(self, error: Exception) -> Exception | None:  # pragma: no cover - abstract
        """Our error for one of the driver's (None: not the driver's, a bug)."""
        raise NotImplementedError

    def files(self) -> tuple:
        """Files on this machine the database lives in (none for a server)."""
        return ()

    def has_table(self, name: str) -> bool:  # pragma: no cover - abstract
        raise NotImplementedError

    def after_copy(self) -> None:
        """After rows were written with their keys: the next key follows the largest one."""

    # --- shared ------------------------------------------------------------------------------
    def all(self, sql: str, params=()) -> list[dict]:
        with self.errors():
            return [dict(row) for row in self._run(sql, params).fetchall()]

    def one(self, sql: str, params=()) -> dict | None:
        rows = self.all(sql, params)
        return rows[0] if rows else None

    def run(self, sql: str, params=()) -> None:
        with self.errors():
            self._run(sql, params)

    def _run(self, sql: str, params):
        return self.connection.execute(sql, tuple(params))

    @contextmanager
    def transaction(self):
        """``BEGIN`` ... ``COMMIT`` (``ROLLBACK`` on any error), one writer at a time."""
        with self.errors():
            self.begin()
            try:
                yield self
            except BaseException:
                self._run("ROLLBACK", ())
                raise
            self._run("COMMIT", ())

    def write(self, statements) -> list[list[dict]]:
        """``statements`` (pairs of SQL and parameters) in one write transaction, as
        :meth:`transaction` runs them (one writer at a time, all or nothing); each one's rows.
        A kind may send them in fewer round trips (PostgreSQL: one)."""
        with self.transaction():
            return [self.all(sql, params) for sql, params in statements]

    @contextmanager
    def errors(self):
        try:
            yield
        except StudyError:
            raise
        except Exception as error:
            ours = self.translate(error)
            if ours is None:
                raise
            raise ours from None

    def not_ours(self, why: str) -> StudyError:
        return StudyError(Diagnostic(f"not a study database ({why})", shown_target(self.target)))

    version = 0  # the schema version of the open database (a reader may hold an older one)

    def check_version(self, version: int) -> None:
        self.version = version
        if version > SCHEMA_VERSION:
            raise StudyError(Diagnostic(f"written by a newer version (schema {version})",
                                        shown_target(self.target)))

    def schema_statements(self, key: str) -> list[str]:
        schema = SCHEMA.replace("{sessions}", SESSIONS.replace("{table}", "sessions"))
        return [s.strip() for s in schema.replace("{id}", key).split(";") if s.strip()]

    def build(self, version: int, key: str) -> None:
        """Inside the write transaction: the schema made (``version`` 0) or brought up to date."""
        if 0 < version < 4:
            for statement in UPGRADE_TO_4:
                self.run(statement)
            self.admit_new_statuses(key)
        for statement in self.schema_statements(key):  # the tables a version before had not
            self.run(statement)

    def admit_new_statuses(self, key: str) -> None:  # pragma: no cover - abstract
        """Version 3 -> 4: let the sessions' status CHECK admit every status of ``STATUSES``."""
        raise NotImplementedError

    def close(self) -> None:
        try:
            self.connection.close()
        except Exception:  # noqa: BLE001 - a broken connection is closed anyway
            pass


def open_database(target: str, *, create: bool = True, durable: bool = True) -> Database:
    """The database at ``target``: a ``postgresql://`` URL, otherwise an SQLite file."""
    if is_url(target):
        from hltl.studies.db_postgres import PostgresDatabase

        return PostgresDatabase(target, create=create, durable=durable)
    from hltl.studies.db_sqlite import SqliteDatabase

    return SqliteDatabase(target, create=create, durable=durable)

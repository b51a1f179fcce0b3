"""Helpers for the served-study tests: a real ``hltl serve study`` on a loopback port, and
visitors scripted over its websocket (the protocol textual-serve's page speaks).

Every wait is bounded; every server started here is stopped (or was killed) by the test
that started it, and its app processes are checked to be gone.
"""

from __future__ import annotations

import asyncio
import os
import re
import signal
import socket
import sqlite3
import subprocess
import time
from pathlib import Path

import aiohttp

from tests.studies.conftest import ENV, hltl_command
from tests.studies.fixtures import MINIMAL

__all__ = ["Server", "Visitor", "free_port", "app_processes", "alive", "AnswerWatch", "read_answers", "SERVED_STUDY",
           "ITEMS"]

# The served tests' study: the studies tests' minimal one (consent, then items that option 1
# answers, nothing after), with a completion code and an attention check.
SERVED_STUDY = MINIMAL.replace(
    "study: {id: s, title: T, version: 1}",
    "study: {id: served, title: Served study, version: 1, completion: {code: C0MPL3TE, "
    "url: 'https://panel.example/done'}}").replace(
    "groups:\n  - {id: g, items: [pref, obj]}",
    "  - {id: att, kind: attention, prompt: Pick the first option., options: [first, second], correct: 0}\n"
    "groups:\n  - {id: g, items: [pref, obj, att]}")
ITEMS = 4


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def app_processes(server_pid: int) -> list[int]:
    """The participant app processes the server started (its children)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()
        except OSError:
            continue
        if int(fields[1]) == server_pid and "participant_app" in _cmdline(stat.parent):
            found.append(int(stat.parent.name))
    return found


def _cmdline(proc: Path) -> str:
    try:
        return (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except OSError:
        return False
    return state != "Z"


class Server:
    """``hltl serve study STUDY --db DB`` in a subprocess, up once it prints ``serving <URL>``."""

    def __init__(self, study: Path, db: Path, *, max_sessions: int = 30, extra=(), public_path: str = ""):
        self.study, self.db, self.port = study, db, free_port()
        self.url = f"http://127.0.0.1:{self.port}/"  # where it listens
        self.public_url = f"http://127.0.0.1:{self.port}{public_path}/"  # where participants' links point
        if public_path:
            extra = (*extra, "--public-url", self.public_url.rstrip("/"))
        self.args = ("serve", "study", study, "--db", db, "--port", self.port, "--max-sessions",
                     max_sessions, *extra)
        self.process = None

    def start(self, timeout: float = 60) -> "Server":
        import select

        self.process = subprocess.Popen(hltl_command(*self.args), stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True, env=ENV)
        ready, _, _ = select.select([self.process.stdout], [], [], timeout)
        line = self.process.stdout.readline() if ready else "(nothing in time)"
        if line.strip() != f"serving {self.public_url}":
            self.process.kill()
            _, err = self.process.communicate(timeout=30)
            raise AssertionError(f"the server did not start: {line!r} {err[-2000:]}")
        return self

    def kill(self) -> list[int]:
        """kill -9 the server; the app processes it had (to check they go too)."""
        children = app_processes(self.process.pid)
        os.kill(self.process.pid, signal.SIGKILL)
        self.process.wait(timeout=30)
        return children

    def stop(self, timeout: float = 30) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        if self.process is not None:
            self.process.stdout.close()
            self.process.stderr.close()

    def __enter__(self) -> "Server":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


class Visitor:
    """One browser tab, scripted: opens a link, types keys, keeps what the app drew."""

    def __init__(self, http: aiohttp.ClientSession, link: str):
        self.http, self.link = http, link
        self.code = None
        self.socket = None
        self.screen = bytearray()  # everything the app sent (escape sequences and text)
        self.said: list = []  # textual-serve's own messages to the page (["open_url", {...}], ...)
        self._reader = None

    async def open(self, *, timeout: float = 60) -> "Visitor":
        """Through the door to the app's first picture (bounded)."""
        response = await self.http.get(self.link)
        page = await response.text()
        assert response.status == 200, (response.status, page)
        self.link = str(response.url)  # after the door's redirect: the participant's own link
        self.code = re.search(r"participant=([^&]+)", self.link).group(1)
        websocket = re.search(r'data-session-websocket-url="([^"]+)"', page).group(1)
        self.socket = await self.http.ws_connect(websocket + "?width=110&height=36")
        self._reader = asyncio.create_task(self._read())
        await self.until(lambda: len(self.screen) > 0, timeout)
        return self

    async def _read(self) -> None:
        async for message in self.socket:
            if message.type == aiohttp.WSMsgType.BINARY:
                self.screen.extend(message.data)
            elif message.type == aiohttp.WSMsgType.TEXT:
                self.said.append(message.json())

    def shows(self, words: str) -> bool:
        return words.encode() in self.screen

    async def until(self, condition, timeout: float = 30) -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            assert time.monotonic() < deadline, f"{self.code}: not there after {timeout} s"
            if self.socket is not None and self.socket.closed and not condition():
                raise ConnectionError(f"{self.code}: the page closed")
            await asyncio.sleep(0.05)

    async def press(self, key: str) -> float:
        """Type ``key``; the wall time it left (for key-to-answer figures)."""
        sent = time.time()
        await self.socket.send_json(["stdin", key])
        return sent

    async def close(self) -> None:
        if self.socket is not None:
            await self.socket.close()
        if self._reader is not None:
            self._reader.cancel()


ANSWERS = "SELECT participant, item, answer, seconds, answered_at FROM answers ORDER BY id"


def read_answers(db) -> list[tuple]:
    """Every answer committed so far (participant, item, answer, seconds, answered_at), in the
    order recorded, read-only; none while the database is not there yet.  ``db``: an SQLite
    file, read with sqlite3 itself (no store between the poll and the file), or a
    ``postgresql://`` URL."""
    from hltl.studies.database import is_url, open_database
    from hltl.studies.model import StudyError

    if is_url(str(db)):
        try:
            database = open_database(str(db), create=False)
        except StudyError:  # the server has not made the tables yet
            return []
        try:
            return [tuple(row.values()) for row in database.all(ANSWERS)]
        finally:
            database.close()
    if not Path(db).exists():
        return []
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5) as connection:
            return connection.execute(ANSWERS).fetchall()
    except sqlite3.Error:
        return []


class AnswerWatch:
    """Polls the study database (read-only, every ``every`` s) and notes when each answer
    first became visible: the moment another connection could read it, committed."""

    def __init__(self, db, every: float = 0.025):
        self.db, self.every = db, every
        self.seen: dict[tuple[str, str], float] = {}  # (participant, item) -> wall time seen
        self.rows: dict[tuple[str, str], tuple] = {}
        self._task = None

    async def __aenter__(self) -> "AnswerWatch":
        self._task = asyncio.create_task(self._poll())
        return self

    async def __aexit__(self, *exc) -> None:
        self._task.cancel()

    async def _poll(self) -> None:
        while True:
            rows = await asyncio.to_thread(self._read)
            at = time.time()
            for row in rows:
                key = (row[0], row[1])
                if key not in self.seen:
                    self.seen[key], self.rows[key] = at, row
            await asyncio.sleep(self.every)

    def _read(self) -> list[tuple]:
        return read_answers(self.db)

    def count(self, code: str) -> int:
        return sum(1 for participant, _ in self.seen if participant == code)


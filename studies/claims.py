"""Who has a session open: one window per participant session, never two.

Starting or resuming a session claims it in the store; a heartbeat thread renews
the claim every few seconds while the store is open, and closing the store (or
ending the session) releases it.  A second window asking for a claimed session is
refused while the claim is live.  A claim is dead once released, once its process
is gone (same computer), or when its heartbeat has been silent for
``STALE_SECONDS``, so a crash never locks a participant out for long.  A released
claim keeps its row and holder: the window that lost its claim to another one
stays refused, also after that one has let go, instead of mixing its answers in.
"""

from __future__ import annotations

import os
import secrets
import socket
import threading
from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime, timezone

from hltl.studies.model import StudyError

__all__ = ["Holder", "Claim", "SessionInUse", "Heartbeat", "RENEW_SECONDS", "STALE_SECONDS", "now"]

RENEW_SECONDS = 5.0
STALE_SECONDS = 20.0


def now() -> datetime:
    return datetime.now(timezone.utc)


class SessionInUse(StudyError):
    """The session is open in another window (or was taken over by one)."""


@dataclass(frozen=True)
class Holder:
    """One open store: a random token, and where it runs (to tell a crash from a busy window)."""

    token: str
    host: str
    pid: int

    @classmethod
    def here(cls) -> "Holder":
        return cls(secrets.token_hex(8), socket.gethostname(), os.getpid())

    def where(self) -> str:
        return "on this computer" if self.host == socket.gethostname() else f"on {self.host}"


@dataclass(frozen=True)
class Claim:
    session: int
    holder: Holder
    seen_at: datetime
    released: bool = False  # its window let go (closed, or the session ended)

    @classmethod
    def from_row(cls, row) -> "Claim":
        return cls(row["session"], Holder(row["token"], row["host"], row["pid"]),
                   datetime.fromisoformat(row["seen_at"]), bool(row["released"]))

    def silent_for(self, at: datetime) -> float:
        """Seconds since the last renewal; a renewal "from the future" (a host whose clock runs
        ahead) counts by its distance too, so a wrong clock cannot hold a session for ever."""
        return abs((at - self.seen_at).total_seconds())

    def is_live(self, at: datetime, stale_seconds: float = STALE_SECONDS) -> bool:
        """Held, and renewed lately by a process that still runs (as far as this computer can tell)."""
        if self.released:
            return False
        if self.holder.host == socket.gethostname() and not _process_runs(self.holder.pid):
            return False
        return self.silent_for(at) < stale_seconds


def _process_runs(pid: int) -> bool:
    """Whether ``pid`` is a running process: not gone, and not a zombie (killed, not yet reaped)."""
    if os.name != "posix":
        return True  # no cheap check: the heartbeat's silence decides
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # somebody else's process
        return True
    return not _is_zombie(pid)


def _is_zombie(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as file:
            stat = file.read()
    except OSError:  # no /proc (macOS): kill(pid, 0) has to do
        return False
    return stat.rpartition(")")[2].split()[:1] == ["Z"]  # the state follows "(command)"


class Heartbeat:
    """Calls ``renew`` (one renewal of a holder's claims, on a connection of its own) each
    ``every`` seconds until stopped; a renewal that meets a busy or unreachable database
    tries again next time (a claim only dies after ``STALE_SECONDS`` of silence)."""

    def __init__(self, renew: Callable[[], None], *, every: float = RENEW_SECONDS,
                 close: Callable[[], None] = lambda: None):
        self.renew, self.every, self.close = renew, every, close
        self._stopped = threading.Event()
        self._thread = threading.Thread(target=self._run, name="claims-heartbeat", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        try:
            while not self._stopped.wait(self.every):
                try:
                    self.renew()
                except StudyError:
                    continue
        finally:
            self.close()

    def stop(self) -> None:
        self._stopped.set()
        self._thread.join(timeout=10.0)

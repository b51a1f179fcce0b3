"""One server process's way into the study: its store, and the engine's moves per request.

Each worker process holds its store connections in threads of their own (``Engine.call``):
one with SQLite, ``STORE_THREADS`` with PostgreSQL (a connection each); requests' store calls
queue for them and each starts the moment a thread is free, so a slow commit never holds up
the event loop, nor does a busy event loop hold up the store.  The calls of two threads may
meet over one session (two tabs): the store decides (one answer per item, the claim checked
in each write), and what this process keeps is checked against the store on every call, so
a copy kept a moment late is read again.  Nothing about
a participant lives only here: the store has it all, so any worker (or a restarted server)
serves any link.  What a process read of a running session (its steps, the items answered)
it keeps (:class:`Kept`) and checks on every request against the store in one read (the
session's status and answer count: answers are only added, one per item), so a request
costs one query instead of six, and an answer another worker recorded is seen at once.  All workers of a server
share one claim holder (from the server's secret): a session claimed by one may be
recorded by another, while a lab machine's terminal holding it is still refused.
"""

from __future__ import annotations

import asyncio
import hashlib
import hmac
import logging
import os
import socket
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from functools import partial

from hltl.studies import runner
from hltl.studies.claims import Holder
from hltl.studies.database import is_url
from hltl.studies.runner import AlreadyAnswered
from hltl.studies.session import Session
from hltl.studies.model import StudyError
from hltl.studies.store import Recruitment, SessionRecord, Store, StoreUnavailable

from hltl.tui.web.steps import answer_value, lead_pages, standing

__all__ = ["Engine", "Standing", "DoorRules", "DoorClosed", "Kept", "ACTIVE_SECONDS"]

ACTIVE_SECONDS = 600.0  # a session seen this recently is "in progress" (for --max-sessions)
STORE_THREADS = 4  # a PostgreSQL store's threads (and connections) per server process
KEPT_AT_MOST = 50_000  # sessions (and link spellings) one process keeps in memory; then it starts afresh


@dataclass(frozen=True)
class DoorRules:
    """How the door treats newcomers: at most ``fresh_codes_per_minute`` fresh codes per client
    address and minute (counted in the store, so all workers share it); a code issued and never
    used (no consent, no decline) lapses after ``lapse_hours``; the client's address is the
    peer's, or the last ``X-Forwarded-For`` entry when the peer is the ``trusted_proxy``."""

    fresh_codes_per_minute: int = 30
    lapse_hours: float = 24.0
    trusted_proxy: str | None = None


class DoorClosed(Exception):
    """The client's address had its fresh codes for this minute (``DoorRules``)."""
log = logging.getLogger("hltl.serve")


@dataclass(frozen=True)
class Standing:
    """Where a link's code stands: ``status`` is "fresh" (no session yet: the leading pages),
    "running" (with its session and the position to show) or the session's end."""

    code: str
    status: str
    record: SessionRecord | None = None
    session: Session | None = None
    position: int = 0


@dataclass(frozen=True)
class Kept:
    """What this process last read of one running session it claimed: its record (the steps
    never change), the items answered and its failed attention checks."""

    record: SessionRecord
    answered: frozenset[str]
    attention_failures: int

    def session(self, study) -> Session:
        return Session(study, self.record.steps, answered=self.answered, attention_failures=self.attention_failures)


class Engine:
    def __init__(self, study, db: str, secret: bytes, *, max_sessions: int, door: DoorRules = DoorRules(),
                 durable: bool = True):
        self.study, self.max_sessions, self.door = study, max_sessions, door
        self._secret = secret
        token = hashlib.sha256(b"claims:" + secret).hexdigest()[:16]
        self._open = partial(Store, db, holder=Holder(token, socket.gethostname(), os.getpid()), durable=durable)
        self._stores = [self._open()]  # this thread's; with SQLite every call's
        self._local = threading.local()
        self._own_stores = is_url(db)  # PostgreSQL: a connection per store thread
        lapsed = self.store.lapse_unused_codes(door.lapse_hours)
        if lapsed:
            log.info("lapsed %d codes never used in %g hours", lapsed, door.lapse_hours)
        self.lead = lead_pages(study)
        self._thread = ThreadPoolExecutor(max_workers=STORE_THREADS if self._own_stores else 1,
                                          thread_name_prefix="hltl-store")
        self._claimed: set[int] = set()  # sessions this process has claimed (once is enough)
        self._active: dict[str, float] = {}  # code -> when last seen (monotonic s)
        self._shown: dict[tuple[int, int], int] = {}  # (session, position) -> first sent (wall ms)
        self._kept: dict[str, Kept] = {}  # stored code -> its running session as last read
        self._spellings: dict[str, str] = {}  # a link's code -> its stored spelling (codes with a session)

    @property
    def store(self) -> Store:
        """The calling thread's store: with PostgreSQL each store thread opens its own at its
        first call (a database out of reach then: StoreUnavailable, and the next call tries
        again); with SQLite every call shares one."""
        if not self._own_stores or threading.current_thread() is threading.main_thread():
            return self._stores[0]
        store = getattr(self._local, "store", None)
        if store is None:
            try:
                store = self._local.store = self._open()
            except StoreUnavailable:
                raise
            except StudyError as error:  # cannot connect now: a 503, as a connection lost meanwhile
                raise StoreUnavailable(error.diagnostics) from None
            self._stores.append(store)
        return store

    async def call(self, job, *args, **keywords):
        """``job(*args, **keywords)`` in a store thread, after the calls queued before it.

        Threads of their own rather than a lock around a pool's: the next call starts as soon as
        one ends, not once the event loop has come round to resuming the request that made it.
        SQLite has one (its writers take turns anyway, and a second connection would wait out
        the first's lock in sleeps); PostgreSQL ``STORE_THREADS``, each with its connection,
        so one call's round trip to the database no longer holds up every other call."""
        return await asyncio.get_running_loop().run_in_executor(self._thread, partial(job, *args, **keywords))

    def close(self) -> None:
        self._thread.shutdown(wait=True)  # the calls queued run first
        for store in self._stores:
            store.close()

    # --- in progress ----------------------------------------------------------------------
    def full(self, code: str | None = None) -> bool:
        """No room for one more session in progress (a code already in progress has its room)."""
        horizon = time.monotonic() - ACTIVE_SECONDS
        self._active = {c: at for c, at in self._active.items() if at > horizon}
        return code not in self._active and len(self._active) >= self.max_sessions

    def _seen(self, code: str) -> None:
        self._active[code] = time.monotonic()

    def first_shown(self, record: SessionRecord, position: int, now_ms: int) -> int:
        """When this step was first sent (by this process): a reload does not restart its clock."""
        if len(self._shown) > 50_000:
            self._shown.clear()
        return self._shown.setdefault((record.id, position), now_ms)

    # --- what this process keeps of running sessions ----------------------------------------
    def _checked(self, kept: Kept, status: str, answers: int) -> tuple[SessionRecord, Session | None]:
        """The kept session as the store has it now (``status``, ``answers``: its one read); the
        answered items read again only when another process (a worker beside this one, a
        second tab there) recorded an answer meanwhile."""
        if status != "running":
            return replace(kept.record, status=status), None
        if answers != len(kept.answered):
            return kept.record, runner.resumed(self.store, self.study, kept.record)
        return kept.record, kept.session(self.study)

    def _keep(self, code: str, record: SessionRecord, session: Session) -> None:
        if len(self._kept) > KEPT_AT_MOST:
            self._kept.clear()
        self._kept[code] = Kept(record, frozenset(session.answered), session.attention_failures)

    def _forget(self, code: str) -> None:
        self._kept.pop(code, None)
        self._active.pop(code, None)

    # --- the moves (each runs in a store thread) ---------------------------------------------
    def known(self, code: str) -> str | None:
        """The stored spelling of a link's code (StudyError: two spellings), None: unknown."""
        found = runner.resolve_code(self.store, code, exact_wins=False)
        return found if self.store.codes_like(found) else None

    def visit(self, code: str, asked: int | None = None) -> Standing | None:
        """Where a link's ``code`` stands (:meth:`stand`), None: an unknown code.  The stored
        spelling of a code with a session is kept: it cannot change (a code differing only in
        case is never issued beside one, and a code with a session is never deleted)."""
        found = self._spellings.get(code) or self.known(code)
        if found is None:
            return None
        here = self.stand(found, asked)
        if here.status not in ("fresh", "lapsed") and code not in self._spellings:
            if len(self._spellings) > KEPT_AT_MOST:
                self._spellings.clear()
            self._spellings[code] = found
        return here

    def panel_code(self, recruitment: Recruitment) -> str | None:
        if not (recruitment.participant and recruitment.study):
            return None
        return self.store.code_for_panel(recruitment.participant, recruitment.study)

    def client_key(self, address: str) -> str:
        """What the door's count keeps of a client's address: a keyed hash, never the address."""
        return hmac.new(self._secret, b"door:" + address.encode(), hashlib.sha256).hexdigest()[:16]

    def stand(self, code: str, asked: int | None = None) -> Standing:
        """Where ``code`` (stored spelling) stands now, its session claimed by this server:
        "fresh" (issued, no session yet), "lapsed" (issued and unused for the door's ``lapse_hours``), ..."""
        kept = self._kept.get(code)
        state = self.store.session_state(kept.record.id) if kept is not None else None
        if state is not None:
            record, session = self._checked(kept, *state)
        else:
            if not self.store.has_session(code):
                return Standing(code, "lapsed" if self.store.lapsed(code, self.door.lapse_hours) else "fresh")
            record = self.store.session(code)
            if record.status == "running" and record.id not in self._claimed:
                record, session = runner.resume(self.store, self.study, code)
                self._claimed.add(record.id)
            elif record.status == "running":
                session = runner.resumed(self.store, self.study, record)
        if record.status != "running":
            self._forget(code)
            return Standing(code, record.status, record)
        return self._at(code, record, session, asked)

    def _at(self, code: str, record: SessionRecord, session: Session, asked: int | None) -> Standing:
        """A running session (as read, or as kept) at the step to show."""
        self._keep(code, record, session)
        self._seen(code)
        position = standing(self.study, record.steps, session.position, asked)
        while session.position < position:  # pages read (or consent given) since the last answer
            session.continue_page(agree=True)
        return Standing(code, "running", record, session, position)

    def begin(self, code: str | None, recruitment: Recruitment, *, agree: bool, client: str = "") -> str:
        """The consent given (or refused) on the leading pages: the session is made now, or the
        code's existing session kept (a second tab, a replayed form).  A fresh code counts
        against ``client``'s (its address's) fresh codes this minute: DoorClosed over them."""
        code = code or self.panel_code(recruitment)
        if code is None:  # a fresh code: it, its panel ids and its session made in one transaction
            if not self.store.admit_fresh_code(self.client_key(client), self.door.fresh_codes_per_minute):
                raise DoorClosed(client)
            code = runner.new_code()
            entered = runner.Entered(*runner.start(self.store, self.study, code=code, recruitment=recruitment,
                                                   consented=agree))
        elif self.store.has_session(code):
            return code
        else:
            entered = runner.enter(self.store, self.study, code, consented=agree)
        self._claimed.add(entered.record.id)
        if agree:
            self._keep(code, entered.record, entered.session)  # the next page reads only its state
            self._seen(code)
            log.info("join %s", code)
        else:
            self.store.finish(entered.record, "declined")
            log.info("decline %s", code)
        return code

    def decline(self, code: str, position: int) -> None:
        """A consent page met later in the session refused (only from the page it is at)."""
        here = self.stand(code, position)
        if here.status == "running" and here.position == position:
            self.store.finish(here.record, "declined")
            self._forget(code)
            log.info("decline %s", code)

    def agree(self, code: str, position: int) -> None:
        """A consent page met later in the session agreed to: its time recorded (from its own page)."""
        here = self.stand(code, position)
        if here.status == "running" and here.position == position:
            self.store.consent(here.record)

    def give(self, code: str, position: int, item_id: str, choice: int | None, *, seconds: float,
             timed_out: bool, browser_ms: float | None = None) -> str:
        """Record option ``choice`` (its index as written), posted from the page of ``item_id`` at
        ``position`` ``seconds`` after it was first sent (``browser_ms``: the browser's own time,
        None without JavaScript): "recorded", "timed out",
        "stale" (that page is no longer the current one: not recorded) or the session's end."""
        kept = self._kept.get(code)
        if kept is not None:  # first as kept, without reading: the write checks that nothing changed
            here = self._at(code, kept.record, kept.session(self.study), position)
            outcome = self._give(here, position, item_id, choice, seconds, timed_out, browser_ms,
                                 answers=len(kept.answered))
            if outcome is not None:
                return outcome
        here = self.stand(code, position)  # not kept, or changed meanwhile: as the store has it now
        if here.status != "running":
            return here.status
        return self._give(here, position, item_id, choice, seconds, timed_out, browser_ms)

    def _give(self, here: Standing, position: int, item_id: str, choice: int | None, seconds: float,
              timed_out: bool, browser_ms: float | None, *, answers: int | None = None) -> str | None:
        """:meth:`give` at ``here``; ``answers``: only while the session has that many answers and
        is running, this server's (None: it has not, nothing recorded)."""
        session, code = here.session, here.code
        if session.position != position or session.item is None or session.item.id != item_id:
            return "stale" if answers is None else None
        try:
            value = None if timed_out else answer_value(session.item, session.current, choice)
            answer = runner.give(self.store, here.record, session, value, seconds=seconds, timed_out=timed_out,
                                 browser_ms=browser_ms, answers=answers)
        except AlreadyAnswered:
            return "stale"  # a replayed form, or another tab a moment sooner
        if answer is None:
            return None
        if session.state in runner.ENDED:
            runner.finish_if_done(self.store, here.record, session)
            self._forget(code)
            log.info("%s %s", "finish" if session.state == "done" else "screen out", code)
        else:
            self._keep(code, here.record, session)  # what the store has now: its answer added
        return "timed out" if answer.timed_out else "recorded"

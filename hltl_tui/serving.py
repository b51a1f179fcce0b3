"""``hltl serve study``: the participant's screen in a browser, through textual-serve.

textual-serve (1.1.x; pinned) runs one fixed command per browser connection and reads
only ``fontsize``, ``width`` and ``height`` from the URL, so the routes here are ours,
over its public pieces: :class:`textual_serve.app_service.AppService` runs and relays
one app process, its ``static`` folder holds the browser's terminal (xterm.js).

- ``GET /?participant=CODE`` is the door: a malformed, unknown or case-ambiguous code
  gets a page saying so; a known one gets the terminal page, whose websocket carries a
  one-time ticket for that code (the page never echoes the code into a command).
- ``GET /`` without a code issues a fresh one (``hltl.studies.runner.new_code``) with the
  recruitment panel's ids (``PROLIFIC_PID``, ``STUDY_ID``, ``SESSION_ID``) and redirects to
  its link, which the participant can keep to come back.
- ``GET /ws/TICKET`` starts ``python -m hltl.tui.participant_app --code CODE`` (the study
  file and database in its environment).  A reload of a link stops that link's earlier
  process first (its browser has gone), so its claim is free; a second tab that stays
  open is told "open in another window" by the app, as in the terminal.
- At most ``max_sessions`` app processes run; a visitor over the cap gets a "try again in
  a minute" page (HTTP 503), not a hang.
"""

from __future__ import annotations

import asyncio
import html
import re
import secrets
import shlex
import signal
import sys
from dataclasses import dataclass, field
from pathlib import Path

from aiohttp import WSMsgType, web

__all__ = ["StudyServer", "PANEL_KEYS", "loopback"]

PANEL_KEYS = ("PROLIFIC_PID", "STUDY_ID", "SESSION_ID")  # a recruitment panel's ids in a link
_PANEL_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")
TICKET_SECONDS = 120.0  # a page's ticket is good this long (the page connects at once)
RELOAD_GRACE = 2.0  # how long a new connection waits for its code's old tab to go (a reload)
STOP_SECONDS = 15.0  # how long an old process may take to stop before the new one starts anyway

PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="stylesheet" href="static/css/xterm.css"><script src="static/js/textual.js"></script>
<style>
body {{ background: #0c181f; margin: 0; color: #eee; font-family: sans-serif; }}
.note {{ display: none; position: absolute; top: 40%; width: 100%; text-align: center; font-size: 20px; }}
body.-closed .note {{ display: block; }}
body.-closed .textual-terminal {{ opacity: 0.2; }}
</style></head>
<body><div id="terminal" class="textual-terminal" data-session-websocket-url="{websocket}"
data-font-size="{font_size}"></div>
<div class="note">This page has closed. Your answers are saved: open your link again to continue.</div>
</body></html>
"""
NOTICE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>body {{ font-family: sans-serif; max-width: 40em; margin: 4em auto; line-height: 1.5; }}</style>
</head><body><h1>{title}</h1><p>{text}</p></body></html>
"""


def loopback(host: str) -> bool:
    return host in ("localhost", "::1") or host.startswith("127.")


@dataclass
class _Running:
    """One visitor's app process and the websocket it talks through."""

    code: str
    service: object  # textual_serve.app_service.AppService
    websocket: web.WebSocketResponse
    done: asyncio.Event = field(default_factory=asyncio.Event)  # set once the process has stopped


class StudyServer:
    def __init__(self, study, db: str, *, study_path: str | None, host: str = "127.0.0.1", port: int = 8000,
                 public_url: str | None = None, max_sessions: int = 30, python: str = sys.executable):
        self.study, self.db, self.study_path = study, db, study_path
        self.host, self.port, self.max_sessions, self.python = host, port, max_sessions, python
        self.public_url = (public_url or f"http://{host}:{port}").rstrip("/")
        self.running: list[_Running] = []
        self.tickets: dict[str, tuple[str, float]] = {}
        self._store_lock = asyncio.Lock()
        self._store = None
        from textual_serve.download_manager import DownloadManager

        self.downloads = DownloadManager()

    # --- running ------------------------------------------------------------------------------
    async def serve(self, *, announce=print) -> None:
        """Listen until SIGINT or SIGTERM; ``announce`` gets ``serving <URL>`` once connections
        are accepted."""
        import os

        import textual_serve

        from hltl.tui.participant_app import DB_ENV, STUDY_ENV
        from hltl.studies.store import Store

        os.environ[DB_ENV] = self.db  # each app process reads them from its environment
        if self.study_path:
            os.environ[STUDY_ENV] = str(Path(self.study_path).resolve())
        self._store = Store(self.db)
        app = web.Application()
        app.add_routes([web.get("/", self.door), web.get("/ws/{ticket}", self.connect),
                        web.static("/static", Path(textual_serve.__file__).parent / "static")])
        runner = web.AppRunner(app, handle_signals=False)
        await runner.setup()
        await web.TCPSite(runner, self.host, self.port).start()
        announce(f"serving {self.public_url}/")
        stopped = asyncio.Event()
        loop = asyncio.get_running_loop()
        for signum in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(signum, stopped.set)
        try:
            await stopped.wait()
        finally:
            for visit in list(self.running):
                await visit.websocket.close()
            await asyncio.wait_for(self._all_stopped(), timeout=STOP_SECONDS)
            await runner.cleanup()
            self._store.close()

    async def _all_stopped(self) -> None:
        while self.running:
            await self.running[0].done.wait()

    async def _with_store(self, job):
        """Run ``job(store)`` in a thread (a database call never holds up the other visitors),
        one at a time (the server's one connection)."""
        async with self._store_lock:
            return await asyncio.to_thread(job, self._store)

    # --- the door ----------------------------------------------------------------------------
    async def door(self, request: web.Request) -> web.StreamResponse:
        from hltl.studies.model import StudyError
        from hltl.studies.runner import new_code, resolve_code
        from hltl.studies.store import Recruitment, StoreUnavailable, valid_code

        panel = {key: request.query.get(key) for key in PANEL_KEYS}
        bad = [key for key, value in panel.items() if value is not None and not _PANEL_ID.match(value)]
        if bad:
            return self.notice(400, "This link is not valid", f"The link's {', '.join(bad)} is not valid: "
                               "check that you copied the whole link.")
        code = request.query.get("participant")
        try:
            if code is None:
                code = new_code()
                recruitment = Recruitment(panel["PROLIFIC_PID"], panel["STUDY_ID"], panel["SESSION_ID"])
                await self._with_store(lambda store: store.issue(code, recruitment))
                raise web.HTTPSeeOther(f"?participant={code}")  # relative: a proxy may serve us under a path
            if not valid_code(code):
                return self.notice(400, "This link is not valid", "The participant code in this link is "
                                   "not valid: check that you copied the whole link.")
            found = await self._with_store(lambda store: (resolve_code(store, code, exact_wins=False),
                                                         store.codes_like(code)))
        except StoreUnavailable:
            return self.notice(503, "The study cannot be reached", "The study's database cannot be reached "
                               "right now. Please try again in a minute: your link stays valid.",
                               headers={"Retry-After": "60"})
        except StudyError as error:  # a code in two spellings
            return self.notice(409, "This link needs the researcher", "\n".join(
                d.message for d in error.diagnostics))
        if not found[1]:
            return self.notice(404, "Unknown participant code", "There is no participant with the code in "
                               "this link. Check that you copied the whole link, or ask the researcher.")
        if self._full(found[0]):
            return self.notice(503, "The study is busy", "Many people are taking part right now. Please try "
                               "again in a minute: your link stays valid.", headers={"Retry-After": "60"})
        now = asyncio.get_running_loop().time()
        self.tickets = {t: kept for t, kept in self.tickets.items() if kept[1] > now}  # pages never opened
        ticket = secrets.token_urlsafe(16)
        self.tickets[ticket] = (found[0], now + TICKET_SECONDS)
        websocket = self.public_url.replace("http", "ws", 1) + f"/ws/{ticket}"
        font_size = request.query.get("fontsize", "16")
        page = PAGE.format(title=html.escape(self.study.title), websocket=html.escape(websocket),
                           font_size=int(font_size) if font_size.isdigit() and 8 <= int(font_size) <= 40 else 16)
        return web.Response(text=page, content_type="text/html", headers={"Cache-Control": "no-store"})

    def _full(self, code: str) -> bool:
        """No room for one more process (a reload of a running code takes its old one's place)."""
        return len([v for v in self.running if v.code != code]) >= self.max_sessions

    def notice(self, status: int, title: str, text: str, headers=None) -> web.Response:
        page = NOTICE.format(title=html.escape(title), text=html.escape(text))
        return web.Response(status=status, text=page, content_type="text/html", headers=headers)

    # --- one visitor's app --------------------------------------------------------------------
    async def connect(self, request: web.Request) -> web.WebSocketResponse:
        from textual_serve.app_service import AppService

        code, expires = self.tickets.pop(request.match_info["ticket"], (None, 0.0))
        websocket = web.WebSocketResponse(heartbeat=15)
        await websocket.prepare(request)
        if code is None or expires < asyncio.get_running_loop().time():
            await websocket.close(message=b"this page has expired: open your link again")
            return websocket
        await self._take_over(code)
        if self._full(code):
            await websocket.close(message=b"the study is busy: try again in a minute")
            return websocket
        command = f"exec {shlex.quote(self.python)} -m hltl.tui.participant_app --code {shlex.quote(code)}"
        service = AppService(command, write_bytes=websocket.send_bytes, write_str=websocket.send_str,
                             close=websocket.close, download_manager=self.downloads)
        visit = _Running(code, service, websocket)
        self.running.append(visit)
        try:
            await service.start(_size(request, "width", 80), _size(request, "height", 24))
            await self._relay(websocket, service)
        finally:
            try:
                await service.stop()
            finally:
                self.running.remove(visit)
                visit.done.set()
        return websocket

    async def _take_over(self, code: str) -> None:
        """A reload: the browser closed the old page's websocket as it left, so that page's
        process is stopped (and its claim freed) before the new one starts.  A tab that stays
        open keeps its process; the new one then says "open in another window"."""
        for old in [v for v in self.running if v.code == code]:
            deadline = asyncio.get_running_loop().time() + RELOAD_GRACE
            while not old.websocket.closed and asyncio.get_running_loop().time() < deadline:
                await asyncio.sleep(0.05)
            if old.websocket.closed:
                try:
                    await asyncio.wait_for(old.done.wait(), timeout=STOP_SECONDS)
                except asyncio.TimeoutError:
                    pass

    async def _relay(self, websocket: web.WebSocketResponse, service) -> None:
        """The browser's keys, sizes and focus to the app process (textual-serve's protocol)."""
        async for message in websocket:
            if message.type != WSMsgType.TEXT:
                continue
            kind, data = (message.json() + [None])[:2]
            if kind == "stdin":
                await service.send_bytes(str(data).encode("utf-8"))
            elif kind == "resize" and isinstance(data, dict):
                await service.set_terminal_size(_bounded(data.get("width"), 80), _bounded(data.get("height"), 24))
            elif kind == "ping":
                await websocket.send_json(["pong", data])
            elif kind == "blur":
                await service.blur()
            elif kind == "focus":
                await service.focus()


def _size(request: web.Request, key: str, default: int) -> int:
    return _bounded(request.query.get(key), default)


def _bounded(value, default: int) -> int:
    try:
        return min(max(int(value), 10), 500)
    except (TypeError, ValueError):
        return default

"""The participant's pages: Starlette routes over :class:`hltl.tui.web.engine.Engine`.

- ``GET /`` is the door and every page: ``?participant=CODE`` shows where that code
  stands (``&step=N`` names a page before its next item, so a reload shows the same
  page); without a code a recruitment panel's participant (``PROLIFIC_PID`` +
  ``STUDY_ID``) seen before is sent to their first code, anyone else sees the consent
  page, and nothing is stored until consent is given or refused.  The door issues a
  bounded number of fresh codes per client address and minute (429 over it) and refuses
  codes that lapsed unused (410): :class:`hltl.tui.web.engine.DoorRules`.
- ``POST page`` leaves a page (consent: agree, decline, "are you sure?"), ``POST answer``
  records an answer; both answer with a redirect (303) to ``./?participant=CODE``.
  Every form carries a token the server signed (:mod:`hltl.tui.web.tokens`): a form
  without one (another site's) or with a forged one is refused (400); an answer from a
  page that is no longer current is not recorded and the current page is shown.
- ``GET pictures/NAME`` is a page's picture, from the study's folder: only a name some page
  gives as its ``image``, and only inside that folder (:mod:`hltl.studies.pictures`).
- All links are relative, so a proxy may serve the study under a path.
"""

from __future__ import annotations

import contextlib
import ipaddress
import logging
import os
import re
import secrets
import sys
import time
from pathlib import Path
from urllib.parse import urlencode

from jinja2 import Environment, PackageLoader, select_autoescape
from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import FileResponse, HTMLResponse, RedirectResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from hltl.grammar.errors import HltlError
from hltl.studies.claims import SessionInUse
from hltl.studies.pictures import picture_file
from hltl.studies.store import Recruitment, StoreUnavailable, valid_code
from hltl.tui.study_view import finish_lines
from hltl.tui.web.engine import DoorClosed, DoorRules, Engine, Standing
from hltl.tui.web.steps import formula_html, item_view, page_view
from hltl.tui.web.tokens import Signer, wall_ms

__all__ = ["make_app", "from_environment", "PANEL_KEYS", "STUDY_ENV", "DB_ENV", "SECRET_ENV", "MAX_ENV",
           "PROXY_ENV", "LAPSE_ENV", "DURABLE_ENV", "client_address"]

PANEL_KEYS = ("PROLIFIC_PID", "STUDY_ID", "SESSION_ID")  # a recruitment panel's ids in a link
STUDY_ENV, DB_ENV, SECRET_ENV, MAX_ENV = ("HLTL_SERVE_STUDY", "HLTL_SERVE_DB", "HLTL_SERVE_SECRET",
                                          "HLTL_SERVE_MAX_SESSIONS")
PROXY_ENV, LAPSE_ENV, DURABLE_ENV = "HLTL_SERVE_TRUSTED_PROXY", "HLTL_SERVE_LAPSE_HOURS", "HLTL_SERVE_DURABLE"
SWITCH_SECONDS = 0.0005  # a served process's GIL switch interval (from_environment)
MAX_FORM_BYTES = 4096  # a page's form is a token and two short values
_PANEL_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")
_PLAIN = re.compile(r"^[\x20-\x7e]{0,600}$")  # form values are ours: printable ASCII, short
HEADERS = {"Cache-Control": "no-store", "X-Frame-Options": "DENY", "Referrer-Policy": "no-referrer",
           "Content-Security-Policy": "default-src 'self'; frame-ancestors 'none'; form-action 'self'"}
TIMED_OUT = "Time's up: that question closed, and the study goes on with the next one."
log = logging.getLogger("hltl.serve")


class Refused(Exception):
    """A request answered with a notice page (status, title, text)."""

    def __init__(self, status: int, title: str, text: str, headers: dict | None = None):
        super().__init__(title)
        self.status, self.title, self.text, self.headers = status, title, text, headers or {}


BAD_LINK = "This link is not valid"
BUSY = Refused(503, "The study is busy", "Many people are taking part right now. Please try again in a "
               "minute: your link stays valid.", {"Retry-After": "60"})
UNREACHABLE = Refused(503, "The study cannot be reached", "The study's database cannot be reached right "
                      "now. Please try again in a minute: your link stays valid.", {"Retry-After": "60"})
TOO_MANY = Refused(429, "Too many new sessions from here", "Many people have started this study from your "
                   "network in the last minute. Please wait a minute, then open your study link again.",
                   {"Retry-After": "60"})
LAPSED = Refused(410, "This link has expired", "This link was not used within a day, so it has expired. Open "
                 "the study's link on the website where you found the study again to take part.")
EXPIRED = Refused(400, "This page has expired", "This form was not sent by this study's page. Open your "
                  "study link again to continue.")


def make_app(study, db: str, *, secret: bytes, max_sessions: int = 300, door: DoorRules = DoorRules(),
             durable: bool = True) -> Starlette:
    """The ASGI app of one server process (one store connection, opened at startup; ``durable``:
    each answer's commit waits for the disk, :class:`hltl.studies.database.Database`)."""
    pages = Pages(study, db, secret, max_sessions, door, durable)
    return Starlette(routes=[Route("/", pages.door), Route("/page", pages.page, methods=["POST"]),
                             Route("/answer", pages.answer, methods=["POST"]),
                             Route("/pictures/{name:path}", pages.picture),
                             Mount("/static", StaticFiles(packages=[("hltl.tui.web", "static")]))],
                     lifespan=pages.lifespan)


def from_environment() -> Starlette:
    """The app as each uvicorn worker builds it (``factory=True``): the study, database and
    secret come from the environment the server set (a URL's password stays out of argv)."""
    from hltl.tui.study_view import read_study

    # A store thread, back from the database, waits for the event loop to let go of the GIL: at
    # most Python's 5 ms by default, 0.5 ms here (200 participants: commit p95 190 -> 52 ms and
    # 360 -> 200 ms in two runs on a loaded machine, for about a tenth more CPU).
    sys.setswitchinterval(SWITCH_SECONDS)

    door = DoorRules(lapse_hours=float(os.environ.get(LAPSE_ENV) or DoorRules.lapse_hours),
                     trusted_proxy=os.environ.get(PROXY_ENV) or None)
    return make_app(read_study(os.environ.get(STUDY_ENV) or None), os.environ[DB_ENV],
                    secret=bytes.fromhex(os.environ[SECRET_ENV]), max_sessions=int(os.environ.get(MAX_ENV, 300)),
                    door=door, durable=os.environ.get(DURABLE_ENV) == "1")


class Pages:
    def __init__(self, study, db: str, secret: bytes, max_sessions: int, door: DoorRules, durable: bool):
        self.study, self.db, self.secret, self.max_sessions, self.rules = study, db, secret, max_sessions, door
        self.durable = durable
        self.signer = Signer(secret)
        self.folder = Path(study.filename).parent  # where the pages' pictures are
        self.pictures = frozenset(page.image for page in study.pages if page.image)
        self.engine: Engine | None = None
        # compiled once: the package's templates do not change while it serves (no stat per request)
        self.templates = Environment(loader=PackageLoader("hltl.tui.web", "templates"), auto_reload=False,
                                     autoescape=select_autoescape(default=True), trim_blocks=True, lstrip_blocks=True)
        self.templates.filters["formula"] = formula_html
        self._views: dict[tuple, dict] = {}  # a page's or a shown item's view: the study does not change

    @contextlib.asynccontextmanager
    async def lifespan(self, _app):
        """One store connection per process, opened as it starts, closed (claims let go) as it stops."""
        self.engine = Engine(self.study, self.db, self.secret, max_sessions=self.max_sessions, door=self.rules,
                             durable=self.durable)
        try:
            yield
        finally:
            self.engine.close()

    # --- GET: the door and every page --------------------------------------------------------
    async def door(self, request: Request) -> Response:
        try:
            return await self._door(request)
        except Refused as refused:
            return self.notice(refused)

    async def _door(self, request: Request) -> Response:
        query = request.query_params
        recruitment = panel(query)
        asked = _number(query.get("step"))
        code = query.get("participant")
        engine = self.engine
        async with self.guarded():
            if code is None:
                found = await engine.call(engine.panel_code, recruitment)
                if found is not None:  # the same panel participant: their first session back
                    return see(found)
                return await self._fresh(request, None, recruitment, asked)
            if not valid_code(code):
                raise Refused(400, BAD_LINK, "The participant code in this link is not valid: check that "
                              "you copied the whole link.")
            here = await engine.call(engine.visit, code, asked)  # one trip to the store's thread
            if here is None:
                raise Refused(404, "Unknown participant code", "There is no participant with the code in "
                              "this link. Check that you copied the whole link, or ask the researcher.")
            if here.status == "lapsed":
                raise LAPSED
            if here.status == "fresh":
                return await self._fresh(request, here.code, recruitment, asked)
        if here.status != "running":
            return self.ended(here)
        return self.step(request, here)

    async def _fresh(self, request: Request, code: str | None, recruitment: Recruitment, asked) -> Response:
        """Before any session: the leading pages up to consent (a study without consent starts
        at once); over the cap, "try again in a minute"."""
        engine = self.engine
        if await engine.call(engine.full, code):
            raise BUSY
        if not engine.lead:
            return see(await engine.call(engine.begin, code, recruitment, agree=True,
                                         client=client_address(request, self.rules.trusted_proxy)))
        position = asked if asked is not None and asked < len(engine.lead) else 0
        token = self.signer.sign(k="lead", c=code or "", p=list(_panel_values(recruitment)), s=position)
        return self.render("page.html", self.page_view(engine.lead[position].id), token=token,
                           confirming=request.query_params.get("confirm") == "1")

    def step(self, request: Request, here: Standing) -> Response:
        session, position = here.session, here.position
        step = here.record.steps[position] if position < len(here.record.steps) else None
        notice = TIMED_OUT if request.query_params.get("notice") == "timeout" else None
        if step is None:  # nothing left to show (a study without items): its end
            return self.ended(Standing(here.code, "completed"))
        if step.kind == "page":
            token = self.signer.sign(k="page", c=here.code, s=position)
            return self.render("page.html", self.page_view(step.id),
                               token=token, notice=notice, confirming=request.query_params.get("confirm") == "1")
        item = self.study.item(step.id)
        sent = self.engine.first_shown(here.record, position, wall_ms())
        answered, total = session.progress()
        view = self.viewed(("item", step), lambda: item_view(self.study, item, step))
        remaining = None if item.time_limit is None else max(int(item.time_limit * 1000) - (wall_ms() - sent), 0)
        token = self.signer.sign(k="item", c=here.code, s=position, i=item.id, t=sent)
        missing = request.query_params.get("missing") == "1"
        return self.render("item.html", view, token=token, notice=notice, number=answered + 1,
                           total=total, remaining_ms=remaining,
                           error="Choose one of the options, then Next." if missing else None)

    def ended(self, here: Standing) -> Response:
        """The end page: thanks, and the study's code and address for that end (``completion``,
        ``no_consent``, ``screen_out``), the address followed after a few seconds."""
        link = self.study.end_link(here.status)
        if here.status == "declined":
            text = ["You chose not to take part. Thank you for your time: nothing more is asked of you"
                    + (", and you can close this page." if not link else ".")]
        else:
            text = [finish_lines(here.status, None, None)]
        return self.render("end.html", {"kind": "end"}, status=here.status, text=text, completion=link,
                           code_label="Your completion code" if here.status == "completed" else "Your code")

    async def picture(self, request: Request) -> Response:
        """A page's picture; anything else (another file, a way out of the folder) is not found."""
        name = request.path_params["name"]
        file = picture_file(self.folder, name) if name in self.pictures else None
        if file is None:
            return self.notice(Refused(404, "No such picture", "This study has no picture of that name."))
        return FileResponse(file, headers={"Cache-Control": "public, max-age=3600",
                                           "X-Content-Type-Options": "nosniff"})

    # --- POST: leaving a page ----------------------------------------------------------------
    async def page(self, request: Request) -> Response:
        try:
            form, token = await self.posted(request, ("page", "lead"))
            choice = form.get("choice", "next")
            if choice not in ("next", "agree", "decline", "sure", "back"):
                raise Refused(400, "This form is not valid", "Open your study link again to continue.")
            async with self.guarded():
                return await self._leave(token, choice, client_address(request, self.rules.trusted_proxy))
        except Refused as refused:
            return self.notice(refused)

    async def _leave(self, token: dict, choice: str, client: str) -> Response:
        engine, code, position = self.engine, token["c"] or None, token["s"]
        recruitment = Recruitment(*(value or None for value in token.get("p", (None,) * 3)))
        if choice in ("decline", "back"):
            return see(code, step=position, confirm=choice == "decline", panel=recruitment)
        if token["k"] == "lead":
            consent = self.study.page(engine.lead[position].id).kind == "consent"
            if not consent:
                return see(code, step=position + 1, panel=recruitment)
            if choice != "sure" and await engine.call(engine.full, code):
                raise BUSY
            code = await engine.call(engine.begin, code, recruitment, agree=choice != "sure", client=client)
            return see(code, step=position + 1 if choice != "sure" else None)
        if choice == "sure":
            await engine.call(engine.decline, code, position)
            return see(code)
        if choice == "agree":
            await engine.call(engine.agree, code, position)
        here = await engine.call(engine.stand, code, position)
        return see(code, step=position + 1 if here.status == "running" and here.position == position else None)

    # --- POST: an answer ---------------------------------------------------------------------
    async def answer(self, request: Request) -> Response:
        """Record the answer; the redirect's ``Server-Timing: commit`` says how long from this
        handler's start to the answer committed (what the load test reports): with the wait for
        a store thread behind other requests, without the time the request waited in the
        socket and the event loop before uvicorn handed it here (Locust's end-to-end figure has
        that)."""
        arrived = time.perf_counter()
        try:
            form, token = await self.posted(request, ("item",))
            timed_out = form.get("timeout") == "1"
            choice = _number(form.get("choice"))
            item = self.study.item(token["i"])
            count = 2 if item.kind == "preference" else len(item.options)
            if choice is None and not timed_out:
                return see(token["c"], step=token["s"], missing=True)
            if choice is not None and choice >= count:
                raise Refused(400, "This answer is not valid", "Open your study link again to continue.")
            engine, code, position = self.engine, token["c"], token["s"]
            seconds = max(wall_ms() - int(token["t"]), 0) / 1000.0
            browser_ms = _number(form.get("browser_ms"))  # the script's; None without JavaScript
            async with self.guarded():
                outcome = await engine.call(lambda: engine.give(code, position, item.id, choice, seconds=seconds,
                                                                timed_out=timed_out, browser_ms=browser_ms))
            moved = see(code, notice="timeout" if outcome == "timed out" else None)
            moved.headers["Server-Timing"] = f"commit;dur={(time.perf_counter() - arrived) * 1000:.1f}"
            return moved
        except Refused as refused:
            return self.notice(refused)

    # --- shared ------------------------------------------------------------------------------
    async def posted(self, request: Request, kinds: tuple[str, ...]) -> tuple[dict, dict]:
        """The form's values and its verified token; Refused for anything not from our page."""
        length = request.headers.get("content-length")
        if length is None or not length.isdigit() or int(length) > MAX_FORM_BYTES:
            raise Refused(413, "This form is too large", "Open your study link again to continue.")
        async with request.form(max_files=0, max_fields=10) as form:
            values = {key: value for key, value in form.items() if isinstance(value, str)}
        if any(not _PLAIN.match(value) for value in values.values()):
            raise Refused(400, "This form is not valid", "Open your study link again to continue.")
        token = self.signer.read(values.get("token"))
        if token is None or token.get("k") not in kinds:
            raise EXPIRED
        return values, token

    @contextlib.asynccontextmanager
    async def guarded(self):
        """The store's troubles as pages: unreachable (503), a session another computer holds
        (409), a code in two spellings (409)."""
        try:
            yield
        except StoreUnavailable:
            raise UNREACHABLE from None
        except DoorClosed:
            raise TOO_MANY from None
        except SessionInUse:
            raise Refused(409, "Your session is open elsewhere", "Your session is open on another "
                          "computer. Continue there, or close it and open your link here again.") from None
        except HltlError as error:
            raise Refused(409, "This link needs the researcher", "\n".join(
                d.message for d in error.diagnostics)) from None

    def page_view(self, page_id: str) -> dict:
        return self.viewed(("page", page_id), lambda: page_view(self.study, self.study.page(page_id)))

    def viewed(self, key: tuple, make) -> dict:
        """A view made once (formulas parsed and printed once, not on every request); the
        templates only read it.  Bounded: shuffled options make a view per order shown."""
        view = self._views.get(key)
        if view is None:
            if len(self._views) > 10_000:
                self._views.clear()
            view = self._views[key] = make()
        return view

    def render(self, template: str, view: dict, *, status_code: int = 200, headers: dict | None = None,
               **extra) -> HTMLResponse:
        page = self.templates.get_template(template).render(study=self.study, view=view, **extra)
        return HTMLResponse(page, status_code=status_code, headers={**HEADERS, **(headers or {})})

    def notice(self, refused: Refused) -> HTMLResponse:
        return self.render("notice.html", {"kind": "notice"}, status_code=refused.status,
                           headers=refused.headers, heading=refused.title, text=refused.text)


def see(code: str | None, *, step: int | None = None, confirm: bool = False, missing: bool = False,
        notice: str | None = None, panel: Recruitment | None = None) -> RedirectResponse:
    """303 to the participant's page (relative: a proxy may serve the study under a path)."""
    query = {"participant": code} if code else dict(zip(PANEL_KEYS, _panel_values(panel or Recruitment())))
    query = {key: value for key, value in query.items() if value}
    query.update({key: value for key, value in (("step", step), ("confirm", 1 if confirm else None),
                                                ("missing", 1 if missing else None), ("notice", notice))
                  if value is not None})
    return RedirectResponse("./?" + urlencode(query), status_code=303, headers={"Cache-Control": "no-store"})


def client_address(request: Request, trusted_proxy: str | None) -> str:
    """The participant's address: the peer's, or, when the peer is the proxy the server was told
    to trust, the address that proxy put last in ``X-Forwarded-For`` (anyone else could write
    that header, so it is believed from that proxy only)."""
    peer = request.client.host if request.client else ""
    forwarded = request.headers.get("x-forwarded-for", "")
    if trusted_proxy is None or peer != trusted_proxy or not forwarded.strip():
        return peer
    last = forwarded.split(",")[-1].strip()
    try:
        return str(ipaddress.ip_address(last))
    except ValueError:
        return peer


def panel(query) -> Recruitment:
    values = [query.get(key) for key in PANEL_KEYS]
    bad = [key for key, value in zip(PANEL_KEYS, values) if value is not None and not _PANEL_ID.match(value)]
    if bad:
        raise Refused(400, BAD_LINK, f"The link's {', '.join(bad)} is not valid: check that you copied the "
                      "whole link.")
    return Recruitment(*values)


def _panel_values(recruitment: Recruitment) -> tuple:
    return recruitment.participant, recruitment.study, recruitment.session


def _number(text: str | None) -> int | None:
    return int(text) if text is not None and text.isdigit() and len(text) <= 6 else None


def new_secret() -> str:
    return secrets.token_hex(32)

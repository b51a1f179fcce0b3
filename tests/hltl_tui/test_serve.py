"""``hltl serve study``: the door, links and codes, reloads, the cap, and a server killed mid-study;
30 scripted participants at once on loopback (the load figures print with ``-s``)."""

from __future__ import annotations

import asyncio
import json
import os
import re
import statistics
import time

import aiohttp
import pytest

from hltl.studies.store import Store

from tests.hltl_tui.served import ITEMS, SERVED_STUDY, AnswerWatch, Server, Visitor, alive, read_answers
from tests.cli import hltl_process as hltl  # `hltl serve` as a process: it listens, and sets its environment

SETTLE = 0.45  # a little over the participant screen's 0.3 s: keys sooner are taken as a double press


@pytest.fixture
def served(tmp_path):
    study = tmp_path / "served.yaml"
    study.write_text(SERVED_STUDY, encoding="utf-8")
    return study, tmp_path / "served.db"


@pytest.fixture(params=["sqlite", "postgresql"])
def served_either(request, served):
    """The served study over each kind of store: an SQLite file, a real PostgreSQL server's
    database (several serving machines can share one)."""
    study, db = served
    if request.param == "postgresql":
        db = request.getfixturevalue("postgres_cluster").new_database()
    return study, db


def run(coroutine, timeout: float):
    """Run a test's visitors in one event loop, bounded in time."""
    async def bounded():
        async with aiohttp.ClientSession() as http:
            return await asyncio.wait_for(coroutine(http), timeout)
    return asyncio.run(bounded())


async def take_part(visitor: Visitor, watch: AnswerWatch, latencies: list[float]) -> None:
    """Consent, then option 1 for every item; each key-to-recorded time goes to ``latencies``.
    Resumes where the database says it stopped, so it works again after a reconnect."""
    if watch.count(visitor.code) < ITEMS:
        await first_answer(visitor, watch)
    while watch.count(visitor.code) < ITEMS:
        given = watch.count(visitor.code)
        await asyncio.sleep(SETTLE)
        sent = await visitor.press("1")
        if await _recorded(visitor, watch, given + 1, 15.0):
            latencies.append(max(watch.seen[_last(watch, visitor.code)] - sent, 0.0))


async def first_answer(visitor: Visitor, watch: AnswerWatch) -> None:
    """Past the consent page (or straight at the first open item, after a resume): Enter agrees
    on the page and does nothing on an item (no option is chosen yet); 1 answers an item."""
    given = watch.count(visitor.code)
    while watch.count(visitor.code) == given:
        await visitor.press("\r")
        await asyncio.sleep(SETTLE)
        await visitor.press("1")
        await _recorded(visitor, watch, given + 1, 3.0)


async def _recorded(visitor: Visitor, watch: AnswerWatch, count: int, within: float) -> bool:
    deadline = time.monotonic() + within
    while watch.count(visitor.code) < count:
        if time.monotonic() > deadline:
            return False
        if visitor.socket.closed:
            raise ConnectionError(visitor.code)
        await asyncio.sleep(0.01)
    return True


def _last(watch: AnswerWatch, code: str):
    return max((key for key in watch.seen if key[0] == code), key=watch.seen.get)


def stored(db) -> list[tuple]:
    return read_answers(db)


def statuses(db) -> dict[str, str]:
    with Store(db, create=False) as store:
        return {s["participant"]: s["status"] for s in store.sessions()}


def figures(latencies: list[float]) -> dict:
    ordered = sorted(latencies)
    return {"answers": len(ordered), "median_ms": round(1000 * statistics.median(ordered)),
            "p95_ms": round(1000 * ordered[int(0.95 * (len(ordered) - 1))]), "max_ms": round(1000 * ordered[-1])}


def report(name: str, data: dict) -> None:
    """The figures on stdout (``pytest -s``), and in $HLTL_LOAD_REPORT if set."""
    print(f"\n{name}: {json.dumps(data)}")
    if os.environ.get("HLTL_LOAD_REPORT"):
        with open(os.environ["HLTL_LOAD_REPORT"], "a", encoding="utf-8") as out:
            out.write(json.dumps({name: data}) + "\n")


# --- the door -------------------------------------------------------------------------------------


def test_the_door_refuses_bad_links_and_issues_fresh_codes_with_panel_ids(served):
    study, db = served

    async def visits(http):
        with Server(study, db) as server:
            answers = {}
            for query in ("participant=P-NOBODY", "participant=bad%20code", "participant=x;rm", "PROLIFIC_PID=a%20b"):
                async with http.get(server.url + "?" + query) as response:
                    answers[query] = (response.status, await response.text())
            async with http.get(server.url + "?PROLIFIC_PID=5f3a&STUDY_ID=st1&SESSION_ID=se9",
                                allow_redirects=False) as response:
                answers["fresh"] = (response.status, response.headers["Location"])
            return answers

    answers = run(visits, 120)
    assert answers["participant=P-NOBODY"][0] == 404 and "no participant" in answers["participant=P-NOBODY"][1]
    assert all(answers[q][0] == 400 and "not valid" in answers[q][1]
               for q in ("participant=bad%20code", "participant=x;rm", "PROLIFIC_PID=a%20b"))
    status, location = answers["fresh"]
    code = location.split("participant=")[1]
    assert status == 303 and len(code) == len("P-XXXX-XXXX-XXXX-XXXX")
    with Store(db, create=False) as store:
        assert store.codes_like(code.lower()) == [code]
        recruited = store.recruitment(code)
        assert (recruited.participant, recruited.study, recruited.session) == ("5f3a", "st1", "se9")


def test_a_study_file_that_does_not_check_stops_the_server_before_it_listens(served, tmp_path):
    study, db = served
    study.write_text(SERVED_STUDY.replace("correct: 0}", "correct: 5}"), encoding="utf-8")
    result = hltl("serve", "study", study, "--db", db, "--port", "1", check_rc=1, timeout=60)
    assert f"{study}:" in result.stderr and "items[2].correct" in result.stderr
    assert "serving" not in result.stdout and "Traceback" not in result.stderr


def test_behind_a_proxy_at_a_path_the_pages_links_stay_under_that_path(served):
    """A proxy serving the study at /study/ (and passing the rest on): the page loaded its
    scripts from /static and the door sent a new participant to /?participant=..., both
    outside the proxy's path."""
    study, db = served

    async def visits(http):
        with Server(study, db, public_path="/study") as server:
            async with http.get(server.url + "?PROLIFIC_PID=5f3a", allow_redirects=False) as response:
                location = response.headers["Location"]
            async with http.get(server.url + location) as response:
                page = await response.text()
            return location, page

    location, page = run(visits, 120)
    assert location.startswith("?participant=P-")  # relative: /study/?PROLIFIC_PID=... -> /study/?participant=...
    assert 'href="static/css/xterm.css"' in page and 'src="static/js/textual.js"' in page
    assert re.search(r'data-session-websocket-url="ws://127\.0\.0\.1:\d+/study/ws/', page)


def test_a_host_other_than_loopback_is_warned_about(served):
    study, db = served
    result = hltl("serve", "study", study, "--db", db, "--host", "192.0.2.1", "--port", "8000", check_rc=1)
    assert "warning: listening on 192.0.2.1: other machines can reach this study" in result.stderr
    assert "cannot listen on 192.0.2.1:8000" in result.stderr  # a documentation address: not this machine


@pytest.mark.parametrize("args, words", [(("--port", "99999"), "must be at most 65535"),
                                         (("--public-url", "example.org/study"), "http:// or https://")])
def test_a_port_or_public_url_that_cannot_work_is_a_usage_error(served, args, words):
    study, db = served
    result = hltl("serve", "study", study, "--db", db, *args, check_rc=2)
    assert words in result.stderr and "Traceback" not in result.stderr and "serving" not in result.stdout


def test_a_reload_takes_over_a_second_tab_is_refused_and_a_finished_code_shows_its_end(served_either):
    study, db = served_either

    async def visits(http):
        async with AnswerWatch(db) as watch:
            with Server(study, db) as server:
                first = await Visitor(http, server.url).open()
                code, link = first.code, first.link
                await first_answer(first, watch)
                other = await Visitor(http, link).open()  # a second tab while the first is open
                await other.until(lambda: other.shows("open in another window"))
                await other.close()
                await first.close()  # the page reloads: its websocket goes first
                again = await Visitor(http, link).open()
                await take_part(again, watch, [])
                await again.until(lambda: again.shows("C0MPL3TE"))  # the completion code
                await asyncio.sleep(SETTLE)
                await again.press("\r")  # the button back to the panel has the focus: the browser opens it
                await again.until(lambda: ["open_url", {"url": "https://panel.example/done", "new_tab": True}]
                                  in again.said)
                await again.close()
                back = await Visitor(http, link).open()  # a finished code: its end again
                await back.until(lambda: back.shows("C0MPL3TE"))
                await back.close()
                return code

    code = run(visits, 240)
    assert statuses(db) == {code: "completed"}
    assert sorted(row[1] for row in stored(db)) == ["att", "obj.hierarchical", "obj.standard", "pref"]


def test_over_the_cap_a_visitor_is_asked_to_try_again_in_a_minute(served):
    study, db = served

    async def visits(http):
        with Server(study, db, max_sessions=1) as server:
            first = await Visitor(http, server.url).open()
            async with http.get(server.url) as response:
                busy = (response.status, response.headers.get("Retry-After"), await response.text())
            await first.close()
            await asyncio.sleep(1.0)
            second = await Visitor(http, server.url).open()  # room again once the first has gone
            await second.close()
            return busy

    status, retry, text = run(visits, 120)
    assert status == 503 and retry == "60" and "try again in a minute" in text


# --- thirty at once, and a server killed half-way ---------------------------------------------------------


PARTICIPANTS = 30
ORPHANS_GO = 30.0  # s: the apps of a killed server quit by themselves (about 1-4 s; 2 cores, shared)


@pytest.mark.slow  # thirty served participants: minutes on 2 shared cores
def test_thirty_participants_at_once_lose_and_duplicate_nothing(served):
    study, db = served
    latencies: list[float] = []

    async def visits(http):
        async with AnswerWatch(db) as watch:
            with Server(study, db) as server:
                started = time.monotonic()
                visitors = await asyncio.gather(*(Visitor(http, server.url).open(timeout=180)
                                                  for _ in range(PARTICIPANTS)))
                opened = time.monotonic() - started
                await asyncio.gather(*(take_part(v, watch, latencies) for v in visitors))
                for visitor in visitors:
                    await visitor.close()
                return [v.code for v in visitors], opened, time.monotonic() - started

    codes, opened, took = run(visits, 600)
    rows = stored(db)
    assert len(rows) == PARTICIPANTS * ITEMS == len({(r[0], r[1]) for r in rows})
    assert statuses(db) == dict.fromkeys(codes, "completed")
    report("load", {**figures(latencies), "participants": PARTICIPANTS, "open_s": round(opened, 1),
                    "total_s": round(took, 1)})


@pytest.mark.slow  # thirty served participants: minutes on 2 shared cores
def test_a_server_killed_half_way_loses_nothing_and_everyone_resumes_from_their_link(served):
    study, db = served
    latencies: list[float] = []
    seen = {}

    async def visits(http):
        async with AnswerWatch(db) as watch:
            server = Server(study, db).start()
            try:
                visitors = await asyncio.gather(*(Visitor(http, server.url).open(timeout=180)
                                                  for _ in range(PARTICIPANTS)))
                tasks = [asyncio.create_task(take_part(v, watch, latencies)) for v in visitors]
                half = PARTICIPANTS * ITEMS // 2
                while len(watch.seen) < half:
                    await asyncio.sleep(0.02)
                children = server.kill()
                killed_at = time.monotonic()
                seen["before"] = stored(db)
                while any(alive(pid) for pid in children) and time.monotonic() - killed_at < ORPHANS_GO:
                    await asyncio.sleep(0.05)
                seen["orphans"] = [pid for pid in children if alive(pid)]
                seen["orphans_gone_s"] = round(time.monotonic() - killed_at, 2)
                await asyncio.gather(*tasks, return_exceptions=True)  # their pages have closed
                with Store(db, create=False) as store:
                    seen["held"] = store.held_elsewhere()
                server.start()  # on the same port: the links stay good
                restarted = time.monotonic()
                again = await asyncio.gather(*(Visitor(http, v.link).open(timeout=180) for v in visitors))
                await asyncio.gather(*(take_part(v, watch, latencies) for v in again))
                seen["resumed_s"] = round(time.monotonic() - restarted, 1)
                for visitor in again:
                    await visitor.close()
                return [v.code for v in visitors], len(children)
            finally:
                server.stop()

    codes, children = run(visits, 900)
    assert seen["orphans"] == [] and seen["held"] == set()  # no app outlived its server with a claim
    rows = stored(db)
    assert rows[:len(seen["before"])] == seen["before"]  # everything recorded before the kill is kept
    assert len(rows) == PARTICIPANTS * ITEMS == len({(r[0], r[1]) for r in rows})
    assert statuses(db) == dict.fromkeys(codes, "completed")
    report("kill -9", {"recorded_before_kill": len(seen["before"]), "apps_at_kill": children,
                       "orphans_gone_s": seen["orphans_gone_s"], "all_resumed_and_done_s": seen["resumed_s"],
                       **figures(latencies)})

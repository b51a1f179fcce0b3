"""The participant's pages (``hltl.tui.web``) through their routes, as a browser without
JavaScript uses them (Starlette's TestClient, the app in this process): consent before any
row, panel participants getting their session back, a whole study, reloads, two tabs,
stale and replayed forms, bad input, time, the cap; over SQLite and a real PostgreSQL.  The
formulas' shipped font, and a page's picture served from the study's folder and nowhere else."""

from __future__ import annotations

import re

import pytest
from starlette.testclient import TestClient

from hltl.studies.study_file import load_study
from hltl.studies.store import Store
from hltl.tui.web.app import make_app

from tests.hltl_tui.served import ITEMS, SERVED_STUDY, TIMED_STUDY, Participant, operator_characters, read_answers

SECRET = b"test secret"


@pytest.fixture(params=["sqlite", "postgresql"])
def db(request, tmp_path):
    if request.param == "postgresql":
        return request.getfixturevalue("postgres_cluster").new_database()
    return str(tmp_path / "served.db")


@pytest.fixture
def sqlite_db(tmp_path):
    return str(tmp_path / "served.db")


def client(db, text: str = SERVED_STUDY, **options) -> TestClient:
    app = make_app(load_study(text, filename="served.yaml"), db, secret=SECRET, **options)
    return TestClient(app, base_url="http://127.0.0.1")


def rows(db, table: str) -> int:
    with Store(db, create=False) as store:
        return len(store.db.all(f"SELECT * FROM {table}"))


PANEL = "./?PROLIFIC_PID=5f3a&STUDY_ID=st1&SESSION_ID=se9"


def test_consent_comes_before_any_row_and_the_same_panel_participant_gets_their_session_back(db):
    with client(db) as http:
        visitor = Participant(http, PANEL).open()
        assert visitor.status == 200 and visitor.heading == "Hello" and visitor.shows("I agree")
        visitor.open()  # a reload of the consent page: still nothing stored
        assert rows(db, "participants") == rows(db, "sessions") == 0
        visitor.agree()
        code = visitor.code
        assert visitor.heading == "How to read the formulas" and code.startswith("P-")
        with Store(db, create=False) as store:
            recruited = store.recruitment(code)
            assert (recruited.participant, recruited.study, recruited.session) == ("5f3a", "st1", "se9")
            assert store.session(code).status == "running"
        again = Participant(http, "./?PROLIFIC_PID=5f3a&STUDY_ID=st1&SESSION_ID=other").open()
        assert again.code == code and again.heading == "How to read the formulas"
        assert rows(db, "recruitment") == rows(db, "sessions") == 1


def test_a_whole_study_by_forms_ends_on_the_completion_code_and_link(db):
    with client(db) as http:
        visitor = Participant(http, PANEL).open().take_part()
        assert visitor.heading == "Thank you" and visitor.shows("C0MPL3TE")
        assert 'href="https://panel.example/done"' in visitor.page
        back = Participant(http, visitor.link).open()  # a finished code: its end again
        assert back.heading == "Thank you" and back.shows("C0MPL3TE")
    with Store(db, create=False) as store:
        assert store.session(visitor.code).status == "completed"
    assert sorted(row[1] for row in read_answers(db)) == ["att", "obj.hierarchical", "obj.standard", "pref"]


def test_a_reload_resumes_two_tabs_show_the_current_step_and_a_stale_or_replayed_form_records_nothing(db):
    with client(db) as http:
        first = Participant(http, PANEL).open().agree().post("page", choice="next")
        assert first.heading == f"Question 1 of {ITEMS}"
        reloaded = Participant(http, first.link).open()
        assert reloaded.heading == f"Question 1 of {ITEMS}" and reloaded.token == first.token
        stale_token = first.token
        first.answer(1)
        assert first.heading == f"Question 2 of {ITEMS}"
        second_tab = Participant(http, "./?participant=" + first.code).open()
        assert second_tab.heading == f"Question 2 of {ITEMS}"
        replay = http.post("answer", data={"token": stale_token, "choice": "0"}, follow_redirects=False)
        assert replay.status_code == 303 and replay.headers["location"] == f"./?participant={first.code}"
        second_tab.answer(0)
        first.answer(0)  # a page made stale by the other tab: not recorded, the current one shown
        assert first.heading == f"Question 3 of {ITEMS}"
    answers = read_answers(db)
    assert len(answers) == 2 and answers[0][2] in ("standard", "hierarchical")


def test_two_workers_on_one_database_each_go_on_from_the_answers_the_other_recorded(db):
    """Each worker keeps what it read of a session; an answer another worker recorded meanwhile
    is seen at the next request (the page after it, and the older form stale), never shown again."""
    with client(db) as one, client(db) as two:
        here = Participant(one, PANEL).open().agree().post("page", choice="next")
        assert here.heading == "Question 1 of 4"
        old_form = here.token
        there = Participant(two, here.link).open().answer(0)  # item 1, through the other worker
        assert there.heading == "Question 2 of 4"
        assert Participant(one, here.link).open().heading == "Question 2 of 4"
        here.answer(0)  # worker one's page of item 1, posted after worker two recorded it: stale
        assert here.heading == "Question 2 of 4" and len(read_answers(db)) == 1
        assert here.token != old_form
        here.answer(0)  # item 2 through worker one; then worker two goes on from item 3
        assert Participant(two, here.link).open().heading == "Question 3 of 4"
        there.open().take_part()
        assert there.heading == "Thank you" and Participant(one, here.link).open().heading == "Thank you"
    assert len(read_answers(db)) == ITEMS


def test_forms_posted_at_once_are_each_recorded_once_on_the_stores_threads(db):
    """With PostgreSQL a server's store calls run on several threads, a connection each: six
    participants' answers posted at once, each form four times (a double click, a replay),
    are recorded once each, and every participant goes on to the next question."""
    import asyncio
    from urllib.parse import urlencode

    with client(db) as http:
        people = [Participant(http, f"./?PROLIFIC_PID=p{k}&STUDY_ID=st1").open().agree().post("page", choice="next")
                  for k in range(6)]
    assert {person.heading for person in people} == {"Question 1 of 4"}
    app = make_app(load_study(SERVED_STUDY, filename="served.yaml"), db, secret=SECRET)

    async def post(form: dict) -> int:  # one POST straight to the ASGI app: its status
        body = urlencode(form).encode()
        scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "POST",
                 "scheme": "http", "path": "/answer", "raw_path": b"/answer", "query_string": b"", "root_path": "",
                 "headers": [(b"host", b"127.0.0.1"), (b"content-type", b"application/x-www-form-urlencoded"),
                             (b"content-length", str(len(body)).encode())],
                 "client": ("127.0.0.1", 50000), "server": ("127.0.0.1", 80)}
        sent, started = [{"type": "http.request", "body": body, "more_body": False}], []

        async def receive():
            return sent.pop() if sent else await asyncio.Event().wait()

        async def send(message):
            if message["type"] == "http.response.start":
                started.append(message["status"])

        await app(scope, receive, send)
        return started[0]

    async def post_at_once() -> list[int]:
        async with app.router.lifespan_context(app):
            return await asyncio.gather(*(post({"token": person.token, "choice": "0"})
                                          for person in people for _ in range(4)))

    assert set(asyncio.run(post_at_once())) == {303}
    assert sorted(row[0] for row in read_answers(db)) == sorted(person.code for person in people)
    with client(db) as http:
        assert {Participant(http, person.link).open().heading for person in people} == {"Question 2 of 4"}


def test_declining_asks_once_then_speaks_to_the_participant_and_is_counted(sqlite_db):
    with client(sqlite_db) as http:
        visitor = Participant(http, PANEL).open().post("page", choice="decline")
        assert visitor.shows("Are you sure you do not want to take part?") and rows(sqlite_db, "sessions") == 0
        visitor.post("page", choice="back")
        assert visitor.shows("I agree") and not visitor.shows("Are you sure")
        visitor.post("page", choice="decline").post("page", choice="sure")
        assert visitor.heading == "You did not take part" and not visitor.shows(visitor.code)
    with Store(sqlite_db, create=False) as store:
        assert store.session(visitor.code).status == "declined"


def test_the_door_refuses_bad_links_and_forms_not_from_its_pages(sqlite_db):
    with client(sqlite_db) as http:
        for link, status, words in (("./?participant=P-NOBODY", 404, "no participant"),
                                    ("./?participant=bad%20code", 400, "not valid"),
                                    ("./?participant=x;rm", 400, "not valid"),
                                    ("./?PROLIFIC_PID=a%20b", 400, "not valid")):
            response = http.get(link)
            assert response.status_code == status and words in response.text, link
        visitor = Participant(http, PANEL).open().agree().post("page", choice="next")
        token = visitor.token
        forged = token[:-4] + ("0000" if not token.endswith("0000") else "1111")
        for fields, status in (({"choice": "0"}, 400),  # no token: another site's form (CSRF)
                               ({"token": forged, "choice": "0"}, 400),
                               ({"token": token, "choice": "7"}, 400),  # no such option
                               ({"token": token, "choice": "\x00\x01"}, 400),  # binary
                               ({"token": token, "choice": "0" * 5000}, 413)):  # over-long
            response = http.post("answer", data=fields, follow_redirects=False)
            assert response.status_code == status, fields
        assert read_answers(sqlite_db) == []
        missing = http.post("answer", data={"token": token})  # Next with nothing chosen
        assert "Choose one of the options" in missing.text and read_answers(sqlite_db) == []


def test_seconds_are_the_servers_from_page_sent_to_answer_received_and_a_late_answer_times_out(sqlite_db, monkeypatch):
    import hltl.tui.web.app as app_module

    now = [1_000_000]
    monkeypatch.setattr(app_module, "wall_ms", lambda: now[0])
    with client(sqlite_db, TIMED_STUDY) as http:
        visitor = Participant(http, PANEL).open().agree().post("page", choice="next")
        assert 'data-remaining-ms="2000"' in visitor.page
        now[0] += 700
        assert 'data-remaining-ms="1300"' in Participant(http, visitor.link).open().page  # a reload keeps the clock
        now[0] += 600
        visitor.answer(0)  # 1.3 s after it was first sent
        assert "Time's up" not in visitor.page
        now[0] += 61_234
        visitor.answer(0)  # the next item has no limit: a minute is a minute
    seconds = [(row[1], row[3]) for row in read_answers(sqlite_db)]
    assert seconds == [("run", 1.3), ("pref", 61.234)]


def test_an_answer_after_the_time_limit_or_a_countdown_run_out_is_timed_out(sqlite_db, monkeypatch):
    import hltl.tui.web.app as app_module

    now = [1_000_000]
    monkeypatch.setattr(app_module, "wall_ms", lambda: now[0])
    with client(sqlite_db, TIMED_STUDY) as http:
        late = Participant(http, PANEL).open().agree().post("page", choice="next")
        now[0] += 2500
        late.answer(1)
        assert late.shows("Time's up") and late.heading == f"Question 2 of {ITEMS + 1}"
        ran_out = Participant(http, "./?PROLIFIC_PID=other&STUDY_ID=st1").open().agree().post("page", choice="next")
        ran_out.post("answer", timeout="1")  # the page's script, when its countdown ran out
        assert ran_out.shows("Time's up")
    with Store(sqlite_db, create=False) as store:
        timed = [a for a in store.answers() if a["item"] == "run"]
    assert [(a["answer"], a["timed_out"], a["seconds"]) for a in timed] == [(None, 1, 2.0), (None, 1, 2.0)]


def test_over_the_cap_a_newcomer_is_asked_to_try_again_in_a_minute(sqlite_db):
    with client(sqlite_db, max_sessions=1) as http:
        first = Participant(http, PANEL).open().agree()
        busy = http.get("./?PROLIFIC_PID=late&STUDY_ID=st1")
        assert busy.status_code == 503 and busy.headers["retry-after"] == "60"
        assert "try again in a minute" in busy.text
        assert Participant(http, first.link).open().status == 200  # those in progress go on


def test_every_page_has_lang_a_heading_labelled_controls_and_focus_on_the_first(sqlite_db):
    with client(sqlite_db) as http:
        visitor = Participant(http, PANEL).open()
        seen = [visitor.page]
        visitor.agree()
        seen.append(visitor.page)
        visitor.post("page", choice="next")
        seen.append(visitor.page)
        assert visitor.shows("<fieldset>") and visitor.shows("<legend>")
        assert re.search(r'<progress max="4" value="0" aria-labelledby="question-number">', visitor.page)
        assert all(re.search(r'<label class="option"><input type="radio"', visitor.page) for _ in [0])
        visitor.take_part()
        seen.append(visitor.page)
    for page in seen:
        assert '<html lang="en">' in page and page.count("<h1") == 1
    assert all(" autofocus" in page for page in seen[:3])


def test_consent_is_recorded_with_its_time_and_the_browsers_time_beside_the_servers(db):
    with client(db) as http:
        visitor = Participant(http, PANEL).open().agree()
        with Store(db, create=False) as store:
            (session,) = store.sessions()
        assert session["consented_at"] is not None and session["consented_at"] >= session["started_at"]
        visitor.post("page", choice="next")
        visitor.post("answer", choice="1", browser_ms="1234")  # what the page's script adds
        visitor.answer(0)  # without JavaScript the field is empty
        visitor.post("answer", choice="0", browser_ms="soon")  # not a number: not the browser's time
    with Store(db, create=False) as store:
        given = store.answers()
    assert [row["browser_ms"] for row in given] == [1234.0, None, None]
    assert all(row["option_order"] in ("0,1", "1,0") for row in given)


def test_declining_gives_the_studys_no_consent_code_and_link(sqlite_db):
    text = SERVED_STUDY.replace("version: 1,", "version: 1, no_consent: {code: N0C0NS, url: "
                                "'https://panel.example/no'},")
    with client(sqlite_db, text) as http:
        visitor = Participant(http, PANEL).open().post("page", choice="decline").post("page", choice="sure")
        assert visitor.heading == "You did not take part" and not visitor.shows("Participant")
        assert visitor.shows('Your code: <strong id="completion-code">N0C0NS<') and 'href="https://panel.example/no"' in visitor.page
        assert not visitor.shows("C0MPL3TE")  # the completion code is for finishing


def test_a_failed_attention_check_screens_out_with_its_own_code_and_status(sqlite_db):
    text = SERVED_STUDY.replace("version: 1,", "version: 1, screen_out: {after_attention_failures: 1, "
                                "code: SCR33N, url: 'https://panel.example/out'},").replace(
        "items: [pref, obj, att]", "items: [att, pref, obj]")
    with client(sqlite_db, text) as http:
        visitor = Participant(http, PANEL).open().agree().post("page", choice="next")
        assert visitor.shows("Pick the first option.")
        visitor.answer(1)  # the wrong one
        assert visitor.heading == "Thank you" and visitor.shows("The study ends here for you")
        assert visitor.shows('Your code: <strong id="completion-code">SCR33N<') and 'href="https://panel.example/out"' in visitor.page
        assert not visitor.shows("C0MPL3TE")
        assert Participant(http, visitor.link).open().shows("SCR33N")  # come back: the same end
    with Store(sqlite_db, create=False) as store:
        assert store.session(visitor.code).status == "screened_out"
    assert [row[1] for row in read_answers(sqlite_db)] == ["att"]


def test_shuffled_options_are_shown_in_the_sessions_order_and_recorded_as_written(sqlite_db):
    text = SERVED_STUDY.replace("version: 1,", "version: 1, shuffle_options: true,").replace(
        "options: [first, second], correct: 0", "options: [first, second, third, fourth], correct: 0").replace(
        "items: [pref, obj, att]", "items: [att, pref, obj]")
    with client(sqlite_db, text) as http:
        for number in range(12):  # some sessions draw another order than as written
            visitor = Participant(http, f"./?PROLIFIC_PID=p{number}&STUDY_ID=st1").open().agree()
            visitor.post("page", choice="next")
            shown = re.findall(r'name="choice" value="(\d)"', visitor.page)
            labels = re.findall(r"<span>(first|second|third|fourth)</span>", visitor.page)
            assert [["first", "second", "third", "fourth"][int(v)] for v in shown] == labels
            assert re.findall(r'name="choice" value="(\d)"', Participant(http, visitor.link).open().page) == shown
            visitor.answer(int(shown[0]))  # the first option shown, whichever it is
            if shown[0] != "0":
                break
        else:
            pytest.fail("twelve sessions all showed the options as written")
    with Store(sqlite_db, create=False) as store:
        last = [row for row in store.answers() if row["participant"] == visitor.code]
    assert last[0]["answer"] == shown[0] and last[0]["option_order"] == ",".join(shown)
    assert last[0]["correct"] == 0


@pytest.fixture
def store_clock(monkeypatch):
    """The store's clock, standing still until a test moves it (``store_clock[0]``)."""
    from hltl.studies.claims import now

    clock = [now().replace(second=5)]
    monkeypatch.setattr("hltl.studies.store.now", lambda: clock[0])
    return clock


def test_the_door_issues_a_bounded_number_of_fresh_codes_per_address_and_minute(db, store_clock):
    from datetime import timedelta

    from hltl.tui.web.engine import DoorRules

    door = DoorRules(fresh_codes_per_minute=3, trusted_proxy="10.0.0.1")
    with client(db, door=door) as http:
        for number in range(3):
            assert Participant(http, f"./?PROLIFIC_PID=p{number}&STUDY_ID=st1").open().agree().code
        refused = Participant(http, "./?PROLIFIC_PID=p3&STUDY_ID=st1").open().agree()
        assert refused.status == 429 and refused.shows("Please wait a minute") and refused.code is None
        again = Participant(http, "./?PROLIFIC_PID=p0&STUDY_ID=st1").open()  # known: not a fresh code
        assert again.status == 200 and again.code
        proxied, untrusted = (TestClient(http.app, base_url="http://127.0.0.1", client=(peer, 4000))
                              for peer in ("10.0.0.1", "10.0.0.2"))  # the app's, already started
        for number, forwarded in enumerate(("203.0.113.5", "198.51.100.1, 203.0.113.5", "203.0.113.9")):
            proxied.headers["X-Forwarded-For"] = forwarded  # the proxy's last entry is the client
            visitor = Participant(proxied, f"./?PROLIFIC_PID=x{number}&STUDY_ID=st1")
            assert visitor.open().agree().status == 200, forwarded
        untrusted.headers["X-Forwarded-For"] = "192.0.2.77"  # not from the proxy: not believed
        for number in range(3):
            assert Participant(untrusted, f"./?PROLIFIC_PID=u{number}&STUDY_ID=st1").open().agree().code
        assert Participant(untrusted, "./?PROLIFIC_PID=u9&STUDY_ID=st1").open().agree().status == 429
        with Store(db, create=False) as store:
            counted = store.db.all("SELECT client, issued FROM door ORDER BY issued")
        assert sorted(row["issued"] for row in counted) == [1, 2, 3, 3]  # per address, in the store
        assert not any("." in row["client"] for row in counted)  # a keyed hash, never the address
        store_clock[0] += timedelta(minutes=1)  # the next minute: the door opens again
        assert Participant(http, "./?PROLIFIC_PID=p4&STUDY_ID=st1").open().agree().code
    with Store(db, create=False) as store:
        assert [row["issued"] for row in store.db.all("SELECT issued FROM door")] == [1]  # the old minute gone


def test_a_code_issued_and_never_used_lapses_and_the_earliest_panel_code_comes_back(sqlite_db):
    from datetime import timedelta

    from hltl.studies.claims import now
    from hltl.studies.store import Recruitment

    with Store(sqlite_db) as store:  # as an older door left them: codes issued before any consent
        for code, hours_ago in (("P-OLD", 30), ("P-NEW", 1), ("P-FIRST", 3), ("P-SECOND", 2)):
            panel = Recruitment("twice", "st1") if code in ("P-FIRST", "P-SECOND") else Recruitment()
            store.issue(code, panel)
            at = (now() - timedelta(hours=hours_ago)).isoformat(timespec="milliseconds")
            store.db.run("UPDATE participants SET created_at = ? WHERE code = ?", (at, code))
            store.db.run("UPDATE recruitment SET recorded_at = ? WHERE participant = ?", (at, code))
    with client(sqlite_db) as http:  # the server's start forgets codes unused for 24 h
        lapsed = Participant(http, "./?participant=P-OLD").open()
        assert lapsed.status == 404
        assert Participant(http, "./?participant=P-NEW").open().shows("I agree")
        twice = Participant(http, "./?PROLIFIC_PID=twice&STUDY_ID=st1").open()
        assert twice.code == "P-FIRST"  # the earliest recorded of two
        twice.take_part()
        assert Participant(http, "./?PROLIFIC_PID=twice&STUDY_ID=st1").open().heading == "Thank you"
    with Store(sqlite_db, create=False) as store:
        assert store.codes_like("P-OLD") == [] and store.codes_like("P-NEW") == ["P-NEW"]


def test_a_code_that_lapses_while_the_server_runs_says_so(sqlite_db, store_clock):
    from datetime import timedelta

    from hltl.tui.web.engine import DoorRules

    with Store(sqlite_db) as store:
        store.issue("P-LATE")
    with client(sqlite_db, door=DoorRules(lapse_hours=2)) as http:
        assert Participant(http, "./?participant=P-LATE").open().shows("I agree")
        store_clock[0] += timedelta(hours=3)
        expired = Participant(http, "./?participant=P-LATE").open()
    assert expired.status == 410 and expired.shows("This link has expired")


def test_the_formulas_font_ships_with_its_licence_is_served_and_has_every_operator_of_both_notations(sqlite_db):
    from importlib import resources

    from fontTools.ttLib import TTFont

    fonts = resources.files("hltl.tui.web").joinpath("static", "fonts")
    assert "SIL OPEN FONT LICENSE Version 1.1" in fonts.joinpath("OFL.txt").read_text(encoding="utf-8")
    with fonts.joinpath("NotoSansMath-Regular.woff2").open("rb") as file:
        characters = TTFont(file).getBestCmap()
    assert sorted(c for c in operator_characters() if ord(c) not in characters) == []
    with client(sqlite_db) as http:
        css = http.get("static/study.css")
        font = http.get("static/fonts/NotoSansMath-Regular.woff2")
    assert re.search(r'@font-face \{ font-family: "Noto Sans Math"; src: url\("fonts/NotoSansMath-Regular'
                     r'\.woff2"\)', css.text)
    assert re.search(r'\.formula \{ font-family: "Noto Sans Math"', css.text)
    assert font.status_code == 200 and font.content[:4] == b"wOF2"


def test_a_pages_picture_is_drawn_with_its_alt_text_and_served_only_from_the_studys_folder(tmp_path):
    from hltl.tui.study_view import read_study

    from tests.studies.fixtures import PICTURE_ALT, write_pictured

    study = write_pictured(tmp_path / "study")
    (tmp_path / "study" / "unnamed.png").write_bytes((tmp_path / "study" / "pictures" / "grid.png").read_bytes())
    (tmp_path / "outside.png").write_bytes(b"not for participants")
    app = make_app(read_study(str(study)), str(tmp_path / "served.db"), secret=SECRET)
    with TestClient(app, base_url="http://127.0.0.1") as http:
        visitor = Participant(http, PANEL).open().agree()
        assert visitor.heading == "The robots' grid"
        assert f'<p class="picture"><img src="pictures/pictures/grid.png" alt="{PICTURE_ALT}"></p>' in visitor.page
        picture = http.get("pictures/pictures/grid.png")
        assert picture.status_code == 200 and picture.headers["content-type"] == "image/png"
        assert picture.content == (tmp_path / "study" / "pictures" / "grid.png").read_bytes()
        for name in ("unnamed.png", "pictured.yaml", "../outside.png", "%2e%2e/outside.png",
                     "pictures/..%2f..%2foutside.png", "pictures/%2e%2e/%2e%2e/outside.png", "/etc/passwd"):
            refused = http.get("pictures/" + name)
            assert refused.status_code == 404 and b"not for participants" not in refused.content, name

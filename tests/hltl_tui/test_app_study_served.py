"""The app one visitor of a served study gets (``hltl.tui.participant_app``), driven with pilot:
the participant's screen and nothing else, from the door to the finish page (a visitor never
sees the researcher's file or screens: not in the quit question, not through ctrl+t, F1 or F2
on the finish page)."""

from __future__ import annotations

import asyncio

from hltl.tui.participant_app import Visit, make_participant_app
from hltl.tui.screens.message import ConfirmDialog
from hltl.tui.screens.participant import ParticipantScreen
from hltl.studies.runner import new_code
from hltl.studies.store import Recruitment, Store
from tests.hltl_tui.served import SERVED_STUDY
from tests.hltl_tui.test_app_study import RESEARCHER_KEYS, screen_lines

KEYS = (*RESEARCHER_KEYS, "ctrl+u", "ctrl+s", "ctrl+o", "ctrl+e")  # the terminal app's, and the researcher's lock


async def until(pilot, condition, what: str, timeout: float = 20.0) -> None:
    deadline = asyncio.get_running_loop().time() + timeout
    while not condition():
        assert asyncio.get_running_loop().time() < deadline, what
        await pilot.pause(0.05)


async def researcher_keys_do_nothing(app, pilot) -> None:
    screen, stack = app.screen, list(app.screen_stack)
    for key in KEYS:
        await pilot.press(key)
        await pilot.pause()
        assert app.screen is screen and app.screen_stack == stack and app.is_running, key


def test_a_visitor_reaches_the_participants_screen_only_and_no_file_name(tmp_path):
    study, db = tmp_path / "served-study.yaml", tmp_path / "lab-answers.db"
    study.write_text(SERVED_STUDY, encoding="utf-8")
    code = new_code()
    with Store(db) as store:
        store.issue(code, Recruitment())
    app = make_participant_app(Visit(code, str(db), str(study)))
    seen = {}

    async def scenario():
        async with app.run_test(size=(110, 36)) as pilot:
            await until(pilot, lambda: isinstance(app.screen, ParticipantScreen), "the participant's screen")
            participant = app.screen
            participant.settle_seconds = 0.0
            await researcher_keys_do_nothing(app, pilot)  # on the consent page
            await pilot.press("enter")
            await until(pilot, lambda: participant.phase == "item", "the first item")
            await pilot.press("ctrl+q")
            await until(pilot, lambda: isinstance(app.screen, ConfirmDialog), "the quit question")
            seen["quit"] = screen_lines(app)
            await pilot.press("escape")
            await until(pilot, lambda: app.screen is participant, "back at the item")
            await researcher_keys_do_nothing(app, pilot)  # mid-study
            seen["item"] = screen_lines(app)
            for _ in range(10):
                if participant.phase == "finish":
                    break
                await pilot.press("1")
                await until(pilot, lambda: participant.phase in ("item", "finish"), "the next step")
                await pilot.pause(0.05)
            assert participant.phase == "finish"
            await researcher_keys_do_nothing(app, pilot)  # on the finish page
            seen["finish"] = screen_lines(app)

    asyncio.run(scenario())
    assert "Leave the study now?" in seen["quit"] and "answers so far are saved" in seen["quit"]
    assert code in seen["item"] and "C0MPL3TE" in seen["finish"] and "Return to the study" in seen["finish"]
    for text in seen.values():
        for researcher in ("served-study", "lab-answers", str(tmp_path), "scenario1", ".hltl", "Results",
                           "Researcher", "Editor", "Plan"):
            assert researcher not in text, (researcher, text)
    with Store(db, create=False) as store:
        assert [s["status"] for s in store.sessions()] == ["completed"]
        assert len(store.answers()) == 4

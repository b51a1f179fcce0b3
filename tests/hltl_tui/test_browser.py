"""A participant in a real browser: Debian's chromium, headless, driven by playwright with the
system executable (no browser download).  The test reads the screen as the app drew it (the
websocket's bytes through pyte, a terminal emulator) to know where to click and what is shown.

Without chromium the test is skipped, unless ``HLTL_REQUIRE_CHROMIUM`` is set (CI), which makes
that a failure.
"""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import time
from pathlib import Path

import pytest

from tests.hltl_tui.served import SERVED_STUDY, Server

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# Root needs --no-sandbox; the network is closed, so nothing may phone home.
CHROMIUM_ARGS = ["--no-sandbox", "--headless=new", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-dev-shm-usage"]

if not Path(CHROMIUM).exists():
    if os.environ.get("HLTL_REQUIRE_CHROMIUM"):
        pytest.fail("HLTL_REQUIRE_CHROMIUM is set but chromium is not installed", pytrace=False)
    pytest.skip("chromium not installed (apt-get install chromium)", allow_module_level=True)


class Screen:
    """What the app drew in the page's terminal, as text with positions (pyte emulates it)."""

    def __init__(self):
        self.data = bytearray()
        self.size = (80, 24)  # columns, rows: what the page's terminal told the app
        self.current = None

    def attach(self, websocket) -> None:
        """The page's (new) terminal connection: what it draws from now on is the screen."""
        self.data.clear()
        self.current = websocket
        websocket.on("framereceived", lambda payload: self.data.extend(payload)
                     if isinstance(payload, bytes) and websocket is self.current else None)
        websocket.on("framesent", self._sent)

    def _sent(self, payload) -> None:
        if isinstance(payload, str) and payload.startswith('["resize"'):
            size = json.loads(payload)[1]
            self.size = (size["width"], size["height"])

    def lines(self) -> list[str]:
        import pyte

        screen = pyte.Screen(*self.size)
        pyte.ByteStream(screen).feed(bytes(self.data))
        return screen.display

    def find(self, words: str) -> tuple[int, int] | None:
        """(column, row) of ``words`` on screen, or None."""
        for row, line in enumerate(self.lines()):
            if words in line:
                return line.index(words), row
        return None


def wait(page, condition, what: str, timeout: float = 60.0):
    """``condition()`` once true; playwright's own wait in between, so its events (the
    websocket frames) are taken in meanwhile."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = condition()
        if found:
            return found
        page.wait_for_timeout(100)
    raise AssertionError(f"not seen within {timeout} s: {what}")  # pragma: no cover


def answers(db) -> list[tuple[str, str, str | None]]:
    """(item, answer, the form a preference item showed first) of every answer, in order."""
    if not Path(db).exists():
        return []
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as connection:
        return connection.execute("SELECT item, answer, first FROM answers ORDER BY id").fetchall()


def test_a_participant_answers_in_chromium_reloads_mid_study_and_resumes(tmp_path):
    from playwright.sync_api import sync_playwright

    study, db = tmp_path / "served.yaml", tmp_path / "served.db"
    study.write_text(SERVED_STUDY, encoding="utf-8")
    shot = tmp_path / "item-page.png"
    screen = Screen()
    with Server(study, db) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1100, "height": 700})
            page.on("websocket", screen.attach)
            page.goto(server.url)
            first = screen.current
            link = page.url
            assert "participant=P-" in link  # a fresh code, in the link the participant keeps

            def press(key: str, then: str) -> None:
                """Type ``key`` as a person does: again if nothing happened (a key that came while
                the app was still starting, or in the step's first instant, counts for nothing)."""
                given = len(answers(db))
                for attempt in range(3):
                    page.keyboard.press(key)
                    try:
                        wait(page, lambda: screen.find(then) or len(answers(db)) > given, then, timeout=20)
                        break
                    except AssertionError:
                        if attempt == 2:
                            raise AssertionError(f"{then!r} not shown\n" + "\n".join(screen.lines())
                                                 + f"\n{answers(db)}") from None
                wait(page, lambda: screen.find(then), then)

            wait(page, lambda: screen.find("I agree"), "the consent page")
            page.focus(".xterm-helper-textarea")
            page.wait_for_timeout(500)  # the step settles: a key sooner is taken as a double press
            press("Enter", "Question 1 of 4")
            page.wait_for_timeout(500)
            press("2", "Question 2 of 4")  # the keyboard: the second formula shown
            page.wait_for_timeout(500)
            column, row = wait(page, lambda: screen.find("1. p happens"), "the options")
            box = page.locator(".xterm-screen").bounding_box()
            columns, rows = screen.size
            page.mouse.click(box["x"] + (column + 2.5) * box["width"] / columns,
                             box["y"] + (row + 0.5) * box["height"] / rows)  # the mouse: option 1
            wait(page, lambda: screen.find("Question 3 of 4"), "the third item")
            page.screenshot(path=str(shot))
            page.reload()  # mid-study: the link takes over from its own earlier app
            wait(page, lambda: screen.current is not first and screen.find("Question 3 of 4")
                 and screen.find("1. p happens"), "the third item again, after the reload")
            page.focus(".xterm-helper-textarea")
            page.wait_for_timeout(500)
            press("1", "Question 4 of 4")
            assert page.url == link
        finally:
            browser.close()
    given = answers(db)
    assert len(given) == 3 and given[0][0] == "pref" and given[1][0].startswith("obj.")
    shown_second = {"standard": "hierarchical", "hierarchical": "standard"}[given[0][2]]
    assert given[0][1] == shown_second and given[1][1] == "0" and given[2][1] == "0"  # key 2, click 1, key 1
    from PIL import Image

    with Image.open(shot) as image:
        assert image.size == (1100, 700)
        colours = image.convert("RGB").getcolors(maxcolors=1_000_000)
        assert len(colours) > 20, "the screenshot is blank"  # text, borders and highlights
    print(f"\nscreenshot of an item page: {shot}")
    keep = os.environ.get("HLTL_SCREENSHOT")
    if keep:
        shutil.copy(shot, keep)

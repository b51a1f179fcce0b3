"""The app's placeholder screen starts, shows the welcome text and quits on q."""

from __future__ import annotations

import asyncio

from hltl_tui.app import WELCOME, make_app


def test_welcome_screen_and_quit():
    async def scenario():
        app = make_app()
        async with app.run_test() as pilot:
            welcome = app.query_one("#welcome")
            assert "H-LTL_f Studio" in str(welcome.render())
            await pilot.press("q")
        return app

    app = asyncio.run(scenario())
    assert app.return_code == 0
    assert "hltl --help" in WELCOME

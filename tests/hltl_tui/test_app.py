"""The app starts on the mode asked for, switches modes by key and quits."""

from __future__ import annotations

import asyncio

from hltl_tui.app import Launch, make_app, parse_args


def run(app, steps):
    async def scenario():
        async with app.run_test(size=(140, 45)) as pilot:
            await steps(app, pilot)
        return app
    return asyncio.run(scenario())


def test_modes_switch_by_key_and_ctrl_q_quits():
    seen = []

    async def steps(app, pilot):
        seen.append(app.current_mode)
        await pilot.press("f2")
        seen.append(app.current_mode)
        await pilot.press("f3")
        seen.append(app.current_mode)
        await pilot.press("f1")
        seen.append(app.current_mode)
        await pilot.press("ctrl+q")

    app = run(make_app(), steps)
    assert seen == ["editor", "plan", "study", "editor"]
    assert app.return_code == 0


def test_launch_from_the_command_line():
    launch = parse_args(["x.hltl", "--world", "office", "--mode", "plan"])
    assert launch == Launch(spec="x.hltl", world="office", mode="plan")

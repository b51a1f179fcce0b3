"""The editor: live checking, sizes, the flat comparison, saving without losing work."""

from __future__ import annotations

import asyncio
import os
import shutil

from hltl_tui.app import Launch, make_app
from tests.conftest import ROOT

SCENARIO1 = ROOT / "samples" / "specs" / "scenario1.hltl"
WAIT_STEPS = 200  # x 0.05 s: ten seconds at most, far above what a check takes


def drive(launch: Launch, steps, size=(150, 45)):
    async def scenario():
        app = make_app(launch)
        async with app.run_test(size=size) as pilot:
            await steps(app, pilot)
        return app
    return asyncio.run(scenario())


def status(app) -> str:
    return str(app.screen.query_one("#status").render())


def panel(app, selector: str) -> str:
    return str(app.screen.query_one(selector).render())


async def until(pilot, condition, what: str) -> None:
    for _ in range(WAIT_STEPS):
        if condition():
            return
        await pilot.pause(0.05)
    raise AssertionError(f"timed out waiting for {what}")


async def settled(app, pilot) -> None:
    await until(pilot, lambda: "up to date" in status(app) or "problem" in status(app), "live checking")


def table_rows(app) -> dict[str, list[str]]:
    table = app.screen.query_one("#sizes")
    return {str(table.get_row_at(i)[0]): [str(c) for c in table.get_row_at(i)] for i in range(table.row_count)}


def test_opening_a_sample_shows_its_hierarchy_sizes_and_flat_comparison():
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        seen["rows"] = table_rows(app)
        seen["tree"] = [str(n.label) for n in app.screen.query_one("#hierarchy").root.children]
        seen["root"] = str(app.screen.query_one("#hierarchy").root.label)
        seen["problems"] = panel(app, "#problems")
        seen["title"] = app.screen.sub_title

    drive(Launch(spec=str(SCENARIO1), world="office"), steps)
    # Sizes from issue 3's table: scenario 1 is 15 states / 43 transitions over its formulas.
    assert seen["rows"]["total"][3] == "15 / 43"
    assert set(seen["rows"]) == {"phi1_1", "phi2_1", "phi2_2", "total"}
    assert seen["root"].startswith("phi1_1  L1 · composite")
    assert [label.split()[0] for label in seen["tree"]] == ["phi2_1", "phi2_2"]
    assert seen["problems"] == "no problems"
    assert seen["title"].endswith("scenario1.hltl")  # not "(modified)": nothing typed yet


def test_comparison_panel_matches_the_compare_command():
    from grammar import load_spec
    from hltl_tui import live
    from planner.automata.sizes import compare

    spec = load_spec(SCENARIO1.read_text(), str(SCENARIO1))
    expected = compare(spec)
    found = live.compare_flat(spec)
    assert (found.l_std, found.l_hier) == (expected.l_std, expected.l_hier) == (21, 23)
    assert found.standard.sizes == expected.standard.sizes
    assert found.standard.sizes.states == 20


def test_live_limits_stop_a_huge_flat_automaton_and_say_how_far_it_got():
    from grammar import load_spec
    from hltl_tui import live

    path = ROOT / "samples" / "specs" / "scenario123.hltl"
    spec = load_spec(path.read_text(), str(path))
    quick = live.Limits(seconds_per_formula=2.0, flat_seconds=0.5, flat_states=2_000)
    found = live.compare_flat(spec, quick)
    assert found.standard.stopped
    assert live.describe_build(found.standard).startswith("> ")
    assert found.hierarchical is not None and found.hierarchical.sizes.states == 78


def test_a_syntax_error_is_shown_with_its_place_and_f8_goes_there(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        source.load_text("root = F a & F b\na = F (x &\nb = G y\n")
        await until(pilot, lambda: "problem" in status(app), "the problem")
        seen["problems"] = panel(app, "#problems")
        seen["tree"] = str(app.screen.query_one("#hierarchy").root.label)
        seen["rows"] = app.screen.query_one("#sizes").row_count
        source.cursor_location = (0, 0)
        await pilot.press("f8")
        seen["cursor"] = source.cursor_location

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert "new.hltl:2:" in seen["problems"] and "error" in seen["problems"]
    assert "fix the problems" in seen["tree"]
    assert seen["rows"] == 0  # no sizes for a broken text
    assert seen["cursor"][0] == 1  # line 2, zero-based


def test_an_unknown_proposition_is_named_when_a_world_is_given(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").load_text("root = F d5 & F kitchn\n")
        await until(pilot, lambda: "problem" in status(app), "the problem")
        seen["problems"] = panel(app, "#problems")

    drive(Launch(spec=str(tmp_path / "s.hltl"), world="office"), steps)
    assert "kitchn" in seen["problems"]


def test_the_latest_text_wins_when_edits_come_quickly(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        source.load_text("root = F a & F b\na = F x\nb = G y\n")
        await pilot.pause(0.01)
        source.load_text("root = F a\na = F (x U\n")
        await until(pilot, lambda: "problem" in status(app), "the second text's problem")
        await app.workers.wait_for_complete()
        await pilot.pause(0.5)  # a stale result would land in this window
        seen["problems"] = panel(app, "#problems")
        seen["status"] = status(app)

    drive(Launch(spec=str(tmp_path / "s.hltl")), steps)
    assert "s.hltl:2:" in seen["problems"]
    assert "problem" in seen["status"]


def test_save_writes_the_file_and_a_new_spec_asks_for_a_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").load_text("root = F a\n")
        await pilot.pause(0.05)
        seen["title_before"] = app.screen.sub_title
        await pilot.press("ctrl+s")
        await pilot.pause(0.1)
        dialog_input = app.screen.query_one("#path")
        dialog_input.value = str(tmp_path / "mine.hltl")
        await pilot.press("enter")
        await pilot.pause(0.1)
        seen["title_after"] = app.screen.sub_title
        await pilot.press("ctrl+q")  # nothing unsaved: quits at once

    app = drive(Launch(), steps)
    assert (tmp_path / "mine.hltl").read_text() == "root = F a\n"
    assert "(modified)" in seen["title_before"] and "(modified)" not in seen["title_after"]
    assert app.return_code == 0
    assert not list(tmp_path.glob(".*.saving"))


def test_quitting_with_unsaved_changes_asks_and_staying_keeps_the_text(tmp_path):
    path = tmp_path / "s1.hltl"
    shutil.copy(SCENARIO1, path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        source.insert("# a note\n", (0, 0))
        await pilot.press("ctrl+q")
        await pilot.pause(0.1)
        seen["asked"] = type(app.screen).__name__
        await pilot.press("escape")  # stay
        await pilot.pause(0.1)
        seen["back"] = type(app.screen).__name__
        seen["text"] = app.screen.query_one("#source").text

    drive(Launch(spec=str(path)), steps)
    assert seen["asked"] == "ConfirmDialog"
    assert seen["back"] == "EditorScreen"
    assert seen["text"].startswith("# a note\n")
    assert path.read_text() == SCENARIO1.read_text()  # nothing written without a save


def test_save_asks_before_overwriting_a_file_changed_on_disk(tmp_path):
    path = tmp_path / "s1.hltl"
    shutil.copy(SCENARIO1, path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        path.write_text("# someone else's version\nroot = F x\n")
        stat = path.stat()
        os.utime(path, (stat.st_atime, stat.st_mtime + 5))
        app.screen.query_one("#source").insert("# mine\n", (0, 0))
        await pilot.press("ctrl+s")
        await pilot.pause(0.1)
        seen["asked"] = type(app.screen).__name__
        await pilot.press("escape")  # do not overwrite
        await pilot.pause(0.1)

    drive(Launch(spec=str(path)), steps)
    assert seen["asked"] == "ConfirmDialog"
    assert path.read_text().startswith("# someone else's version")


def test_f5_hands_a_valid_spec_to_the_plan_screen_and_refuses_a_broken_one(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        source.load_text("root = F (a &\n")
        await until(pilot, lambda: "problem" in status(app), "the problem")
        await pilot.press("f5")
        seen["broken"] = app.current_mode
        source.load_text(SCENARIO1.read_text())
        await settled(app, pilot)
        await until(pilot, lambda: "up to date" in status(app), "the valid text")
        await pilot.press("f5")
        await pilot.pause(0.1)
        seen["valid"] = app.current_mode

    drive(Launch(spec=str(tmp_path / "s.hltl")), steps)
    assert seen == {"broken": "editor", "valid": "plan"}


def test_enter_on_a_formula_row_shows_its_automaton_and_d_saves_its_dot(tmp_path):
    from grammar import load_spec
    from planner.automata import ltlf_to_dfa
    from planner.automata.export import to_dot

    path = tmp_path / "s1.hltl"
    shutil.copy(SCENARIO1, path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        table = app.screen.query_one("#sizes")
        table.focus()
        table.move_cursor(row=list(table_rows(app)).index("phi2_2"))
        await pilot.press("enter")
        await until(pilot, lambda: type(app.screen).__name__ == "AutomatonDialog", "the automaton dialog")
        await pilot.press("d")
        await pilot.pause(0.1)
        await pilot.press("escape")
        await pilot.pause(0.05)
        seen["back"] = type(app.screen).__name__

    drive(Launch(spec=str(path)), steps)
    dfa = ltlf_to_dfa(load_spec(path.read_text(), str(path)).formula("phi2_2"))
    assert (tmp_path / "s1.phi2_2.dot").read_text() == to_dot(dfa)
    assert seen["back"] == "EditorScreen"

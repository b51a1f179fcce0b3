"""The editor: live checking, sizes, the flat comparison, saving without losing work."""

from __future__ import annotations

import pytest

import asyncio
import os
import shutil
from pathlib import Path

from hltl.grammar.budget import Budget
from hltl.tui.app import Launch, make_app
from tests.conftest import ROOT

SCENARIO1 = ROOT / "samples" / "specs" / "scenario1.hltl"
WAIT_STEPS = 200  # x 0.05 s: ten seconds at most, far above what a check of a small spec takes
# The three-scenario specs' check takes about 8 s on a quiet machine (the flat automaton's 3 s
# limit among them), and twice that beside another busy test worker.
BIG_SPEC_SECONDS = 60.0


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


def only_notes(listed: str) -> bool:
    """"no problems", then lint's ends-with-leaf note(s) (scenario 1's phi2_1 ends its safety
    constraint on purpose): information, neither an error nor a warning."""
    return (listed.startswith("no problems · 1 note\n") and ": note (ends-with-leaf): " in listed
            and ": warning" not in listed and ": error" not in listed)


def problems(app) -> str:
    """Every problem the panel lists (it scrolls: not all of them may be in view)."""
    return app.screen.query_one("#problems").text


async def until(pilot, condition, what: str, seconds: float = WAIT_STEPS * 0.05) -> None:
    for _ in range(round(seconds / 0.05)):
        if condition():
            return
        await pilot.pause(0.05)
    raise AssertionError(f"timed out waiting for {what}")


async def settled(app, pilot, seconds: float = WAIT_STEPS * 0.05) -> None:
    await until(pilot, lambda: "up to date" in status(app) or "problem" in status(app), "live checking", seconds)


async def show_broken(app, pilot, text: str) -> None:
    """Put ``text`` in the editor and wait until its problems are shown."""
    app.screen.query_one("#source").load_text(text)
    await until(pilot, lambda: "problem" in status(app), "the problems of the new text")


def scenario1_copy(tmp_path) -> Path:
    """A copy of scenario 1 the test may edit and save."""
    path = tmp_path / "s1.hltl"
    shutil.copy(SCENARIO1, path)
    return path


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
        seen["problems"] = problems(app)
        seen["title"] = app.screen.sub_title

    drive(Launch(spec=str(SCENARIO1), world="office"), steps)
    # The engine's reference sizes (docs/automata.md): scenario 1 is 15 states / 43 transitions.
    assert seen["rows"]["total"][1] == "15 / 43"
    assert set(seen["rows"]) == {"phi1_1", "phi2_1", "phi2_2", "total"}
    assert seen["root"].startswith("phi1_1  L1 · composite")
    assert [label.split()[0] for label in seen["tree"]] == ["phi2_1", "phi2_2"]
    assert only_notes(seen["problems"]), seen["problems"]
    assert seen["title"].endswith("scenario1.hltl")  # not "(modified)": nothing typed yet


def test_comparison_panel_matches_the_compare_command():
    from hltl.grammar import load_spec
    from hltl.tui import live
    from hltl.planner.automata.sizes import compare

    spec = load_spec(SCENARIO1.read_text(), str(SCENARIO1))
    expected = compare(spec)
    found = live.compare_flat(spec)
    assert (found.l_std, found.l_hier) == (expected.l_std, expected.l_hier) == (21, 23)
    assert found.standard.sizes == expected.standard.sizes
    assert found.standard.sizes.states == 20


def test_comparison_panel_says_what_hltl_compare_says_of_the_meaning(capsys):
    """Must show: the flat comparison panel and `hltl compare` say the same thing in the same words."""
    from rich.console import Console

    from hltl.grammar import load_spec
    from hltl.tui import live
    from hltl.tui.cli import main
    from hltl.tui.widgets.insight import comparison_table

    spec = load_spec(SCENARIO1.read_text(), str(SCENARIO1))
    console = Console(width=400, record=True)
    console.print(comparison_table(live.compare_flat(spec), live.flat_meaning(spec)))
    panel = console.export_text()
    assert main(["compare", str(SCENARIO1)]) == 0
    said = capsys.readouterr().out.splitlines()
    reading = next(line for line in said if line.startswith("reading the spec as"))
    verdict = next(line for line in said if line.startswith("not equivalent:"))
    assert reading in panel and verdict.split(" (")[0] in panel
    assert verdict.startswith("not equivalent: this trace satisfies the spec but not its flat formula")


def test_live_limits_bound_both_sides_of_a_huge_flat_spec():
    from hltl.grammar import load_spec
    from hltl.tui import live

    path = ROOT / "samples" / "specs" / "flat123.hltl"
    spec = load_spec(path.read_text(), str(path))  # one formula, the flat 1∧2∧3
    quick = live.LiveBudgets(Budget(0.3), Budget(0.3, 2_000))
    measured = live.measure(spec, quick)
    found = live.compare_flat(spec, quick, measured=measured)
    assert all(b.stopped for b in measured.builds.values())
    assert found.hierarchical is None and found.standard.stopped  # neither side ran unbounded
    assert live.describe_build(found.hierarchical).startswith("— (a formula stopped")
    again = live.measure(spec, quick)  # typing elsewhere does not pay the limit again
    assert all(again.builds[name] is measured.builds[name] for name in spec.names)


def test_live_limits_stop_a_huge_flat_automaton_and_say_how_far_it_got():
    from hltl.grammar import load_spec
    from hltl.tui import live

    path = ROOT / "samples" / "specs" / "scenario123.hltl"
    spec = load_spec(path.read_text(), str(path))
    quick = live.LiveBudgets(Budget(2.0), Budget(0.5, 2_000))
    found = live.compare_flat(spec, quick)
    assert found.standard.stopped
    described = live.describe_build(found.standard)  # 2,000 states or 0.5 s, whichever first
    assert described.startswith(("> ", "≥ ")) and described.endswith(("(state limit)", "(time limit)"))
    assert found.hierarchical is not None and found.hierarchical.sizes.states == 78


def test_a_stopped_build_says_which_limit_stopped_it_and_that_its_count_is_a_lower_bound():
    """The flat size read "> 5915", "> 27 (3.0 s, stopped)" or "> 3355" on three runs while the
    status said "sizes and flat comparison up to date"."""
    from hltl.grammar import load_spec
    from hltl.tui import live

    path = ROOT / "samples" / "specs" / "scenario123.hltl"
    spec = load_spec(path.read_text(), str(path))
    by_states = live.compare_flat(spec, live.LiveBudgets(Budget(5.0), Budget(60.0, 300)))
    by_time = live.compare_flat(spec, live.LiveBudgets(Budget(5.0), Budget(0.3, 10**9)))
    assert by_states.standard.limit == "states" and by_time.standard.limit == "time"
    assert live.describe_build(by_states.standard) == "> 300 states (state limit)"
    reached = by_time.standard.states_reached
    assert live.describe_build(by_time.standard) == f"≥ {reached:,} states (time limit)"
    said = live.comparison_status(by_time)
    assert "stopped at its time limit" in said and "is a lower bound" in said and "up to date" in said
    assert live.comparison_status(live.compare_flat(load_spec(SCENARIO1.read_text()))) == \
        "ok · sizes and flat comparison up to date"


def test_a_syntax_error_is_shown_with_its_place_and_f8_goes_there(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        await show_broken(app, pilot, "root = F a & F b\na = F (x &\nb = G y\n")
        seen["problems"] = problems(app)
        seen["tree"] = str(app.screen.query_one("#hierarchy").root.label)
        seen["stale"] = app.screen.query_one("#sizes").has_class("-stale")
        source.cursor_location = (0, 0)
        await pilot.press("f8")
        seen["cursor"] = source.cursor_location

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert seen["problems"].startswith("2:") and "error" in seen["problems"]  # the file is the one on screen
    assert "fix the problems" in seen["tree"]
    assert seen["stale"]  # the last valid text's sizes stay, dimmed
    assert seen["cursor"][0] == 1  # line 2, zero-based


def test_an_unknown_proposition_is_named_when_a_world_is_given(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        await show_broken(app, pilot, "root = F d5 & F kitchn\n")
        seen["problems"] = problems(app)

    drive(Launch(spec=str(tmp_path / "s.hltl"), world="office"), steps)
    assert "kitchn" in seen["problems"]


def test_results_of_an_older_text_are_dropped(tmp_path):
    from hltl.tui import live
    from hltl.tui.screens.editor import TextChecked

    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        screen = app.screen
        broken = live.check("root = F (x U\n", "old.hltl")
        screen.post_message(TextChecked(screen.generation - 1, "root = F (x U\n", broken, (), 0.0))
        await pilot.pause(0.1)
        seen["problems"] = problems(app)

    drive(Launch(spec=str(SCENARIO1)), steps)
    assert only_notes(seen["problems"]), seen["problems"]


def test_while_the_diagrams_are_busy_the_old_figures_are_dimmed_until_the_new_ones_come(tmp_path):
    from hltl.planner.automata import SHARED, clear_cache

    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        clear_cache()  # nothing built yet: the sizes must wait for the diagrams
        with SHARED.lock:  # as another construction in the shared diagrams would hold them
            app.screen.query_one("#source").load_text("root = F a & F b\na = F x\nb = G y\n")
            await until(pilot, lambda: "sizing automata" in status(app), "the check, then the sizing")
            seen["stale"] = app.screen.query_one("#sizes").has_class("-stale")
            seen["tree"] = [str(n.label).split()[0] for n in app.screen.query_one("#hierarchy").root.children]
        await until(pilot, lambda: "up to date" in status(app), "the new figures")
        seen["rows"] = set(table_rows(app))
        seen["fresh"] = not app.screen.query_one("#sizes").has_class("-stale")

    drive(Launch(spec=str(SCENARIO1)), steps)
    assert seen["stale"] and seen["fresh"]
    assert seen["tree"] == ["a", "b"]  # the check itself does not wait for the diagrams
    assert seen["rows"] == {"root", "a", "b", "total"}


@pytest.mark.slow  # over 2 s: make test-slow
def test_a_file_that_cannot_be_read_is_never_overwritten_by_a_save(tmp_path):
    path = tmp_path / "latin1.hltl"
    original = "# café\nroot = F a\n".encode("latin-1")
    path.write_bytes(original)
    seen = {}

    async def steps(app, pilot):
        await until(pilot, lambda: type(app.screen).__name__ == "ErrorDialog", "the error")
        seen["error"] = str(app.screen.query_one("#dialog-text").render())
        await pilot.press("escape")
        app.screen.query_one("#source").load_text("root = F b\n")
        await pilot.press("ctrl+s")
        await until(pilot, lambda: type(app.screen).__name__ == "PathDialog", "save as")
        seen["suggested"] = app.screen.query_one("#path").value
        await pilot.press("enter")
        await until(pilot, lambda: type(app.screen).__name__ == "ConfirmDialog", "the question")
        await pilot.press("enter")  # Enter alone answers no
        await pilot.pause(0.05)
        seen["after"] = type(app.screen).__name__

    drive(Launch(spec=str(path)), steps)
    assert "not a UTF-8 text file" in seen["error"]
    assert seen["suggested"] == str(path)
    assert seen["after"] == "EditorScreen"
    assert path.read_bytes() == original


@pytest.mark.slow  # over 2 s: make test-slow
def test_enter_in_the_quit_question_stays(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").insert("# more\n", (0, 0))
        await pilot.press("ctrl+q")
        await pilot.press("ctrl+q")  # asked once, not twice
        await pilot.press("enter")
        await pilot.pause(0.05)
        seen["screen"] = type(app.screen).__name__

    app = drive(Launch(spec=str(tmp_path / "s.hltl")), steps)
    assert seen["screen"] == "EditorScreen"
    assert app.return_code is None  # still running when the test ended it


@pytest.mark.slow  # over 2 s: make test-slow
def test_save_writes_the_file_and_a_new_spec_asks_for_a_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").load_text("root = F a\n")
        await until(pilot, lambda: "(modified)" in app.screen.sub_title, "the title's mark")  # a busy worker may delay it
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


@pytest.mark.slow  # over 2 s: make test-slow
def test_quitting_with_unsaved_changes_asks_and_staying_keeps_the_text(tmp_path):
    path = scenario1_copy(tmp_path)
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


@pytest.mark.slow  # over 2 s: make test-slow
def test_save_asks_before_overwriting_a_file_changed_on_disk(tmp_path):
    path = scenario1_copy(tmp_path)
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


@pytest.mark.slow  # over 3 s: make test-slow
def test_f5_hands_a_valid_spec_to_the_plan_screen_and_refuses_a_broken_one(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        await show_broken(app, pilot, "root = F (a &\n")
        await pilot.press("f5")
        seen["broken"] = app.current_mode
        source.load_text(SCENARIO1.read_text())
        await settled(app, pilot)
        await until(pilot, lambda: "up to date" in status(app), "the valid text")
        await pilot.press("f5")
        await pilot.pause(0.1)
        seen["valid"] = app.current_mode
        seen["handed"] = app.screen.spec_text

    drive(Launch(spec=str(tmp_path / "s.hltl")), steps)
    assert (seen["broken"], seen["valid"]) == ("editor", "plan")
    assert seen["handed"] == SCENARIO1.read_text()


def test_f5_right_after_typing_checks_the_text_on_screen_not_the_last_checked_one(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").insert("(", (0, 0))  # broken, and not yet checked
        await pilot.press("f5")
        seen["mode"] = app.current_mode

    drive(Launch(spec=str(SCENARIO1)), steps)
    assert seen["mode"] == "editor"


@pytest.mark.slow  # over 2 s: make test-slow
def test_enter_on_a_formula_row_shows_its_automaton_and_d_saves_its_dot(tmp_path):
    from hltl.grammar import load_spec
    from hltl.planner.automata import ltlf_to_dfa
    from hltl.planner.automata.export import to_dot

    path = scenario1_copy(tmp_path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        table = app.screen.query_one("#sizes")
        table.focus()
        table.move_cursor(row=list(table_rows(app)).index("phi2_2"))
        await pilot.press("enter")
        await until(pilot, lambda: type(app.screen).__name__ == "AutomatonDialog", "the automaton dialog")
        await pilot.press("d")
        await until(pilot, lambda: type(app.screen).__name__ == "PathDialog", "where to save")
        await pilot.press("enter")  # the suggested place: next to the spec
        await until(pilot, lambda: type(app.screen).__name__ == "AutomatonDialog", "the dialog again")
        await pilot.press("escape")
        await pilot.pause(0.05)
        seen["back"] = type(app.screen).__name__

    drive(Launch(spec=str(path)), steps)
    dfa = ltlf_to_dfa(load_spec(path.read_text(), str(path)).formula("phi2_2"))
    assert (tmp_path / "s1.phi2_2.dot").read_text() == to_dot(dfa)
    assert seen["back"] == "EditorScreen"


def test_words_are_coloured_by_kind_and_problems_underlined_until_the_next_edit(tmp_path):
    from hltl.tui.widgets.spec_text import ERROR, STYLE_OF_KIND

    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        await show_broken(app, pilot, "root = F (d5 & kitchn)\n")
        seen["line0"] = sorted(source._highlights[0])
        source.insert(" ", (1, 0))
        await pilot.pause(0.05)  # the Changed message, well before the next check (0.3 s)
        seen["after_edit"] = [h for h in source._highlights[0] if h[2] == ERROR]

    drive(Launch(spec=str(tmp_path / "s.hltl"), world="office"), steps)
    line = "root = F (d5 & kitchn)"
    styles = {line[start:end]: style for start, end, style in seen["line0"] if style != ERROR}
    assert styles["F"] == STYLE_OF_KIND["temporal"] and styles["&"] == STYLE_OF_KIND["boolean"]
    assert styles["root"] == STYLE_OF_KIND["definition"] and styles["d5"] == STYLE_OF_KIND["name"]
    underlined = [line[start:end] for start, end, style in seen["line0"] if style == ERROR]
    assert underlined == ["kitchn"]
    assert seen["after_edit"] == []  # an edit moves words: old places are forgotten


def test_ctrl_o_with_a_mistyped_path_asks_instead_of_opening_a_starter(tmp_path):
    """A mistyped path silently opened the starter template."""
    from hltl.tui.screens.message import ChoiceDialog, PathDialog

    mine = scenario1_copy(tmp_path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        await pilot.press("ctrl+o")
        await until(pilot, lambda: isinstance(app.screen, PathDialog), "the open dialog")
        app.screen.query_one("#path").value = str(tmp_path / "s1.hlt")
        await pilot.press("enter")
        await until(pilot, lambda: isinstance(app.screen, ChoiceDialog), "the question")
        seen["question"] = str(app.screen.query_one("#dialog-text").render())
        await pilot.press("escape")  # Cancel
        seen["text"], seen["title"] = app.screen.query_one("#source").text, app.screen.sub_title

    drive(Launch(spec=str(mine)), steps)
    assert "no file" in seen["question"] and "Did you mean s1.hltl?" in seen["question"]
    assert seen["text"] == mine.read_text() and seen["title"].endswith("s1.hltl")


@pytest.mark.slow  # over 2 s: make test-slow
def test_f12_saves_a_named_file_under_another_name_with_the_suffix(tmp_path):
    """A named file had no Save As, and save-as took a name without .hltl as it was."""
    from hltl.tui.screens.message import PathDialog

    mine = scenario1_copy(tmp_path)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").load_text("root = F b\n")
        await pilot.press("f12")
        await until(pilot, lambda: isinstance(app.screen, PathDialog), "the save-as dialog")
        seen["suggested"] = app.screen.query_one("#path").value
        app.screen.query_one("#path").value = str(tmp_path / "copy")
        await pilot.press("enter")
        await until(pilot, lambda: (tmp_path / "copy.hltl").exists(), "the copy")
        seen["title"] = app.screen.sub_title

    drive(Launch(spec=str(mine)), steps)
    assert seen["suggested"] == str(mine)
    assert (tmp_path / "copy.hltl").read_text() == "root = F b\n" and not (tmp_path / "copy").exists()
    assert mine.read_text() == SCENARIO1.read_text() and seen["title"].endswith("copy.hltl")


def test_the_editor_follows_a_light_theme():
    """The editor stayed dark (monokai) under a light app theme."""
    from hltl.tui.widgets.spec_text import editor_theme

    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        seen["dark"] = source.theme
        app.theme = "textual-light"
        await pilot.pause()
        seen["light"] = source.theme

    drive(Launch(spec=str(SCENARIO1)), steps)
    seen = {k: (name, editor_theme(name).base_style.bgcolor) for k, name in seen.items()}
    assert seen["dark"][0] == "hltl-dark" and seen["light"][0] == "hltl-light"
    dark, light = seen["dark"][1].get_truecolor(), seen["light"][1].get_truecolor()
    assert sum(light) > 600 > sum(dark)  # a light background, then a dark one

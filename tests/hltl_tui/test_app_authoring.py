"""The editor's authoring aids as a person uses them: completion, patterns, quick fixes, the reading."""

from __future__ import annotations

import pytest

from hltl.tui.app import Launch
from hltl.tui.screens.fixes import FixDialog
from hltl.tui.screens.patterns import HoleForm, PatternPicker
from tests.hltl_tui.test_app_editor import drive, panel, problems, scenario1_copy, settled, status, until

TYPED = {"(": "left_parenthesis", " ": "space"}


async def type_text(pilot, text: str) -> None:
    await pilot.press(*(TYPED.get(ch, ch) for ch in text))


async def checked(app, pilot, text: str, cursor) -> None:
    """Put ``text`` in the editor, wait for its check, and place the cursor."""
    source = app.screen.query_one("#source")
    source.load_text(text)
    await until(pilot, lambda: app.screen.analysed_text == text, "the check of the new text")
    source.focus()
    source.cursor_location = cursor
    await pilot.pause()


def popup_texts(app) -> list[str]:
    popup = app.screen.query_one("#completion")
    return [c.text for c in popup.completions.candidates] if popup.is_open else []


async def popup_for_d1(app, pilot) -> None:
    """A new office file whose leaf is being written: ``task = F (d1`` with the popup open."""
    await settled(app, pilot)
    await checked(app, pilot, "root = F task\ntask = ", (1, 7))
    await type_text(pilot, "F (d1")
    await until(pilot, lambda: popup_texts(app), "the completion popup")


@pytest.mark.slow  # over 2 s: make test-slow
def test_typing_a_region_prefix_offers_the_regions_and_tab_takes_one(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await popup_for_d1(app, pilot)
        seen["offered"] = popup_texts(app)
        seen["world"] = panel(app, "#world")
        await pilot.press("down", "tab")
        seen["line"] = app.screen.query_one("#source").document.get_line(1)
        seen["closed"] = not app.screen.query_one("#completion").is_open
        await pilot.press("right_parenthesis", "enter")  # Enter is the text's again once the popup is gone
        seen["lines"] = app.screen.query_one("#source").text.split("\n")

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert seen["offered"] == ["d1", "d10", "d11", "d12", "d13", "d14"]
    assert seen["world"] == "checked against world office (app)"
    assert seen["line"] == "task = F (d10" and seen["closed"]
    assert seen["lines"][1] == "task = F (d10)" and len(seen["lines"]) == 3


def test_escape_closes_the_popup_and_nothing_matching_takes_no_key(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await popup_for_d1(app, pilot)
        await pilot.press("escape")
        seen["closed"] = not app.screen.query_one("#completion").is_open
        await type_text(pilot, "qq")  # no proposition starts so
        await pilot.press("enter")
        seen["text"] = app.screen.query_one("#source").text

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert seen["closed"] and seen["text"] == "root = F task\ntask = F (d1qq\n"


@pytest.mark.slow  # over 3 s: make test-slow
def test_inserting_deliver_with_its_holes_gives_a_spec_that_checks(tmp_path):
    seen = {}

    async def steps(app, pilot):
        from hltl.grammar.authoring.patterns import patterns

        await settled(app, pilot)
        await checked(app, pilot, "@world office\nroot = F task\ntask = ", (2, 7))
        await pilot.press("ctrl+t")
        await until(pilot, lambda: isinstance(app.screen, PatternPicker), "the pattern picker")
        app.screen.query_one("#pattern-list").highlighted = list(patterns()).index("deliver")
        await pilot.pause()
        seen["about"] = panel(app, "#pattern-about")
        await pilot.press("enter")
        await until(pilot, lambda: isinstance(app.screen, HoleForm), "the hole form")
        for value in ("p", "d10", "carry"):
            await type_text(pilot, value)
            await pilot.press("enter")
        await until(pilot, lambda: not isinstance(app.screen, HoleForm), "the form to close")
        source = app.screen.query_one("#source")
        await until(pilot, lambda: app.screen.analysed_text == source.text, "the check of the new text")
        seen["text"] = source.text
        seen["ok"] = app.screen.analysis.ok

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert "Deliver from p to d10 with carry" in seen["about"]
    assert seen["text"] == "@world office\nroot = F task\ntask = F (p & (carry U (d10 & X !carry)))"
    assert seen["ok"]


def test_a_hole_form_refuses_a_name_the_world_has_not(tmp_path):
    seen = {}

    async def steps(app, pilot):
        from hltl.grammar.authoring.patterns import pattern

        await settled(app, pilot)
        app.push_screen(HoleForm(pattern("avoid"), app.screen.vocabulary, "root = F a\n"))
        await until(pilot, lambda: isinstance(app.screen, HoleForm), "the hole form")
        await type_text(pilot, "pubic")
        await pilot.press("tab")
        await pilot.click("#insert")
        seen["errors"] = panel(app, "#hole-errors")

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert "did you mean 'public'?" in seen["errors"]


@pytest.mark.slow  # over 2 s: make test-slow
def test_a_misspelt_proposition_is_fixed_with_the_quick_fix_key_and_undo_reverts_it(tmp_path):
    seen = {}
    broken = "root = F task\ntask = F (d5 & X dispse)\n"

    async def steps(app, pilot):
        await settled(app, pilot)
        await checked(app, pilot, broken, (1, 3))
        seen["problems"] = problems(app)
        await pilot.press("f6")
        await until(pilot, lambda: isinstance(app.screen, FixDialog), "the quick-fix dialog")
        await pilot.press("enter")
        await until(pilot, lambda: "up to date" in status(app), "the fixed text's check")
        source = app.screen.query_one("#source")
        seen["fixed"] = source.text
        await pilot.press("ctrl+z")
        seen["undone"] = source.text

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert "dispse" in seen["problems"] and "did you mean 'dispose'" in seen["problems"]
    assert seen["fixed"] == broken.replace("dispse", "dispose")
    assert seen["undone"] == broken


async def first_quick_fix(app, pilot, text: str, cursor) -> tuple[list[str], str]:
    """F6 on ``text`` at ``cursor``, Enter on the dialog's first fix: (the fixes offered, the fixed text)."""
    await settled(app, pilot)
    await checked(app, pilot, text, cursor)
    await pilot.press("f6")
    await until(pilot, lambda: isinstance(app.screen, FixDialog), "the quick-fix dialog")
    options = app.screen.query_one("#fix-list")
    offered = [str(options.get_option_at_index(i).prompt) for i in range(options.option_count)]
    await pilot.press("enter")
    await until(pilot, lambda: "up to date" in status(app), "the fixed text's check")
    return offered, app.screen.query_one("#source").text


QUICK_FIXES = {  # broken text, cursor, the fixes offered first, the text after the first
    "an unclosed parenthesis closes where a conjunct ends, or at the end": (
        "root = F task & F b\ntask = F (d3 & photo & G (carrybin -> !public)\nb = F g\n", (1, 3),
        ["Close the parenthesis after 'photo'", "Close the parenthesis: add ')' at the end of the definition"],
        "root = F task & F b\ntask = F (d3 & photo) & G (carrybin -> !public)\nb = F g\n"),
    "a misspelt spec name becomes the spec nobody uses": (
        "root = F a1 & F a22\na1 = F d5\na2 = F g\n", (0, 17), ["Change 'a22' to 'a2'"],
        "root = F a1 & F a2\na1 = F d5\na2 = F g\n"),
}


@pytest.mark.slow  # over 2 s: make test-slow
@pytest.mark.parametrize("case", QUICK_FIXES)
def test_the_quick_fix_dialog_offers_the_repairs_and_enter_takes_the_first(tmp_path, case):
    broken, cursor, first_offered, fixed = QUICK_FIXES[case]
    seen = {}

    async def steps(app, pilot):
        seen["offered"], seen["fixed"] = await first_quick_fix(app, pilot, broken, cursor)

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert seen["offered"][:len(first_offered)] == first_offered
    assert seen["fixed"] == fixed


def test_the_english_panel_reads_the_spec_under_the_cursor(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        row = next(i for i, line in enumerate(source.text.split("\n")) if "phi2_1 =" in line)
        source.cursor_location = (row, 8)
        await pilot.pause()
        seen["phi2_1"] = panel(app, "#reading")
        source.cursor_location = (row + 1, 8)
        await pilot.pause()
        seen["phi2_2"] = panel(app, "#reading")

    drive(Launch(spec=str(scenario1_copy(tmp_path))), steps)
    assert seen["phi2_1"].startswith("phi2_1: At some point, at desk d5 and staying idle, and from the next "
                                     "instant (which must exist):\n  - carrying the bin until emptying the bin")
    assert "\nUntil this task is done, never visit the public area while carrying the bin." in seen["phi2_1"]
    assert seen["phi2_2"].startswith("phi2_2: At some point, at garbage room g, and:")


@pytest.mark.slow  # over 2 s: make test-slow
def test_a_new_task_from_a_pattern_is_wired_into_the_parent_and_checks(tmp_path):
    seen = {}

    async def steps(app, pilot):
        from hltl.grammar.authoring.patterns import patterns

        await settled(app, pilot)
        source = app.screen.query_one("#source")
        source.focus()
        source.cursor_location = (4, 1)  # on task1, a leaf: its parent root gets the new task
        await pilot.press("ctrl+n")
        await until(pilot, lambda: isinstance(app.screen, PatternPicker), "the pattern picker")
        app.screen.query_one("#pattern-list").highlighted = list(patterns()).index("avoid")
        await pilot.press("enter")
        await until(pilot, lambda: isinstance(app.screen, HoleForm), "the hole form")
        await type_text(pilot, "public")
        await pilot.press("enter")
        await until(pilot, lambda: not isinstance(app.screen, HoleForm), "the form to close")
        await until(pilot, lambda: "up to date" in status(app), "the check of the new task")
        seen["text"] = source.text

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert "L1: root = F task1 & F task2 & F task" in seen["text"]
    assert seen["text"].rstrip().endswith("task = G !public")


def test_the_palette_offers_the_editors_commands(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        seen["titles"] = [c.title for c in app.get_system_commands(app.screen)]

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps)
    assert {"Insert pattern  (^t)", "New task from pattern  (^n)", "Quick fix  (f6)",
            "Complete  (^space, ^@)", "Choose world…"} <= set(seen["titles"])


def test_the_line_that_reads_what_the_cursor_is_in_is_shown_in_reverse(tmp_path):
    """The reading names its lines' spans: the cursor in `carrybin U emptybin` marks the item
    that reads it; on the spec's name no line is marked."""
    seen = {}

    def reversed_lines(app) -> list[str]:
        content = app.screen.query_one("#reading").visual
        text = str(content)
        return [text[span.start:span.end] for span in content.spans if span.style.reverse]

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        row, line = next((i, line) for i, line in enumerate(source.text.split("\n")) if "phi2_1 =" in line)
        source.cursor_location = (row, line.index("carrybin U") + 3)
        await pilot.pause()
        seen["inner"] = reversed_lines(app)
        source.cursor_location = (row, line.index("F (d5") + 1)
        await pilot.pause()
        seen["outer"] = reversed_lines(app)
        source.cursor_location = (row, line.index("phi2_1"))
        await pilot.pause()
        seen["name"] = reversed_lines(app)

    drive(Launch(spec=str(scenario1_copy(tmp_path))), steps)
    assert seen["inner"] == ["  - carrying the bin until emptying the bin (which must come);"]
    assert seen["outer"] == ["At some point, at desk d5 and staying idle, and from the next instant (which must exist):"]
    assert seen["name"] == []

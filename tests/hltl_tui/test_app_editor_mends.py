"""Issue 22's editor mends, found by a new user at 80x24 in tmux: each as that user met it."""

from __future__ import annotations

import re
import shutil

import pytest

from hltl.tui.app import Launch
from hltl.tui.screens.fixes import FixDialog
from hltl.tui.screens.message import ChoiceDialog, PathDialog
from hltl.tui.screens.patterns import HoleForm
from tests.conftest import ROOT
from tests.hltl_tui.snapshots import screen_text
from tests.hltl_tui.test_app_authoring import checked, popup_texts, type_text
from tests.hltl_tui.test_app_editor import BIG_SPEC_SECONDS, drive, scenario1_copy, settled, status, until
from tests.hltl_tui.test_app_editor_layout import region_text

NARROW = (80, 24)
SPECS = ROOT / "samples" / "specs"


# --- F6 follows the problem under the cursor ---------------------------------------------

SECOND_ROOT = "@world office\nroot = F a\na = F d5\nb = F kitchn\n"  # line 4: a second root, and 'kitchn'


@pytest.mark.slow  # over 2 s: make test-slow
def test_f6_offers_the_fixes_of_the_problem_under_the_cursor_not_of_another_on_its_line(tmp_path):
    """On 'kitchn' (no fix: the office has no such place) F6 applied the second-root fix of 'b'."""
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        await checked(app, pilot, SECOND_ROOT, (3, 8))  # in 'kitchn'
        await pilot.press("f6")
        await pilot.pause()
        seen["dialog on kitchn"] = isinstance(app.screen, FixDialog)
        seen["said"] = [n.message for n in app._notifications]
        app.screen.query_one("#source").cursor_location = (3, 0)  # on 'b', the second root
        await pilot.press("f6")
        await until(pilot, lambda: isinstance(app.screen, FixDialog), "the quick-fix dialog")
        seen["problem on b"] = app.screen.problem.message

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps, size=NARROW)
    assert not seen["dialog on kitchn"]
    assert any(m.startswith("no quick fix for the problem here: the world 'office' has no proposition 'kitchn'")
               for m in seen["said"]), seen["said"]
    assert "'b' is a second root" in seen["problem on b"]


# --- the completion popup: on screen, and only names that may stand there ---------------

COMPOSITE = """\
@world office
L1: root = F task_a & F task_b
L2: task_a = F task_c & F 
    task_b = F d5
L3: task_c = F d1
    task_d = F d2
    task_e = F d3
"""


def test_the_completion_popup_stays_on_screen_and_offers_only_the_specs_a_composite_may_use(tmp_path):
    """At 80 columns the popup ran off the right edge, offering the root and task_b (the root's)."""
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        row = 2
        await checked(app, pilot, COMPOSITE, (row, len(COMPOSITE.split("\n")[row])))
        await type_text(pilot, "ta")
        await until(pilot, lambda: popup_texts(app), "the completion popup")
        popup = app.screen.query_one("#completion")
        seen["offered"], seen["region"] = popup_texts(app), popup.region
        seen["cursor x"] = app.screen.query_one("#source").cursor_screen_offset.x

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps, size=NARROW)
    assert seen["offered"] == ["task_d", "task_e"]
    region = seen["region"]
    assert seen["cursor x"] + 64 > NARROW[0]  # where the popup used to run off the screen
    assert region.x >= 0 and region.right <= NARROW[0] and region.bottom <= NARROW[1], region


# --- long lines, the hierarchy's labels ---------------------------------------------------

def test_after_a_long_line_the_text_scrolls_back_to_show_the_line_starts(tmp_path):
    """After typing at the end of line 7 the view stayed scrolled right on every other line."""
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        source = app.screen.query_one("#source")
        source.focus()
        source.cursor_location = (6, len(source.document.get_line(6)))  # the end of phi2_1's long line
        await type_text(pilot, " & F p")
        await pilot.pause()
        seen["scrolled"] = source.scroll_x
        await pilot.press("down", "home")
        await pilot.pause()
        seen["back"] = source.scroll_x
        seen["text"] = "\n".join(region_text(app, source))

    drive(Launch(spec=str(scenario1_copy(tmp_path))), steps, size=NARROW)
    assert seen["scrolled"] > 0 and seen["back"] == 0
    assert "L1: phi1_1 = F phi2_1" in seen["text"] and "    phi2_2 = F (g" in seen["text"]


@pytest.mark.slow  # over 2 s: make test-slow
def test_every_label_of_the_hierarchy_shows_its_real_length_at_80x24():
    """Four levels deep a label was cut to 'length 1' for a length-10 leaf."""
    from hltl.grammar import load_spec
    from hltl.tui import live

    path = SPECS / "scenario123.hltl"
    expected = {row.name: row.length for row in live.hierarchy_rows(load_spec(path.read_text()))}
    shown: dict[str, str] = {}

    async def steps(app, pilot):
        await until(pilot, lambda: "ok" in status(app) or "up to date" in status(app), "the check",
                    BIG_SPEC_SECONDS)
        tree = app.screen.query_one("#hierarchy")
        tree.focus()
        await until(pilot, lambda: app.screen.can_view_entire(tree), "the hierarchy in view")
        for y in range(tree.virtual_size.height):
            tree.scroll_to(y=y, animate=False, immediate=True)
            await pilot.pause()
            for line in region_text(app, tree)[1:-1]:  # inside the border
                found = re.search(r"\b(phi\d_\d)\b(.*)", line)
                if found:
                    shown[found.group(1)] = found.group(2).strip(" │▁▂▃▄▅▆▇█")

    drive(Launch(spec=str(path)), steps, size=NARROW)
    assert set(shown) == set(expected)
    for name, label in shown.items():
        number = re.search(r"\blen(?:gth)? (\d+)$", label)
        assert number is not None and int(number.group(1)) == expected[name], (name, label)


def test_the_hierarchy_says_to_fix_the_problems_in_words_that_fit(tmp_path):
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        await checked(app, pilot, SECOND_ROOT, (0, 0))
        tree = app.screen.query_one("#hierarchy")
        tree.focus()  # scrolls it into view in the side column
        await until(pilot, lambda: app.screen.can_view_entire(tree), "the hierarchy in view")
        seen["lines"] = region_text(app, tree)

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps, size=NARROW)
    assert any(line.strip("│ ").endswith("(fix the problems to see it)") for line in seen["lines"]), seen["lines"]


# --- "compared with the saved version" after opening another file or saving ------------

async def compared_with_saved(app, pilot) -> str:
    """An edit that changes the meaning, compared with the saved version: the panel's words."""
    from tests.hltl_tui.test_app_editor_meaning import pick, shown

    source = app.screen.query_one("#source")
    edited = source.text.replace("F (d5 & default & X", "F (d7 & default & X")
    source.load_text(edited)
    await until(pilot, lambda: app.screen.analysed_text == edited, "the check of the edit")
    await pick(app, pilot, "Compare with saved version")
    await until(pilot, lambda: "not equivalent" in shown(app, "#changes"), "the witness")
    return shown(app, "#changes")


@pytest.mark.slow  # over 2 s: make test-slow
def test_the_saved_version_comparison_goes_when_another_file_is_opened(tmp_path):
    other = tmp_path / "s2.hltl"
    shutil.copy(SPECS / "scenario2.hltl", other)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        seen["compared"] = await compared_with_saved(app, pilot)
        app.screen._open(other)
        await pilot.pause()
        seen["shown after opening"] = app.screen.query_one("#changes").display

    drive(Launch(spec=str(scenario1_copy(tmp_path))), steps)
    assert "not equivalent" in seen["compared"]
    assert seen["shown after opening"] is False


@pytest.mark.slow  # over 2 s: make test-slow
def test_saving_says_the_text_is_the_saved_version_now(tmp_path):
    from tests.hltl_tui.test_app_editor_meaning import shown

    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        seen["compared"] = await compared_with_saved(app, pilot)
        await pilot.press("ctrl+s")
        await until(pilot, lambda: "(modified)" not in app.screen.sub_title, "the save")
        seen["after saving"] = shown(app, "#changes")

    drive(Launch(spec=str(scenario1_copy(tmp_path))), steps)
    assert "not equivalent" not in seen["after saving"]
    assert " ".join(seen["after saving"].split()).startswith("the text on screen is the saved version now")


# --- the plan screen plans the editor's file of now -------------------------------------

@pytest.mark.slow  # over 2 s: make test-slow
def test_the_plan_screen_plans_the_file_the_editor_has_now_and_names_it(tmp_path):
    """After F5 on one file, opening another and F3, the plan screen planned the first; its
    Task field read only "editor's spec:"."""
    other = tmp_path / "s2.hltl"
    shutil.copy(SPECS / "scenario2.hltl", other)
    seen = {}

    def plan_status(app) -> str:
        return str(app.screen.query_one("#plan-status").render())

    async def steps(app, pilot):
        await settled(app, pilot)
        await pilot.press("f5")
        await until(pilot, lambda: plan_status(app).startswith("solved"), "the first plan")
        seen["first task"] = _task_line(app)
        await pilot.press("f2")
        app.screen._open(other)
        await settled(app, pilot)
        await pilot.press("f3")
        await pilot.pause()
        seen["task"], seen["status"] = _task_line(app), plan_status(app)
        await pilot.press("ctrl+g")
        await until(pilot, lambda: plan_status(app).startswith("solved"), "the second plan")
        await pilot.pause()
        seen["title"] = str(app.screen.query_one("#plan-title").render())

    drive(Launch(spec=str(scenario1_copy(tmp_path))), steps, size=NARROW)
    assert "s1.hltl (edit" in seen["first task"]
    assert "s2.hltl (edit" in seen["task"] and "the editor has s2.hltl now" in seen["status"]
    assert seen["title"].startswith(str(other))


def _task_line(app) -> str:
    return next(line for line in screen_text(app).splitlines() if line.lstrip().startswith("Task"))


# --- ctrl+t: an example is not a value; the description whole ----------------------------

def test_a_holes_example_reads_as_an_example_and_an_empty_form_says_so(tmp_path):
    from hltl.grammar.authoring.patterns import pattern

    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        chosen = pattern("prompt_reaction")
        app.push_screen(HoleForm(chosen, app.screen.vocabulary, ""))
        await until(pilot, lambda: isinstance(app.screen, HoleForm), "the hole form")
        await pilot.pause()
        fields = list(app.screen.query("Input"))
        seen["placeholders"] = [field.placeholder for field in fields]
        seen["style"] = fields[0].get_component_rich_style("input--placeholder")
        seen["shown"] = " ".join(" ".join(region_text(app, app.screen.query_one("#hole-description"))).split())
        seen["description"] = chosen.description
        await pilot.click("#insert")
        seen["errors"] = str(app.screen.query_one("#hole-errors").render())
        seen["buttons"] = app.screen.query_one("#insert").region

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps, size=NARROW)
    assert seen["placeholders"] == ["e.g. dispose", "e.g. emptybin"]  # the pattern's office example
    assert seen["style"].italic
    assert seen["shown"] == seen["description"]  # whole, on as many lines as it takes
    assert seen["errors"].startswith("t and r: nothing typed yet")
    assert seen["buttons"].bottom <= NARROW[1]  # Insert in sight at 80x24


# --- the open dialog's "Did you mean"; the final newline ---------------------------------

def test_did_you_mean_opens_the_file_meant(tmp_path):
    meant = tmp_path / "flat2.hltl"
    shutil.copy(SPECS / "flat2.hltl", meant)
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        await pilot.press("ctrl+o")
        await until(pilot, lambda: isinstance(app.screen, PathDialog), "the open dialog")
        app.screen.query_one("#path").value = str(tmp_path / "flat22.hltl")
        await pilot.press("enter")
        await until(pilot, lambda: isinstance(app.screen, ChoiceDialog), "the question")
        seen["question"] = screen_text(app)
        await pilot.press("enter")  # the first answer: open the file meant
        await pilot.pause()
        seen["file"] = app.screen.file.path

    drive(Launch(spec=str(tmp_path / "new.hltl")), steps, size=NARROW)
    assert "Did you mean flat2.hltl?" in seen["question"] and "Open flat2.hltl" in seen["question"]
    assert "New file" in seen["question"] and seen["file"] == meant


def test_a_saved_file_ends_with_a_newline_and_is_not_modified_after(tmp_path):
    path = tmp_path / "typed.hltl"
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot)
        app.screen.query_one("#source").load_text("root = F d5")  # typed, no Enter at the end
        await pilot.press("ctrl+s")
        await until(pilot, path.exists, "the save")
        await pilot.pause()
        seen["title"] = app.screen.sub_title

    drive(Launch(spec=str(path)), steps, size=NARROW)
    assert path.read_text() == "root = F d5\n"
    assert "(modified)" not in seen["title"]


# --- the plan footer ---------------------------------------------------------------------

@pytest.mark.slow  # over 2 s: make test-slow
def test_the_plan_footer_reads_step_and_keeps_every_screen_key_whole_at_80x24():
    from tests.hltl_tui.test_app_plan_layout import drive as drive_plan, planned

    seen = {}

    async def steps(app, pilot, messages):
        await planned(app, pilot, messages)
        lines = screen_text(app).splitlines()
        seen["footer"], seen["status"] = lines[-1], lines[-2]

    drive_plan(steps, NARROW)
    assert "[ ] step" in seen["footer"] and "∓" not in seen["footer"]
    assert "f2 Editor f4 Study" in seen["footer"]
    assert "space plays" in seen["status"]

"""The editor at every terminal size (nothing cut off or overlapping from 80x24 up): the sizes table, the problems panel,
the comparison panel, the footer, and the snapshots of scenario123."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest

from hltl.grammar.budget import Budget
from hltl.tui import live

from hltl.tui.app import Launch
from tests.conftest import ROOT
from tests.hltl_tui.snapshots import SIZES, assert_snapshot, masked_durations, screen_text
from tests.hltl_tui.test_app_editor import BIG_SPEC_SECONDS, drive, settled, status, until

SCENARIO123 = ROOT / "samples" / "specs" / "scenario123.hltl"
SIX_PROBLEMS = """\
@world office
root = F a & F b
a = F (kitchn & X dd5)
b = F (gg & X (emptybn & F (dd1 & ofice)))
"""


def region_text(app, widget) -> list[str]:
    """The lines of the screen inside ``widget``'s region (border included), as drawn now."""
    lines = screen_text(app).splitlines()
    region = widget.region
    return [line[region.x:region.right].ljust(region.width)
            for line in lines[region.y:region.bottom]]


def scenario123(steps, size):
    drive(Launch(spec=str(SCENARIO123)), steps, size=size)


# --- found 1: the sizes table ---------------------------------------------------------

@pytest.mark.slow  # over 3 s: make test-slow
@pytest.mark.parametrize("size", [(120, 36), (80, 24)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_the_sizes_table_shows_every_name_and_column_whole_on_first_paint(size):
    """At 120 columns the first row was cut, names read `phi2_` and the time column `ti`."""
    from hltl.grammar import load_spec

    names = load_spec(SCENARIO123.read_text()).names
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot, BIG_SPEC_SECONDS)
        table = app.screen.query_one("#sizes")
        table.focus()  # scrolls it into view where the column is too short for every panel
        await until(pilot, lambda: app.screen.can_view_entire(table), "the table in view")
        seen["lines"] = region_text(app, table)

    scenario123(steps, size)
    lines = seen["lines"]
    header = next(i for i, line in enumerate(lines) if "spec" in line and "states" in line)
    assert re.search(r"\btime\b", lines[header]), lines[header]
    assert lines[header + 1].split("│")[1].split()[0] == names[0]  # the first row is the first spec
    rows = [line for line in lines[header + 1:] if re.search(r"phi\d_\d", line)]
    shown = [re.search(r"phi\d_\d\b", row).group(0) for row in rows]
    assert shown == list(names[:len(shown)]) and len(shown) >= 5
    columns = {row.index(" / ") for row in rows}  # the states column starts in one place
    assert len(columns) == 1, rows
    assert all(re.search(r"\d+ ms\b", row) for row in rows)  # and the time column is whole


# --- found 2: the problems panel -------------------------------------------------------

def test_every_problem_can_be_reached_by_scrolling_and_a_cut_list_says_how_many_more(tmp_path):
    """With 6 problems only 2 were visible, scrolling did not reveal the rest, and no
    '… and N more' appeared."""
    path = tmp_path / "six.hltl"
    path.write_text(SIX_PROBLEMS)
    seen = {}

    async def steps(app, pilot):
        await until(pilot, lambda: "6 problem" in status(app), "the six problems")
        await pilot.pause()
        panel = app.screen.query_one("#problems")
        seen["top"] = "\n".join(region_text(app, panel))
        panel.scroll_end(animate=False)
        await pilot.pause()
        seen["bottom"] = "\n".join(region_text(app, panel))

    drive(Launch(spec=str(path)), steps, size=(120, 36))
    assert "kitchn" in seen["top"] and re.search(r"… and \d more", seen["top"])
    assert "ofice" in seen["bottom"]  # the sixth problem, once scrolled to


def test_one_problem_taller_than_the_panel_is_not_counted_as_one_more(tmp_path):
    """At 80x24 the only problem, cut by the panel's rows, read '… and 1 more' under it."""
    path = tmp_path / "one.hltl"
    path.write_text((ROOT / "samples/specs/scenario1.hltl").read_text() + "\nextra = F (d10 & X dispose)\n")
    seen = {}

    async def steps(app, pilot):
        await until(pilot, lambda: "1 problem" in status(app), "the one problem")
        await pilot.pause()
        panel = app.screen.query_one("#problems")
        seen["cut"] = panel.virtual_size.height > panel.scrollable_content_region.height
        seen["border"] = panel.border_subtitle

    drive(Launch(spec=str(path)), steps, size=(80, 24))
    assert seen == {"cut": True, "border": "… (scroll for the rest)"}


def test_f10_gives_the_problems_panel_the_whole_screen_at_80x24(tmp_path):
    """Maximised, the panel kept its 5 rows (its height in the layout) in a screen of 24."""
    path = tmp_path / "six.hltl"
    path.write_text(SIX_PROBLEMS)
    seen = {}

    async def steps(app, pilot):
        await until(pilot, lambda: "6 problem" in status(app), "the six problems")
        panel = app.screen.query_one("#problems")
        panel.focus()
        await pilot.press("f10")
        await pilot.pause()
        seen["maximised"], seen["height"] = app.screen.maximized is panel, panel.region.height
        seen["text"] = "\n".join(region_text(app, panel))

    drive(Launch(spec=str(path)), steps, size=(80, 24))
    assert seen["maximised"] and seen["height"] >= 22
    assert "kitchn" in seen["text"] and "ofice" in seen["text"]  # all six at once


# --- found 3: the comparison panel and the footer --------------------------------------

@pytest.mark.slow  # over 3 s: make test-slow
@pytest.mark.parametrize("size", [(120, 36), (80, 24)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_the_comparison_panel_keeps_its_border_and_hint_and_can_be_maximised(size):
    """At 120x36 the comparison panel lost its bottom border and hint; at 80x24 it was gone
    and could not be focused or maximised."""
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot, BIG_SPEC_SECONDS)
        await pilot.pause(0.2)  # the status line just grew: let the layout follow
        panel = app.screen.query_one("#comparison")
        panel.focus()  # as Tab or Escape from the text would: the side column scrolls to it
        await until(pilot, lambda: app.screen.can_view_entire(panel), "the panel in view")
        seen["focused"] = app.screen.focused is panel
        seen["lines"] = region_text(app, panel)
        await pilot.press("f10")
        await pilot.pause()
        seen["maximised"] = app.screen.maximized is panel
        seen["height"] = panel.region.height
        seen["whole"] = screen_text(app)

    scenario123(steps, size)
    lines = seen["lines"]
    assert seen["focused"] and seen["maximised"]
    assert seen["height"] >= size[1] - 2  # the screen but the footer (its column height was 16 at most)
    assert "hierarchical vs flat" in lines[0] and lines[-1].strip().startswith("╰")
    assert "long limits" in " ".join(lines)  # the hint, on screen
    assert "…" not in "".join(lines[:6])  # the table's words whole ("hierarchic…" at 80 columns)
    assert "hierarchical vs flat" in seen["whole"]


@pytest.mark.slow  # over 3 s: make test-slow
@pytest.mark.parametrize("size", [(120, 36), (80, 24)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_the_footer_shows_quit_help_and_the_other_screens(size):
    """The footer was cut: no F3 at 120 columns, no Quit or F1-F3 at 80."""
    seen = {}

    async def steps(app, pilot):
        await settled(app, pilot, BIG_SPEC_SECONDS)
        seen["footer"] = screen_text(app).splitlines()[-1]

    scenario123(steps, size)
    for key in ("^q Quit", "f1 Help", "f3 Plan", "f4 Study", "^s Save"):
        assert key in seen["footer"], seen["footer"]


# --- the must-show: snapshots of scenario123 at three sizes --------------------------------

@pytest.mark.slow  # over 3 s: make test-slow
@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_editor_snapshot_of_scenario123(size, monkeypatch):
    monkeypatch.chdir(ROOT)  # the header shows the path as given: the same in every checkout
    # One limit for the flat automaton: with the time limit and the state limit both live, which
    # one a 126,480-state product meets first depends on the machine's speed, and so would the
    # status line. The time limit alone stops it on every machine (the whole build takes minutes).
    monkeypatch.setattr(live, "LIVE", replace(live.LIVE, flat=Budget(live.LIVE.flat.seconds)))

    async def steps(app, pilot):
        app.screen.query_one("#source").cursor_blink = False  # a blink is a timing too: always on
        await settled(app, pilot, BIG_SPEC_SECONDS)
        await until(pilot, lambda: app.screen._examples_done == app.screen.generation, "the example runs",
                    BIG_SPEC_SECONDS)
        await pilot.pause(0.2)
        assert_snapshot(app, f"editor-{size[0]}x{size[1]}")

    with masked_durations():  # from the start: the first check's figures come before any key
        drive(Launch(spec="samples/specs/scenario123.hltl"), steps, size=size)

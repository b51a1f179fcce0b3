"""Snapshot tests without a plugin: Textual's own SVG screenshot, compared with a stored file.

Why not pytest-textual-snapshot: 1.1.0 pins syrupy 4.8.0, which needs pytest below 9,
and the project runs pytest 9; pinning the whole suite's runner back for one plugin is the
wrong trade.  Textual already draws the screen as SVG (``App.export_screenshot`` uses the
same compositor render); this module stores that SVG beside a plain-text copy of the same
screen, so a review reads the text and a person can open the picture.

- A snapshot is ``snapshots/<name>.txt`` and ``snapshots/<name>.svg``.  The text is compared
  first (a readable diff in the failure), then the SVG (colours and styles).
- ``HLTL_UPDATE_SNAPSHOTS=1 pytest ...`` writes them instead of comparing; review the diff.
- A mismatch leaves ``<name>.actual.txt`` / ``.actual.svg`` beside the stored files (ignored
  by git) to look at.
- Live timings are masked at their one source, ``hltl.tui.durations`` (``masked_durations``),
  so a run that took 0.31 s and one that took 0.29 s draw the same picture.
"""

from __future__ import annotations

import difflib
import io
import os
from contextlib import contextmanager
from pathlib import Path

from rich.console import Console

FOLDER = Path(__file__).parent / "snapshots"
SIZES = ((80, 24), (120, 36), (200, 50))  # a laptop split pane, a usual window, a big terminal


def render(app) -> tuple[str, str]:
    """The screen in front as (plain text, SVG), drawn as ``App.export_screenshot`` draws it."""
    width, height = app.size
    console = Console(width=width, height=height, file=io.StringIO(), force_terminal=True,
                      color_system="truecolor", record=True, legacy_windows=False, safe_box=False)
    console.print(app.screen._compositor.render_update(full=True, screen_stack=app._background_screens))
    text = console.export_text(clear=False)
    return "\n".join(line.rstrip() for line in text.splitlines()) + "\n", console.export_svg(title=app.title)


def screen_text(app) -> str:
    return render(app)[0]


@contextmanager
def masked_durations():
    """Every duration the app shows reads ``#.## s`` / ``## ms`` meanwhile."""
    from hltl.tui import durations

    before, durations.MASKED = durations.MASKED, True
    try:
        yield
    finally:
        durations.MASKED = before


def assert_snapshot(app, name: str) -> None:
    """The screen in front equals the stored snapshot ``name`` (or is stored, when updating)."""
    text, svg = render(app)
    stored_text, stored_svg = FOLDER / f"{name}.txt", FOLDER / f"{name}.svg"
    if os.environ.get("HLTL_UPDATE_SNAPSHOTS"):
        FOLDER.mkdir(exist_ok=True)
        stored_text.write_text(text, encoding="utf-8")
        stored_svg.write_text(svg, encoding="utf-8")
        return
    assert stored_text.exists(), f"no snapshot {name}: run with HLTL_UPDATE_SNAPSHOTS=1 and review it"
    expected_text = stored_text.read_text(encoding="utf-8")
    same_svg = stored_svg.exists() and stored_svg.read_text(encoding="utf-8") == svg
    if text == expected_text and same_svg:
        return
    (FOLDER / f"{name}.actual.txt").write_text(text, encoding="utf-8")
    (FOLDER / f"{name}.actual.svg").write_text(svg, encoding="utf-8")
    diff = "".join(difflib.unified_diff(expected_text.splitlines(True), text.splitlines(True),
                                        f"{name}.txt (stored)", f"{name}.actual.txt"))
    raise AssertionError(f"snapshot {name} differs; see {FOLDER}/{name}.actual.svg\n"
                         + (diff or "the text is the same: colours or styles changed"))

"""The editor's find bar: one line under the text, open while a word is looked for.

Enter (or down) selects the next match in the text, up the one before, both wrapping
around; Escape closes the bar and gives the text its focus back, with the match selected.
The text area finds and selects the matches (``SpecTextArea.step_match``); the bar
holds the word and says which match is selected.
"""

from __future__ import annotations

from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal
from textual.widgets import Input, Label, Static

from hltl.tui.editing import matches
from hltl.tui.widgets.spec_text import SpecTextArea

__all__ = ["FindBar"]


class FindBar(Horizontal):
    """Find in ``text_area`` (the screen's SpecTextArea)."""

    DEFAULT_CSS = """
    FindBar {
        height: 1;
        background: $boost;
    }
    FindBar Label {
        padding: 0 1;
    }
    FindBar #find-input {
        width: 1fr;
    }
    FindBar #find-count {
        width: auto;
        min-width: 10;
        padding: 0 1;
        color: $text-muted;
    }
    """

    BINDINGS = [Binding("escape", "close", "Close find", show=False),
                Binding("down", "step(1)", "Next match", show=False),
                Binding("up", "step(-1)", "Previous match", show=False)]

    def __init__(self, text_area: SpecTextArea, **kwargs):
        super().__init__(**kwargs)
        self.text_area = text_area
        self._at = -1  # the match selected last (index into the matches of the text now)
        self.display = False

    def compose(self) -> ComposeResult:
        yield Label("find:")
        yield Input(id="find-input", compact=True, placeholder="text (lowercase: any case)")
        yield Static("", id="find-count", markup=False)

    def open(self) -> None:
        """Show the bar with the selected text (one line) as its word, ready to type."""
        selected = self.text_area.selected_text
        field = self.query_one(Input)
        if selected and "\n" not in selected:
            field.value = selected
        self.display = True
        self._at = -1
        field.focus()

    @on(Input.Submitted, "#find-input")
    def _next(self) -> None:
        self.action_step(1)

    @on(Input.Changed, "#find-input")
    def _word_changed(self) -> None:
        self._at = -1
        self._say(len(self._found()), None)

    def action_step(self, step: int) -> None:
        count, at = self.text_area.step_match(self.query_one(Input).value, self._at, step)
        if at is not None:
            self._at = at
        self._say(count, at)

    def action_close(self) -> None:
        self.display = False
        self.text_area.focus()

    def _found(self) -> list:
        return matches(self.text_area.text, self.query_one(Input).value)

    def _say(self, count: int, at: int | None) -> None:
        word = self.query_one(Input).value
        if not word:
            text = ""
        elif not count:
            text = "no match"
        else:
            text = f"{at + 1} of {count}" if at is not None else f"{count} match{'es' * (count != 1)}"
        self.query_one("#find-count", Static).update(text)

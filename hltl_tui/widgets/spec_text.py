"""The editor's text area: coloured by the grammar's own word kinds, problems underlined.

Textual colours text from tree-sitter captures; there is no tree-sitter grammar
for H-LTL_f, so this fills the same highlight map from ``hltl.grammar.tokens``
instead (byte offsets per line, as Textual expects) and adds two more styles,
``hltl.error`` for the place of each problem the checker reported and
``hltl.warning`` for each semantic warning (``hltl.planner.reasoning.lint``).

While the completion popup (``popup``) is open, the keys it needs (up, down, Tab,
Enter, Escape) go to it; every other key closes it.  Typing a letter of a word
asks the screen for completions (``CompletionWanted``).
"""

from __future__ import annotations

import dataclasses

from rich.style import Style
from textual import events
from textual._text_area_theme import TextAreaTheme
from textual.binding import Binding
from textual.message import Message
from textual.widgets import TextArea

__all__ = ["SpecTextArea", "STYLE_OF_KIND", "ERROR", "WARNING", "theme_for", "editor_theme"]

STYLE_OF_KIND = {
    "temporal": "keyword",
    "boolean": "operator",
    "name": "variable.builtin",
    "definition": "function",
    "level": "type",
    "constant": "boolean",
    "comment": "comment",
    "punctuation": "punctuation.bracket",
    "invalid": "hltl.error",
    "directive": "keyword",
}
ERROR = "hltl.error"
WARNING = "hltl.warning"


# The text's colours follow the app's theme: a light app gets a light editor.
BASES = {"hltl-dark": ("monokai", "bright_red", "yellow"), "hltl-light": ("github_light", "red3", "dark_orange3")}


def editor_theme(name: str) -> TextAreaTheme:
    base_name, error_colour, warning_colour = BASES[name]
    base = TextAreaTheme.get_builtin_theme(base_name)
    styles = {**base.syntax_styles, ERROR: Style(color=error_colour, underline=True, bold=True),
              WARNING: Style(color=warning_colour, underline=True)}
    return dataclasses.replace(base, name=name, syntax_styles=styles)


def theme_for(app_theme) -> str:
    """The editor's theme for a Textual app theme (``Theme.dark``)."""
    return "hltl-dark" if app_theme.dark else "hltl-light"


class SpecTextArea(TextArea):
    """A code editor for ``.hltl`` text; ``show_problems`` underlines where the checker points."""

    _problems: tuple[tuple[int, int, str], ...] = ()  # (row, column, style), 0-based; TextArea colours during __init__

    # Every editor moves to the text's start and end with ctrl+Home / ctrl+End; Textual's has no such keys.
    BINDINGS = [
        Binding("ctrl+home", "text_start", "Start of text", show=False),
        Binding("ctrl+end", "text_end", "End of text", show=False),
        Binding("ctrl+shift+home", "text_start(True)", "Select to the start", show=False),
        Binding("ctrl+shift+end", "text_end(True)", "Select to the end", show=False),
    ]

    class CompletionWanted(Message):
        """A word is being typed (or the popup's word changed): complete it."""

    class CompletionChosen(Message):
        """Tab or Enter took the popup's highlighted candidate."""

    def __init__(self, text: str = "", **kwargs):
        super().__init__(text, soft_wrap=False, tab_behavior="indent", show_line_numbers=True,
                         highlight_cursor_line=True, **kwargs)
        for name in BASES:
            self.register_theme(editor_theme(name))
        self.theme = "hltl-dark"
        self.popup = None  # the screen's CompletionPopup

    def on_mount(self) -> None:
        self._follow(self.app.current_theme)
        self.app.theme_changed_signal.subscribe(self, self._follow)

    def _follow(self, app_theme) -> None:
        self.theme = theme_for(app_theme)

    async def _on_key(self, event: events.Key) -> None:
        popup = self.popup
        if popup is not None and popup.is_open and event.key in ("up", "down", "tab", "enter", "escape"):
            event.stop()
            event.prevent_default()
            if event.key in ("up", "down"):
                popup.move(-1 if event.key == "up" else 1)
            elif event.key == "escape":
                popup.hide()
            else:
                self.post_message(self.CompletionChosen())
            return
        await super()._on_key(event)
        typed = event.character is not None and (event.character.isalnum() or event.character in "_@")
        if typed or (event.key == "backspace" and popup is not None and popup.is_open):
            self.post_message(self.CompletionWanted())
        elif popup is not None and popup.is_open:
            popup.hide()

    def action_text_start(self, select: bool = False) -> None:
        self.move_cursor((0, 0), select=select)

    def action_text_end(self, select: bool = False) -> None:
        self.move_cursor(self.document.end, select=select)

    def on_mouse_down(self) -> None:
        if self.popup is not None:
            self.popup.hide()

    def show_problems(self, places, warnings=()) -> None:
        """Underline the word at each ``(line, column)`` (1-based, as diagnostics give them):
        errors at ``places``, warnings at ``warnings``."""
        self._problems = tuple((line - 1, max(column - 1, 0), style)
                               for found, style in ((places, ERROR), (warnings, WARNING))
                               for line, column in found if line > 0)
        self._build_highlight_map()
        self.refresh()

    def forget_problems(self) -> None:
        if self._problems:
            self.show_problems(())

    def _build_highlight_map(self) -> None:
        from hltl.grammar.tokens import classify

        self._line_cache.clear()
        highlights = self._highlights
        highlights.clear()
        lines = self.document.lines
        for row, line in enumerate(lines):
            for start, end, kind in classify(line):
                highlights[row].append((_byte(line, start), _byte(line, end), STYLE_OF_KIND[kind]))
        for row, column, style in self._problems:
            if row < len(lines):
                line = lines[row]
                end = _word_end(line, column)
                highlights[row].append((_byte(line, column), _byte(line, end), style))


def _byte(line: str, column: int) -> int:
    return len(line[:column].encode("utf-8"))


def _word_end(line: str, column: int) -> int:
    """The end of the word at ``column`` (at least one character, or the line's end)."""
    if column >= len(line):
        return len(line)
    end = column + 1
    if _in_word(line[column]):
        while end < len(line) and _in_word(line[end]):
            end += 1
    return end


def _in_word(ch: str) -> bool:
    return ch.isalnum() or ch == "_"

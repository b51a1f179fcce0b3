"""F1: help for the screen in front, its keys (as the user's keymap has them) and, for the
editor, the language reference."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Label, Static

from hltl.tui.help_text import help_for
from hltl.tui.keymap import APP, SCREEN_KEYS

__all__ = ["HelpScreen", "key_rows"]


def key_rows(app, keys, screen) -> list[tuple[str, str]]:
    """(keys as shown, description) per action of ``keys`` that works on ``screen`` now (a
    participant mid-session is not shown the researcher's keys); one row per group."""
    from textual.actions import parse

    chosen = dict(app.launch.keys)
    rows: dict[str, tuple[list[str], str]] = {}
    for key in keys:
        target, name, parameters = parse(key.action)
        if not (app if target == "app" else screen).check_action(name, parameters):
            continue
        shown = [app.get_key_display(Binding(k, key.action)) for k in chosen.get(key.id, key.keys).split(",")]
        found = rows.setdefault(key.group or key.action, ([], key.group or key.description))
        found[0].extend(k for k in shown if k not in found[0])
    return [(" ".join(shown), description) for shown, description in rows.values()]


class HelpScreen(ModalScreen[None]):
    """Help for ``mode`` (None: a dialog or another screen, then only the app's keys)."""

    BINDINGS = [Binding("escape,f1,q", "dismiss", "Close")]
    DEFAULT_CSS = """
    HelpScreen #help-dialog {
        width: 100;
        max-width: 95%;
        height: 90%;
        border: thick $primary 60%;
        background: $surface;
        padding: 0 1;
    }
    HelpScreen #help-body {
        height: 1fr;
    }
    HelpScreen #help-text {
        height: auto;
    }
    """

    def __init__(self, mode: str | None, under):
        super().__init__(classes="dialog")
        self.mode, self.under = mode, under  # the screen the help is about

    def compose(self) -> ComposeResult:
        screen_rows = key_rows(self.app, SCREEN_KEYS.get(self.mode, ()), self.under)
        title = f"Help: the {self.mode} screen" if self.mode else "Help"
        with Vertical(id="help-dialog"):
            yield Label(f"{title}   (Escape or F1 closes)", id="dialog-title", markup=False)
            with VerticalScroll(id="help-body"):
                yield Static(help_for(self.mode, screen_rows, key_rows(self.app, APP, self.under)), id="help-text")

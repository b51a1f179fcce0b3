"""One formula's automaton in a dialog, with a key to save it as Graphviz DOT."""

from __future__ import annotations

from pathlib import Path

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Footer, Label, Static

from hltl_tui.files import write_whole

__all__ = ["AutomatonDialog"]


class AutomatonDialog(ModalScreen[None]):
    """States and guarded edges of one DFA; ``d`` writes its DOT next to the spec."""

    BINDINGS = [Binding("escape,enter", "dismiss", "Close"), Binding("d", "save_dot", "Save DOT")]

    def __init__(self, title: str, drawing, dot: str, dot_path: Path):
        super().__init__(classes="dialog")
        self._title, self._drawing, self._dot, self.dot_path = title, drawing, dot, dot_path

    def compose(self) -> ComposeResult:
        with Vertical(id="automaton-dialog"):
            yield Label(self._title, id="dialog-title")
            with VerticalScroll():
                yield Static(self._drawing, id="automaton-drawing")
            yield Label(f"d: save as {self.dot_path}   Esc: close", id="automaton-hint")
        yield Footer()

    def action_save_dot(self) -> None:
        try:
            write_whole(self.dot_path, self._dot)
        except OSError as error:
            self.notify(f"could not save {self.dot_path}: {error}", severity="error")
            return
        self.notify(f"saved {self.dot_path}")

"""The spec editor (placeholder until the editor lands)."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.screen import Screen
from textual.widgets import Footer, Header, TextArea


class EditorScreen(Screen):
    def __init__(self, launch):
        super().__init__()
        self.launch = launch

    def compose(self) -> ComposeResult:
        yield Header()
        yield TextArea(id="source")
        yield Footer()

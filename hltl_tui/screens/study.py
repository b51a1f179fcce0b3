"""The study runner (placeholder until the study screen lands)."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.screen import Screen
from textual.widgets import Footer, Header, Static


class StudyScreen(Screen):
    def __init__(self, launch):
        super().__init__()
        self.launch = launch

    def compose(self) -> ComposeResult:
        yield Header()
        yield Static("Study runner", id="study-placeholder")
        yield Footer()

"""Plan previews (placeholder until the plan screen lands)."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.screen import Screen
from textual.widgets import Footer, Header, Static


class PlanScreen(Screen):
    def __init__(self, launch):
        super().__init__()
        self.launch = launch
        self.spec_text: str | None = None
        self.spec_file: str | None = None

    def compose(self) -> ComposeResult:
        yield Header()
        yield Static("Plan previews", id="plan-placeholder")
        yield Footer()

    def use_spec(self, text: str, filename: str) -> None:
        self.spec_text, self.spec_file = text, filename

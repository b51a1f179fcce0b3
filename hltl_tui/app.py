"""The Textual app: a welcome screen until the app issue brings the editor and previews."""

from __future__ import annotations

WELCOME = (
    "H-LTL_f Studio\n\n"
    "The editor with live checking, plan previews and the study runner arrive with the app issue.\n"
    "Meanwhile the `hltl` command does the work: `hltl --help`.\n\n"
    "Press q to quit."
)


def make_app():
    """The app object (a factory, so tests build it without running it)."""
    from textual.app import App, ComposeResult
    from textual.binding import Binding
    from textual.widgets import Footer, Header, Static

    class StudioApp(App):
        TITLE = "H-LTL_f Studio"
        BINDINGS = [Binding("q", "quit", "Quit", id="quit")]

        def compose(self) -> ComposeResult:
            yield Header()
            yield Static(WELCOME, id="welcome")
            yield Footer()

    return StudioApp()


def main() -> int:
    make_app().run()
    return 0

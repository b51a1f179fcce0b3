"""The Textual app (placeholder until the app issue): shows what the Studio will offer."""

from __future__ import annotations


def main() -> int:
    from textual.app import App, ComposeResult
    from textual.widgets import Footer, Header, Static

    class StudioApp(App):
        TITLE = "H-LTL_f Studio"
        BINDINGS = [("q", "quit", "Quit")]

        def compose(self) -> ComposeResult:
            yield Header()
            yield Static(
                "H-LTL_f Studio\n\nThe editor, plan previews and the study runner arrive with the "
                "app issue.\nUse the `hltl` command meanwhile: `hltl --help`.\n\nPress q to quit.",
                id="welcome",
            )
            yield Footer()

    StudioApp().run()
    return 0

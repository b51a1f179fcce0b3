"""The researcher's start panel: which study, where answers go, whose turn it is."""

from __future__ import annotations

from pathlib import Path

from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
from textual.widgets import Button, Input, Label, Static

__all__ = ["StartPanel", "unfinished_codes"]

RESUME_NOTE = ("Every answer is saved the moment it is given. Quitting or a crash loses nothing: "
               "type the participant's code and press Resume to continue where they stopped.")
LOCK_NOTE = ("Start and Resume hand the screen to the participant. It comes back only with your "
             "passphrase (ctrl+u on their screen), so set one before the first participant.")
LOCK_SET = "Passphrase set: ctrl+u and the passphrase take the participant's screen back."


def unfinished_codes(store_path: str, study) -> list[str]:
    """Codes of this study's running sessions in the store (none when there is no store yet),
    each open in another window marked so.

    A store that cannot be read lists nothing here: Start and Resume report it properly.
    """
    from studies.database import is_url

    if not (is_url(store_path) or Path(store_path).is_file()):
        return []
    from grammar.errors import HltlError
    from studies.store import Store

    try:
        with Store(store_path, create=False) as store:
            elsewhere = store.held_elsewhere()
            return [s["participant"] + (" (open in another window)" if s["participant"] in elsewhere else "")
                    for s in store.sessions() if s["status"] == "running" and s["study"] == study.sha256]
    except HltlError:
        return []


class StartPanel(Vertical):
    def __init__(self, store_path: str, **kwargs):
        super().__init__(**kwargs)
        self.store_path = store_path

    def compose(self) -> ComposeResult:
        from studies.runner import new_code

        yield Static("Loading the study...", id="study-which", markup=False)
        yield Static(f"Answers go to {Path(self.store_path).resolve()}", id="study-where", markup=False)
        with Horizontal(id="study-code-row"):
            yield Label("Participant code ")
            yield Input(new_code(), id="study-code", placeholder="letters, digits, - and _")
            yield Button("Start", id="study-start", variant="primary", disabled=True)
            yield Button("Resume", id="study-resume", disabled=True)
        with Horizontal(id="study-lock-row"):
            yield Label("Researcher passphrase ")
            yield Input(id="study-passphrase", password=True, placeholder="set once, kept while the app runs")
        yield Static(LOCK_NOTE, id="study-lock-note", markup=False)
        yield Static("", id="study-unfinished", markup=False)
        yield Static(RESUME_NOTE, id="study-note", markup=False)

    @property
    def code(self) -> str:
        return self.query_one("#study-code", Input).value.strip()

    @property
    def passphrase(self) -> str:
        return self.query_one("#study-passphrase", Input).value

    def passphrase_taken(self) -> None:
        """The typed passphrase is the lock now: the field empties (nobody reads it later)."""
        self.query_one("#study-passphrase", Input).value = ""
        self.query_one("#study-lock-note", Static).update(LOCK_SET)

    def show_study(self, study, unfinished: list[str]) -> None:
        """The loaded study; Start and Resume work from now on."""
        self.query_one("#study-which", Static).update(
            f"Study: {study.title} (version {study.version}), {len(study.items)} items\n"
            f"from {study.filename}")
        self.show_unfinished(unfinished)
        for button in self.query(Button):
            button.disabled = False
        self.query_one("#study-code", Input).focus()

    def show_unavailable(self, reason: str) -> None:
        self.query_one("#study-which", Static).update(reason)
        for button in self.query(Button):
            button.disabled = True

    def show_unfinished(self, codes: list[str]) -> None:
        self.query_one("#study-unfinished", Static).update(
            f"Unfinished sessions: {', '.join(codes)}" if codes else "")

    def new_participant(self) -> None:
        """A fresh code for the next participant, ready to edit."""
        from studies.runner import new_code

        code = self.query_one("#study-code", Input)
        code.value = new_code()
        code.focus()

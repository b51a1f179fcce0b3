"""The app one visitor of a served study gets: the participant's screen for one code, and nothing else.

``hltl serve study`` starts one process of this per browser connection (through
textual-serve), as ``python -m hltl.tui.participant_app --code CODE``; the study file and
the database come in the environment (``HLTL_SERVE_STUDY``, ``HLTL_SERVE_DB``), so a
database URL's password never shows in a process list.  There is no editor, no plan
screen, no results, no researcher's key and no file name on screen: the door
(:func:`hltl.studies.runner.enter`) starts, resumes or ends the code's session, or says why
it cannot.

A process whose server died ends with it (on Linux the kernel ends it at once; elsewhere a
thread notices within a second), so no orphan holds a participant's session: a claim dies
with its process.
"""

from __future__ import annotations

import argparse
import os
import threading
from dataclasses import dataclass

__all__ = ["Visit", "make_participant_app", "main", "STUDY_ENV", "DB_ENV"]

STUDY_ENV, DB_ENV = "HLTL_SERVE_STUDY", "HLTL_SERVE_DB"
ORPHAN_CHECK_SECONDS = 0.25


@dataclass(frozen=True)
class Visit:
    code: str
    db: str
    study: str | None = None  # None: the bundled study


def make_participant_app(visit: Visit):
    """The app object for one visitor, built but not running."""
    from textual import work
    from textual.app import App
    from textual.binding import Binding
    from textual.screen import Screen
    from textual.widgets import Static

    from hltl.grammar.errors import HltlError
    from hltl.tui.screens.base import StudioScreen
    from hltl.tui.screens.participant import ParticipantScreen
    from hltl.tui.study_view import read_study

    class DoorScreen(Screen):
        """A link that leads nowhere: why, in the participant's words."""

        def __init__(self, text: str):
            super().__init__()
            self.text = text

        def compose(self):
            yield Static(self.text, id="door-text", markup=False)

    class ParticipantApp(App):
        TITLE = "Study"
        CSS_PATH = "app.tcss"
        ENABLE_COMMAND_PALETTE = False
        BINDINGS = [Binding("ctrl+q", "request_quit", "Leave", priority=True)]

        def on_mount(self) -> None:
            self.push_screen(DoorScreen("Opening your session..."))
            watch_parent(self)
            self.open_visit()

        @work(thread=True, exit_on_error=False)
        def open_visit(self) -> None:
            from hltl.studies import runner
            from hltl.studies.store import Store

            store = None
            try:
                study = read_study(visit.study)
                store = Store(visit.db)
                entered = runner.enter(store, study, visit.code)
            except HltlError as error:
                if store is not None:
                    store.close()
                self.call_from_thread(self.refused, error)
                return
            self.call_from_thread(self.entered, study, store, entered)

        def entered(self, study, store, entered) -> None:
            self.push_screen(ParticipantScreen(store, entered.record, entered.session,
                                               completion=study.completion))

        def refused(self, error) -> None:
            from hltl.studies.claims import SessionInUse

            if isinstance(error, SessionInUse):
                text = ("Your session is open in another window or tab. Continue there, or close it and "
                        "open your link here again.")
            else:  # the door's own words (unknown code, a code in two spellings, a broken study)
                text = "\n".join(d.message for d in error.diagnostics)
            self.push_screen(DoorScreen(f"{text}\n\nYou can close this page."))

        def action_request_quit(self) -> None:
            if isinstance(self.screen, StudioScreen) and self.screen.owns_quit:
                self.screen.request_quit()
            else:  # the door, or a dialog over the participant's screen
                self.exit(0)

    return ParticipantApp()


def watch_parent(app) -> None:
    """Quit when the process that started this one (the server) is gone: an orphan would keep
    its claim on the participant's session alive through its heartbeat.  The app is asked to
    exit (its store lets the claim go); if it has not within a few seconds, the process ends
    anyway: every answer is committed already, and a dead process holds no claim."""
    from textual import messages

    parent = os.getppid()
    _die_with_parent()

    def watch() -> None:
        stop = threading.Event()
        while not stop.wait(ORPHAN_CHECK_SECONDS):
            if os.getppid() != parent:
                try:
                    app.post_message(messages.ExitApp())  # thread-safe, and it never waits
                except Exception:  # noqa: BLE001 - the app is going already
                    pass
                stop.wait(3.0)
                os._exit(0)

    threading.Thread(target=watch, name="orphan-watch", daemon=True).start()


def _die_with_parent() -> None:
    """On Linux, ask the kernel to end this process the moment its parent dies (at once, even
    with every core busy); elsewhere the watching thread does it."""
    import ctypes
    import signal
    import sys

    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="hltl-participant", description="One visitor of a served study.")
    parser.add_argument("--code", required=True, help="the participant code from the link")
    parser.add_argument("--db", default=os.environ.get(DB_ENV), help=f"the study database (default ${DB_ENV})")
    parser.add_argument("--study", default=os.environ.get(STUDY_ENV) or None,
                        help=f"the study file (default ${STUDY_ENV}, else the bundled study)")
    args = parser.parse_args(argv)
    if not args.db:
        parser.error(f"no database: give --db or set {DB_ENV}")
    app = make_participant_app(Visit(args.code, args.db, args.study))
    app.run()
    return app.return_code or 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())

"""The Textual app: an editor with live checking, plan previews and a study runner.

This module only assembles: what to open comes in a :class:`Launch`, each mode's
screen lives in ``hltl.tui.screens``, keys in ``hltl.tui.keymap``, the layout and
theme in ``app.tcss`` (each widget's own looks in its ``DEFAULT_CSS``).
:class:`StudioApp` can be imported, typed and started bare (``textual run
hltl.tui.app:StudioApp`` opens a new file); ``make_app`` is the factory the tests drive.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from textual.app import App, SystemCommand
from textual.screen import Screen

from hltl.tui.keymap import APP, bindings
from hltl.tui.screens.base import StudioScreen
from hltl.tui.screens.editor import EditorScreen
from hltl.tui.screens.message import ConfirmDialog
from hltl.tui.screens.plan import PlanScreen
from hltl.tui.screens.study import StudyScreen

__all__ = ["Launch", "StudioApp", "make_app", "main"]

MODES = ("editor", "plan", "study")


@dataclass(frozen=True)
class Launch:
    """What the app opens with; every field has a default a newcomer can live with."""

    spec: str | None = None  # the .hltl file the editor opens (created on first save)
    world: str | None = None  # the app's world (name or path) for files without an @world line
    mode: str = "editor"
    study: str | None = None  # study file for the study runner (default: the bundled paper study)
    store: str = "study-results.sqlite"  # the study database (--db) the study runner records answers in
    keys: tuple[tuple[str, str], ...] = ()  # (binding id, keys) the user chose over the defaults


class StudioApp(App):
    """The studio: one mode per screen (editor, plan, study), each made the first time it is shown."""

    TITLE = "H-LTL_f Studio"
    CSS_PATH = "app.tcss"
    BINDINGS = bindings(APP)

    def __init__(self, launch: Launch = Launch()):
        super().__init__()
        self.launch = launch
        self.mode_screens: dict[str, StudioScreen] = {}  # mode -> its screen, once made
        for mode, screen in (("editor", EditorScreen), ("plan", PlanScreen), ("study", StudyScreen)):
            self.add_mode(mode, partial(self._make_screen, mode, screen))

    def _make_screen(self, mode: str, screen: type[StudioScreen]) -> StudioScreen:
        self.mode_screens[mode] = made = screen(self.launch)
        return made

    def on_mount(self) -> None:
        if self.launch.keys:
            self.set_keymap(dict(self.launch.keys))
        self.switch_mode(self.launch.mode)

    def plan_spec(self, text: str, filename: str, world: str | None) -> None:
        """Hand the editor's spec (and its world when the text names none) to the plan screen."""
        self.switch_mode("plan")
        self.mode_screens["plan"].use_spec(text, filename, world)

    def check_action(self, action: str, parameters: tuple) -> bool | None:
        """App keys (mode switches, the palette) are the screens' to refuse: a study
        participant mid-session must not reach the researcher's screens.  The key of the
        screen in front is left out (of the footer too)."""
        if action == "switch_mode" and parameters and parameters[0] == self.current_mode:
            return False
        return all(screen.allows_app_action(action) for screen in self._studio_screens())

    def _studio_screens(self) -> list[StudioScreen]:
        """The stack's full screens, front last (dialogs left out)."""
        return [screen for screen in self.screen_stack if isinstance(screen, StudioScreen)]

    def unsaved_work(self) -> list[str]:
        """What quitting now would lose, one line per screen that has some."""
        return [line for screen in self.mode_screens.values() if (line := screen.unsaved())]

    def action_help(self) -> None:
        """F1: help for the screen in front (a second F1 closes it)."""
        from hltl.tui.screens.help import HelpScreen

        if isinstance(self.screen, HelpScreen):
            self.screen.dismiss(None)
            return
        mode = next((m for m, s in self.mode_screens.items() if s is self.screen), None)
        self.push_screen(HelpScreen(mode, self.screen))

    def action_toggle_maximize(self) -> None:
        """Fill the screen with the focused panel, or give the others their room back."""
        screen = self.screen
        if screen.maximized is not None:
            screen.minimize()
        elif screen.focused is None or not screen.maximize(screen.focused):
            self.notify("this panel cannot be maximised; focus another (Tab)", severity="warning")

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        """The palette: every key of the app and of the screen in front (with its key), the
        screen's commands without a key, our quit (which asks about unsaved work), the
        exports, and Textual's theme and screenshot."""
        from hltl.tui.palette import commands

        yield from commands(self, screen)

    def action_request_quit(self) -> None:
        if isinstance(self.screen, ConfirmDialog):
            return  # the question is already asked
        owner = next((s for s in reversed(self._studio_screens()) if s.owns_quit), None)
        if owner is not None:  # a participant has the screen: theirs to say what quitting is
            if owner is self.screen:
                owner.request_quit()
            return
        unsaved = self.unsaved_work()
        if not unsaved:
            self.exit(0)
            return
        question = "Quit now?\n\n" + "\n".join(unsaved)
        self.push_screen(ConfirmDialog(question, yes="Quit", no="Stay"),
                         lambda yes: self.exit(0) if yes else None)


def make_app(launch: Launch = Launch()) -> StudioApp:
    """The app object, built but not running (what the tests drive)."""
    return StudioApp(launch)


def parse_args(argv=None) -> Launch:
    """The Launch a command line asks for; bad files raise HltlError (printed by ``main``)."""
    from hltl.tui.cli.common import DB_HELP, add_version

    parser = argparse.ArgumentParser(
        prog="hltl-tui", description="H-LTL_f Studio: write hierarchical specs with live checking, "
        "automaton sizes and the flat comparison; preview plans; run comprehension studies.")
    parser.add_argument("spec", nargs="?", metavar="FILE.hltl",
                        help="spec to edit (a new file is created on first save)")
    parser.add_argument("--world", metavar="WORLD",
                        help="the world (bundled name such as 'office', or a path) for a file without "
                             "an @world line (default: office for a new file)")
    parser.add_argument("--mode", choices=MODES, default="editor", help="the screen to start on")
    parser.add_argument("--study", metavar="STUDY.yaml", help="study file (default: the bundled paper study)")
    parser.add_argument("--db", dest="store", metavar="DB", default=Launch.store,
                        help=f"the study's database, as in hltl study: {DB_HELP} (default {Launch.store})")
    parser.add_argument("--store", dest="store", help=argparse.SUPPRESS)  # its name before --db
    add_version(parser)
    parser.add_argument("--keys", metavar="KEYS.yaml",
                        help="your own keys: binding id -> keys (default: ~/.config/hltl/keys.yaml if present)")
    args = parser.parse_args(argv)
    if args.spec is not None and Path(args.spec).is_dir():
        parser.error(f"{args.spec} is a directory, not a spec file")
    if args.world is not None:
        from hltl.planner.world_format import find_world

        find_world(args.world)  # a broken world stops here, with its place, not inside the app
    return Launch(spec=args.spec, world=args.world, mode=args.mode, study=args.study, store=args.store,
                  keys=_user_keys(args.keys))


def _user_keys(named: str | None) -> tuple[tuple[str, str], ...]:
    from hltl.tui.user_keys import default_path, load_keys

    path = Path(named) if named else default_path()
    if named is None and not path.exists():
        return ()
    return load_keys(path)


def main(argv=None) -> int:
    """``hltl-tui``: check the command line, then run the app until the user quits."""
    from hltl.grammar.errors import HltlError
    from hltl.tui.cli.common import EXIT_USAGE, print_error

    try:
        launch = parse_args(argv)
    except HltlError as error:
        print_error(error)
        return EXIT_USAGE
    app = make_app(launch)
    app.run()
    return app.return_code or 0

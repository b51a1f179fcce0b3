"""The Textual app: an editor with live checking, plan previews and a study runner.

This module reads the command line into a :class:`Launch` (what to open) and starts the
app; the App itself is :class:`hltl.tui.studio.StudioApp`, each mode's screen lives in
``hltl.tui.screens``, keys in ``hltl.tui.keymap``, the layout and theme in ``app.tcss``
(each widget's own looks in its ``DEFAULT_CSS``).  ``make_app`` is the factory the tests
drive without a terminal.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hltl.tui.studio import StudioApp

__all__ = ["Launch", "make_app", "main"]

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


def make_app(launch: Launch = Launch()) -> StudioApp:
    """The app object, built but not running (what the tests drive)."""
    from hltl.tui.studio import StudioApp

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

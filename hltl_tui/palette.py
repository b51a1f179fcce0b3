"""The command palette (ctrl+p): every key of the app and of the screen in front, with the
key it is on, and the exports that have no key.

Built from ``hltl.tui.keymap`` so the palette, the footer and the help list the same
actions; an action the screen refuses now (no plan to step through, a participant
mid-session) is left out.  Textual's own Quit is replaced by ours, which asks first.
"""

from __future__ import annotations

from functools import partial

from textual.actions import parse
from textual.app import SystemCommand
from textual.binding import Binding

from hltl.tui.keymap import APP, SCREEN_KEYS
from hltl.tui.screens.base import StudioScreen

__all__ = ["commands"]


def commands(app, screen):
    """SystemCommands for ``screen`` (the screen the palette was opened on)."""
    mode = next((m for m, s in app.mode_screens.items() if s is screen), None)
    for action, (description, keys) in _actions(app, screen, mode).items():
        shown = ", ".join(keys)
        yield SystemCommand(f"{description}  ({shown})", f"key: {shown}", partial(app.run_action, action, screen))
    if isinstance(screen, StudioScreen):
        yield from screen.palette_commands()
    yield from exports(app)
    yield SystemCommand("Theme", "Change the colours (the editor follows light and dark)", app.action_change_theme)
    yield SystemCommand("Screenshot", "Save an SVG picture of the screen",
                        lambda: app.set_timer(0.1, app.deliver_screenshot))


def _actions(app, screen, mode) -> dict[str, tuple[str, list[str]]]:
    """Action -> (description, keys as shown) for every key usable on ``screen`` now."""
    chosen = dict(app.launch.keys)
    found: dict[str, tuple[str, list[str]]] = {}
    for key in (*SCREEN_KEYS.get(mode, ()), *APP):
        target, name, parameters = parse(key.action)
        if name == "pick" or not (app if target == "app" else screen).check_action(name, parameters):
            continue  # a participant's answers are not commands; nor is what the screen refuses now
        keys = found.setdefault(key.action, (key.description, []))[1]
        keys += [app.get_key_display(Binding(k, name)) for k in chosen.get(key.id, key.keys).split(",")]
    return found


def exports(app):
    """Exports without a key of their own: the study's answers and figures."""
    from hltl.tui.screens import export as export_actions

    yield SystemCommand("Export study answers as CSV", f"from {app.launch.store}, one row per answer "
                        "(as hltl study export)", partial(export_actions.study_csv, app))
    yield SystemCommand("Export study figures", f"from {app.launch.store}: preferences.png and objective.png "
                        "(as hltl study analyze --figures)", partial(export_actions.study_figures, app))

"""Every key the app answers to, as data: one place to read them, ids to remap them.

A binding's ``id`` is what a user keymap names (``App.set_keymap``), so keys can
change without touching the screens.  Screens build their ``BINDINGS`` from here.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Key", "APP", "EDITOR", "PLAN", "STUDY", "PARTICIPANT", "bindings"]


@dataclass(frozen=True)
class Key:
    id: str
    keys: str
    action: str
    description: str
    show: bool = True
    priority: bool = False


APP = (
    Key("app.editor", "f1", "app.switch_mode('editor')", "Editor"),
    Key("app.plan", "f2", "app.switch_mode('plan')", "Plan"),
    Key("app.study", "f3", "app.switch_mode('study')", "Study"),
    Key("app.quit", "ctrl+q", "app.request_quit", "Quit", priority=True),
)

EDITOR = (
    Key("editor.save", "ctrl+s", "save", "Save", priority=True),
    Key("editor.open", "ctrl+o", "open", "Open", priority=True),
    Key("editor.next_problem", "f8", "next_problem", "Next problem"),
    Key("editor.compare", "ctrl+r", "compare", "Compare flat (longer)", priority=True),
    Key("editor.plan", "f5", "plan", "Plan this spec"),
)

PLAN = (
    Key("plan.run", "ctrl+g", "run", "Plan", priority=True),
    Key("plan.cancel", "escape", "cancel", "Cancel"),
    # [ and ] step through the plan from anywhere (no form field needs brackets);
    # the arrows and home/end do too unless a text field wants them for its cursor.
    Key("plan.earlier", "[", "step(-1)", "t-1", priority=True),
    Key("plan.later", "]", "step(1)", "t+1", priority=True),
    Key("plan.earlier_arrow", "left", "step(-1)", "t-1", show=False),
    Key("plan.later_arrow", "right", "step(1)", "t+1", show=False),
    Key("plan.first", "home", "step_to(0)", "t=0", show=False),
    Key("plan.last", "end", "step_to(-1)", "last t", show=False),
)

STUDY = (  # the researcher's start panel and results
    Key("study.start", "ctrl+n", "start", "Start participant", priority=True),
    Key("study.resume", "ctrl+r", "resume", "Resume code", priority=True),
    Key("study.reload", "ctrl+l", "reload", "Reload study file", priority=True),
    Key("study.results", "ctrl+t", "toggle_results", "Run / Results", priority=True),
    Key("study.refresh", "f5", "refresh_results", "Refresh results"),
)

PARTICIPANT = (  # what a participant can press: answers, and (at the terminal) the researcher's lock
    *(Key(f"study.option_{n}", str(n), f"pick({n})", f"Answer {n}", show=False) for n in range(1, 10)),
    Key("study.researcher", "ctrl+u", "unlock", "Researcher", priority=True),
)


def bindings(keys) -> list:
    """Textual ``Binding`` objects for ``keys`` (imported here so the CLI never loads Textual)."""
    from textual.binding import Binding

    return [Binding(k.keys, k.action, k.description, show=k.show, priority=k.priority, id=k.id)
            for k in keys]

"""The plan screen's two panels: the form (what to plan) and the result (what came of it).

The form shows a task's own settings (``hltl.planner.settings``, the defaults ``hltl plan``
uses too) and reads back what the user changed; the result pane draws a plan with
``hltl.tui.plan_view`` at one instant.  Neither runs anything: the screen does.
"""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Grid, Horizontal, VerticalScroll
from textual.widgets import Button, Input, Label, Select, Static

from hltl.tui import plan_view
from hltl.tui.plan_form import FIELDS, PLACEHOLDERS, form_texts

__all__ = ["PlanForm", "ResultPane", "MapView", "SIDE_BY_SIDE"]

# Short labels for the form's fields (the form is narrow); the long hint is the tooltip.
LABELS = {"robots": "Robots", "seed": "Seed", "starts": "Starts", "heuristics": "Heuristics",
          "weight": "Weight w", "omega": "ω min-max", "timeout": "Timeout s"}
SIDE_BY_SIDE = 82  # columns the result pane needs to put the instant table beside the map
WIDE = 150  # ... and to put the summary beside the timeline


class PlanForm(VerticalScroll, can_focus=False):
    """Task, team and options; one compact row per field, so the whole form fits 24 rows."""

    DEFAULT_CSS = """
    PlanForm #plan-buttons {
        height: 1;
        margin-bottom: 1;
    }
    PlanForm #plan-buttons Button {
        min-width: 10;
        margin-right: 1;
    }
    PlanForm #plan-form-errors {
        height: auto;
        color: $error;
    }
    PlanForm #plan-fields {
        grid-size: 2;
        grid-columns: 10 1fr;
        grid-rows: 1;
        grid-gutter: 0 1;
        height: auto;
    }
    PlanForm #plan-fields Label {
        color: $text-muted;
    }
    """

    def __init__(self, tasks: list[str], **kwargs):
        super().__init__(**kwargs)
        self._tasks = tasks

    def compose(self) -> ComposeResult:
        with Horizontal(id="plan-buttons"):
            yield Button("Plan", id="plan-run", variant="primary", compact=True)
            yield Button("Cancel", id="plan-cancel", disabled=True, compact=True)
        yield Static("", id="plan-form-errors", markup=False)
        with Grid(id="plan-fields"):
            yield Label("Task")
            yield Select([(n, n) for n in self._tasks], value=self._tasks[0], allow_blank=False,
                         id="plan-source", compact=True)
            for name, hint, _ in FIELDS:
                yield Label(LABELS[name])
                field = Input("", id=f"plan-{name}", placeholder=PLACEHOLDERS.get(name, ""), compact=True)
                field.tooltip = hint
                yield field
            yield Label("Objective")
            yield Select([("sum", "sum"), ("minmax", "minmax")], value="sum", allow_blank=False,
                         id="plan-objective", compact=True)

    def fill(self, settings, previous=None) -> None:
        """Show ``settings`` (a task was chosen) in every field still showing ``previous``
        (the last task's): what the user typed stays."""
        before = form_texts(previous) if previous is not None else {}
        for name, text in form_texts(settings).items():
            field = self.query_one(f"#plan-{name}", Input)
            if previous is None or field.value == before[name]:
                field.value = text
        objective = self.query_one("#plan-objective", Select)
        if previous is None or objective.value == previous.objective:
            objective.value = settings.objective

    def texts(self) -> dict[str, str]:
        return {name: self.query_one(f"#plan-{name}", Input).value for name, *_ in FIELDS}

    def mark(self, errors: dict[str, str]) -> None:
        """Flag the fields that are wrong and say why above them."""
        for name, *_ in FIELDS:
            self.query_one(f"#plan-{name}", Input).set_class(name in errors, "-invalid")
        self.query_one("#plan-form-errors", Static).update("\n".join(errors.values()))


class MapView(Static, can_focus=True):
    """The map at instant t; focused after a plan so the step keys reach the screen."""


class ResultPane(VerticalScroll, can_focus=False, inherit_bindings=False):
    """The result: title, the scenario's words, the map at t and what each robot does then,
    the timeline and the summary, in that order (what matters most first at 80x24).

    It scrolls with the mouse and the page keys but binds neither Home/End nor the arrows,
    so those move through time, never the pane.  It is the panel that maximises.
    """

    ALLOW_MAXIMIZE = True
    # What matters at t first: the map (focused after a plan) and its legend, the instant table
    # beside the map where both fit (else under it: -stacked), the timeline folded onto more
    # lines (never cut), then the summary.  A run on its way dims the result (-stale).
    DEFAULT_CSS = """
    ResultPane.-stale {
        opacity: 50%;
    }
    ResultPane #plan-title {
        text-style: bold;
    }
    ResultPane #plan-description {
        color: $text-muted;
    }
    ResultPane #plan-summary, ResultPane #plan-timeline, ResultPane #plan-description {
        height: auto;
    }
    ResultPane #plan-more {
        height: auto;
        margin-top: 1;
    }
    ResultPane #plan-more.-stacked {
        layout: vertical;
    }
    ResultPane #plan-timeline {
        width: auto;
        max-width: 100%;
    }
    ResultPane #plan-summary {
        width: 1fr;
        padding: 0 0 0 2;
    }
    ResultPane #plan-more.-stacked #plan-summary {
        width: 100%;
        padding: 1 0 0 0;
    }
    ResultPane #plan-problem {
        height: auto;
        border: round $warning 60%;
        padding: 0 1;
        margin: 1 0;
    }
    ResultPane #plan-now {
        height: auto;
        margin-top: 1;
    }
    ResultPane #plan-now.-stacked {
        layout: vertical;
    }
    ResultPane #plan-map {
        width: auto;
        height: auto;
        border: round $primary 50%;
        padding: 0 1;
    }
    ResultPane #plan-map:focus {
        border: round $accent;
    }
    ResultPane #plan-legend {
        height: auto;
        color: $text-muted;
    }
    ResultPane #plan-instant {
        width: 1fr;
        height: auto;
        padding: 0 0 0 2;
    }
    ResultPane #plan-now.-stacked #plan-instant {
        width: 100%;
        padding: 1 0 0 0;
    }
    """
    BINDINGS = [Binding("up", "scroll_up", show=False), Binding("down", "scroll_down", show=False),
                Binding("pageup", "page_up", show=False), Binding("pagedown", "page_down", show=False)]

    def compose(self) -> ComposeResult:
        yield Static("", id="plan-title", markup=False)
        yield Static("", id="plan-description", markup=False)
        yield Static("", id="plan-problem", markup=False)
        with Horizontal(id="plan-now"):
            yield MapView("", id="plan-map")
            yield Static("", id="plan-instant")
        yield Static("", id="plan-legend")
        with Horizontal(id="plan-more"):
            yield Static("", id="plan-timeline")
            yield Static("", id="plan-summary")

    def on_mount(self) -> None:
        for part in ("#plan-problem", "#plan-now", "#plan-legend", "#plan-timeline", "#plan-summary"):
            self.query_one(part).display = False

    def on_resize(self) -> None:
        """The instant table goes under the map, and the summary under the timeline, when
        they do not fit side by side (a big terminal shows each pair in one row)."""
        self.query_one("#plan-now").set_class(self.size.width < SIDE_BY_SIDE, "-stacked")
        self.query_one("#plan-more").set_class(self.size.width < WIDE, "-stacked")

    def show(self, title: str, description: str, result, problem: str | None) -> None:
        """A finished run (``result`` None: refused before planning) and what went wrong, if anything."""
        self.remove_class("-stale")
        self.query_one("#plan-title", Static).update(title)
        about = self.query_one("#plan-description", Static)
        about.update(description)
        about.display = bool(description)
        summary = self.query_one("#plan-summary", Static)
        summary.display = result is not None
        summary.update("" if result is None else plan_view.summary(result))
        panel = self.query_one("#plan-problem", Static)
        panel.display = problem is not None
        panel.update(problem or "")
        has_plan = result is not None and result.plan is not None
        for part in ("#plan-now", "#plan-legend", "#plan-timeline"):
            self.query_one(part).display = has_plan

    def draw(self, problem, plan, t: int) -> None:
        """The plan at instant ``t``: map, legend, each robot's step, the timeline marked at t."""
        grid = plan_view.grid_map(plan, problem.world, at=t)
        grid.rstrip()  # the CLI's trailing blank line would pad the map's frame
        self.query_one("#plan-map", Static).update(grid)
        self.query_one("#plan-legend", Static).update(plan_view.legend(plan, problem.world, at=t))
        self.query_one("#plan-instant", Static).update(plan_view.instant(plan, t))
        self.query_one("#plan-timeline", Static).update(plan_view.timeline(plan, problem.spec, at=t))

"""Plan previews: pick a task and a team, plan it in the background, step through the plan.

The form on the left says what to plan (a bundled scenario, or the editor's spec
on the launch world), the pane on the right shows the result the way ``hltl plan``
prints it, plus one instant ``t`` that the user moves with the keys in
``keymap.PLAN``.  The search runs in a thread worker; it can be cancelled (the
worker's cancel hook is the plan's budget's), reports progress to the status line
and posts its result as a message.

Plans build their automata in decision diagrams of their own (an ``automata.Manager``
the screen holds), so the editor's background builds never hold a run up and a run
never stops them; its clock (the planner's timeout) starts with it.  A cancelled run leaves the previous
result on display.  What went wrong is kept in the result pane's panel; a dialog
shows it too, but only while this screen is in front: a run that ends while the
user is on another screen (the study, say) only leaves a brief notice there, and
no dialog follows when the user comes back (the panel has the message).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from rich.text import Text
from textual import on, work
from textual.app import ComposeResult
from textual.containers import Horizontal
from textual.message import Message
from textual.reactive import var
from textual.widgets import Button, Header, Input, Select, Static
from textual.worker import Worker, WorkerState, get_current_worker

from hltl.grammar.errors import HltlError
from hltl.tui import durations
from hltl.tui.keymap import PLAN, bindings
from hltl.tui.screens.base import StudioScreen
from hltl.tui.live import DEFAULT_WORLD
from hltl.tui.plan_form import EDITOR_SPEC, PlanRequest, read_form, task_defaults
from hltl.tui.screens.message import report_error
from hltl.tui.widgets.footer import Footer
from hltl.tui.widgets.plan_panels import PlanForm, ResultPane

if TYPE_CHECKING:
    from hltl.planner import PlanResult

__all__ = ["PlanScreen"]

PROGRESS_EVERY = 0.1      # seconds between progress reports from the worker
PLAY_STEP = 0.4           # seconds per instant while the plan plays


# --- messages from the worker --------------------------------------------------------

@dataclass
class Planned(Message):
    """The planner's answer (solved, infeasible, timeout or cancelled) for run ``run``."""

    run: int
    problem: object  # the planned problem (None: cancelled before it was built)
    result: PlanResult


@dataclass
class RunStarted(Message):
    """Run ``run`` started at ``at`` (``time.monotonic``): its clock starts there."""

    run: int
    at: float


@dataclass
class Refused(Message):
    """The inputs of run ``run`` could not be planned: the error says where and why."""

    run: int
    error: HltlError


# --- the screen ----------------------------------------------------------------------

class PlanScreen(StudioScreen):
    BINDINGS = bindings(PLAN)
    # The instant on display (tests and users read it in the instant table's title); its watcher
    # draws the plan there, again too when a new plan starts at the same instant.
    t = var(0, init=False, always_update=True)

    def __init__(self, launch):
        super().__init__()
        self.launch = launch
        self.spec_text: str | None = None
        self.spec_file: str | None = None
        self.spec_world: str | None = None  # the editor's world for a spec without an @world line
        self._run = 0                 # the newest run; older runs' messages are stale
        self._active: PlanRequest | None = None
        self._cancelling = False      # Escape was pressed on the active run
        self._started: float | None = None  # when the newest run started (None: not yet)
        self._diagrams = None         # the plans' own decision diagrams (a Manager), made on the first run
        self._counts = (0, 0)         # expanded, generated, from the newest progress report
        self._shown = None            # (problem, result) on display
        self._worker: Worker | None = None
        self._defaults = None         # the chosen task's settings (Settings), once read
        self._shown_stem = "plan"     # a name for files saved from the result on display
        self._playing = False
        self._description = ""

    def compose(self) -> ComposeResult:
        from hltl.planner import bundled_scenarios

        names = list(bundled_scenarios())
        if "scenario1" in names:  # the paper's first scenario opens the list
            names.insert(0, names.pop(names.index("scenario1")))
        yield Header()
        with Horizontal(id="plan-body"):
            yield PlanForm(names, id="plan-form")
            yield ResultPane(id="plan-result")
        yield Static("", id="plan-status", markup=False)
        yield Footer(compact=True)

    def on_mount(self) -> None:
        self._ticker = self.set_interval(0.25, self._show_running, pause=True)  # elapsed time while running
        self._player = self.set_interval(PLAY_STEP, self._play_step, pause=True)  # play: one instant a tick
        self._status(f"{self._key('plan.run')} or Plan runs the search")
        self._choose_task(str(self.query_one("#plan-source", Select).value))
        if self.spec_text is not None:
            self._offer_editor_spec()

    @on(Select.Changed, "#plan-source")
    def _task_changed(self, event: Select.Changed) -> None:
        self._choose_task(str(event.value))

    def _choose_task(self, source: str) -> None:
        """Fill the form with the task's own settings (those ``hltl plan`` would use) and words."""
        try:
            defaults, self._description = task_defaults(source, self.launch.world or DEFAULT_WORLD)
        except HltlError as error:  # a broken bundled scenario is a bug, but say it, don't crash
            report_error(self, f"Cannot read {source}", error.render())
            return
        self.query_one(PlanForm).fill(defaults, previous=self._defaults)
        self._defaults = defaults
        if self._shown is None:
            self.query_one("#plan-description", Static).update(self._description)

    def use_spec(self, text: str, filename: str, world: str | None) -> None:
        """Plan the editor's spec now, on the world the editor checked it against (its @world,
        else ``world``); it stays a choice of the form."""
        self.spec_text, self.spec_file, self.spec_world = text, filename, world
        if self.is_mounted:
            self._offer_editor_spec()

    def on_screen_resume(self) -> None:
        """Back on this screen: "the editor's spec" is the editor's text now, whichever file it
        has opened (or whatever was typed) since it was handed over."""
        current = self.app.editor_spec()
        if current is None or current == (self.spec_text, self.spec_file, self.spec_world):
            return
        other_file = current[1] != self.spec_file
        self.spec_text, self.spec_file, self.spec_world = current
        self._list_editor_spec()
        if self._active is None and self.query_one("#plan-source", Select).value == EDITOR_SPEC:
            what = f"the editor has {Path(self.spec_file).name} now" if other_file else "the editor's text changed"
            self._status(f"{what}: {self._key('plan.run')} plans it")

    def _offer_editor_spec(self) -> None:
        self._list_editor_spec()
        self.query_one("#plan-source", Select).value = EDITOR_SPEC
        self._choose_task(EDITOR_SPEC)  # Select.Changed comes later; the run reads the form now
        self.action_run()

    def _list_editor_spec(self) -> None:
        """The task list with the editor's file first, named so that a narrow field still shows
        the file (the choice stays as it was)."""
        from hltl.planner import bundled_scenarios

        source = self.query_one("#plan-source", Select)
        chosen = source.value
        editor = Text(editor_choice(self.spec_file))  # Text: a name is not markup
        with source.prevent(Select.Changed):  # the same choice: the form keeps what was typed in it
            source.set_options([(editor, EDITOR_SPEC), *((n, n) for n in bundled_scenarios())])
            if chosen != Select.NULL:
                source.value = chosen
                source.mutate_reactive(Select.value)  # the same value: its label is drawn again

    # --- running -------------------------------------------------------------------

    def action_run(self) -> None:
        request = self._request()
        if request is None:
            return
        self._run += 1
        self._active, self._started, self._counts = request, None, (0, 0)
        self._cancelling = False
        self.query_one("#plan-cancel", Button).disabled = False
        if self._shown is None:
            self.query_one("#plan-title", Static).update(f"Planning {request.describe()} …")
        else:  # the old result stays, dimmed, until the new one replaces it
            self.query_one("#plan-result").add_class("-stale")
        self._ticker.resume()
        self.refresh_bindings()
        self._show_running()
        self._worker = self._plan(request, self._run)

    @on(Button.Pressed, "#plan-run")
    @on(Input.Submitted)
    def _run_pressed(self) -> None:
        self.action_run()

    @on(Button.Pressed, "#plan-cancel")
    def action_cancel(self) -> None:
        if self._active is None:
            return
        self.workers.cancel_group(self, "plan")
        self._cancelling = True
        self._show_running()

    def _request(self) -> PlanRequest | None:
        """The form as a request, or None after marking what is wrong."""
        form = self.query_one(PlanForm)
        values, errors = read_form(form.texts())
        form.mark(errors)
        if errors:
            self._status("fix the form first: " + "; ".join(errors))
            return None
        if self._defaults is None:
            self._status("the task could not be read: choose another")
            return None
        source = self.query_one("#plan-source", Select).value
        objective = self.query_one("#plan-objective", Select).value
        settings = self._defaults.override(objective=str(objective), **values)
        return PlanRequest(str(source), settings, spec_text=self.spec_text, spec_file=self.spec_file or "<editor>",
                           world=self.spec_world or self.launch.world or DEFAULT_WORLD)

    @work(thread=True, exclusive=True, group="plan", exit_on_error=False)
    def _plan(self, request: PlanRequest, run: int) -> None:
        """Build and solve the problem in the plans' own diagrams (the editor's builds never
        hold it up); post what came of it."""
        from hltl.planner import plan
        from hltl.planner.automata import Manager

        worker = get_current_worker()

        def cancelled() -> bool:
            return worker.is_cancelled

        if self._diagrams is None:
            self._diagrams = Manager()
        self.post_message(RunStarted(run, time.monotonic()))
        try:
            problem, options = request.build()
        except HltlError as error:  # the spec or the team cannot be planned; anything else is a bug
            self.post_message(Refused(run, error))
            return
        result = plan(problem, options, cancel=cancelled, progress=self._reporter(run, cancelled),
                      diagrams=self._diagrams)
        self.post_message(Planned(run, problem, result))

    def _reporter(self, run: int, cancelled):
        """A progress callback for the worker thread that updates the status a few times a second."""
        last = [0.0]

        def report(expanded: int, generated: int) -> None:
            now = time.monotonic()
            if now - last[0] < PROGRESS_EVERY or cancelled():
                return  # a cancelled worker must not wait on an app that may be closing
            last[0] = now
            try:
                self.app.call_from_thread(self._progress, run, expanded, generated)
            except RuntimeError:  # the app stopped between the check and the call
                pass
        return report

    def _progress(self, run: int, expanded: int, generated: int) -> None:
        if run == self._run and self._active is not None:
            self._counts = (expanded, generated)
            self._show_running()

    def on_run_started(self, message: RunStarted) -> None:
        if message.run == self._run and self._active is not None:
            self._started = message.at
            self._show_running()

    def _show_running(self) -> None:
        """The status while a run is on: its clock and progress."""
        if self._active is None:
            return
        run, cancels = self._active, f"{self._key('plan.cancel')} cancels"
        if self._cancelling:  # the clock goes on, but the status keeps saying what was asked
            self._status(f"cancelling {run.describe()} …")
            return
        expanded, generated = self._counts
        elapsed = 0.0 if self._started is None else time.monotonic() - self._started
        self._status(f"planning {run.describe()} · {durations.seconds(elapsed, 1)} of {run.timeout:g} s · {expanded:,} "
                     f"expanded, {generated:,} generated · {cancels}")

    def _finish(self) -> PlanRequest:
        """The run is over (whatever came of it): stop the clock, give back its request."""
        request, self._active = self._active, None
        self._ticker.pause()
        self.query_one("#plan-cancel", Button).disabled = True
        self.refresh_bindings()
        return request

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.worker is self._worker and event.state == WorkerState.ERROR:
            self._finish()
            self._fail("The planner hit an internal error (please report it)", repr(event.worker.error),
                       "the planner failed: an internal error (please report it)")

    # --- results -------------------------------------------------------------------

    def on_refused(self, message: Refused) -> None:
        if message.run != self._run:
            return
        request = self._finish()
        self._fail(f"Cannot plan {request.describe()}", message.error.render(),
                   f"cannot plan {request.describe()}: see the message")

    def _fail(self, title: str, text: str, status: str) -> None:
        """A run that went wrong: the panel keeps the message; a dialog only if this screen is in front.

        Titles and texts go to the dialog as plain strings (never markup built from a path).
        """
        self._show(title, None, problem=text)
        self._status(status)
        report_error(self, title, text, elsewhere=f"{title}: the message is on the plan screen")

    def on_planned(self, message: Planned) -> None:
        if message.run != self._run:
            return
        request, result = self._finish(), message.result
        if result.status == "cancelled" and self._shown is not None:
            self._keep_previous(result)
            return
        self._shown_stem = request.stem
        self._show(request.describe(), (message.problem, result), problem=_why_no_plan(result))
        self._status(_outcome(result) + (f" · {self._steps_hint()}" if result.plan else ""))
        if result.plan is not None:
            self.query_one("#plan-map").focus()

    def _keep_previous(self, result) -> None:
        """A cancelled run: the result shown before it stays, at the same instant."""
        self.query_one("#plan-result").remove_class("-stale")
        kept = "plan" if self._plan_shown() is not None else "result"
        hint = f" · {self._steps_hint()}" if kept == "plan" else ""
        self._status(f"{_outcome(result)} · the {kept} shown is the previous one{hint}")

    def _show(self, title: str, shown, problem: str | None) -> None:
        """A finished run: title, summary, the problem panel if any, map and timeline if a plan."""
        self._shown = shown
        self._pause()
        self.query_one(ResultPane).show(title, self._description, None if shown is None else shown[1], problem)
        self.t = 0
        self.refresh_bindings()

    def watch_t(self, t: int) -> None:
        if self._plan_shown() is not None:
            problem, result = self._shown
            self.query_one(ResultPane).draw(problem, result.plan, t)

    # --- the time scrubber ---------------------------------------------------------

    def check_action(self, action: str, parameters) -> bool | None:
        """Keys that need a plan, or a run, are off (and out of the footer) without one."""
        if action in ("step", "step_to", "play", "save_plan"):
            return self._plan_shown() is not None
        if action == "cancel":
            return self._active is not None
        return True

    def action_play(self) -> None:
        """Play the plan one instant every PLAY_STEP seconds, or pause it; at the end it starts over."""
        plan = self._plan_shown()
        if plan is None:
            return
        if self._playing:
            self._pause()
            # no instant named: the keys step on while paused, the instant table's title says t
            self._status(f"paused · {self._key('plan.play')} plays on from the instant shown")
            return
        if self.t >= plan.horizon:
            self._go_to(0)
        self._playing = True
        self._player.resume()
        self._status(f"playing from t = {self.t} · {self._key('plan.play')} pauses")

    def _play_step(self) -> None:
        plan = self._plan_shown()
        if plan is None or self.t >= plan.horizon:
            self._pause()
            return
        self._go_to(self.t + 1)

    def _pause(self) -> None:
        self._playing = False
        self._player.pause()

    def action_save_plan(self) -> None:
        """The plan on display as ``hltl plan --json`` writes it."""
        from hltl.tui.cli.common import json_text
        from hltl.tui.screens.export import save_as, text_writer
        from hltl.planner.plan import result_json

        if self._shown is None or self._plan_shown() is None:
            return
        problem, result = self._shown
        save_as(self, "Save the plan as JSON (as hltl plan --json writes it):", f"{self._shown_stem}.plan.json",
                text_writer(lambda: json_text(result_json(result, problem.robots))))

    def action_toggle_form(self) -> None:
        """Fold the form away for a wider result (a small terminal), or bring it back."""
        form = self.query_one(PlanForm)
        form.display = not form.display

    def action_step(self, delta: int) -> None:
        self._go_to(self.t + delta)

    def action_step_to(self, t: int) -> None:
        """Show instant ``t``; a negative ``t`` counts from the end, as in Python."""
        plan = self._plan_shown()
        if plan is not None:
            self._go_to(t if t >= 0 else plan.horizon + 1 + t)

    def _go_to(self, t: int) -> None:
        """Show instant ``t``, held within the plan (stepping past either end stays there)."""
        plan = self._plan_shown()
        if plan is not None:
            self.t = min(max(t, 0), plan.horizon)

    def _plan_shown(self):
        return None if self._shown is None else self._shown[1].plan

    # --- small helpers -------------------------------------------------------------

    def _steps_hint(self) -> str:
        return (f"{self._key('plan.earlier')} and {self._key('plan.later')} step through time, "
                f"{self._key('plan.play')} plays")

    def _key(self, binding_id: str) -> str:
        """The key a binding id is on now (a user keymap may have moved it)."""
        for active in self.active_bindings.values():
            if active.binding.id == binding_id:
                return self.app.get_key_display(active.binding)
        return next(k.keys.split(",")[0] for k in PLAN if k.id == binding_id)

    def _status(self, text: str) -> None:
        self.query_one("#plan-status", Static).update(text)


def editor_choice(filename: str) -> str:
    """The task list's name for the editor's spec: the file first (at 80 columns the field shows
    about 17 characters).

    >>> editor_choice("/tmp/specs/flat2.hltl")
    'flat2.hltl (editor)'
    """
    return f"{Path(filename).name} (editor)"


def _outcome(result) -> str:
    """One status line for a finished run."""
    seconds = durations.seconds(result.runtime_s)
    if result.status == "solved":
        verdict = "verified" if result.verified else "FAILED verification"
        return f"solved in {seconds} · cost {result.cost:g} · {verdict}"
    if result.status == "cancelled":
        return f"cancelled after {seconds}"
    return f"no plan: {result.status} after {seconds}"


def _why_no_plan(result) -> str | None:
    """The problem panel's text for a run without a (verified) plan; None when all is well."""
    if result.status == "solved":
        return None if result.verified else "The plan failed verification (a planner bug):\n" + \
            "\n".join(result.problems)
    advice = {
        "infeasible": "No plan exists for this task and team.",
        "timeout": "Out of time before a plan was found: raise the timeout, or try heuristics all "
                   "(fast) or bound (optimal).",
        "cancelled": "Cancelled: nothing was planned.",
    }.get(result.status, f"The search stopped ({result.status}).")
    return advice  # the summary's note above says what the planner found

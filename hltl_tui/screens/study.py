"""The study runner: start or resume a participant, administer the study, read the results.

A second front end over the engine ``hltl study run`` uses: ``studies.runner``
starts or resumes a (record, session) pair, the screen shows ``session.current``,
calls ``session.present()`` when an item is on screen (the session's clock times
the answer) and hands every answer to ``runner.give``, which commits it before
the next step is shown.  Loading the study and the pandas analysis run in
thread workers; the store of a running session stays in the UI thread, because
an SQLite connection belongs to the thread that opened it.
"""

from __future__ import annotations

import sqlite3
import time

from textual import work
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.message import Message
from textual.screen import Screen
from textual.widgets import (Button, ContentSwitcher, Footer, Header, Input, OptionList, Static,
                             TabbedContent, TabPane)
from textual.worker import Worker, WorkerState, get_current_worker

from grammar.errors import HltlError
from hltl_tui.keymap import STUDY, bindings
from hltl_tui.screens.message import report_error
from hltl_tui.study_view import declined_line, read_study
from hltl_tui.widgets.study_results import ResultsPanel, load_report
from hltl_tui.widgets.study_start import StartPanel, unfinished_codes
from hltl_tui.widgets.study_step import StepView, answer_value
from studies import runner
from studies.claims import SessionInUse
from studies.session import monotonic_ms

__all__ = ["StudyScreen"]

COUNTDOWN_TICK = 0.2  # seconds between countdown updates (and time-out checks)
# Actions that make sense in one phase only (the others are hidden from the footer).
PHASE_OF_ACTION = {"start": "start", "resume": "start", "reload": "start",
                   "pick": "item", "next_participant": "finish"}
# Researcher keys a participant must not reach mid-session (a page or an item is shown).
RESEARCHER_ACTIONS = {"toggle_results", "refresh_results"}
RESEARCHER_APP_ACTIONS = {"switch_mode", "command_palette"}
PANEL_OF_PHASE = {"start": "study-start-panel", "page": "study-step", "item": "study-step",
                  "finish": "study-finish"}


def describe(error: Exception) -> str:
    """A user's error as text to read: diagnostics with their place, or the database's words."""
    if isinstance(error, sqlite3.Error):
        return f"database error: {error}"
    return "\n".join(d.message if d.file.startswith("<") else d.render()
                     for d in error.diagnostics)


class StudyScreen(Screen):
    BINDINGS = bindings(STUDY)
    # An answer this soon (s) after its item appeared is the second half of a double press
    # meant for the item before: ignored.  Wall time, not the session's clock (tests fake it).
    settle_seconds = 0.3
    # Start this soon (s) after the start panel came back is the rest of the double press that
    # left the finish page (Enter on Next participant, or ctrl+n, which both start and next use).
    start_settle_seconds = 0.5

    class StudyLoaded(Message):
        def __init__(self, study, problem: str = ""):
            super().__init__()
            self.study, self.problem = study, problem  # study None: the problem says why

    class ResultsReady(Message):
        def __init__(self, outcome: dict | str):
            super().__init__()
            self.outcome = outcome  # a report, or a sentence saying why there is none

    class WorkFailed(Message):
        def __init__(self, title: str, text: str):
            super().__init__()
            self.title, self.text = title, text

    def __init__(self, launch):
        super().__init__()
        self.launch = launch
        self.clock = monotonic_ms  # the clock sessions time answers with (tests put a fake here)
        self.study = None
        self.phase = "start"  # start | page | item | finish
        self.store = self.record = self.session = None
        self._countdown = None
        self._step_shown_at = 0.0  # time.monotonic() when the current page or item appeared
        self._phase_entered_at = 0.0  # time.monotonic() when the phase last changed

    def compose(self) -> ComposeResult:
        yield Header()
        with TabbedContent(id="study-tabs"):
            with TabPane("Run", id="study-run"):
                with ContentSwitcher(initial="study-start-panel", id="study-switcher"):
                    yield StartPanel(self.launch.store, id="study-start-panel")
                    yield StepView(id="study-step")
                    with Vertical(id="study-finish"):
                        yield Static(id="study-finish-text", markup=False)
                        yield Button("Next participant", id="study-next", variant="primary")
            with TabPane("Results", id="study-results"):
                yield ResultsPanel(id="study-results-panel")
        yield Footer()

    def on_mount(self) -> None:
        self.load_study()

    def on_unmount(self) -> None:
        self._close_store()

    @property
    def mid_session(self) -> bool:
        return self.phase in ("page", "item")

    def unsaved(self) -> str | None:
        """Answers are committed as given, so nothing is lost; but a participant mid-session
        should not be dropped by one stray key: the app asks before quitting."""
        if not self.mid_session:
            return None
        code = self.record.participant
        return f"A participant is mid-session (answers so far are saved; resume with the code {code})."

    def allows_app_action(self, action: str) -> bool:
        """The app asks before running its own keys: none of the researcher's mid-session."""
        return not (self.mid_session and action in RESEARCHER_APP_ACTIONS)

    # --- the study file ------------------------------------------------------------------
    @work(thread=True, exclusive=True, group="study-load", exit_on_error=False)
    def load_study(self) -> None:
        try:
            study = read_study(self.launch.study)
        except HltlError as error:
            self._post_unless_replaced(self.StudyLoaded(None, describe(error)))
        else:
            self._post_unless_replaced(self.StudyLoaded(study))

    def _post_unless_replaced(self, message: Message) -> None:
        """A worker's result, unless a newer worker of its group took over meanwhile."""
        if not get_current_worker().is_cancelled:
            self.post_message(message)

    def on_study_screen_study_loaded(self, message: StudyLoaded) -> None:
        self.study = message.study
        if self.study is not None:
            self._show_start()
            return
        self.query_one(StartPanel).show_unavailable(
            "No study to run: fix the study file, then reload it (Ctrl+L).")
        self.refresh_bindings()
        report_error(self, "Cannot use this study file", message.problem)

    def action_reload(self) -> None:
        self.study = None
        self.query_one(StartPanel).show_unavailable("Loading the study...")
        self.refresh_bindings()
        self.load_study()

    # --- starting and resuming ------------------------------------------------------------
    def action_start(self) -> None:
        self._open_session(lambda store, code: runner.start(store, self.study, code=code or None,
                                                            clock=self.clock))

    def action_resume(self) -> None:
        self._open_session(lambda store, code: runner.resume(store, self.study, code, clock=self.clock))

    def on_input_submitted(self, event: Input.Submitted) -> None:
        if event.input.id == "study-code" and self.study is not None:
            self.action_start()

    def _open_session(self, open_with) -> None:
        """Start or resume through the engine; any refusal is a message, the panel stays.

        Only from the start panel, and not in the instant after it came back: a second Enter
        in the code field (or on Next participant) would start a second session."""
        from studies.store import Store

        if self.phase != "start" or time.monotonic() - self._phase_entered_at < self.start_settle_seconds:
            return
        code, store = self.query_one(StartPanel).code, None
        try:
            store = Store(self.launch.store)
            record, session = open_with(store, code)
        except (HltlError, sqlite3.Error) as error:
            if store is not None:
                store.close()
            report_error(self, f"Cannot run participant '{code}'", describe(error))
            return
        self.store, self.record, self.session = store, record, session
        self._show_current()

    def action_next_participant(self) -> None:
        self._show_start()
        self.query_one(StartPanel).new_participant()

    def _show_start(self) -> None:
        self.sub_title = self.study.title
        self.query_one(StartPanel).show_study(self.study, unfinished_codes(self.launch.store, self.study))
        self._enter("start")

    # --- administering --------------------------------------------------------------------
    def _show_current(self) -> None:
        """Show where the session stands: a page, an item (its clock starts) or the end."""
        self._stop_countdown()
        state = self.session.state
        if state == "page":
            page = self.study.page(self.session.current.id)
            self.query_one(StepView).show_page(page, self._whereabouts())
            self._enter("page")
            self._step_shown_at = time.monotonic()
        elif state == "item":
            self._show_item()
        else:
            self._finish()

    def _show_item(self) -> None:
        """Show the item; its clock (and countdown) start only while it is in front."""
        self._stop_countdown()
        item = self.session.item
        self.query_one(StepView).show_item(item, self.session.current, self._whereabouts())
        self._enter("item")
        self._step_shown_at = time.monotonic()
        if not self.is_current:
            return  # covered: on_screen_resume presents it
        self.session.present()
        if item.time_limit is not None:
            self._countdown = self.set_interval(COUNTDOWN_TICK, self._tick)
            self._tick()

    def on_screen_suspend(self) -> None:
        """Covered (a dialog) or hidden: the participant cannot see the item, so it stops."""
        self._stop_countdown()

    def on_screen_resume(self) -> None:
        """In front again: the item is shown anew and its clock restarts (the time behind a
        dialog is not the participant's)."""
        if self.phase == "item" and self.session is not None:
            self._show_item()

    def _whereabouts(self) -> str:
        answered, total = self.session.progress()
        where = f"Question {answered + 1} of {total}" if self.session.state == "item" \
            else f"{answered} of {total} questions answered"
        return (f"{where}  ·  participant {self.record.participant} (answers are saved as given; "
                "this code resumes the session)")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        pressed = {
            "study-start": self.action_start, "study-resume": self.action_resume,
            "study-next": self.action_next_participant,
            "study-continue": lambda: self._leave_page(agree=True),
            "study-agree": lambda: self._leave_page(agree=True),
            "study-decline": lambda: self._leave_page(agree=False),
        }.get(event.button.id)
        if pressed is not None:
            event.stop()
            pressed()

    def _leave_page(self, *, agree: bool) -> None:
        if self.phase == "page" and self._settled():  # a held Enter must not skip pages
            self.session.continue_page(agree=agree)
            self._show_current()

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        event.stop()
        if self.phase == "item" and self._settled():
            self._commit(answer_value(self.session.item, self.session.current, event.option_index))

    def action_pick(self, number: int) -> None:
        """A number key; one with no option is refused here, in the participant's words."""
        if not self._settled():
            return
        if number > self.query_one(StepView).option_count:
            self.query_one(StepView).show_refused()
            return
        self._commit(answer_value(self.session.item, self.session.current, number - 1))

    def _settled(self) -> bool:
        """Whether the step has been shown long enough for a key or click to be meant for it."""
        return time.monotonic() - self._step_shown_at >= self.settle_seconds

    def _commit(self, value=None, *, timed_out: bool = False) -> None:
        """Record the answer through the engine, then show the next step; a refused answer stays."""
        try:
            answer = runner.give(self.store, self.record, self.session, value, timed_out=timed_out)
        except SessionInUse as error:  # answered or taken over in another window
            self._stop_elsewhere("This answer was not recorded", error)
            return
        except HltlError as error:  # not for the participant's eyes (item ids, form names)
            self.log.warning(f"answer refused: {describe(error)}")
            self.query_one(StepView).show_refused()
            return
        except sqlite3.Error as error:
            self._stop_on_store_failure(error)
            return
        if answer.timed_out:
            self.notify("The time for that question was up.")  # no item id: a participant reads it
        self._show_current()

    def _tick(self) -> None:
        if self.phase != "item":
            return
        remaining = self.session.remaining_ms()
        self.query_one(StepView).show_countdown(remaining)
        if remaining == 0:
            self._commit(timed_out=True)

    def _stop_countdown(self) -> None:
        if self._countdown is not None:
            self._countdown.stop()
            self._countdown = None

    def _stop_elsewhere(self, title: str, error: SessionInUse) -> None:
        code = self.record.participant
        self._stop_session(title, (
            f"{describe(error)}\n\nThe session of '{code}' has stopped here. Continue in the other "
            f"window, or close it and resume here with the code {code}."))

    def _stop_on_store_failure(self, error: sqlite3.Error) -> None:
        """The answer is not in the store (the session is still at its item): stop, rather than
        let the participant go on into a failing database; resuming asks the item again."""
        code = self.record.participant
        self._stop_session("The answer could not be saved", (
            f"{describe(error)}\n\nThe session of '{code}' has stopped. Every earlier answer is saved: "
            f"once the database works again, resume with the code {code}."))

    def _stop_session(self, title: str, text: str) -> None:
        """End the session here (its answers stay in the store) and say why, on the start panel."""
        self._stop_countdown()
        self._close_store()
        self.record = self.session = None
        self._show_start()
        report_error(self, title, text)

    def _finish(self) -> None:
        declined = self.session.state == "declined"
        answered, total = self.session.progress()
        try:
            runner.finish_if_done(self.store, self.record, self.session)
        except SessionInUse as error:
            self._stop_elsewhere("The end of the session was not recorded", error)
            return
        except sqlite3.Error as error:
            code = self.record.participant
            self._stop_session("The end of the session could not be saved", (
                f"{describe(error)}\n\nEvery answer given is saved ({answered} of {total}), but the "
                f"session of '{code}' is not marked {'declined' if declined else 'completed'} yet: once "
                f"the database works again, resume with the code {code} to record it."))
            return
        self.query_one("#study-finish-text", Static).update(
            declined_line(self.record.participant, answered) if declined else
            f"Done, thank you! Participant {self.record.participant}: all {answered} of {total} "
            "answers are saved.")
        self._close_store()
        self._enter("finish")
        self.query_one("#study-next", Button).focus()

    def _close_store(self) -> None:
        if self.store is not None:
            self.store.close()
        self.store = None

    def _enter(self, phase: str) -> None:
        """Show the phase's panel; the footer's keys change with the phase only (it is slow)."""
        self.query_one("#study-switcher", ContentSwitcher).current = PANEL_OF_PHASE[phase]
        if phase != self.phase:
            self.phase = phase
            self._phase_entered_at = time.monotonic()
            tabs = self.query_one(TabbedContent)
            if self.mid_session:  # the participant sees the Run tab, with no tab row to click away
                tabs.active = "study-run"
            tabs.set_class(self.mid_session, "-participant")
            self.refresh_bindings()

    def check_action(self, action: str, parameters: tuple) -> bool | None:
        """Keys of one phase only work (and show) in that phase; answer keys only on the Run tab;
        the researcher's keys not while a participant is mid-session."""
        if action in RESEARCHER_ACTIONS:
            return not self.mid_session
        phase = PHASE_OF_ACTION.get(action)
        if phase is None:
            return True
        if phase != self.phase:
            return False
        if action == "pick":
            return self.query_one(TabbedContent).active == "study-run"
        if action in ("start", "resume"):
            return self.study is not None or None
        return True

    # --- results --------------------------------------------------------------------------
    def action_toggle_results(self) -> None:
        tabs = self.query_one(TabbedContent)
        tabs.active = "study-run" if tabs.active == "study-results" else "study-results"
        self._focus_into(tabs.active)

    def _focus_into(self, pane_id: str) -> None:
        """Focus a widget of the pane now shown.  Left in the hidden pane, the focus would move
        to a sibling there, and the tabs follow the focus: back to the pane just left."""
        if pane_id == "study-results":
            panel = self.query_one(ResultsPanel)
            if not panel.has_focus_within:
                self.set_focus(panel)
        else:
            self._focus_phase()

    def _focus_phase(self) -> None:
        """The focus where the current phase wants it: the code, the step's options or button, Next."""
        if self.phase in ("page", "item"):
            self.set_focus(self.query_one(StepView).focus_target())
        else:
            self.set_focus(self.query_one("#study-code" if self.phase == "start" else "#study-next"))

    def on_tabbed_content_tab_activated(self, event: TabbedContent.TabActivated) -> None:
        self.refresh_bindings()
        if event.pane.id == "study-results":
            self.action_refresh_results()

    def action_refresh_results(self) -> None:
        self.query_one(ResultsPanel).show_note("Computing the results...")
        self.compute_results()

    @work(thread=True, exclusive=True, group="study-results", exit_on_error=False)
    def compute_results(self) -> None:
        try:
            outcome = load_report(self.launch.store)
        except (HltlError, sqlite3.Error) as error:
            outcome = f"Cannot read the results: {describe(error)}"
            self._post_unless_replaced(self.WorkFailed("Cannot read the results", describe(error)))
        self._post_unless_replaced(self.ResultsReady(outcome))

    def on_study_screen_results_ready(self, message: ResultsReady) -> None:
        panel = self.query_one(ResultsPanel)
        if isinstance(message.outcome, str):
            panel.show_note(message.outcome)
        else:
            panel.show_report(message.outcome)

    # --- problems -------------------------------------------------------------------------
    def on_study_screen_work_failed(self, message: WorkFailed) -> None:
        report_error(self, message.title, message.text)

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        """A bug in a worker is a message to read, not a crash of the app, and the panel it was
        working for says so instead of 'Loading...' (a replaced worker's bug is nobody's news)."""
        if event.state != WorkerState.ERROR or event.worker.is_cancelled:
            return
        if event.worker.group == "study-load":
            self.query_one(StartPanel).show_unavailable(
                "The study could not be loaded (an unexpected error): reload it with Ctrl+L.")
            self.refresh_bindings()
        elif event.worker.group == "study-results":
            self.query_one(ResultsPanel).show_note("The results could not be computed (an unexpected "
                                                   "error); F5 tries again.")
        error = event.worker.error
        report_error(self, "Unexpected error", f"{type(error).__name__}: {error}")

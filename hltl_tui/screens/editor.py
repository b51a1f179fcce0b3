"""The spec editor: live checking, automaton sizes and the flat comparison as you type.

Each pause in typing starts one worker (a newer edit replaces it) that checks the
text, then sizes every formula's automaton, then compares with the flattened
standard formula, posting each result as soon as it has it.  Results of an older
text are dropped by their generation number, and panels still showing an older
text's figures are dimmed.  The disk is touched only through ``SpecFile``.

The authoring aids are the core's (``hltl.grammar.authoring``): completion under the
cursor as a word is typed, the English reading of the spec under the cursor, quick
fixes of the problem at the cursor, and mission patterns inserted at the cursor or
added as a new task.  Every change they make is one edit of the text area, so one
undo reverts it.  The reasoning aids (warnings, example runs, comparisons, hierarchize)
are in ``editor_meaning``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import RenderableType

from textual import on, work
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.message import Message
from textual.reactive import var
from textual.widgets import DataTable, Header, Static, TextArea, Tree
from textual.worker import Worker, WorkerState, get_current_worker

from hltl.tui import durations, live
from hltl.tui.keymap import EDITOR, bindings
from hltl.tui.screens.base import StudioScreen
from hltl.tui.screens.editor_meaning import MeaningAids
from hltl.tui.screens.message import ChoiceDialog, ConfirmDialog, PathDialog, report_error
from hltl.tui.spec_file import FileProblem, SpecFile, meant_files, missing_file_question, save_as_path
from hltl.tui.widgets.completion import CompletionPopup
from hltl.tui.widgets.find_bar import FindBar
from hltl.tui.widgets.footer import Footer
from hltl.tui.widgets.insight import TOTAL, ComparisonPanel, HierarchyTree, SizesTable
from hltl.tui.widgets.meaning import ChangePanel, RunPanel
from hltl.tui.widgets.problems import ProblemsPanel
from hltl.tui.widgets.spec_text import SpecTextArea

if TYPE_CHECKING:
    from hltl.planner.automata.sizes import Comparison
    from hltl.planner.world_check import Checked

__all__ = ["EditorScreen"]

PAUSE = 0.3  # seconds of no typing before the text is checked again
MAX_EDGES_SHOWN = 500  # rows of an automaton's edge table in its dialog
MAX_DOT_EDGES = 20_000  # above this, DOT is left to `hltl automaton --dot`


@dataclass
class TextChecked(Message):
    """The check of the text of ``generation``, the text itself, and the English reading of each
    spec (name -> ``Reading``, its lines with their spans in the text) when it checks."""

    generation: int
    text: str
    checked: Checked
    rows: tuple  # the hierarchy's rows (live.hierarchy_rows), empty when the text does not check
    seconds: float
    readings: dict = field(default_factory=dict)

    @property
    def analysis(self):
        return self.checked.analysis


@dataclass
class SizesReady(Message):
    """Every formula's automaton size for the text of ``generation``."""

    generation: int
    measured: live.Measured


@dataclass
class ComparisonReady(Message):
    """The flat comparison for the text of ``generation``: the figures, and what the two mean."""

    generation: int
    comparison: Comparison
    meaning: tuple | None = None  # (spec, Equivalence): live.flat_meaning, for equivalence.flat_words


@dataclass
class AutomatonReady(Message):
    """One formula's automaton, drawn (and as DOT, None when too big) by the worker that built it."""

    name: str
    drawing: RenderableType
    dot: str | None


class EditorScreen(MeaningAids, StudioScreen):
    """One spec file: its text, what it means, and what is wrong with it."""

    BINDINGS = bindings(EDITOR)
    # Classes for app.tcss: what folds at 80x24 (-narrow, -short), what grows on a big terminal.
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (100, "-normal"), (160, "-wide")]
    VERTICAL_BREAKPOINTS = [(0, "-short"), (30, "-normal-height"), (45, "-tall")]

    # The check on display (hltl.grammar Analysis; a new check is shown even when it equals the
    # last one) and the world it used (planner.world_check.WorldChoice): their watchers show them.
    analysis = var(None, init=False, always_update=True)
    choice = var(None, init=False)

    def __init__(self, launch):
        super().__init__()
        self.launch = launch
        self.file = SpecFile(None, live.STARTER)
        self.generation = 0
        self.analysed_text: str | None = None  # the text ``analysis`` is of
        self.rows = ()  # the hierarchy of that text (live.hierarchy_rows)
        self.chosen_world: str | None = launch.world  # the app's world (hltl-tui --world, the palette)
        self.readings: dict = {}  # spec -> Reading (English, line by line), for the text last checked
        self._scheduled_text: str | None = None
        self._pause_timer = None
        self._problem_index = -1

    # --- layout --------------------------------------------------------------

    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="editor-body"):
            with Vertical(id="text-column"):
                source = SpecTextArea(id="source")
                yield source
                yield FindBar(source, id="find-bar")
            with VerticalScroll(id="insight", can_focus=False):  # side by side from 160 columns
                with Vertical(id="insight-meaning"):  # what the spec means, the one under the cursor first
                    yield Static("", id="reading", markup=False)
                    yield RunPanel("", id="run")
                    yield ChangePanel("", id="changes")
                    yield HierarchyTree("spec", id="hierarchy")
                with Vertical(id="insight-automata"):  # its automata
                    yield SizesTable(id="sizes", cursor_type="row", zebra_stripes=True)
                    yield ComparisonPanel("", id="comparison")
        yield ProblemsPanel(id="problems")
        with Horizontal(id="status-line"):
            yield Static("", id="status", markup=False)
            yield Static("", id="world", markup=False)
        yield Footer(compact=True)
        yield CompletionPopup(id="completion")

    def on_mount(self) -> None:
        self.query_one("#hierarchy").border_title = "hierarchy"
        self.query_one("#sizes").border_title = "automata (Enter: show one)"
        self.query_one("#comparison").border_title = "hierarchical vs flat"
        self.query_one("#reading").border_title = "in English"
        self.query_one("#run").border_title = "example run"
        self.query_one("#problems").border_title = "problems"
        self.source.popup = self.query_one(CompletionPopup)
        self._open(Path(self.launch.spec) if self.launch.spec else None)

    @property
    def fallback_world(self) -> str | None:
        """The world for a text without an ``@world`` line (see ``live.app_world``)."""
        return live.app_world(self.chosen_world, self.file.mtime is None)

    @property
    def source(self) -> SpecTextArea:
        return self.query_one("#source", SpecTextArea)

    # --- files ---------------------------------------------------------------

    def unsaved(self) -> str | None:
        """One line for the quit question when the text differs from the file."""
        if self.file.holds(self.source.text):
            return None
        return f"unsaved changes to {self.file.name}"

    def _open(self, path: Path | None) -> None:
        """Show ``path`` (a new file there if missing); a file that cannot be read is left alone."""
        try:
            self.file = SpecFile.read(path, live.STARTER) if path else SpecFile(None, live.STARTER)
        except FileProblem as error:
            report_error(self, "Could not open the file", str(error))
            if self.analysed_text is not None:
                return  # keep what is being edited
            self.file = SpecFile(None, live.STARTER)  # saving asks for a path: the bad file stays untouched
        self._scheduled_text = self.file.text
        self.source.load_text(self.file.text)
        self._show_title()
        self.file_changed(saved=False)
        self._recheck_now()

    def _show_title(self) -> None:
        mark = "" if self.unsaved() is None else " (modified)"
        self.sub_title = self.file.name + mark

    def action_save(self) -> None:
        if self.file.path is None:
            self.action_save_as()
        else:
            self._save(self.file.path)

    def action_save_as(self) -> None:
        suggestion = str(self.file.path or self.launch.spec or "spec.hltl")
        self.app.push_screen(PathDialog("Save as (path of a .hltl file):", suggestion), self._save_as)

    def _save_as(self, answer: str | None) -> None:
        if not answer:
            return
        try:
            self._save(save_as_path(answer))
        except FileProblem as error:
            report_error(self, "Not saved", str(error))

    def _save(self, target: Path) -> None:
        try:
            question = self.file.question_before_saving(target)
        except FileProblem as error:
            report_error(self, "Not saved", str(error))
            return
        if question is None:
            self._write(target)
        else:
            self.app.push_screen(ConfirmDialog(question, yes="Replace", no="Cancel"),
                                 lambda yes: self._write(target) if yes else None)

    def _write(self, target: Path) -> None:
        renamed = target != self.file.path
        try:
            self.file = self.file.saved_as(target, self.source.text)
        except FileProblem as error:
            report_error(self, "Not saved", str(error))
            return
        self._show_title()
        self.file_changed(saved=True)
        self.notify(f"saved {target}", markup=False)
        if renamed:
            self._recheck_now()  # the file name is part of every diagnostic

    def action_open(self) -> None:
        def ask_path(go: bool | None = True) -> None:
            if go:
                self.app.push_screen(PathDialog("Open (path of a .hltl file):", self.file.name), opened)

        def opened(answer: str | None) -> None:
            path = Path(answer).expanduser() if answer else None
            question = path and missing_file_question(path)  # a mistyped name is not a new file
            if question:
                meant = meant_files(path)
                choices = [*((str(p), f"Open {p.name}") for p in meant), ("new", "New file"), ("cancel", "Cancel")]
                self.app.push_screen(ChoiceDialog(question, choices), lambda chosen: picked(path, chosen))
            elif path:
                self._open(path)

        def picked(path: Path, chosen: str | None) -> None:
            if chosen == "new":
                self._open(path)
            elif chosen not in (None, "cancel"):
                self._open(Path(chosen))  # a file it was meant to be

        if self.unsaved():
            self.app.push_screen(ConfirmDialog(f"Discard {self.unsaved()}?", yes="Discard", no="Keep"), ask_path)
        else:
            ask_path()

    # --- find, go to line, comment toggle --------------------------------------

    def action_find(self) -> None:
        self.query_one(FindBar).open()

    def action_go_to_line(self) -> None:
        row, column = self.source.cursor_location
        # PathDialog is the app's one-line question; here it asks for a place, not a path
        self.app.push_screen(PathDialog("Go to line (12, or 12:5 for a column):", f"{row + 1}:{column + 1}"),
                             self._go_to)

    def _go_to(self, answer: str | None) -> None:
        if answer:
            self.source.go_to(answer)

    def action_toggle_comment(self) -> None:
        self.source.action_toggle_comment()

    # --- live checking -------------------------------------------------------

    @on(TextArea.Changed, "#source")
    def _text_changed(self) -> None:
        self._show_title()
        if self.source.text != self.analysed_text:  # (a load's Changed may come after its check)
            self.source.forget_problems()  # their places were in the text before this edit
        if self.source.text == self._scheduled_text:
            return  # a text just loaded, already being checked
        self._stop_work()
        if self._pause_timer is not None:
            self._pause_timer.stop()
        self._pause_timer = self.set_timer(PAUSE, self._recheck_now)

    def _stop_work(self) -> None:
        """Typing: what the workers were finding out about the older text is no longer wanted."""
        self.workers.cancel_group(self, "live")
        self.stop_meaning()

    def _recheck_now(self, limits: live.LiveBudgets | None = None) -> None:
        """Check the text now, with ``limits`` (the live ones, read at the call, by default)."""
        limits = limits or live.LIVE
        self.generation += 1
        self._scheduled_text = self.source.text
        self._status("checking…")
        self._live(self.source.text, self.file.name, self.fallback_world, self.generation,
                                       limits, self.source.cursor_location[0])

    def action_compare(self) -> None:
        """Rebuild with the long limits, for an automaton the live limits stopped."""
        if self.analysis is None or not self.analysis.ok:
            self.notify("fix the problems first: only a valid spec has automata", severity="warning")
            return
        self._recheck_now(live.THOROUGH)
        seconds = live.worst_case_seconds(self.analysis.spec, live.THOROUGH)
        self.notify(f"building with the long limits (at most {seconds / 60:.0f} min); typing stops it")

    @work(thread=True, exclusive=True, group="live", exit_on_error=False)
    def _live(self, text: str, filename: str, world: str | None, generation: int, limits: live.LiveBudgets,
              row: int = 0) -> None:
        from hltl.grammar.budget import Stopped

        worker = get_current_worker()

        def cancelled() -> bool:
            return worker.is_cancelled

        started = time.perf_counter()
        checked = live.check(text, filename, world)
        analysis = checked.analysis
        rows = live.hierarchy_rows(analysis.spec) if analysis.ok else ()
        readings = live.readings(checked, text)
        self.post_message(TextChecked(generation, text, checked, rows, time.perf_counter() - started, readings))
        if not analysis.ok or cancelled():
            return
        try:
            measured = live.measure(analysis.spec, limits, cancelled)
            self.post_message(SizesReady(generation, measured))
            self.reason(checked, text, generation, cancelled, row)
            comparison = live.compare_flat(analysis.spec, limits, cancelled, measured)
            meaning = live.flat_meaning(analysis.spec, limits, cancelled)
            self.post_message(ComparisonReady(generation, comparison, meaning))
        except Stopped:
            return  # a newer text replaced this one

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.state == WorkerState.CANCELLED and event.worker.group in ("example", "meaning"):
            self.meaning_worker_cancelled(event.worker.group)
        if event.worker.group in ("live", "automaton", "example", "meaning") and event.state == WorkerState.ERROR:
            self._status(f"{event.worker.group} failed; see the message")
            report_error(self, "The editor hit an internal error (please report it)", repr(event.worker.error))

    def on_text_checked(self, message: TextChecked) -> None:
        if message.generation != self.generation:
            return
        self.analysed_text, self.rows, self.readings = message.text, message.rows, message.readings
        self.choice = message.checked.choice
        self.analysis = message.analysis
        count = len(message.analysis.diagnostics)
        verdict = "ok" if message.analysis.ok else f"{count} problem{'s' * (count != 1)}"
        self._status(f"checked in {durations.milliseconds(message.seconds)}: {verdict}"
                     + (" · sizing automata…" if message.analysis.ok else ""))

    def watch_choice(self, choice) -> None:
        self.query_one("#world", Static).update(f"checked against {choice.describe()}")
        self.source.vocabulary = choice.vocabulary

    def watch_analysis(self, analysis) -> None:
        """A new check: its problems, hierarchy and reading; the figures of the older text dimmed."""
        self._show_reading()
        self._problem_index = -1
        self.warnings = ()
        self._show_problems(analysis.diagnostics, analysis.ok)
        if self.analysed_text == self.source.text:  # places in an older text would point at the wrong words
            self.source.show_problems((d.line, d.column) for d in analysis.diagnostics)
        self.query_one(HierarchyTree).show(self.rows, analysis.spec)
        for panel in (self.query_one(SizesTable), self.query_one(ComparisonPanel), self.query_one(RunPanel)):
            panel.set_class(True, "-stale")  # until this text's figures arrive
        self.show_run()

    def on_sizes_ready(self, message: SizesReady) -> None:
        if message.generation != self.generation:
            return
        self.query_one(SizesTable).show(self.rows, message.measured)
        self._status(f"automata sized in {durations.milliseconds(message.measured.seconds)} · "
                     "comparing with the flat formula…")

    def on_comparison_ready(self, message: ComparisonReady) -> None:
        if message.generation != self.generation:
            return
        self.query_one(ComparisonPanel).show(message.comparison, message.meaning)
        self._status(live.comparison_status(message.comparison))

    def on_screen_resume(self) -> None:
        self.show_run()  # an example stopped meanwhile is asked for again

    # --- one automaton -------------------------------------------------------

    @on(DataTable.RowSelected, "#sizes")
    def _open_automaton(self, event: DataTable.RowSelected) -> None:
        name = event.row_key.value
        if name == TOTAL or self.analysis is None or not self.analysis.ok or name not in self.analysis.spec.names:
            return  # the total row, or a table left from an older text
        self._status(f"building the automaton of {name}…")
        self._build_automaton(name, self.analysis.spec.formula(name))

    @work(thread=True, exclusive=True, group="automaton", exit_on_error=False)
    def _build_automaton(self, name: str, formula) -> None:
        """Build, draw and export (drawing only reads the diagrams: no lock needed)."""
        from hltl.grammar.budget import Stopped
        from hltl.tui.automaton_view import automaton_view
        from hltl.planner.automata import ltlf_to_dfa
        from hltl.planner.automata.export import to_dot

        worker = get_current_worker()
        cancelled = lambda: worker.is_cancelled  # noqa: E731
        try:
            dfa = ltlf_to_dfa(formula, live.LIVE.per_formula.again(cancel=cancelled))
            drawing = automaton_view(name, formula, dfa, max_edges=MAX_EDGES_SHOWN)
            dot = to_dot(dfa) if dfa.sizes().transitions <= MAX_DOT_EDGES else None
        except Stopped as stop:
            if not stop.cancelled:
                self.app.call_from_thread(self._status, f"{name}: {stop}")
            return
        self.post_message(AutomatonReady(name, drawing, dot))

    def on_automaton_ready(self, message: AutomatonReady) -> None:
        from hltl.tui.screens.automaton import AutomatonDialog

        self._status(f"automaton of {message.name}")
        if not self.is_current:
            return  # the user went elsewhere meanwhile
        path = self.file.path
        folder, stem = (path.parent, path.stem) if path else (Path.cwd(), "untitled")
        self.app.push_screen(AutomatonDialog(f"automaton of {message.name}", message.drawing, message.dot,
                                             folder / f"{stem}.{message.name}.dot"))

    # --- showing what was found ----------------------------------------------

    def _show_problems(self, diagnostics, ok: bool) -> None:
        self.query_one(ProblemsPanel).show(diagnostics, note="no problems · looking for warnings…" if ok else None)

    @on(Tree.NodeSelected, "#hierarchy")
    def _jump_to_definition(self, event: Tree.NodeSelected) -> None:
        row = event.node.data
        if row is not None and row.line > 0:
            self.source.place_cursor(row.line, 1)

    def action_next_problem(self) -> None:
        diagnostics = (*self.analysis.diagnostics, *self.warnings) if self.analysis else ()
        located = [d for d in diagnostics if d.line > 0]
        if not located:
            self.notify("no problems with a place in the text")
            return
        self._problem_index = (self._problem_index + 1) % len(located)
        problem = located[self._problem_index]
        self.source.place_cursor(problem.line, problem.column)
        self._status(f"problem {self._problem_index + 1} of {len(located)}: {problem.message}")

    def action_plan(self) -> None:
        """Hand the text on screen to the plan screen, checked now if typing outran the worker."""
        text = self.source.text
        analysis = (self.analysis if text == self.analysed_text
                    else live.check(text, self.file.name, self.fallback_world).analysis)
        if analysis is None or not analysis.ok:
            self.notify("fix the problems first: only a valid spec can be planned", severity="warning")
            return
        self.app.plan_spec(*self.spec_to_plan())

    def spec_to_plan(self) -> tuple[str, str, str | None]:
        """The text on screen, its file's name, and the world for it when it names none."""
        return self.source.text, self.file.name, self.fallback_world

    def _status(self, text: str) -> None:
        self.query_one("#status", Static).update(text)

    # --- authoring aids: completion, reading, quick fixes, patterns ------------

    @property
    def vocabulary(self):
        """The vocabulary of the world the last check used (None: no world)."""
        return self.source.vocabulary

    def action_complete(self) -> None:
        self.source.action_complete()

    @on(TextArea.SelectionChanged, "#source")
    def _cursor_moved(self) -> None:
        self._show_reading()
        self.show_run()

    def _spec_under_cursor(self) -> str | None:
        """The spec whose statement the cursor is in (the root's elsewhere), of the text last checked."""
        from hltl.grammar.authoring.edits import definition_at

        spec = self.analysis.spec if self.analysis is not None and self.analysis.ok else None
        if spec is None:
            return None
        name = definition_at(self.source.text, self.source.cursor_location[0])
        return name if name in spec.names else spec.root

    def _show_reading(self) -> None:
        """The English of the spec under the cursor (the root's when the cursor is elsewhere),
        the line that reads what the cursor is in shown in reverse -- while the text is the one
        checked (the spans are that text's)."""
        from rich.text import Text

        self.cursor_spec = self._spec_under_cursor()
        panel = self.query_one("#reading", Static)
        if not self.readings:
            panel.update("(a reading needs a text that checks)")
            return
        name = self.cursor_spec
        reading = self.readings.get(name)
        if reading is None:
            panel.update(f"{name}: ")
            return
        row, column = self.source.cursor_location
        here = live.part_at(reading, row + 1, column + 1) if self.source.text == self.analysed_text else None
        shown = Text(f"{name}: ")
        for i, part in enumerate(reading.parts):
            shown.append("\n" if i else "")
            shown.append(part.line, style="reverse" if i == here else "")
        panel.update(shown)

    def _problem_here(self):
        """The problem under the cursor (``editing.problem_at``: another problem on its line is
        not it); on a line without problems, the nearest problem with fixes; None: none."""
        from hltl.tui.editing import problem_at

        diagnostics = self.analysis.diagnostics if self.analysis else ()
        row, column = self.source.cursor_location
        here = problem_at(diagnostics, self.source.text, (row, column))
        if here is not None:
            return here
        fixable = [d for d in diagnostics if d.fixes and d.line > 0]
        if not fixable:
            return None
        return min(fixable, key=lambda d: (abs(d.line - 1 - row), abs(d.column - 1 - column)))

    def action_quick_fix(self) -> None:
        from hltl.tui.screens.fixes import FixDialog

        if self.source.text != self.analysed_text:
            self.notify("checking the latest change; ask again in a moment")
            return
        problem = self._problem_here()
        if problem is None:
            self.notify("no problem here has a quick fix")
            return
        if not problem.fixes:
            self.notify(f"no quick fix for the problem here: {problem.message}", severity="warning", markup=False)
            return
        self.app.push_screen(FixDialog(problem), self._apply_fix)

    def _apply_fix(self, fix) -> None:
        """Make ``fix`` as one edit of the text area (so one undo takes it back)."""
        from hltl.grammar.authoring.fixes import apply

        if fix is None:
            return
        self.source.replace_whole(apply(self.source.text, fix))
        self.notify(fix.title, markup=False)

    def action_insert_pattern(self) -> None:
        """A pattern, its holes filled, inserted at the cursor."""
        self._pick_pattern("Insert pattern at the cursor", self._insert_formula)

    def action_new_task(self) -> None:
        """A pattern as a new leaf, wired into the parent of the spec under the cursor."""
        if self.analysis is None or not self.analysis.ok or self.source.text != self.analysed_text:
            self.notify("a new task goes into a spec that checks: fix the problems first", severity="warning")
            return
        self._pick_pattern("New task from pattern", self._add_task)

    def _pick_pattern(self, title: str, then) -> None:
        from hltl.grammar.authoring.patterns import instantiate, pattern
        from hltl.tui.screens.patterns import HoleForm, PatternPicker

        specs = self.analysis.spec.names if self.analysis is not None and self.analysis.ok else ()

        def picked(name: str | None) -> None:
            if name is not None:
                chosen = pattern(name)
                self.app.push_screen(HoleForm(chosen, self.vocabulary, self.source.text, specs),
                                     lambda values: then(instantiate(chosen, values)) if values else None)

        self.app.push_screen(PatternPicker(title), picked)

    def _insert_formula(self, formula) -> None:
        from hltl.grammar.authoring.edits import insertion

        cursor = self.source.cursor_location
        self.source.replace(insertion(self.source.text, cursor, formula), cursor, cursor)
        self.source.focus()

    def _add_task(self, formula) -> None:
        from hltl.grammar.authoring.edits import new_task

        fix, _ = new_task(self.source.text, self.analysis.spec, self.source.cursor_location[0], formula)
        self._apply_fix(fix)
        self.source.focus()

    def action_choose_world(self) -> None:
        """The app's world, for texts without an @world line (a bundled name, a world file, or none)."""
        current = self.chosen_world or (self.choice.value if self.choice and self.choice.value else "office")
        self.app.push_screen(PathDialog("World for files without an @world line (office, a .yaml file, "
                                        "or none):", current), self._world_chosen)

    def _world_chosen(self, answer: str | None) -> None:
        from hltl.grammar import HltlError
        from hltl.planner.world_check import choose_world

        if not answer:
            return
        try:
            choose_world("", self.file.name, world=answer)
        except HltlError as error:
            report_error(self, "That world cannot be used", error.render())
            return
        self.chosen_world = answer
        if self.choice is not None and self.choice.origin == "@world":
            self.notify("this file's @world line decides its world; yours applies to files without one")
        self._recheck_now()

    def palette_commands(self):
        """The editor's palette commands that have no key (those with one come from the keymap)."""
        from textual.app import SystemCommand

        yield SystemCommand("Choose world…", "the world a file without an @world line is checked against",
                            self.action_choose_world)
        yield from self.meaning_commands()


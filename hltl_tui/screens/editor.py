"""The spec editor: live checking, automaton sizes and the flat comparison as you type.

Each pause in typing starts one worker (a newer edit replaces it) that checks the
text, then sizes every formula's automaton, then compares with the flattened
standard formula, posting each result as soon as it has it.  Results of an older
text are dropped by their generation number.  Nothing is written to disk except
by an explicit save, which never overwrites a file that changed behind our back
without asking.
"""

from __future__ import annotations

import time
from pathlib import Path

from textual import on, work
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.screen import Screen
from textual.widgets import DataTable, Footer, Header, Static, TextArea, Tree
from textual.worker import Worker, WorkerState, get_current_worker

from hltl_tui import live
from hltl_tui.engine import Cancelled, engine_turn
from hltl_tui.files import write_whole
from hltl_tui.keymap import EDITOR, bindings
from hltl_tui.screens.message import ConfirmDialog, ErrorDialog, PathDialog

__all__ = ["EditorScreen"]

PAUSE = 0.3  # seconds of no typing before the text is checked again
SHOWN_PROBLEMS = 6
FLAT_SHOWN = 300  # characters of the flat formula the comparison panel prints


class Checked(Message):
    def __init__(self, generation: int, analysis, rows, seconds: float):
        super().__init__()
        self.generation, self.analysis, self.rows, self.seconds = generation, analysis, rows, seconds


class Measured(Message):
    def __init__(self, generation: int, measured):
        super().__init__()
        self.generation, self.measured = generation, measured


class Compared(Message):
    def __init__(self, generation: int, comparison):
        super().__init__()
        self.generation, self.comparison = generation, comparison


class AutomatonReady(Message):
    def __init__(self, name: str, formula, dfa):
        super().__init__()
        self.name, self.formula, self.dfa = name, formula, dfa


class EditorScreen(Screen):
    """One spec file: its text, what it means, and what is wrong with it."""

    BINDINGS = bindings(EDITOR)

    def __init__(self, launch):
        super().__init__()
        self.launch = launch
        self.path: Path | None = Path(launch.spec) if launch.spec else None
        self.saved_text = ""
        self.saved_mtime: float | None = None
        self.generation = 0
        self.analysis = None
        self.vocabulary = None
        self._pause_timer = None
        self._problem_index = -1

    # --- layout --------------------------------------------------------------

    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="editor-body"):
            yield TextArea.code_editor("", id="source", soft_wrap=False, tab_behavior="indent")
            with Vertical(id="insight"):
                yield Tree("spec", id="hierarchy")
                yield DataTable(id="sizes", cursor_type="row", zebra_stripes=True)
                yield Static("", id="comparison")
        yield Static("", id="problems")
        yield Static("", id="status")
        yield Footer()

    def on_mount(self) -> None:
        table = self.query_one("#sizes", DataTable)
        table.add_columns("spec", "level", "length", "states / transitions", "time")
        self.query_one("#hierarchy", Tree).border_title = "hierarchy"
        self.query_one("#sizes", DataTable).border_title = "automata"
        self.query_one("#comparison", Static).border_title = "hierarchical vs flat"
        self._load_vocabulary()
        self._open(self.path)

    def _load_vocabulary(self) -> None:
        if not self.launch.world:
            return
        from grammar import HltlError

        try:
            self.vocabulary = live.world_vocabulary(self.launch.world)
        except HltlError as error:
            self._report_error("The world could not be read; propositions are not checked", error)

    # --- files ---------------------------------------------------------------

    @property
    def filename(self) -> str:
        return str(self.path) if self.path else "untitled.hltl"

    @property
    def source(self) -> TextArea:
        return self.query_one("#source", TextArea)

    def unsaved(self) -> str | None:
        """One line for the quit question when the text differs from the file."""
        if self.source.text == self.saved_text:
            return None
        return f"unsaved changes to {self.filename}"

    def _open(self, path: Path | None) -> None:
        text, mtime = live.STARTER, None
        if path is not None and path.exists():
            try:
                text, mtime = path.read_text(encoding="utf-8"), path.stat().st_mtime
            except (OSError, UnicodeDecodeError) as error:
                self._report_error(f"Could not open {path}", error)
                return
        self.path = path
        self.saved_text = text  # the starter text of a new file counts as nothing to lose
        self.saved_mtime = mtime
        self.source.load_text(text)
        self._show_title()
        self._recheck_now()

    def _show_title(self) -> None:
        mark = "" if self.unsaved() is None else " (modified)"
        self.sub_title = self.filename + mark

    def action_save(self) -> None:
        if self.path is None:
            self.app.push_screen(PathDialog("Save as (path of a .hltl file):", "spec.hltl"), self._save_as)
        else:
            self._save(self.path)

    def _save_as(self, answer: str | None) -> None:
        if answer:
            self._save(Path(answer).expanduser(), ask_overwrite=True)

    def _save(self, path: Path, *, ask_overwrite: bool = False) -> None:
        changed_on_disk = (path == self.path and self.saved_mtime is not None and path.exists()
                           and path.stat().st_mtime != self.saved_mtime)
        new_target = ask_overwrite and path.exists() and path != self.path
        if changed_on_disk or new_target:
            why = "changed on disk since it was opened" if changed_on_disk else "already exists"
            self.app.push_screen(ConfirmDialog(f"{path} {why}. Overwrite it?", yes="Overwrite", no="Cancel"),
                                 lambda yes: self._write(path) if yes else None)
            return
        self._write(path)

    def _write(self, path: Path) -> None:
        text = self.source.text
        try:
            write_whole(path, text)
        except OSError as error:
            self._report_error(f"Could not save {path}", error)
            return
        self.path, self.saved_text, self.saved_mtime = path, text, path.stat().st_mtime
        self._show_title()
        self.notify(f"saved {path}")
        self._recheck_now()  # the file name is part of every diagnostic

    def action_open(self) -> None:
        def ask_path(go: bool | None = True) -> None:
            if go:
                self.app.push_screen(PathDialog("Open (path of a .hltl file):", self.filename), opened)

        def opened(answer: str | None) -> None:
            if answer:
                self._open(Path(answer).expanduser())

        if self.unsaved():
            self.app.push_screen(ConfirmDialog(f"Discard {self.unsaved()}?", yes="Discard", no="Keep"), ask_path)
        else:
            ask_path()

    # --- live checking -------------------------------------------------------

    @on(TextArea.Changed, "#source")
    def _text_changed(self) -> None:
        self._show_title()
        if self._pause_timer is not None:
            self._pause_timer.stop()
        self._pause_timer = self.set_timer(PAUSE, self._recheck_now)

    def _recheck_now(self, limits: live.Limits = live.LIVE) -> None:
        self.generation += 1
        self._status("checking…")
        self._live(self.source.text, self.filename, self.generation, limits)

    def action_compare(self) -> None:
        """Rebuild with the long limits, for a flat automaton the live limits stopped."""
        self._recheck_now(live.THOROUGH)
        self.notify("building with the long limits (up to 2 minutes); typing stops it")

    @work(thread=True, exclusive=True, group="live", exit_on_error=False)
    def _live(self, text: str, filename: str, generation: int, limits: live.Limits) -> None:
        worker = get_current_worker()

        def cancelled() -> bool:
            return worker.is_cancelled

        from planner.automata import AutomatonTooLarge

        started = time.perf_counter()
        analysis = live.check(text, filename, self.vocabulary)
        rows = live.hierarchy_rows(analysis.spec) if analysis.ok else ()
        self.post_message(Checked(generation, analysis, rows, time.perf_counter() - started))
        if not analysis.ok or cancelled():
            return
        try:
            with engine_turn(cancelled):
                self.post_message(Measured(generation, live.measure(analysis.spec, limits, cancelled)))
            with engine_turn(cancelled):
                self.post_message(Compared(generation, live.compare_flat(analysis.spec, limits, cancelled)))
        except (Cancelled, AutomatonTooLarge):
            return  # a newer text replaced this one

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.worker.group in ("live", "automaton") and event.state == WorkerState.ERROR:
            self._status(f"{event.worker.group} failed; see the message")
            self._report_error("The editor hit an internal error (please report it)", event.worker.error)

    def on_checked(self, message: Checked) -> None:
        if message.generation != self.generation:
            return
        self.analysis = message.analysis
        self._problem_index = -1
        self._show_problems(message.analysis.diagnostics)
        self._show_tree(message.rows, message.analysis.spec)
        if not message.analysis.ok:
            self.query_one("#sizes", DataTable).clear()
            self.query_one("#comparison", Static).update("")
        ms = message.seconds * 1000
        verdict = "ok" if message.analysis.ok else f"{len(message.analysis.diagnostics)} problem(s)"
        self._status(f"checked in {ms:.0f} ms: {verdict}" + (" · sizing automata…" if message.analysis.ok else ""))

    def on_measured(self, message: Measured) -> None:
        if message.generation != self.generation or self.analysis is None or not self.analysis.ok:
            return
        spec = self.analysis.spec
        table = self.query_one("#sizes", DataTable)
        table.clear()
        for name, build in message.measured.builds.items():
            table.add_row(name, str(spec.level(name)), str(self._length(spec, name)),
                          live.describe_build(build), f"{build.seconds * 1000:.0f} ms", key=name)
        total = message.measured.total
        table.add_row("total", "", "", live.describe_build(total),
                      f"{message.measured.seconds * 1000:.0f} ms", key="(total)")
        self._status(f"automata sized in {message.measured.seconds * 1000:.0f} ms · comparing with the flat formula…")

    def on_compared(self, message: Compared) -> None:
        if message.generation != self.generation:
            return
        found = message.comparison
        self.query_one("#comparison", Static).update(comparison_table(found))
        self._status("ok · sizes and flat comparison up to date")

    @on(DataTable.RowSelected, "#sizes")
    def _open_automaton(self, event: DataTable.RowSelected) -> None:
        name = event.row_key.value
        if self.analysis is None or not self.analysis.ok or name not in self.analysis.spec.names:
            return  # the total row, or a table left from an older text
        self._status(f"building the automaton of {name}…")
        self._build_automaton(name, self.analysis.spec.formula(name))

    @work(thread=True, exclusive=True, group="automaton", exit_on_error=False)
    def _build_automaton(self, name: str, formula) -> None:
        from planner.automata import AutomatonTooLarge, ltlf_to_dfa

        worker = get_current_worker()
        try:
            with engine_turn(lambda: worker.is_cancelled):
                dfa = ltlf_to_dfa(formula, timeout=live.LIVE.seconds_per_formula)
        except Cancelled:
            return
        except AutomatonTooLarge as error:
            self.app.call_from_thread(self.notify, f"{name}: {error}", severity="warning")
            return
        self.post_message(AutomatonReady(name, formula, dfa))

    def on_automaton_ready(self, message: AutomatonReady) -> None:
        from hltl_tui.automaton_view import automaton_view
        from hltl_tui.screens.automaton import AutomatonDialog
        from planner.automata.export import to_dot

        folder = self.path.parent if self.path else Path.cwd()
        stem = self.path.stem if self.path else "untitled"
        self._status(f"automaton of {message.name}")
        self.app.push_screen(AutomatonDialog(f"automaton of {message.name}",
                                             automaton_view(message.name, message.formula, message.dfa),
                                             to_dot(message.dfa), folder / f"{stem}.{message.name}.dot"))

    @staticmethod
    def _length(spec, name: str) -> int:
        from grammar import length

        return length(spec.formula(name))

    # --- showing what was found ----------------------------------------------

    def _show_problems(self, diagnostics) -> None:
        panel = self.query_one("#problems", Static)
        panel.set_class(not diagnostics, "clean")
        if not diagnostics:
            panel.update("no problems")
            return
        shown = [d.render() for d in diagnostics[:SHOWN_PROBLEMS]]
        more = len(diagnostics) - SHOWN_PROBLEMS
        if more > 0:
            shown.append(f"… and {more} more (F8 walks through them)")
        panel.update("\n".join(shown))

    def _show_tree(self, rows, spec) -> None:
        tree = self.query_one("#hierarchy", Tree)
        tree.clear()
        if spec is None:
            tree.root.set_label("(fix the problems to see the hierarchy)")
            return
        by_name = {row.name: row for row in rows}

        def label(row: live.Row) -> str:
            kind = "leaf" if row.leaf else "composite"
            return f"{row.name}  L{row.level} · {kind} · length {row.length}"

        def add(node, name: str) -> None:
            row = by_name[name]
            child = node.add(label(row), data=row, expand=True) if row.children else node.add_leaf(label(row), data=row)
            for name in row.children:
                add(child, name)

        root = by_name[spec.root]
        tree.root.set_label(label(root))
        tree.root.data = root
        for name in root.children:
            add(tree.root, name)
        tree.root.expand_all()

    @on(Tree.NodeSelected, "#hierarchy")
    def _jump_to_definition(self, event: Tree.NodeSelected) -> None:
        row = event.node.data
        if row is not None and row.line > 0:
            self._place_cursor(row.line, 1)

    def action_next_problem(self) -> None:
        diagnostics = self.analysis.diagnostics if self.analysis else ()
        located = [d for d in diagnostics if d.line > 0]
        if not located:
            self.notify("no problems with a place in the text")
            return
        self._problem_index = (self._problem_index + 1) % len(located)
        problem = located[self._problem_index]
        self._place_cursor(problem.line, problem.column)
        self._status(f"problem {self._problem_index + 1} of {len(located)}: {problem.message}")

    def _place_cursor(self, line: int, column: int) -> None:
        self.source.focus()
        self.source.cursor_location = (line - 1, max(column - 1, 0))

    def action_plan(self) -> None:
        if self.analysis is None or not self.analysis.ok:
            self.notify("fix the problems first: only a valid spec can be planned", severity="warning")
            return
        self.app.plan_spec(self.source.text, self.filename)

    # --- messages ------------------------------------------------------------

    def _status(self, text: str) -> None:
        self.query_one("#status", Static).update(text)

    def _report_error(self, title: str, error: BaseException) -> None:
        self.app.push_screen(ErrorDialog(title, str(error) or type(error).__name__))


def comparison_table(found):
    """Table 2's columns for this spec, with a word on what the flat side means."""
    from rich.console import Group
    from rich.table import Table

    table = Table("", "flat", "hierarchical", box=None, padding=(0, 1))
    table.add_row("length", str(found.l_std), str(found.l_hier))
    table.add_row("states / transitions", live.describe_build(found.standard),
                  live.describe_build(found.hierarchical))
    hier_time = "—" if found.hierarchical is None else f"{found.hierarchical.seconds * 1000:.1f} ms"
    table.add_row("build time", f"{found.standard.seconds * 1000:.1f} ms", hier_time)
    from grammar.printer import to_unicode
    from rich.text import Text

    flat_text = to_unicode(found.standard.formula)
    if len(flat_text) > FLAT_SHOWN:
        flat_text = flat_text[:FLAT_SHOWN] + f" … ({len(flat_text)} characters)"
    notes = [Text("flat: " + flat_text, style="dim")]
    if not found.flat_exact:
        notes.append("[yellow]the flat formula is not equivalent here (a child was substituted)[/]")
    if found.standard.stopped:
        notes.append("[dim]the flat build stopped at the live limit; ctrl+r builds it with long limits[/]")
    return Group(table, *notes)

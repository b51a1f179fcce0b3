"""The analysis of a store, as ``hltl study analyze`` prints it, in two DataTables.

:func:`load_report` does the slow part (pandas) and is meant for a worker thread:
it opens its own connection, since SQLite connections stay in their thread.
"""

from __future__ import annotations

from pathlib import Path

from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.widgets import DataTable, Static

__all__ = ["ResultsPanel", "load_report", "NO_ANSWERS"]

FORMS = ("standard", "hierarchical")
NO_ANSWERS = "No answers yet"
TASK_COLUMNS = ("task", "kind", "form", "n", "accuracy", "mean time", "prefer H")


def load_report(store_path: str) -> dict | str:
    """The analysis report of the store, or a sentence saying why there is none yet."""
    if not Path(store_path).is_file():
        return f"{NO_ANSWERS}: {store_path} does not exist (it is made when the first participant starts)."
    from studies.store import Store

    with Store(store_path, create=False) as store:
        rows = store.answers()
    if not rows:
        return f"{NO_ANSWERS} in {store_path}."
    from studies.analysis import analyze, frame

    report = analyze(frame(rows))
    if report["participants"] == 0:
        return f"{NO_ANSWERS} from a completed session ({len(rows)} answers in unfinished sessions)."
    return report


def show(value, unit: str = "") -> str:
    return "-" if value is None else f"{value:.1f}{unit}"


def summary_line(report: dict) -> str:
    """Who counts: the CLI's first line, with the excluded codes and the attention checks."""
    excluded = ", ".join(p["participant"] for p in report["excluded"])
    attention = report["attention"]
    line = (f"participants: {report['participants']}, valid: {report['valid_participants']} "
            f"(objective accuracy >= {100 * report['min_accuracy']:.0f} %)")
    line += f"; excluded: {excluded}" if excluded else ""
    return line + f"\nattention checks: {attention['n']} answered, {show(attention['accuracy'], ' %')} right"


def overview_rows(report: dict) -> list[tuple[str, ...]]:
    """Preference, accuracy and mean time per form, over the valid participants."""
    return [
        ("preferred", *(show(report["preference"][f], " %") for f in FORMS)),
        ("accuracy", *(show(report["accuracy"][f], " %") for f in FORMS)),
        ("mean time", *(show(report["mean_seconds"][f], " s") for f in FORMS)),
    ]


def task_rows(report: dict) -> list[tuple[str, ...]]:
    return [(row["task"], row["kind"], row["form"] or "", str(row["n"]), show(row["accuracy"], " %"),
             show(row["mean_seconds"], " s"), show(row["preference_hierarchical"], " %"))
            for row in report["per_task"]]


class ResultsPanel(VerticalScroll):
    def compose(self) -> ComposeResult:
        yield Static("Open this tab or press F5 to compute the results.", id="results-summary",
                     markup=False)
        overview = DataTable(id="results-overview", cursor_type="row", zebra_stripes=True)
        overview.add_columns("", *FORMS)
        overview.border_title = "Over all answers of valid participants"
        yield overview
        tasks = DataTable(id="results-tasks", cursor_type="row", zebra_stripes=True)
        tasks.add_columns(*TASK_COLUMNS)
        tasks.border_title = "Per task"
        yield tasks

    def show_note(self, text: str) -> None:
        """A sentence instead of tables: no answers yet, computing, or a problem."""
        self.query_one("#results-summary", Static).update(text)
        for table in self.query(DataTable):
            table.clear()
            table.display = False

    def show_report(self, report: dict) -> None:
        self.query_one("#results-summary", Static).update(summary_line(report))
        for table_id, rows in (("#results-overview", overview_rows(report)),
                               ("#results-tasks", task_rows(report))):
            table = self.query_one(table_id, DataTable)
            table.clear()
            table.add_rows(rows)
            table.display = True

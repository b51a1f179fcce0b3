"""The paper's two figures from an analysis report, as PNG files (matplotlib).

- ``preferences.png``: the count of preferences per task (standard vs hierarchical);
- ``objective.png``: accuracy and mean response time per task, by formalism.

matplotlib is imported inside the functions, so importing this module is cheap.  The figures
are ``matplotlib.figure.Figure`` objects, never pyplot's: they need no backend (and so never
switch the one a face chose) and hold no global state to close.  Each file is written whole
(beside its place, then renamed), so a crash never leaves half a figure.
"""

from __future__ import annotations

import io
from pathlib import Path

from hltl.grammar.textfile import write_whole

__all__ = ["write_figures", "figure_paths", "preference_figure", "objective_figure"]

NAMES = ("preferences.png", "objective.png")

COLOURS = {"standard": "#8c8c8c", "hierarchical": "#1f77b4"}
LABELS = {"standard": "standard LTL$_f$", "hierarchical": "H-LTL$_f$"}


def _figure(**options):
    from matplotlib.figure import Figure

    return Figure(**options)


def figure_paths(directory: str | Path) -> tuple[Path, Path]:
    """Where :func:`write_figures` writes: ``preferences.png`` and ``objective.png``."""
    return tuple(Path(directory) / name for name in NAMES)


def write_figures(report: dict, directory: str | Path) -> list[Path]:
    """Write both figures into ``directory`` (created if needed); returns the paths written."""
    Path(directory).mkdir(parents=True, exist_ok=True)
    preferences, objective = figure_paths(directory)
    return [preference_figure(report, preferences), objective_figure(report, objective)]


def _save(figure, path: str | Path) -> Path:
    out = io.BytesIO()
    figure.savefig(out, dpi=150, format="png")
    write_whole(path, out.getvalue())
    return Path(path)


def _bars(axis, tasks: list[str], values: dict[str, list[float]], ylabel: str, fmt: str) -> None:
    """Grouped bars (standard, hierarchical) per task, each labelled with its value."""
    width = 0.38
    top = 0.0
    for k, form in enumerate(("standard", "hierarchical")):
        xs = [i + (k - 0.5) * width for i in range(len(tasks))]
        heights = [0.0 if v is None else v for v in values[form]]
        bars = axis.bar(xs, heights, width, label=LABELS[form], color=COLOURS[form])
        axis.bar_label(bars, labels=["" if v is None else fmt.format(v) for v in values[form]],
                       padding=2, fontsize=8)
        top = max([top, *heights])
    axis.set_xticks(range(len(tasks)), tasks)
    axis.set_ylim(0, max(top, 1) * 1.12)
    axis.set_ylabel(ylabel)
    axis.grid(axis="y", alpha=0.3)
    axis.set_axisbelow(True)
    axis.spines[["top", "right"]].set_visible(False)


def _legend(figure, axis) -> None:
    figure.legend(*axis.get_legend_handles_labels(), loc="outside upper center", ncols=2, frameon=False)


def preference_figure(report: dict, path: str | Path) -> Path:
    rows = [r for r in report["per_task"] if r["kind"] == "preference"]
    tasks = [r["task"] for r in rows]
    counts = {form: [r["counts"][form] for r in rows] for form in ("standard", "hierarchical")}
    figure = _figure(figsize=(7, 3.8), layout="constrained")
    axis = figure.subplots()
    _bars(axis, tasks, counts, "participants preferring", "{:.0f}")
    axis.set_title(f"Preferences per task ({report['valid_participants']} valid participants)", fontsize=10)
    axis.yaxis.get_major_locator().set_params(integer=True)
    _legend(figure, axis)
    return _save(figure, path)


def objective_figure(report: dict, path: str | Path) -> Path:
    rows = [r for r in report["per_task"] if r["kind"] == "choice"]
    tasks = sorted({r["task"] for r in rows}, key=[r["task"] for r in rows].index)
    by = {(r["task"], r["form"]): r for r in rows}

    def column(key: str, form: str) -> list:
        return [by.get((t, form), {}).get(key) for t in tasks]

    figure = _figure(figsize=(9, 3.8), layout="constrained")
    left, right = figure.subplots(1, 2)
    _bars(left, tasks, {f: column("accuracy", f) for f in ("standard", "hierarchical")},
          "accuracy (%)", "{:.0f}")
    left.set_title("Accuracy per task", fontsize=10)
    _bars(right, tasks, {f: column("mean_seconds", f) for f in ("standard", "hierarchical")},
          "mean response time (s)", "{:.1f}")
    right.set_title("Response time per task", fontsize=10)
    _legend(figure, left)
    return _save(figure, path)

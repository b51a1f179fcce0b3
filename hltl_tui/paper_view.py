"""The paper's tables as rich tables: our figure, the paper's under it in parentheses (``hltl bench paper``)."""

from __future__ import annotations

from rich.table import Table
from rich.text import Text

from hltl.planner.bench.paper_tables import Figure, PaperTable

__all__ = ["paper_table", "paper_tables", "figure_text"]

COLUMN_WIDTH = 16  # about what "4000/583634" or "(1036.7 s)" needs, with the borders


def paper_tables(table: PaperTable, width: int) -> list[Table]:
    """The table in as many parts as ``width`` columns need (the label repeated in each);
    the notes go under the last part."""
    per_part = max(2, (width - 12) // COLUMN_WIDTH)
    parts = [range(start, min(start + per_part, len(table.columns)))
             for start in range(0, len(table.columns), per_part)]
    return [paper_table(table, columns, notes=index == len(parts) - 1)
            for index, columns in enumerate(parts)]


def paper_table(table: PaperTable, columns=None, *, notes: bool = True) -> Table:
    """One rich table of ``columns`` (indices; default all)."""
    columns = range(len(table.columns)) if columns is None else columns
    out = Table(title=Text(table.title), caption=Text("\n".join(table.notes)) if notes else None,
                caption_justify="left")
    out.add_column("", no_wrap=True)
    for i in columns:
        out.add_column(table.columns[i], overflow="fold")
    for label, figures in table.rows:
        out.add_row(Text(label), *(figure_text(figures[i], between="\n") for i in columns))
    return out


def figure_text(figure: Figure, *, between: str = " ") -> Text:
    """``0.27 s (11.1 s)``; a missing value says why (``1/3 timeout``), a partial one too.
    ``between`` goes between ours and the paper's (a table puts the paper's on a line of its own)."""
    text = Text()
    if figure.ours is None:
        text.append(figure.note or "-", style="yellow")
    else:
        text.append(_value(figure.kind, figure.ours))
        if figure.note:
            text.append(f", {figure.note}", style="yellow")
    if figure.paper is not None:
        text.append(f"{between}({_value(figure.kind, figure.paper)})", style="dim")
    return text


def _value(kind: str, value) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, (tuple, list)):
        return "/".join(str(v) for v in value)
    if kind == "s":
        return f"{value * 1000:.1f} ms" if value < 1 else f"{value:.1f} s"
    if kind == "cost":
        return f"{value:.1f}"
    return str(value)

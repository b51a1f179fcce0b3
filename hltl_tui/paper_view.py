"""The paper's tables as rich tables: our figure, then the paper's in parentheses (``hltl bench paper``)."""

from __future__ import annotations

from rich.table import Table
from rich.text import Text

from planner.paper_tables import Figure, PaperTable

__all__ = ["paper_table", "figure_text"]


def paper_table(table: PaperTable) -> Table:
    out = Table("", *table.columns, title=Text(table.title), caption=Text("\n".join(table.notes)),
                caption_justify="left")
    for label, figures in table.rows:
        out.add_row(Text(label), *(figure_text(f) for f in figures))
    return out


def figure_text(figure: Figure) -> Text:
    """``0.27 s (11.1 s)``; a missing value says why (``1/3 timeout``), a partial one too."""
    text = Text()
    if figure.ours is None:
        text.append(figure.note or "-", style="yellow")
    else:
        text.append(_value(figure.kind, figure.ours))
        if figure.note:
            text.append(f", {figure.note}", style="yellow")
    if figure.paper is not None:
        text.append(f" ({_value(figure.kind, figure.paper)})", style="dim")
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

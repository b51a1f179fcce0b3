"""What the editor shows beside the text: the hierarchy, the automata, the flat comparison.

Each panel is filled from the immutable results of ``hltl.tui.live``; none of
them computes anything, so they are cheap to redraw on every result.
"""

from __future__ import annotations

from textual.widgets import DataTable, Static, Tree

from hltl.tui import durations, live

__all__ = ["HierarchyTree", "label", "NO_HIERARCHY", "SizesTable", "ComparisonPanel", "comparison_table", "FLAT_SHOWN"]

FLAT_SHOWN = 300  # characters of the flat formula the comparison panel prints
TOTAL = "(total)"  # the sizes table's key of its sum row


NO_HIERARCHY = ("(fix the problems to see the hierarchy)", "(fix the problems to see it)")


class HierarchyTree(Tree):
    """The spec's names from the root down; a node's data is its ``live.Row``.

    Each label is as long as its row has room for (``label``), chosen again when the panel's
    width changes: a cut label would read "length 1" for a length-10 leaf.
    """

    _unchecked = False  # the text shown does not check (its label says to fix the problems)

    def show(self, rows, spec) -> None:
        self.clear()
        self._unchecked = spec is None
        if spec is None:
            self.root.data = None
            self._relabel()
            return
        by_name = {row.name: row for row in rows}

        def add(node, name: str) -> None:
            row = by_name[name]
            if row.children:
                child = node.add(row.name, data=row, expand=True)
                for below in row.children:
                    add(child, below)
            else:
                node.add_leaf(row.name, data=row)

        root = by_name[spec.root]
        self.root.data = root
        for name in root.children:
            add(self.root, name)
        self.root.expand_all()
        self._relabel()

    def on_resize(self) -> None:
        self._relabel()

    def _relabel(self) -> None:
        """Every node's label for the room its line has now (the whole label before a layout)."""
        # the room inside the border, a vertical scrollbar's always kept (it comes after the labels)
        width = self.outer_size.width - self.styles.gutter.width - self.styles.scrollbar_size_vertical
        width = width if self.outer_size.width else 10_000
        if self._unchecked:
            self.root.set_label(next((t for t in NO_HIERARCHY if len(t) <= width), NO_HIERARCHY[-1]))
            return
        nodes = [(self.root, 0)]
        while nodes:
            node, depth = nodes.pop()
            room = width - depth * self.guide_depth - (2 if node.allow_expand else 0)
            if node.data is not None and str(node.label) != (new := label(node.data, room)):
                node.set_label(new)
            nodes += [(child, depth + 1) for child in node.children]


def label(row: live.Row, room: int = 10_000) -> str:
    """The longest of a row's labels that fits ``room`` cells (else its name alone): the kind
    goes first (the tree's ▼ shows a composite), then the word "length"; a number is never cut.

    >>> row = live.Row("phi4_1", 4, True, 10, 1, ())
    >>> [label(row, room) for room in (40, 25, 20, 15, 5)]
    ['phi4_1  L4 · leaf · length 10', 'phi4_1  L4 · length 10', 'phi4_1  L4 · len 10', 'phi4_1  L4', 'phi4_1']
    """
    kind = "leaf" if row.leaf else "composite"
    level = f"{row.name}  L{row.level}"
    for text in (f"{level} · {kind} · length {row.length}", f"{level} · length {row.length}",
                 f"{level} · len {row.length}", level):
        if len(text) <= room:
            return text
    return row.name


class SizesTable(DataTable):
    """One row per formula (states / transitions, build time) and their total; Enter opens one.

    Level and length are beside each name in the hierarchy already; without them the three
    columns fit the editor's narrowest side column (36 cells at 80 columns) whole.
    """

    def on_mount(self) -> None:
        self.add_columns("spec", "states / transitions", "time")

    def show(self, rows, measured) -> None:
        cells = [(row.name, live.describe_build(measured.builds[row.name]),
                  durations.milliseconds(measured.builds[row.name].seconds)) for row in rows]
        cells.append(("total", live.describe_build(measured.total), durations.milliseconds(measured.seconds)))
        self.clear()
        self._fit_columns(cells)
        for values, key in zip(cells, [row.name for row in rows] + [TOTAL]):
            self.add_row(*values, key=key)
        self.set_class(False, "-stale")

    def _fit_columns(self, cells) -> None:
        """Each column as wide as what it shows now.  DataTable's own widths only grow, and are
        measured when the table is next idle: a screen painted before that, or after a longer
        figure was replaced, showed columns too wide or too narrow for their text."""
        from rich.cells import cell_len

        for index, column in enumerate(self.ordered_columns):
            column.auto_width = False
            column.width = max([cell_len(column.label.plain)] + [cell_len(values[index]) for values in cells])


class ComparisonPanel(Static, can_focus=True):
    """Table 2's comparison for the text on screen; it takes the focus so it can be maximised."""

    def show(self, comparison, meaning=None) -> None:
        self.update(comparison_table(comparison, meaning))
        self.set_class(False, "-stale")


def comparison_table(found, meaning=None):
    """Table 2's columns for this spec, with a word on what the flat side means, and (given
    ``meaning``, ``live.flat_meaning``'s answer) whether the two mean the same, as ``hltl
    compare`` says it."""
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    from hltl.grammar.printer import to_unicode

    # Minimum widths keep every word whole in the 37 columns of the side column at 80x24;
    # a long value ("≥ 7,680 states (time limit)") folds onto more lines instead.
    table = Table(box=None, padding=(0, 1), pad_edge=False)
    table.add_column("", width=len("transitions"))
    table.add_column("flat", min_width=len("≥ 7,680"))
    table.add_column("hierarchical", width=len("hierarchical"))
    table.add_row("length", str(found.l_std), str(found.l_hier))
    table.add_row("states / transitions", live.describe_build(found.standard),
                  live.describe_build(found.hierarchical))
    hier_time = "—" if found.hierarchical is None else durations.milliseconds(found.hierarchical.seconds, 1)
    table.add_row("build time", durations.milliseconds(found.standard.seconds, 1), hier_time)
    flat_text = to_unicode(found.standard.formula)
    if len(flat_text) > FLAT_SHOWN:
        flat_text = flat_text[:FLAT_SHOWN] + f" … ({len(flat_text)} characters)"
    notes = []  # what to make of the figures first: the long flat formula comes last
    if not found.flat_exact:
        notes.append(Text("the flat formula is not equivalent here (a child was substituted)", style="yellow"))
    if found.standard.stopped or found.hierarchical is None:
        notes.append(Text("≥ and > are lower bounds: a build stopped at a live limit (a time limit stops at a "
                          "count that depends on the machine's load); ctrl+r builds again with long limits",
                          style="dim"))
    if meaning is not None:
        from hltl.planner.reasoning.equivalence import FLAT_LABELS, flat_words
        from hltl.tui import run_view

        spec, verdict = meaning
        notes.append(run_view.change_view(verdict, flat_words(spec, verdict)[0], *FLAT_LABELS, None))
    return Group(table, *notes, Text("flat: " + flat_text, style="dim"))

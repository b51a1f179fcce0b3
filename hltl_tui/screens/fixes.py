"""The quick-fix dialog: the repairs a problem carries; Enter applies one, Escape closes."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
from textual.widgets import Label, OptionList, Static
from textual.widgets.option_list import Option

__all__ = ["FixDialog"]


class FixDialog(ModalScreen):
    """Pick one of ``problem.fixes``; the dialog's result is the Fix (None: closed)."""

    BINDINGS = [Binding("escape", "dismiss_none", "Close")]
    DEFAULT_CSS = """
    FixDialog #fix-list {
        height: auto;
        max-height: 10;
    }
    """

    def __init__(self, problem):
        super().__init__(classes="dialog")
        self.problem = problem

    def compose(self) -> ComposeResult:
        with Vertical(id="dialog"):
            yield Label("Quick fix", id="dialog-title")
            yield Static(self.problem.render(), id="dialog-text", markup=False)
            yield OptionList(*(Option(fix.title, id=str(i)) for i, fix in enumerate(self.problem.fixes)),
                             id="fix-list")

    def on_mount(self) -> None:
        self.query_one("#fix-list", OptionList).focus()

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        self.dismiss(self.problem.fixes[int(event.option.id)])

    def action_dismiss_none(self) -> None:
        self.dismiss(None)

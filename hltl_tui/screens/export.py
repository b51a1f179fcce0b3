"""Saving something from inside the app: ask where, ask before replacing, write whole, say so.

Every export (a plan as JSON, an automaton as DOT, study answers as CSV, study
figures) goes through :func:`save_as`, so each asks the same questions and a
failure is a notice with the reason, never a traceback or a half-written file.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import Callable

from hltl.grammar.errors import HltlError
from hltl.grammar.textfile import write_whole
from hltl.tui.screens.message import ConfirmDialog, PathDialog
from hltl.studies.database import shown_target

__all__ = ["save_as", "text_writer", "study_csv", "study_figures"]


def text_writer(make_text: Callable[[], str]) -> Callable[[Path], str]:
    """A writer for :func:`save_as` that writes ``make_text()`` whole to the chosen file."""
    def write(path: Path) -> str:
        write_whole(path, make_text())
        return f"saved {path}"
    return write


def save_as(screen, prompt: str, suggestion: str, write: Callable[[Path], str], *, folder: bool = False) -> None:
    """Ask for a path (``suggestion`` filled in), then ``write(path)``, which returns the notice.

    A file that exists is replaced only after a question (``folder``: the path is a folder
    the writer fills, and it is created if missing).
    """
    def chosen(answer: str | None) -> None:
        if not answer:
            return
        path = Path(answer).expanduser()
        problem = _unwritable(path, folder)
        if problem:
            screen.notify(problem, severity="error", markup=False)
        elif path.is_file() and not folder:
            screen.app.push_screen(ConfirmDialog(f"{path} already exists. Replace it?", yes="Replace", no="Keep"),
                                   lambda yes: _write(screen, write, path) if yes else None)
        else:
            _write(screen, write, path)

    screen.app.push_screen(PathDialog(prompt, suggestion), chosen)


def _unwritable(path: Path, folder: bool) -> str | None:
    if folder:
        return f"{path} is a file; give a folder" if path.is_file() else None
    if path.is_dir():
        return f"{path} is a folder; give a file name inside it"
    if not path.parent.exists():
        return f"the folder {path.parent} does not exist"
    return None


def _write(screen, write: Callable[[Path], str], path: Path) -> None:
    try:
        said = write(path)
    except OSError as error:
        screen.notify(f"could not save {path}: {error.strerror or error}", severity="error", markup=False)
    except HltlError as error:
        screen.notify(f"could not save {path}: {error.diagnostics[0].message}", severity="error", markup=False)
    else:
        screen.notify(said, markup=False)


def study_csv(app) -> None:
    """The study database's answers as CSV, one row per answer (``hltl study export``'s file)."""
    from hltl.studies.export import write_answers_csv

    def write(path: Path) -> str:  # replacing a file was asked about already
        return f"wrote {write_answers_csv(app.launch.store, path, force=True)} answers to {path}"

    save_as(app.screen, f"Save the answers in {shown_target(app.launch.store)} as CSV:", "answers.csv", write)


def study_figures(app) -> None:
    """The analysis figures of the study database (``hltl study analyze --figures``'s files)."""
    from hltl.studies.export import figures_from

    def draw(folder: Path) -> None:  # a thread: pandas and matplotlib take seconds
        try:
            written = figures_from(app.launch.store, folder, force=True)
            said, severity = "wrote " + ", ".join(map(str, written)), "information"
        except (OSError, HltlError) as error:
            reason = error.diagnostics[0].message if isinstance(error, HltlError) else error.strerror or error
            said, severity = f"could not write the figures: {reason}", "error"
        app.call_from_thread(app.notify, said, severity=severity, markup=False)

    def write(folder: Path) -> str:
        app.run_worker(partial(draw, folder), thread=True, group="export", exit_on_error=False)
        return f"drawing the figures into {folder} …"

    save_as(app.screen, f"Folder for the figures of {shown_target(app.launch.store)}:", "figures", write, folder=True)

"""Recorded answers out of a study database: one CSV row per answer, and the analysis figures.

One core for both faces: ``hltl study export`` and ``hltl study analyze --figures`` on the
command line, and the app's export commands (which write the same files).
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from studies.store import ANSWER_COLUMNS, Store

__all__ = ["recorded_answers", "answers_csv", "figures_from"]


def recorded_answers(db: str | Path) -> list[dict]:
    """Every answer in the database ``db``, as the store gives them (a missing file is a StudyError)."""
    with Store(db, create=False) as store:
        return store.answers()


def answers_csv(rows) -> str:
    """Long-format CSV text, one row per answer, columns ``ANSWER_COLUMNS``."""
    out = io.StringIO(newline="")
    writer = csv.DictWriter(out, fieldnames=ANSWER_COLUMNS, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def figures_from(db: str | Path, folder: str | Path, **criteria) -> list[Path]:
    """Analyse the answers in ``db`` (``criteria``: those of ``analysis.analyze``) and write the
    figures into ``folder``; the files written."""
    from studies.analysis import analyze, frame
    from studies.figures import write_figures

    return write_figures(analyze(frame(recorded_answers(db)), **criteria), folder)

"""Comprehension studies: define (YAML), administer (a state machine), record (SQLite or
PostgreSQL), analyse (pandas).

No UI code lives here: front ends (``hltl study``, the Textual app) drive
:class:`studies.session.Session` and render the data it returns.  pandas and
matplotlib are imported only by :mod:`studies.analysis` and :mod:`studies.figures`, psycopg only
by :mod:`studies.db_postgres`.

>>> from studies import bundled_study
>>> study = bundled_study()
>>> sum(item.kind == "preference" for item in study.items)
7
"""

from studies.model import Item, Page, Study, StudyError
from studies.schema import bundled_study, load_study

__all__ = ["Item", "Page", "Study", "StudyError", "bundled_study", "load_study"]

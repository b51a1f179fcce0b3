"""Values the studies tests share with the app's study tests (plain imports, not pytest fixtures)."""

from __future__ import annotations

import sqlite3

__all__ = ["FakeClock", "MINIMAL", "silence_claims", "answer_all"]


class FakeClock:
    """A session clock (ms) that moves only when a test moves it."""

    def __init__(self):
        self.now = 1_000

    def __call__(self) -> int:
        return self.now


# The smallest study with a consent page, a preference item and a choice item in both forms.
MINIMAL = """\
study: {id: s, title: T, version: 1}
propositions: [p, q]
pages:
  - {id: consent, kind: consent, title: Hello, text: Do you agree}
items:
  - id: pref
    kind: preference
    prompt: Do p, then q.
    forms:
      standard: F (p & F q)
      hierarchical: |
        root = F (a & F b)
        a = F p
        b = F q
  - id: obj
    kind: choice
    forms: {standard: F p, hierarchical: "root = F a\\na = F p"}
    options: [p happens, q happens]
    correct: 0
groups:
  - {id: g, items: [pref, obj]}
flow: [consent, g]
"""


def silence_claims(db, seconds: float) -> None:
    """Make every session claim look as if its window stopped renewing it ``seconds`` ago
    (a frozen window, or a suspended laptop)."""
    from datetime import timedelta

    from hltl.studies.claims import now

    with sqlite3.connect(db) as connection:
        connection.execute("UPDATE claims SET seen_at = ?", ((now() - timedelta(seconds=seconds)).isoformat(),))


def answer_all(store, record, session, *, seconds: float = 1.25) -> None:
    """Read every page and answer every item (preference: 'standard', others: option 0)."""
    from hltl.studies import runner

    while session.state in ("page", "item"):
        if session.state == "page":
            session.continue_page()
        else:
            runner.give(store, record, session, "standard" if session.item.kind == "preference" else 0,
                        seconds=seconds)

"""Starting, resuming and scripting sessions: the engine and the store, joined.

A front end asks :func:`start` or :func:`resume` for a (record, session) pair,
shows steps, and passes each answer to :func:`give`, which records it before
the session moves on: a failed write leaves the session at the same item.
:func:`load_script` reads an answers file for a scripted participant and
:func:`run_script` plays it.
"""

from __future__ import annotations

import json
import secrets
import sqlite3
import time
from collections.abc import Callable
from dataclasses import dataclass

from grammar.errors import Diagnostic

from studies.claims import SessionInUse
from studies.model import Study, StudyError
from studies.randomise import realise
from studies.session import Answer, Session, monotonic_ms, normalise_answer
from studies.store import SessionRecord, Store, valid_code

__all__ = ["start", "resume", "give", "AlreadyAnswered", "new_code", "Scripted", "load_script",
           "run_script"]


class AlreadyAnswered(SessionInUse):
    """The store has an answer to this item already: the session was open twice."""


def new_code() -> str:
    """A fresh pseudonymous participant code such as ``P-7K2QXM``."""
    alphabet = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789"
    return "P-" + "".join(secrets.choice(alphabet) for _ in range(6))


def start(store: Store, study: Study, *, code: str | None = None,
          seed: int | None = None, clock: Callable[[], int] = monotonic_ms
          ) -> tuple[SessionRecord, Session]:
    """A new session for ``code`` (default: a fresh one), held by ``store`` until it closes;
    ``clock`` times its answers (ms)."""
    code = code or new_code()
    if not valid_code(code):
        raise StudyError(Diagnostic(f"'{code}' is not a participant code (letters, digits, '-', '_'; "
                                    "no names or e-mail addresses)", "<participant code>"))
    seed = secrets.randbits(31) if seed is None else seed
    steps = realise(study, seed)
    record = store.new_session(code, study, seed, steps)
    return record, Session(study, steps, clock=clock)


def resume(store: Store, study: Study, code: str, *,
           clock: Callable[[], int] = monotonic_ms) -> tuple[SessionRecord, Session]:
    """The running session of ``code``, at its first unanswered item, held by ``store`` until it
    closes (SessionInUse while another window holds it); ``clock`` as in start."""
    record = store.session(code)
    if record.status != "running":
        raise StudyError(Diagnostic(f"participant '{code}' has already {record.status} the study",
                                    store.path))
    if record.study != study.sha256:
        raise StudyError(Diagnostic(f"participant '{code}' started a different version of this study "
                                    "file; resume with the file they started with", study.filename))
    store.claim(record)
    return record, Session(study, record.steps, answered=store.answered_items(record.id), clock=clock)


def give(store: Store, record: SessionRecord, session: Session, value=None, *,
         seconds: float | None = None, timed_out: bool = False) -> Answer:
    """Answer the current item and commit the answer before anything else happens.

    The session moves on only once the store has the answer: if the write raises,
    the session is still at the item, so the same answer can be given again.  An answer
    the store has already (the session open twice) is :class:`AlreadyAnswered`.
    """
    answer = session.judge_time_out() if timed_out else session.judge(value, seconds=seconds)
    try:
        store.record(record, answer)
    except sqlite3.IntegrityError as error:
        if "UNIQUE" not in str(error):
            raise
        raise AlreadyAnswered(Diagnostic(
            "this item was already answered - is this participant's session open in another window?",
            store.path)) from None
    session.accept(answer)
    return answer


def finish_if_done(store: Store, record: SessionRecord, session: Session) -> None:
    if session.state in ("done", "declined"):
        store.finish(record, "completed" if session.state == "done" else "declined")


# --- scripted participants -------------------------------------------------------------------


@dataclass(frozen=True)
class Scripted:
    """An answers file: item id -> (answer value, seconds)."""

    answers: dict[str, tuple[object, float]]
    filename: str


def load_script(text: str, study: Study, *, filename: str = "<answers>") -> Scripted:
    """Read ``{item id: {"answer": ..., "seconds": ...}}``; every problem is reported at once."""
    import difflib

    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        lines = text.splitlines()
        source = lines[error.lineno - 1] if 0 < error.lineno <= len(lines) else ""
        raise StudyError(Diagnostic(f"not valid JSON: {error.msg}", filename, error.lineno,
                                    error.colno, source)) from None
    if not isinstance(data, dict):
        raise StudyError(Diagnostic("an answers file is a JSON object: item id -> "
                                    '{"answer": ..., "seconds": ...}', filename))
    ids = [item.id for item in study.items]
    problems, answers = [], {}
    for key, entry in data.items():
        if key not in ids:
            hint = difflib.get_close_matches(key, ids, n=1)
            problems.append(f"unknown item id '{key}'" + (f"; did you mean '{hint[0]}'?" if hint else ""))
            continue
        if not isinstance(entry, dict) or "answer" not in entry:
            problems.append(f"'{key}': expected {{\"answer\": ..., \"seconds\": ...}}")
            continue
        seconds = entry.get("seconds", 0.0)
        if isinstance(seconds, bool) or not isinstance(seconds, (int, float)) or seconds < 0:
            problems.append(f"'{key}': seconds must be a number >= 0, not {seconds!r}")
            continue
        try:
            normalise_answer(study.item(key), entry["answer"], source=filename)
        except StudyError as error:
            problems.append(error.diagnostics[0].message)
            continue
        answers[key] = (entry["answer"], float(seconds))
    if problems:
        raise StudyError([Diagnostic(p, filename) for p in problems])
    return Scripted(answers, filename)


def run_script(store: Store, record: SessionRecord, session: Session, script: Scripted, *,
               pace: float = 0.0, on_answer: Callable[[Answer], None] | None = None) -> str | None:
    """Play the script from where the session stands (consent is given).

    Returns None when the study is done, or the id of the first item the script
    has no answer for (the session stays open, to be resumed).
    """
    while session.state in ("page", "item"):
        if session.state == "page":
            session.continue_page(agree=True)
            continue
        item = session.item
        if item.id not in script.answers:
            return item.id
        if pace:
            time.sleep(pace)
        value, seconds = script.answers[item.id]
        answer = give(store, record, session, value, seconds=seconds)
        if on_answer:
            on_answer(answer)
    finish_if_done(store, record, session)
    return None

"""Starting, resuming and scripting sessions: the engine and the store, joined.

A front end asks :func:`start` or :func:`resume` for a (record, session) pair,
shows steps, and passes each answer to :func:`give`, which records it before
the session moves on: a failed write leaves the session at the same item.
:func:`load_script` reads an answers file for a scripted participant and
:func:`run_script` plays it.
"""

from __future__ import annotations

import math
import secrets
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from hltl.grammar.errors import Diagnostic
from hltl.grammar.yamlcheck import Problems, unknown_name, wrong_type
from hltl.grammar.yamldoc import load_json

from hltl.studies.claims import SessionInUse
from hltl.studies.model import Study, StudyError
from hltl.studies.randomise import realise
from hltl.studies.session import Answer, Session, monotonic_ms, normalise_answer
from hltl.studies.store import Recruitment, SessionRecord, Store, StoreConflict, valid_code

__all__ = ["start", "resume", "give", "leave_page", "enter", "resolve_code", "Entered", "AlreadyAnswered", "new_code",
           "Scripted", "load_script", "run_script"]


class AlreadyAnswered(SessionInUse):
    """The store has an answer to this item already: the session was open twice."""


CODE_ALPHABET = "ABCDEFGHJKMNPQRSTVWXYZ23456789"  # no 0/O, 1/I/L, U: read aloud or typed, never mixed up
CODE_LENGTH = 16  # 30^16 ~ 2^78: a code in a link cannot be guessed (see new_code)


def new_code() -> str:
    """A fresh pseudonymous participant code such as ``P-7K2Q-XM4T-9HJW-R3CD``.

    Codes travel in links, so a code is a credential: 16 characters drawn by ``secrets``
    (the operating system's cryptographic generator) from 30 give about 78 bits, far too
    many to find a running session by trying codes.
    """
    body = "".join(secrets.choice(CODE_ALPHABET) for _ in range(CODE_LENGTH))
    return "P-" + "-".join(body[k:k + 4] for k in range(0, CODE_LENGTH, 4))


def start(store: Store, study: Study, *, code: str | None = None,
          seed: int | None = None, clock: Callable[[], int] = monotonic_ms,
          recruitment: Recruitment = Recruitment(), consented: bool = False) -> tuple[SessionRecord, Session]:
    """A new session for ``code`` (default: a fresh one), held by ``store`` until it closes;
    ``clock`` times its answers (ms); ``consented``: it starts as consent is given."""
    code = code or new_code()
    if not valid_code(code):
        raise StudyError(Diagnostic(f"'{code}' is not a participant code (letters, digits, '-', '_'; "
                                    "no names or e-mail addresses)", "<participant code>"))
    seed = secrets.randbits(31) if seed is None else seed
    steps = realise(study, seed)
    record = store.new_session(code, study, seed, steps, recruitment=recruitment, consented=consented)
    return record, Session(study, steps, clock=clock)


def resolve_code(store: Store, code: str, *, exact_wins: bool = True) -> str:
    """The stored spelling of ``code``, compared case-insensitively.

    A database that holds two codes differing only in case keeps both: the researcher's
    exact spelling picks one (``exact_wins``); a participant's link is refused with both
    named, for the researcher to say which is meant.  An unknown code is returned as given."""
    found = store.codes_like(code)
    if len(found) > 1 and not (exact_wins and code in found):
        raise StudyError(Diagnostic(f"the codes {' and '.join(repr(c) for c in found)} differ only in "
                                    "case; ask the researcher which one is yours", store.where))
    return code if code in found or not found else found[0]


def resume(store: Store, study: Study, code: str, *,
           clock: Callable[[], int] = monotonic_ms) -> tuple[SessionRecord, Session]:
    """The running session of ``code`` (whatever its letters' case), at its first unanswered
    item, held by ``store`` until it closes (SessionInUse while another window holds it);
    ``clock`` as in start."""
    code = resolve_code(store, code)
    record = store.session(code)
    if record.status != "running":
        raise StudyError(Diagnostic(f"participant '{code}' has already {record.status.replace('_', ' ')} "
                                    "the study", store.where))
    if record.study != study.sha256:
        raise StudyError(Diagnostic(f"participant '{code}' started a different version of this study "
                                    "file; resume with the file they started with", study.filename))
    store.claim(record)
    return record, resumed(store, study, record, clock=clock)


def resumed(store: Store, study: Study, record: SessionRecord, *,
            clock: Callable[[], int] = monotonic_ms) -> Session:
    """The session of ``record`` at its first unanswered item, counting its failed attention checks."""
    answered = store.answered_items(record.id)
    return Session(study, record.steps, answered=answered, clock=clock,
                   attention_failures=store.attention_failures(record.id))


@dataclass(frozen=True)
class Entered:
    """Where a link's code leads: its session (started or resumed) or, once it has ended,
    only the record (the finish page is shown again)."""

    record: SessionRecord
    session: Session | None


def enter(store: Store, study: Study, code: str, *, clock: Callable[[], int] = monotonic_ms,
          consented: bool = False) -> Entered:
    """The door of a served study: ``code`` comes from a participant's link.

    A code the server issued starts its session; a running one resumes (SessionInUse while
    another window holds it); an ended one leads to its finish page.  A code the store does
    not know, or one that differs only in case from two, is refused."""
    if not valid_code(code):
        raise StudyError(Diagnostic(f"'{code}' is not a participant code; check your link", "<link>"))
    found = resolve_code(store, code, exact_wins=False)
    if not store.codes_like(found):
        raise StudyError(Diagnostic(f"no participant with the code '{code}'; check your link", "<link>"))
    if not store.has_session(found):
        return Entered(*start(store, study, code=found, clock=clock, recruitment=store.recruitment(found),
                              consented=consented))
    record = store.session(found)
    if record.status != "running":
        return Entered(record, None)
    return Entered(*resume(store, study, found, clock=clock))


def leave_page(store: Store, record: SessionRecord, session: Session, *, agree: bool = True) -> None:
    """Leave the current page; consent given on a consent page is recorded (its time) first."""
    if agree and session.study.page(session.current.id).kind == "consent":
        store.consent(record)
    session.continue_page(agree=agree)


def give(store: Store, record: SessionRecord, session: Session, value=None, *,
         seconds: float | None = None, timed_out: bool = False, browser_ms: float | None = None,
         answers: int | None = None) -> Answer | None:
    """Answer the current item and commit the answer before anything else happens
    (``browser_ms``: the browser's own time for it, recorded beside the server's;
    ``answers``: only while the store has that many answers of the session, as ``session``
    was read, and the session is running and held by ``store``: None, nothing recorded and
    the session not moved, when not).

    The session moves on only once the store has the answer: if the write raises,
    the session is still at the item, so the same answer can be given again.  An answer
    the store has already (the session open twice) is :class:`AlreadyAnswered`.
    """
    answer = session.judge_time_out() if timed_out else session.judge(value, seconds=seconds)
    if browser_ms is not None:
        answer = replace(answer, browser_ms=browser_ms)
    ends = session.ends_with(answer)
    try:
        if not store.record(record, answer, ends=ends, answers=answers):
            return None
    except StoreConflict:
        raise AlreadyAnswered(Diagnostic(
            "this item was already answered - is this participant's session open in another window?",
            store.where)) from None
    session.accept(answer, ended=ends is not None)
    return answer


ENDED = {"done": "completed", "screened_out": "screened_out"}  # a session's end state -> its status


def finish_if_done(store: Store, record: SessionRecord, session: Session) -> None:
    """Record the end of a session that has ended, unless its last answer did already (closing
    the store then lets its claim go)."""
    if session.state == "declined" or (session.state in ENDED and not session.ended_by_answer):
        store.finish(record, ENDED.get(session.state, "declined"))


# --- scripted participants -------------------------------------------------------------------


@dataclass(frozen=True)
class Scripted:
    """An answers file: item id -> (answer value, seconds)."""

    answers: dict[str, tuple[object, float]]
    filename: str


def load_script(text: str, study: Study, *, filename: str = "<answers>") -> Scripted:
    """Read ``{item id: {"answer": ..., "seconds": ...}}``; every problem is reported at once,
    before anything is recorded (a half-played script would leave the session running)."""
    doc = load_json(text, filename, StudyError)
    problems = Problems(doc, StudyError)
    if not problems.expect((), doc.data, dict, f"a JSON object: item id -> {_ENTRY_SHAPE}"):
        problems.raise_any()
    ids = [item.id for item in study.items]
    answers = {}
    for key, entry in doc.data.items():
        if key not in ids:
            problems.add((key,), unknown_name("item id", key, ids), key=True)
        elif problems.expect((key,), entry, dict, _ENTRY_SHAPE) and _entry_checked(problems, key, entry, study):
            answers[key] = (entry["answer"], float(entry["seconds"]))
    problems.raise_any()
    return Scripted(answers, filename)


_ENTRY_KEYS = ("answer", "seconds")
_ENTRY_SHAPE = '{"answer": ..., "seconds": ...}'


def _entry_checked(problems: Problems, key: str, entry: dict, study: Study) -> bool:
    """Whether the entry of item ``key`` can be played; what is wrong with it goes to ``problems``."""
    before = len(problems.diagnostics)
    problems.keys(entry, (key,), _ENTRY_KEYS, required=_ENTRY_KEYS)
    if "seconds" in entry and not _valid_seconds(entry["seconds"]):
        problems.add((key, "seconds"), wrong_type("a finite number >= 0", entry["seconds"]))
    if "answer" in entry:
        try:
            normalise_answer(study.item(key), entry["answer"])
        except StudyError as error:
            problems.add((key, "answer"), error.diagnostics[0].message.removeprefix(f"item '{key}': "))
    return len(problems.diagnostics) == before


def _valid_seconds(value) -> bool:
    """A time the analysis can average: NaN, Infinity and negatives are not."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(float(value)) and value >= 0
    except OverflowError:  # an integer too large to store as a float
        return False


def run_script(store: Store, record: SessionRecord, session: Session, script: Scripted, *,
               pace: float = 0.0, on_answer: Callable[[Answer], None] | None = None) -> str | None:
    """Play the script from where the session stands (consent is given).

    Returns None when the study is done, or the id of the first item the script
    has no answer for (the session stays open, to be resumed).
    """
    while session.state in ("page", "item"):
        if session.state == "page":
            leave_page(store, record, session)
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

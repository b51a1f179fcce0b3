"""What the study report's template shows, as plain rows and sentences: the design (from the
study file), the flow of participants (from the store's sessions and the one exclusion
rule), the tables' cells, the figures' alternative texts, the methods paragraph.

Everything here is text already formatted, so the template only lays it out and a missing
number is decided once (:func:`shown_number`: a dash and the estimate's note, never NaN).
"""

from __future__ import annotations

import math
import statistics
from collections import Counter

from hltl.studies.estimates import Estimate, Table
from hltl.studies.model import FORMS, Study

__all__ = ["design", "flow", "table_view", "figure_views", "methods", "shown_number", "reason_texts", "DASH"]

DASH = "\u2014"
FORM_NAMES = {"standard": "standard LTLf", "hierarchical": "H-LTLf"}


def shown_number(value: float | None) -> str | None:
    """Three significant digits, never in e-notation; None for a missing or non-finite value.

    >>> [shown_number(x) for x in (0.8571, 85.71, 1234.5, 0.01234, float("nan"), None)]
    ['0.857', '85.7', '1,234', '0.0123', None, None]
    """
    if value is None or not math.isfinite(value):
        return None
    if value == 0:
        return "0"
    digits = min(4, max(0, 2 - math.floor(math.log10(abs(value)))))
    return f"{value:,.{digits}f}"


def _p(value: float | None) -> str:
    if value is None or not math.isfinite(value):
        return DASH
    return "< 0.001" if value < 0.001 else f"{value:.3f}"


# --- the tables --------------------------------------------------------------------------------


def table_view(table: Table) -> dict:
    """A table's caption and cells: label, method, n, estimate, 95 % interval, p, note."""
    caption = table.question + (" (sensitivity: without the exclusions)" if table.sensitivity else "")
    return {"caption": caption, "sensitivity": table.sensitivity, "rows": [_cells(row) for row in table.rows]}


def _cells(row: Estimate) -> dict:
    estimate = shown_number(row.estimate)
    low, high = shown_number(row.ci_low), shown_number(row.ci_high)
    note = row.note
    if estimate is None and not note:
        note = "not computed" if row.estimate is None else "not a finite number"
    return {"label": row.label, "method": row.method, "n": f"{row.n:,}", "estimate": estimate or DASH,
            "interval": f"{low} to {high}" if estimate and low and high else DASH, "p": _p(row.p), "note": note,
            "missing": estimate is None}


# --- the design ----------------------------------------------------------------------------------


def design(study: Study, recorded) -> dict:
    """The study file's design: the flow of pages and groups, the items, timing, randomisation."""
    from hltl.studies.status import status_report

    status = status_report(list(recorded.sessions), study)
    kinds = Counter(item.kind for item in study.items)
    return {
        "summary": f"{len(study.items)} items ({', '.join(f'{n} {kind}' for kind, n in kinds.items())}) and "
                   f"{len(study.pages)} pages, in the order below.",
        "steps": [_step(study, ref) for ref in study.flow],
        "rows": [{"id": item.id, "kind": item.kind, "task": item.task or DASH,
                   "form": FORM_NAMES.get(item.form, "both" if item.forms else DASH),
                   "options": str(len(item.options)), "limit": _seconds(item.time_limit)} for item in study.items],
        "timing": _timing(study),
        "randomisation": _randomisation(study, status),
    }


def _step(study: Study, ref: str) -> str:
    page = next((p for p in study.pages if p.id == ref), None)
    if page is not None:
        return f"{page.kind} page \u201c{page.title}\u201d"
    group = study.group(ref)
    rules = ["shuffled, every order equally likely" if group.shuffle else "in the written order"]
    if group.no_adjacent_same_task:
        rules.append("no two items of one task next to each other")
    if group.counterbalance_forms:
        rules.append("forms counterbalanced: each participant sees half of the preference items with the "
                     "standard form first and half with the hierarchical, which ones drawn at random")
    return f"group \u201c{group.id}\u201d: {len(group.items)} items, {'; '.join(rules)}"


def _many(n: int, word: str) -> str:
    """``1 order``, ``2 orders``."""
    return f"{n} {word}{'s' * (n != 1)}"


def _seconds(limit: float | None) -> str:
    return DASH if limit is None else f"{limit:g} s"


def _timing(study: Study) -> str:
    limits = [item.time_limit for item in study.items]
    timed = [x for x in limits if x is not None]
    where = "Times are the server's: from sending a question's page to receiving its answer."
    if not timed:
        return f"No item has a time limit. {where}"
    counts = {limit: limits.count(limit) for limit in dict.fromkeys(timed)}
    listed = ", ".join(f"{limit:g} s on {_many(n, 'item')}" for limit, n in counts.items())
    untimed = len(limits) - len(timed)
    rest = f"; {_many(untimed, 'item')} without a limit" if untimed else ""
    return (f"Time limits: {listed}{rest}. An answer given after its limit is recorded as timed out: wrong for "
            f"a choice or trace item, left out of the preferences. {where}")


def _randomisation(study: Study, status: dict) -> list[str]:
    lines = []
    sessions = sum(o["count"] for o in status["orders"])
    if any(group.shuffle for group in study.groups):
        most = max((o["count"] for o in status["orders"]), default=0)
        lines.append(f"Each session draws its own order of the shuffled groups (from a seed it records): "
                     f"{_many(len(status['orders']), 'distinct order')} in {_many(sessions, 'session')}, none "
                     f"drawn more than {_many(most, 'time')}.")
    if status["arms"]:
        lines.append(f"Which preference items show the hierarchical form first (the arm): "
                     f"{_many(len(status['arms']), 'distinct arm')} drawn.")
    if study.shuffle_options:
        lines.append("The options of each item are shown in an order of each session's own.")
    if study.screen_out is not None:
        after = study.screen_out.after_attention_failures
        lines.append(f"A session ends (screened out) at its {_ordinal(after)} failed attention check.")
    return lines or ["Every participant sees the items in the written order."]


def _ordinal(n: int) -> str:
    return {1: "first", 2: "second", 3: "third"}.get(n, f"{n}th")


# --- the flow of participants ------------------------------------------------------------------


def flow(study: Study, recorded, analysis: dict) -> dict:
    """Sessions started, declined, running, screened out and completed (the store's statuses),
    those excluded with their reasons (``analysis.exclusion_reasons``), and those analysed."""
    from hltl.studies.status import status_report

    status = status_report(list(recorded.sessions), study)
    excluded = analysis["excluded"]
    after = [person for person in excluded if "screened out" not in person["reasons"]]
    why = {reason: sum(reason in person["reasons"] for person in after) for reason in ("accuracy", "attention")}
    criteria = (analysis["min_accuracy"], analysis["max_attention_failures"])
    reasons = "; ".join(f"{_REASONS[reason](*criteria)}: {n}" for reason, n in why.items() if n)
    rule = "" if study.screen_out is None else \
        f"at the {_ordinal(study.screen_out.after_attention_failures)} failed attention check"
    stages = [(0, "Started a session", len(recorded.sessions), ""),  # (depth in the flow, ...)
              (1, "Declined consent", status["declined"], "no answers analysed"),
              (1, "Still running", status["running"], "not analysed until it ends"),
              (1, "Screened out", status["screened_out"], rule),
              (1, "Completed", status["completed"], ""),
              (2, "Excluded after completing", len(after), reasons),
              (2, "Analysed", analysis["valid_participants"], "")]
    minutes = [p["minutes"] for p in status["participants"] if p["status"] == "completed"]
    timed_out = sum(p["timed_out"] for p in status["participants"])
    notes = []
    if minutes:
        notes.append(f"Completed sessions took a median of {statistics.median(minutes):.1f} minutes "
                     f"({min(minutes):.1f} to {max(minutes):.1f}).")
    notes.append(f"{_many(timed_out, 'answer')} timed out.")
    if recorded.others:
        notes.append(f"{_many(recorded.others, 'session')} of another study file in the same database "
                     f"{'is' if recorded.others == 1 else 'are'} not counted.")
    return {"stages": [{"depth": depth, "label": label, "count": count, "note": note}
                       for depth, label, count, note in stages],
            "excluded": [{"code": person["participant"],
                          "accuracy": _percent(person["objective_accuracy"]),
                          "attention": str(person["attention_failures"]),
                          "reasons": "; ".join(reason_texts(person, *criteria))} for person in excluded],
            "notes": notes}


_REASONS = {
    "screened out": lambda least, most: "screened out",
    "accuracy": lambda least, most: f"objective accuracy below {100 * least:g} %",
    "attention": lambda least, most: f"more than {_many(most, 'attention check')} failed",
}


def reason_texts(person: dict, min_accuracy: float, max_attention_failures: int | None) -> list[str]:
    """Why ``person`` (an ``analyze`` report's ``excluded`` entry) was excluded, in words."""
    return [_REASONS[reason](min_accuracy, max_attention_failures) for reason in person["reasons"]]


def _percent(value: float | None) -> str:
    shown = shown_number(value)
    return DASH if shown is None else f"{shown} %"


# --- the figures -------------------------------------------------------------------------------


def figure_views(analysis: dict, uris: dict[str, str]) -> list[dict]:
    """The figures with data to show, each with a title, an alternative text that says what
    the picture shows (its numbers, for whoever cannot see it) and its ``data:`` URI."""
    rows = analysis["per_task"]
    preference = [r for r in rows if r["kind"] == "preference"]
    choice = [r for r in rows if r["kind"] == "choice"]
    shown = []
    if preference and "preferences.png" in uris:
        counts = {form: ", ".join(f"{r['task']} {r['counts'][form]}" for r in preference) for form in FORMS}
        shown.append({"uri": uris["preferences.png"], "title": "Preferences per task",
                      "alt": f"Bar chart of how many of the {analysis['valid_participants']} analysed participants "
                             f"preferred each form, per task. Hierarchical: {counts['hierarchical']}. "
                             f"Standard: {counts['standard']}.",
                      "caption": "How many participants preferred each form, per task (grey: standard LTLf; "
                                 "blue: H-LTLf)."})
    if choice and "objective.png" in uris:
        def listed(key: str, unit: str) -> str:
            return "; ".join(f"{FORM_NAMES[form]} " + ", ".join(
                f"{r['task']} {shown_number(r[key]) or 'none'}{unit}" for r in choice if r["form"] == form)
                for form in FORMS)

        shown.append({"uri": uris["objective.png"], "title": "Accuracy and response time per task",
                      "alt": f"Two bar charts per task, by form. Accuracy: {listed('accuracy', ' %')}. Mean "
                             f"response time: {listed('mean_seconds', ' s')}.",
                      "caption": "Accuracy (left) and mean response time (right) of the choice items, per task "
                                 "and form."})
    return shown


# --- the methods paragraph -------------------------------------------------------------------------


def methods(study: Study, tables: tuple[Table, ...], min_accuracy: float, max_attention_failures: int | None,
            software: dict[str, str]) -> dict:
    """The methods paragraph's sentences: who counts, the exclusion rule, every method the
    tables name, and the software with its versions."""
    named = list(dict.fromkeys(row.method for table in tables for row in table.rows))
    rule = ["their session was screened out (ended at a failed attention check)",
            f"their objective accuracy (the share of their choice answers that are right; a timed-out answer "
            f"is wrong) was below {100 * min_accuracy:g} %"]
    if max_attention_failures is not None:
        rule.append(f"they failed more than {_many(max_attention_failures, 'attention check')}")
    intervals = any(row.ci_low is not None for table in tables for row in table.rows)
    return {
        "who": "The analysis counts the sessions that ended (completed or screened out); running and declined "
               "sessions are left out.",
        "rule": "A participant was excluded if " + ", if ".join(rule[:-1]) + ", or if " + rule[-1] + ".",
        "tests": named,
        "intervals": "Intervals are 95 %." if intervals else "",
        "sensitivity": any(table.sensitivity for table in tables),
        "software": ", ".join(f"{name} {version}" for name, version in software.items()),
    }

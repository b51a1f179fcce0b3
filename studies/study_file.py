"""The study file format: reading a file, and the checks it must pass to become a :class:`Study`.

Each ``_section`` function reads one part of the document, reports what is
wrong through ``doc.error(path, message)`` and returns what it could build, so
a file with several mistakes gets all of them in one run.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import replace
from importlib import resources

from hltl.grammar.errors import Diagnostic, HltlError
from hltl.grammar.yamldoc import YamlDoc, load_yaml, render_path
from hltl.studies.model import (
    FORMS, KINDS, NOTATIONS, PAGE_KINDS, TRACE_OPTIONS, Completion, Example, Group, Item, Page, Study,
    StudyError,
)

__all__ = ["load_study", "bundled_study", "bundled_path"]

BUNDLED = "paper.yaml"

_TOP = ("study", "propositions", "pages", "items", "groups", "flow")
_ITEM_KEYS = {
    "preference": ("id", "kind", "task", "prompt", "forms", "time_limit"),
    "choice": ("id", "kind", "task", "prompt", "forms", "options", "correct", "time_limit"),
    "trace": ("id", "kind", "task", "prompt", "formula", "trace", "satisfies", "time_limit"),
    "attention": ("id", "kind", "prompt", "options", "correct", "time_limit"),
}


def bundled_path() -> str:
    """Path of the bundled study (a replication of the paper's user study)."""
    return str(resources.files("hltl.studies").joinpath("data", BUNDLED))


def bundled_study() -> Study:
    text = resources.files("hltl.studies").joinpath("data", BUNDLED).read_text(encoding="utf-8")
    return load_study(text, filename=f"studies/data/{BUNDLED}")


def load_study(text: str, *, filename: str = "<study>") -> Study:
    """Parse and validate a study definition; raise :class:`StudyError` with every problem."""
    report = _Report(load_yaml(text, filename, StudyError), text)
    study = build_study(report, report.doc.data)
    if report.diagnostics:
        raise StudyError(report.diagnostics)
    return study


class _Report:
    """The study document and every problem found in it so far, each named by its path."""

    def __init__(self, doc: YamlDoc, text: str):
        self.doc, self.text, self.filename = doc, text, doc.filename
        self.diagnostics: list[Diagnostic] = []

    def error(self, path, message: str) -> None:
        self.diagnostics.append(self.doc.diagnostic(path, f"{render_path(path)}: {message}"))

    def formula_error(self, path, diagnostic: Diagnostic) -> None:
        """A diagnostic from the language core, moved from the formula text into the file."""
        moved = self.doc.inner_diagnostic(path, diagnostic)
        self.diagnostics.append(replace(moved, message=f"{render_path(path)}: {diagnostic.message}"))


def build_study(doc, data) -> Study | None:
    if not isinstance(data, dict):
        doc.error((), "a study file is a mapping with the keys " + ", ".join(_TOP))
        return None
    _known_keys(doc, data, (), _TOP)
    for key in _TOP:
        if key not in data:
            doc.error((), f"missing '{key}'")
    header = _header(doc, data.get("study"))
    propositions = _propositions(doc, data.get("propositions"))
    pages = _pages(doc, data.get("pages"))
    items, item_paths = _items(doc, data.get("items"), propositions, header.get("time_limit"))
    groups = _groups(doc, data.get("groups"), items, item_paths)
    flow = _flow(doc, data.get("flow"), pages, groups)
    _ids_unique(doc, data)
    return Study(
        id=str(header.get("id", "")), title=str(header.get("title", "")),
        version=str(header.get("version", "")), propositions=tuple(propositions),
        pages=tuple(pages), items=tuple(items), groups=tuple(groups), flow=tuple(flow),
        source=doc.text, filename=doc.filename, notation=header.get("notation", NOTATIONS[0]),
        completion=header.get("completion", Completion()),
    )


# --- small readers --------------------------------------------------------------------------


def _known_keys(doc, mapping: dict, path, allowed) -> None:
    for key in mapping:
        if key not in allowed:
            hint = difflib.get_close_matches(str(key), allowed, n=1)
            doc.error(path + (key,), f"unknown key '{key}'" + (f"; did you mean '{hint[0]}'?" if hint
                      else f" (expected {', '.join(allowed)})"))


def _text(doc, mapping: dict, path, key, *, required=True, default="") -> str:
    value = mapping.get(key)
    if value is None:
        if required:
            doc.error(path, f"missing '{key}'")
        return default
    if not isinstance(value, (str, int, float)) or isinstance(value, bool):
        doc.error(path + (key,), f"'{key}' must be text")
        return default
    return str(value)


def _flag(doc, mapping: dict, path, key) -> bool:
    value = mapping.get(key, False)
    if not isinstance(value, bool):
        doc.error(path + (key,), f"'{key}' must be true or false")
        return False
    return value


def _seconds(doc, mapping: dict, path, default=None) -> float | None:
    value = mapping.get("time_limit", default)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not _finite(value) or value <= 0:
        doc.error(path + ("time_limit",), "'time_limit' must be a positive, finite number of seconds "
                  "(or null)")
        return None
    return float(value)


def _finite(value: int | float) -> bool:
    """Not NaN or infinite, and small enough to be a float (YAML reads ``.nan`` and ``.inf``)."""
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


def _list(doc, value, path, what) -> list:
    if value is None:
        return []
    if not isinstance(value, list):
        doc.error(path, f"'{path[-1]}' must be a list of {what}")
        return []
    return value


def _entries(doc, value, path, what):
    """(index, mapping, path) of each entry of a list of mappings that has an ``id``."""
    for index, entry in enumerate(_list(doc, value, path, what)):
        here = path + (index,)
        if not isinstance(entry, dict):
            doc.error(here, f"each entry of '{path[-1]}' is a mapping ({what})")
            continue
        if not isinstance(entry.get("id"), str) or not entry["id"].strip():
            doc.error(here, "missing 'id' (a name such as 'task5')")
            continue
        yield index, entry, here


# --- sections ----------------------------------------------------------------------------------


def _header(doc, value) -> dict:
    if not isinstance(value, dict):
        if value is not None:
            doc.error(("study",), "'study' must be a mapping with id, title, version")
        return {}
    _known_keys(doc, value, ("study",), ("id", "title", "version", "time_limit", "notation", "completion"))
    for key in ("id", "title"):
        _text(doc, value, ("study",), key)
    notation = value.get("notation", NOTATIONS[0])
    if notation not in NOTATIONS:
        doc.error(("study", "notation"), f"'notation' is one of {', '.join(NOTATIONS)}")
        notation = NOTATIONS[0]
    return {**value, "time_limit": _seconds(doc, value, ("study",)), "notation": notation,
            "completion": _completion(doc, value.get("completion"))}


def _completion(doc, value) -> Completion:
    """``completion: {code: ..., url: ...}``: what the finish page gives a recruited participant."""
    path = ("study", "completion")
    if value is None:
        return Completion()
    if not isinstance(value, dict):
        doc.error(path, "'completion' is a mapping with 'code' and/or 'url'")
        return Completion()
    _known_keys(doc, value, path, ("code", "url"))
    code = _text(doc, value, path, "code", required=False) or None
    url = _text(doc, value, path, "url", required=False) or None
    if url is not None and not url.startswith(("https://", "http://")):
        doc.error(path + ("url",), "'url' must be a web address (https://...)")
        url = None
    if code is None and url is None:
        doc.error(path, "'completion' needs a 'code', a 'url' or both")
    return Completion(code, url)


def _propositions(doc, value) -> list[str]:
    names = []
    for index, name in enumerate(_list(doc, value, ("propositions",), "names")):
        if not isinstance(name, str) or not name.isidentifier():
            doc.error(("propositions", index), f"'{name}' is not a proposition name")
        else:
            names.append(name)
    return names


def _pages(doc, value) -> list[Page]:
    pages = []
    for _, entry, path in _entries(doc, value, ("pages",), "a page"):
        _known_keys(doc, entry, path, ("id", "kind", "title", "text", "examples", "operators"))
        kind = entry.get("kind")
        if kind not in PAGE_KINDS:
            doc.error(path + ("kind",), f"page kind must be one of {', '.join(PAGE_KINDS)}")
        examples = []
        for j, example in enumerate(_list(doc, entry.get("examples"), path + ("examples",), "examples")):
            here = path + ("examples", j)
            if not isinstance(example, dict):
                doc.error(here, "an example is a mapping with 'formula' and 'explanation'")
                continue
            _known_keys(doc, example, here, ("formula", "explanation"))
            formula = _text(doc, example, here, "formula")
            _check_standard(doc, here + ("formula",), formula, None)
            examples.append(Example(formula, _text(doc, example, here, "explanation")))
        pages.append(Page(entry["id"], str(kind), _text(doc, entry, path, "title"),
                          _text(doc, entry, path, "text"), tuple(examples),
                          _flag(doc, entry, path, "operators")))
    return pages


def _items(doc, value, propositions, default_limit) -> tuple[list[Item], dict[str, tuple]]:
    """The items, and where each was written (a choice entry makes one item per form)."""
    items, written_at = [], {}
    for _, entry, path in _entries(doc, value, ("items",), "an item"):
        kind = entry.get("kind")
        if kind not in KINDS:
            doc.error(path + ("kind",), f"item kind must be one of {', '.join(KINDS)}")
            continue
        _known_keys(doc, entry, path, _ITEM_KEYS[kind])
        reader = {"preference": _preference, "choice": _choice, "trace": _trace,
                  "attention": _attention}[kind]
        common = {"id": entry["id"], "kind": kind,
                  "task": None if kind == "attention" else str(entry.get("task", entry["id"])),
                  "prompt": _text(doc, entry, path, "prompt", required=kind != "choice"),
                  "time_limit": _seconds(doc, entry, path, default_limit)}
        made = reader(doc, entry, path, propositions, common)
        items.extend(made)
        written_at.update((item.id, path) for item in made)
    return items, written_at


def _forms(doc, entry, path, propositions, need_both: bool) -> list[tuple[str, str]]:
    forms = entry.get("forms")
    if not isinstance(forms, dict) or not forms:
        doc.error(path, "missing 'forms' (a mapping with 'standard' and/or 'hierarchical')")
        return []
    _known_keys(doc, forms, path + ("forms",), FORMS)
    if need_both:
        for form in FORMS:
            if form not in forms:
                doc.error(path + ("forms",), f"missing the '{form}' form")
    out = []
    for form in FORMS:
        if form in forms:
            text = _text(doc, forms, path + ("forms",), form)
            check = _check_standard if form == "standard" else _check_hierarchical
            check(doc, path + ("forms", form), text, propositions)
            out.append((form, text))
    return out


def _preference(doc, entry, path, propositions, common):
    forms = _forms(doc, entry, path, propositions, need_both=True)
    return [Item(**common, options=FORMS, forms=tuple(forms))]


def _choice(doc, entry, path, propositions, common):
    options, correct = _options(doc, entry, path)
    forms = _forms(doc, entry, path, propositions, need_both=False)
    prompt = common.pop("prompt") or "Which instruction does this formula describe?"
    return [Item(**{**common, "id": f"{common['id']}.{form}"}, prompt=prompt, options=options,
                 correct=correct, form=form, formula=text) for form, text in forms]


def _attention(doc, entry, path, propositions, common):
    options, correct = _options(doc, entry, path)
    return [Item(**common, options=options, correct=correct)]


def _options(doc, entry, path) -> tuple[tuple[str, ...], int | None]:
    options = [str(o) for o in _list(doc, entry.get("options"), path + ("options",), "texts")]
    if len(options) < 2:
        doc.error(path + ("options",) if "options" in entry else path,
                  "needs 'options': a list of at least two answers")
    if len(set(options)) != len(options):
        doc.error(path + ("options",), "two options have the same text")
    correct = entry.get("correct")
    if isinstance(correct, bool) or not isinstance(correct, int) or not 0 <= correct < max(len(options), 1):
        doc.error(path + ("correct",) if "correct" in entry else path,
                  f"'correct' must be the index (from 0) of the right option, 0..{max(len(options) - 1, 0)}")
        correct = None
    return tuple(options), correct


def _trace(doc, entry, path, propositions, common):
    text = _text(doc, entry, path, "formula")
    formula = _check_standard(doc, path + ("formula",), text, propositions)
    steps = []
    for index, step in enumerate(_list(doc, entry.get("trace"), path + ("trace",), "steps")):
        step = [] if step is None else step
        if not isinstance(step, list) or not all(isinstance(p, str) for p in step):
            doc.error(path + ("trace", index), "a step is a list of propositions, e.g. [s_cc] or []")
            continue
        for p in step:
            if p not in propositions:
                doc.error(path + ("trace", index), f"unknown proposition '{p}'")
        steps.append(frozenset(step))
    if not steps:
        doc.error(path, "needs 'trace': a list of steps, each a list of propositions")
    truth = None
    if formula is not None and steps:
        from hltl.grammar.semantics import holds

        truth = holds(formula, steps)
        stated = entry.get("satisfies")
        if stated is not None and stated is not truth:
            doc.error(path + ("satisfies",), f"says {str(stated).lower()}, but the trace "
                      f"{'satisfies' if truth else 'does not satisfy'} the formula")
    return [Item(**common, options=TRACE_OPTIONS, correct=None if truth is None else int(not truth),
                 form="standard", formula=text, trace=tuple(steps))]


def _check_standard(doc, path, text, propositions):
    """The parsed formula, or None after reporting why it does not parse."""
    from hltl.grammar.formula import atoms
    from hltl.grammar.parser import parse_formula

    if not text:
        return None
    try:
        formula = parse_formula(text, filename=doc.filename)
    except HltlError as error:
        for diagnostic in error.diagnostics:
            doc.formula_error(path, diagnostic)
        return None
    if propositions is not None:
        unknown = sorted(atoms(formula) - set(propositions))
        if unknown:
            doc.error(path, f"unknown proposition{'s' * (len(unknown) > 1)} {', '.join(unknown)} "
                      "(not in 'propositions')")
    return formula


def _check_hierarchical(doc, path, text, propositions):
    from hltl.grammar import load_spec

    if not text:
        return None
    try:
        return load_spec(text, filename=doc.filename, vocabulary=propositions)
    except HltlError as error:
        for diagnostic in error.diagnostics:
            doc.formula_error(path, diagnostic)
        return None


def _groups(doc, value, items, item_paths) -> list[Group]:
    by_id = {item.id: item for item in items}
    choice_bases = {}
    for item in items:
        if item.kind == "choice":
            choice_bases.setdefault(item.id.rsplit(".", 1)[0], []).append(item.id)
    used: dict[str, str] = {}
    groups = []
    for _, entry, path in _entries(doc, value, ("groups",), "a group"):
        _known_keys(doc, entry, path, ("id", "items", "shuffle", "no_adjacent_same_task",
                                       "counterbalance_forms"))
        members = []
        for j, ref in enumerate(_list(doc, entry.get("items"), path + ("items",), "item ids")):
            ids = choice_bases.get(ref) or ([ref] if ref in by_id else None)
            if ids is None:
                hint = difflib.get_close_matches(str(ref), list(by_id) + list(choice_bases), n=1)
                doc.error(path + ("items", j), f"no item '{ref}'" + (f"; did you mean '{hint[0]}'?" if hint else ""))
                continue
            for item_id in ids:
                if item_id in used:
                    doc.error(path + ("items", j), f"item '{item_id}' is already in group '{used[item_id]}'")
                used[item_id] = entry["id"]
                members.append(item_id)
        group = Group(entry["id"], tuple(members), _flag(doc, entry, path, "shuffle"),
                      _flag(doc, entry, path, "no_adjacent_same_task"),
                      _flag(doc, entry, path, "counterbalance_forms"))
        _check_spacing(doc, path, group, by_id)
        groups.append(group)
    for item in items:
        if item.id not in used:
            doc.error(item_paths.get(item.id, ("items",)), f"item '{item.id}' is in no group, so nobody "
                      "would see it")
    return groups


def _check_spacing(doc, path, group: Group, by_id) -> None:
    """'No two adjacent from the same task' must be possible for the group's items."""
    if not group.no_adjacent_same_task:
        return
    if not group.shuffle:
        doc.error(path + ("no_adjacent_same_task",), "needs 'shuffle: true' (the order is random)")
    tasks = [by_id[i].task for i in group.items if by_id[i].task is not None]
    most = max((tasks.count(t) for t in set(tasks)), default=0)
    if most > (len(group.items) + 1) // 2:
        doc.error(path + ("no_adjacent_same_task",), f"cannot be met: {most} of the "
                  f"{len(group.items)} items share one task")


def _flow(doc, value, pages, groups) -> list[str]:
    known = {p.id for p in pages} | {g.id for g in groups}
    flow = []
    for index, ref in enumerate(_list(doc, value, ("flow",), "page and group ids")):
        if ref not in known:
            doc.error(("flow", index), f"no page or group '{ref}'")
        elif ref in flow:
            doc.error(("flow", index), f"'{ref}' appears twice")
        else:
            flow.append(ref)
    for group in groups:
        if group.id not in flow:
            doc.error(("flow",), f"group '{group.id}' is not in the flow")
    return flow


def _ids_unique(doc, data) -> None:
    """Each id names one page, item or group: a repeat is reported at the repeated entry."""
    seen: dict[str, tuple] = {}
    for thing_id, path in _written_ids(data):
        if thing_id in seen:
            line, _ = doc.doc.position(seen[thing_id])
            doc.error(path, f"id '{thing_id}' is used twice (also {render_path(seen[thing_id][:2])}, "
                      f"line {line})")
        else:
            seen[thing_id] = path


def _written_ids(data):
    """(id, path of the entry's 'id') of every page, item and group as written; a choice item
    stands for one id per form."""
    for section in ("pages", "items", "groups"):
        entries = data.get(section)
        for index, entry in enumerate(entries if isinstance(entries, list) else ()):
            if not isinstance(entry, dict) or not isinstance(entry.get("id"), str):
                continue
            path = (section, index, "id")
            forms = entry.get("forms") if section == "items" and entry.get("kind") == "choice" else None
            if isinstance(forms, dict):
                for form in (f for f in FORMS if f in forms):
                    yield f"{entry['id']}.{form}", path
            else:
                yield entry["id"], path

"""The plan screen's form as data: field readers, and the request a run is made from.

UI-free, so the rules of the form (what each field accepts, what an empty field
means, how a request becomes a problem) are tested without a terminal, and the
worker thread reads a frozen request, never a widget.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hltl.tui.live import DEFAULT_WORLD
from hltl.planner.settings import Settings, heuristics_text, settings_for

__all__ = ["EDITOR_SPEC", "FIELDS", "PLACEHOLDERS", "task_defaults", "form_texts", "read_form",
           "PlanRequest"]

EDITOR_SPEC = "<editor>"  # the source value meaning "the spec the editor handed over"


# --- the form: text in, checked values (or a message per field) out ------------------

def _robots(text: str) -> int:
    value = _integer(text, "robots")
    if value < 1:
        raise ValueError(f"robots must be at least 1, not {value}")
    return value


def _integer(text: str, name: str) -> int:
    try:
        return int(text.strip())
    except ValueError:
        raise ValueError(f"{name} must be a whole number, not {text.strip()!r}") from None


def _heuristics(text: str) -> frozenset[str]:
    from hltl.planner import parse_heuristics

    return parse_heuristics(text)


def _timeout(text: str) -> float:
    try:
        value = float(text.strip())
    except ValueError:
        raise ValueError(f"timeout must be a number of seconds, not {text.strip()!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"timeout must be a positive number of seconds, not {text.strip()}")
    return value


def _starts(text: str):
    """Start cells (an empty field samples them with the seed)."""
    from hltl.planner.problem import parse_cells

    try:
        cells = parse_cells(text)
    except ValueError as error:
        raise ValueError(f"start cells: {error}") from None
    return cells or None


def _number(name: str, low: float, high: float | None = None):
    """A reader for a number field between ``low`` and ``high``."""
    def read(text: str) -> float:
        try:
            value = float(text.strip())
        except ValueError:
            raise ValueError(f"{name} must be a number, not {text.strip()!r}") from None
        if not math.isfinite(value) or value < low or (high is not None and value > high):
            bounds = f"between {low:g} and {high:g}" if high is not None else f"at least {low:g}"
            raise ValueError(f"{name} must be {bounds}, not {text.strip()}")
        return value
    return read


# id, label, reader: the text fields, in the order the form shows them.  Each is filled with
# the task's own setting (planner.settings); an emptied field means that setting again.
FIELDS = (
    ("robots", "Robots", _robots),
    ("seed", "Seed", lambda text: _integer(text, "seed")),
    ("starts", "Start cells (x,y x,y …)", _starts),
    ("heuristics", "Heuristics (all, none, bound, list)", _heuristics),
    ("weight", "Automaton guide weight w", _number("weight", 0.0)),
    ("omega", "ω of min-max", _number("omega", 0.0, 1.0)),
    ("timeout", "Timeout (s)", _timeout),
)

PLACEHOLDERS = {"starts": "empty: by the seed"}


def task_defaults(source: str, world: str = DEFAULT_WORLD) -> tuple[Settings, str]:
    """What a task plans with unless the form says otherwise, and its description: a scenario's
    settings and words, or the shared defaults for the editor's spec (``hltl plan``'s too)."""
    from hltl.planner import bundled_scenarios, load_scenario

    if source == EDITOR_SPEC:
        return settings_for(None), f"The editor's spec on the {world} world."
    scenario = load_scenario(bundled_scenarios()[source])
    return settings_for(scenario), scenario.description


def form_texts(settings: Settings) -> dict[str, str]:
    """What each field shows for ``settings``."""
    starts = " ".join(f"{x},{y}" for x, y in settings.starts) if settings.starts else ""
    return {"robots": str(settings.robots), "seed": "" if settings.seed is None else str(settings.seed),
            "starts": starts, "heuristics": heuristics_text(settings.heuristics),
            "weight": f"{settings.weight:g}", "omega": f"{settings.omega:g}", "timeout": f"{settings.timeout:g}"}


def read_form(texts: dict[str, str]) -> tuple[dict, dict[str, str]]:
    """The form's values by field id (None: empty, the task's own), and a message for each
    field that is wrong."""
    values, errors = {}, {}
    for name, _, reader in FIELDS:
        text = texts.get(name, "")
        try:
            values[name] = reader(text) if text.strip() else None
        except ValueError as error:
            errors[name] = str(error)
    return values, errors


@dataclass(frozen=True)
class PlanRequest:
    """One run's inputs, fixed when the user asks, so the worker reads no widgets."""

    source: str                 # a bundled scenario's name, or EDITOR_SPEC
    settings: Settings = Settings()
    spec_text: str | None = None
    spec_file: str = "<editor>"
    world: str | None = None  # the editor's world for a spec without an @world line

    @property
    def timeout(self) -> float:
        return self.settings.timeout

    @property
    def objective(self) -> str:
        return self.settings.objective

    @property
    def stem(self) -> str:
        """A short name for files made from this run (``scenario1``, ``myspec``)."""
        from pathlib import Path

        return Path(self.spec_file).stem if self.source == EDITOR_SPEC else self.source

    def describe(self) -> str:
        task = f"{self.spec_file} on {self._world_name()}" if self.source == EDITOR_SPEC else self.source
        return f"{task} · {self.settings.describe_team()} · {self.settings.objective}"

    def build(self):
        """The checked problem and the options; input errors raise HltlError."""
        from hltl.planner import make_problem

        world, spec = self._task()
        return make_problem(world, spec, self.settings.team(world)), self.settings.options()

    def _world_name(self) -> str:
        from hltl.grammar.check import world_directive

        directive = world_directive(self.spec_text or "")
        return directive.value if directive else (self.world or "no world")

    def _task(self):
        """The world and the spec to plan: a scenario's, or the editor's spec on the world the
        editor checks it against (one decision for both screens)."""
        from hltl.grammar.errors import Diagnostic, SpecError
        from hltl.planner import PlanningError, bundled_scenarios, load_scenario
        from hltl.planner.world_check import check_spec_text

        if self.source != EDITOR_SPEC:
            scenario = load_scenario(bundled_scenarios()[self.source])
            return scenario.world, scenario.spec
        checked = check_spec_text(self.spec_text or "", self.spec_file, fallback=self.world)  # as the editor
        if not checked.ok:
            raise SpecError(checked.analysis.diagnostics)
        if checked.choice.world is None:
            raise PlanningError(Diagnostic("this spec names no world to plan on: add an '@world' line "
                                           "(@world office) or choose a world in the editor", self.spec_file))
        return checked.choice.world, checked.analysis.spec

"""The plan screen's form as data: field readers, and the request a run is made from.

UI-free, so the rules of the form (what each field accepts, what an empty field
means, how a request becomes a problem) are tested without a terminal, and the
worker thread reads a frozen request, never a widget.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from planner.planning import PlanOptions

__all__ = ["EDITOR_SPEC", "FIELDS", "PLACEHOLDERS", "read_form", "PlanRequest"]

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
    from planner import parse_heuristics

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
    """Start cells, or None to sample them with the seed."""
    from planner.problem import parse_cells

    if not text.strip():
        return None
    try:
        cells = parse_cells(text)
    except ValueError as error:
        raise ValueError(f"start cells: {error}") from None
    return cells or None


def _optional_number(name: str, low: float, high: float | None = None):
    """A reader for a number field that may stay empty (then the scenario's value is used)."""
    def read(text: str) -> float | None:
        if not text.strip():
            return None
        try:
            value = float(text.strip())
        except ValueError:
            raise ValueError(f"{name} must be a number, not {text.strip()!r}") from None
        if not math.isfinite(value) or value < low or (high is not None and value > high):
            bounds = f"between {low:g} and {high:g}" if high is not None else f"at least {low:g}"
            raise ValueError(f"{name} must be {bounds}, not {text.strip()}")
        return value
    return read


# id, label, default, reader: the text fields, in the order the form shows them
FIELDS = (
    ("robots", "Robots", "6", _robots),
    ("seed", "Seed", "1", lambda text: _integer(text, "seed")),
    ("starts", "Start cells (x,y x,y …)", "", _starts),
    ("heuristics", "Heuristics (all, none, bound, list)", "all", _heuristics),
    ("weight", "Automaton guide weight w", "", _optional_number("weight", 0.0)),
    ("omega", "ω of min-max", "", _optional_number("omega", 0.0, 1.0)),
    ("timeout", "Timeout (s)", "120", _timeout),
)


# what an empty optional field means, shown inside it
PLACEHOLDERS = {"starts": "empty: sampled by the seed",
                "weight": f"empty: the scenario's or {PlanOptions.weight:g}",
                "omega": f"empty: the scenario's or {PlanOptions.omega:g}"}


def read_form(texts: dict[str, str]) -> tuple[dict, dict[str, str]]:
    """The form's values by field id, and a message for each field that is wrong (a field not
    given reads as its default)."""
    values, errors = {}, {}
    for name, _, default, reader in FIELDS:
        try:
            values[name] = reader(texts.get(name, default))
        except ValueError as error:
            errors[name] = str(error)
    return values, errors


@dataclass(frozen=True)
class PlanRequest:
    """One run's inputs, fixed when the user asks, so the worker reads no widgets."""

    source: str                 # a bundled scenario's name, or EDITOR_SPEC
    robots: int
    seed: int
    heuristics: frozenset[str]
    objective: str
    timeout: float
    starts: tuple | None = None  # given cells (then they set the team's size), or sampled by seed
    weight: float | None = None  # None: the scenario's, else the planner's default
    omega: float | None = None
    spec_text: str | None = None
    spec_file: str = "<editor>"
    world: str | None = None  # the editor's world for a spec without an @world line

    def describe(self) -> str:
        task = f"{self.spec_file} on {self._world_name()}" if self.source == EDITOR_SPEC else self.source
        team = (f"{len(self.starts)} robots at given cells" if self.starts
                else f"{self.robots} robots (seed {self.seed})")
        return f"{task} · {team} · {self.objective}"

    def build(self):
        """The checked problem and the options; input errors raise HltlError."""
        from planner import PlanOptions, make_problem

        world, spec, robots, defaults = self._task()
        weight = self.weight if self.weight is not None else defaults.get("weight", PlanOptions.weight)
        omega = self.omega if self.omega is not None else defaults.get("omega", PlanOptions.omega)
        options = PlanOptions(heuristics=self.heuristics, objective=self.objective, timeout=self.timeout,
                              weight=float(weight), omega=float(omega))
        return make_problem(world, spec, robots), options

    def _world_name(self) -> str:
        from grammar.check import world_directive

        directive = world_directive(self.spec_text or "")
        return directive.value if directive else (self.world or "no world")

    def _task(self):
        """World, spec, team and the scenario's option defaults (weight, omega)."""
        from grammar.errors import Diagnostic, SpecError
        from planner import PlanningError, bundled_scenarios, load_scenario, robots_at
        from planner.vocabulary import check_spec_text

        if self.source != EDITOR_SPEC:
            scenario = load_scenario(bundled_scenarios()[self.source])
            team = scenario.team(count=self.robots, seed=self.seed, starts=self.starts)
            return scenario.world, scenario.spec, team, scenario.planner
        checked = check_spec_text(self.spec_text or "", self.spec_file, fallback=self.world)  # as the editor
        if not checked.ok:
            raise SpecError(checked.analysis.diagnostics)
        world, spec = checked.choice.world, checked.analysis.spec
        if world is None:
            raise PlanningError(Diagnostic("this spec names no world to plan on: add an '@world' line "
                                           "(@world office) or choose a world in the editor", self.spec_file))
        starts = self.starts or world.sample_starts(self.robots, self.seed)
        return world, spec, robots_at(world, starts), {}

"""Scenario files: a world, a spec and a team, bundled for ``hltl plan`` and benchmarks.

    name: scenario1
    world: ../worlds/office.yaml     # paths are relative to the scenario file
    spec: ../specs/scenario1.hltl
    robots:
      count: 6                       # sampled on unlabelled cells with `seed` ...
      seed: 0
      group: service                 # optional; the world's first group otherwise
      # starts: [[3, 2], [20, 6]]    # ... or given explicitly
    planner:                         # optional defaults, overridden on the command line
      heuristics: all
      objective: sum
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

from hltl.grammar.check import load_spec_file
from hltl.grammar.textfile import read_text
from hltl.grammar.yamldoc import YamlDoc, load_yaml
from hltl.planner.errors import ScenarioError
from hltl.planner.problem import Robot, robots_at
from hltl.planner.world import Cell, World
from hltl.planner.world_format import load_world

__all__ = ["Scenario", "load_scenario", "bundled_scenarios"]

_KEYS = {"name", "description", "world", "spec", "robots", "planner"}
_ROBOT_KEYS = {"count", "seed", "group", "starts"}


@dataclass(frozen=True, eq=False)
class Scenario:
    name: str
    world: World
    spec: object
    count: int
    seed: int | None = 0
    starts: tuple[Cell, ...] | None = None
    group: str | None = None
    planner: dict = field(default_factory=dict)
    description: str = ""

    def team(self, *, count: int | None = None, seed: int | None = None,
             starts: tuple[Cell, ...] | None = None) -> tuple[Robot, ...]:
        """The robots, with the file's choices unless overridden."""
        if starts is None and count is None and seed is None and self.starts is not None:
            starts = self.starts
        if starts is None:
            starts = self.world.sample_starts(count or self.count, self.seed if seed is None else seed)
        return robots_at(self.world, starts, self.group)


def bundled_scenarios() -> dict[str, Path]:
    """Name -> path of every scenario shipped in ``samples/scenarios``."""
    folder = resources.files("hltl.samples").joinpath("scenarios")
    return {Path(p.name).stem: Path(str(p)) for p in sorted(folder.iterdir(), key=lambda p: p.name)
            if p.name.endswith(".yaml")}


def load_scenario(path: str | Path) -> Scenario:
    """Read a scenario file and what it names; errors point at the offending line."""
    path = Path(path)
    doc = load_yaml(read_text(path, ScenarioError), str(path), ScenarioError)
    data = doc.data
    if not isinstance(data, dict):
        raise doc.error(ScenarioError, (), "a scenario file must be a mapping (world, spec, robots)")
    for key in data:
        if key not in _KEYS:
            raise doc.error(ScenarioError, (key,), f"unknown key '{key}' (expected: {', '.join(sorted(_KEYS))})")
    world = load_world(_named_file(doc, path, "world"))
    spec = load_spec_file(_named_file(doc, path, "spec"))
    count, seed, starts, group = _robots(doc, data.get("robots") or {})
    planner = _planner(doc, data.get("planner") or {})
    scenario = Scenario(str(data.get("name", path.stem)), world, spec, count, seed, starts, group,
                        dict(planner), str(data.get("description", "")))
    if starts is not None:
        scenario.team()  # check the cells now, while the file is at hand
    return scenario


def _named_file(doc: YamlDoc, path: Path, key: str) -> Path:
    value = doc.data.get(key)
    if not isinstance(value, str) or not value:
        raise doc.error(ScenarioError, (key,), f"'{key}' must name a file (relative to the scenario)")
    target = (path.parent / value).resolve()
    if not target.is_file():
        raise doc.error(ScenarioError, (key,), f"no such file: {value} (looked in {path.parent})")
    return target


def _planner(doc: YamlDoc, planner) -> dict:
    """The ``planner:`` defaults, each checked at its line (a bad one would fail every run later)."""
    from hltl.planner.settings import PLANNER_KEYS

    if not isinstance(planner, dict):
        raise doc.error(ScenarioError, ("planner",), "'planner' must be a mapping of option defaults")
    for key, value in planner.items():
        if key not in PLANNER_KEYS:
            raise doc.error(ScenarioError, ("planner", key), f"unknown key '{key}' "
                            f"(expected: {', '.join(PLANNER_KEYS)})")
        problem = _planner_value(key, value)
        if problem:
            raise doc.error(ScenarioError, ("planner", key), f"'{key}' {problem}, not {value!r}")
    return dict(planner)


def _planner_value(key: str, value) -> str | None:
    """Why ``value`` cannot be the default of ``key``, or None."""
    from hltl.planner.planning import parse_heuristics

    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if key == "heuristics":
        try:
            parse_heuristics(str(value))
        except ValueError as error:
            return f"must be all, none or a list of heuristics ({error})"
    elif key == "objective" and value not in ("sum", "minmax"):
        return "must be sum or minmax"
    elif key == "weight" and not (number and value >= 0):
        return "must be a number of at least 0"
    elif key == "omega" and not (number and 0 <= value <= 1):
        return "must be a number between 0 and 1"
    elif key == "timeout" and not (number and value > 0):
        return "must be a positive number of seconds"
    return None


def _robots(doc: YamlDoc, robots):
    if not isinstance(robots, dict):
        raise doc.error(ScenarioError, ("robots",), "'robots' must be a mapping (count, seed, starts, group)")
    for key in robots:
        if key not in _ROBOT_KEYS:
            raise doc.error(ScenarioError, ("robots", key), f"unknown key '{key}' "
                            f"(expected: {', '.join(sorted(_ROBOT_KEYS))})")
    starts = robots.get("starts")
    if starts is not None:
        ok = isinstance(starts, list) and starts and all(
            isinstance(c, list) and len(c) == 2 and all(isinstance(v, int) for v in c) for c in starts)
        if not ok:
            raise doc.error(ScenarioError, ("robots", "starts"), "'starts' must be a list of [x, y] cells")
        starts = tuple((c[0], c[1]) for c in starts)
    count = robots.get("count", len(starts) if starts else 1)
    if not isinstance(count, int) or count < 1:
        raise doc.error(ScenarioError, ("robots", "count"), "'count' must be a positive integer")
    seed = robots.get("seed", 0)
    if seed is not None and not isinstance(seed, int):
        raise doc.error(ScenarioError, ("robots", "seed"), "'seed' must be an integer")
    group = robots.get("group")
    return count, seed, starts, group

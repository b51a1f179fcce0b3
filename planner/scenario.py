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
from hltl.grammar.yamlcheck import Problems, is_a, wrong_type
from hltl.grammar.yamldoc import load_yaml
from hltl.planner.errors import ScenarioError
from hltl.planner.problem import Robot, robots_at
from hltl.planner.world import Cell, World
from hltl.planner.world_format import load_world

__all__ = ["Scenario", "load_scenario", "bundled_scenarios"]

_KEYS = ("name", "description", "world", "spec", "robots", "planner")
_ROBOT_KEYS = ("count", "seed", "group", "starts")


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
    """Read a scenario file and what it names; errors point at the offending line (every problem
    of the scenario file at once; the world and spec files it names report their own)."""
    path = Path(path)
    doc = load_yaml(read_text(path, ScenarioError), str(path), ScenarioError)
    problems = Problems(doc, ScenarioError)
    data = doc.data
    if not problems.expect((), data, dict, "a mapping (world, spec, robots)"):
        problems.raise_any()
    problems.keys(data, (), _KEYS, required=("world", "spec"))
    files = {key: _named_file(problems, path, data, key) for key in ("world", "spec") if key in data}
    count, seed, starts, group = _robots(problems, data.get("robots") or {})
    planner = _planner(problems, data.get("planner") or {})
    problems.raise_any()
    world = load_world(files["world"])
    spec = load_spec_file(files["spec"])
    scenario = Scenario(str(data.get("name", path.stem)), world, spec, count, seed, starts, group,
                        dict(planner), str(data.get("description", "")))
    if starts is not None:
        scenario.team()  # check the cells now, while the file is at hand
    return scenario


def _named_file(problems: Problems, path: Path, data: dict, key: str) -> Path | None:
    value = data[key]
    if not isinstance(value, str) or not value:
        problems.add((key,), wrong_type("a file name (relative to the scenario)", value))
        return None
    target = (path.parent / value).resolve()
    if not target.is_file():
        problems.add((key,), f"no such file: {value} (looked in {path.parent})")
        return None
    return target


def _planner(problems: Problems, planner) -> dict:
    """The ``planner:`` defaults, each checked at its line (a bad one would fail every run later)."""
    from hltl.planner.settings import PLANNER_KEYS

    if problems.mapping(("planner",), planner, PLANNER_KEYS, what="a mapping of option defaults") is None:
        return {}
    for key, value in planner.items():
        problem = _planner_value(key, value) if key in PLANNER_KEYS else None
        if problem:
            problems.add(("planner", key), wrong_type(problem, value))
    return dict(planner)


def _planner_value(key: str, value) -> str | None:
    """What ``value`` must be to be the default of ``key``, when it is not."""
    from hltl.planner.planning import parse_heuristics

    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if key == "heuristics":
        try:
            parse_heuristics(str(value))
        except ValueError as error:
            return f"all, none or a list of heuristics ({error})"
    elif key == "objective" and value not in ("sum", "minmax"):
        return "sum or minmax"
    elif key == "weight" and not (number and value >= 0):
        return "a number of at least 0"
    elif key == "omega" and not (number and 0 <= value <= 1):
        return "a number between 0 and 1"
    elif key == "timeout" and not (number and value > 0):
        return "a positive number of seconds"
    return None


def _robots(problems: Problems, robots):
    path = ("robots",)
    if problems.mapping(path, robots, _ROBOT_KEYS, what="a mapping (count, seed, starts, group)") is None:
        return 1, 0, None, None
    starts = robots.get("starts")
    if starts is not None:
        ok = isinstance(starts, list) and starts and all(
            isinstance(c, list) and len(c) == 2 and all(is_a(v, int) for v in c) for c in starts)
        if ok:
            starts = tuple((c[0], c[1]) for c in starts)
        else:
            problems.add(path + ("starts",), wrong_type("a list of [x, y] cells", starts))
            starts = None
    count = robots.get("count", len(starts) if starts else 1)
    if not (is_a(count, int) and count >= 1):
        problems.add(path + ("count",), wrong_type("a positive integer", count))
    seed = robots.get("seed", 0)
    if seed is not None and not is_a(seed, int):
        problems.add(path + ("seed",), wrong_type("an integer", seed))
    group = robots.get("group")
    if group is not None and not is_a(group, str):
        problems.add(path + ("group",), wrong_type("a group name", group))
    return count, seed, starts, group

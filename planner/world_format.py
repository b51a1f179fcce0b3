"""The world YAML format: reading a file (or a bundled world) into a checked ``World``.

Every rule of the format is checked here, and each violation is reported at
the line and column of the value that breaks it.  Keys::

    name, description           text
    grid                        list of equal-length rows, top row first
    regions                     name: list of [x, y] cells
    actions.initial_mode        the mode every robot starts in
    actions.default             the idle action (label of start states)
    actions.default_mode        where `default` leads (default: initial_mode)
    actions.no_default_from     modes without a `default` edge
    actions.transitions         list of [mode, action, next mode]
    actions.only_in             action: regions where a step with it may start
    groups                      name: `all` or a list of actions
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources
from pathlib import Path

from hltl.grammar.check import did_you_mean
from hltl.grammar.errors import Diagnostic
from hltl.grammar.textfile import read_text
from hltl.grammar.yamldoc import YamlDoc, load_yaml
from hltl.planner.errors import WorldError
from hltl.planner.world import OBSTACLE, FREE, ActionModel, RobotGroup, World

__all__ = ["load_world", "find_world", "bundled_world", "bundled_world_names", "parse_world", "read_world"]

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_KEYS = {"name", "description", "grid", "regions", "actions", "groups"}
_ACTION_KEYS = {"initial_mode", "default", "default_mode", "no_default_from", "transitions", "only_in"}


def load_world(path: str | Path) -> World:
    """Read and check a world file; problems raise ``WorldError`` at their line."""
    return parse_world(read_text(path, WorldError), filename=str(path))


def find_world(name: str | Path) -> World:
    """A world file, or a bundled world by its bare name (``office``)."""
    if not Path(name).exists() and not Path(name).suffix:
        return bundled_world(str(name))
    return load_world(name)


def bundled_world_names() -> tuple[str, ...]:
    """The worlds shipped in ``samples/worlds`` (``office``)."""
    folder = resources.files("hltl.samples").joinpath("worlds")
    return tuple(sorted(Path(p.name).stem for p in folder.iterdir() if p.name.endswith(".yaml")))


@lru_cache(maxsize=16)
def bundled_world(name: str) -> World:
    """A world shipped in ``samples/worlds`` (e.g. ``"office"``); read once (the files ship with
    the package and worlds are immutable: the editor asks for its world on every check)."""
    resource = resources.files("hltl.samples").joinpath("worlds", f"{name}.yaml")
    if not resource.is_file():
        known = bundled_world_names()
        raise WorldError(Diagnostic(f"no bundled world '{name}'{did_you_mean(name, known)} "
                                    f"(bundled: {', '.join(known)}; or a world file)", name))
    return parse_world(resource.read_text(encoding="utf-8"), filename=f"samples/worlds/{name}.yaml")


def parse_world(text: str, *, filename: str = "<world>") -> World:
    """Build a ``World`` from YAML text (see ``docs/planner.md`` for the format)."""
    return read_world(load_yaml(text, filename, WorldError))


def read_world(doc: YamlDoc) -> World:
    data = doc.data
    _expect(doc, (), data, dict, "a world file must be a mapping (name, grid, regions, actions)")
    _no_unknown(doc, (), data, _KEYS)
    rows = _rows(doc, data)
    world = World(
        name=str(data.get("name", "world")),
        rows=rows,
        regions=(),
        actions=_action_model(doc, data),
        groups=(),
        description=str(data.get("description", "")),
        source=doc.filename,
    )
    regions = _regions(doc, data, world)
    world = World(world.name, rows, regions, world.actions, (), world.description, doc.filename)
    _check_marked_cells(doc, world)
    groups = _groups(doc, data, world.actions)
    return World(world.name, rows, regions, world.actions, groups, world.description, doc.filename)


def _fail(doc: YamlDoc, path, message: str) -> WorldError:
    return doc.error(WorldError, path, message)


def _expect(doc, path, value, kind, message):
    if not isinstance(value, kind) or isinstance(value, bool) and kind is not bool:
        raise _fail(doc, path, message)


def _no_unknown(doc, path, mapping: dict, allowed: set[str]) -> None:
    for key in mapping:
        if key not in allowed:
            raise _fail(doc, path + (key,), f"unknown key '{key}' (expected one of: {', '.join(sorted(allowed))})")


def _name(doc, path, value, what: str) -> str:
    if not isinstance(value, str) or not _NAME.match(value):
        raise _fail(doc, path, f"{what} must be a name (letters, digits, _), got {value!r}")
    return value


def _rows(doc, data) -> tuple[str, ...]:
    if "grid" not in data:
        raise _fail(doc, (), "missing key 'grid' (rows of the map, top row first)")
    grid = data["grid"]
    if isinstance(grid, str):
        grid = [line.strip() for line in grid.strip().splitlines()]
    _expect(doc, ("grid",), grid, list, "'grid' must be a list of rows")
    if not grid:
        raise _fail(doc, ("grid",), "'grid' has no rows")
    for i, row in enumerate(grid):
        _expect(doc, ("grid", i), row, str, "each grid row must be a string")
        if len(row) != len(grid[0]):
            raise _fail(doc, ("grid", i), f"row has {len(row)} cells, the first row has {len(grid[0])}")
    if all(ch == OBSTACLE for row in grid for ch in row):
        raise _fail(doc, ("grid",), "the grid has no free cell")
    return tuple(grid)


def _cell(doc, path, value, world: World) -> tuple[int, int]:
    ok = isinstance(value, list) and len(value) == 2 and all(
        isinstance(v, int) and not isinstance(v, bool) for v in value)
    if not ok:
        raise _fail(doc, path, f"a cell is [x, y] with integers, got {value!r}")
    cell = (value[0], value[1])
    if not world.in_grid(cell):
        raise _fail(doc, path, f"cell {list(cell)} is outside the {world.width} x {world.height} grid")
    if not world.is_free(cell):
        raise _fail(doc, path, f"cell {list(cell)} is an obstacle")
    return cell


def _regions(doc, data, world: World):
    regions = data.get("regions", {}) or {}
    _expect(doc, ("regions",), regions, dict, "'regions' must map region names to lists of cells")
    out = []
    for name, cells in regions.items():
        path = ("regions", name)
        _name(doc, path, name, "a region name")
        _expect(doc, path, cells, list, f"region '{name}' needs a list of [x, y] cells")
        if not cells:
            raise _fail(doc, path, f"region '{name}' has no cells")
        out.append((name, frozenset(_cell(doc, path + (i,), c, world) for i, c in enumerate(cells))))
    return tuple(out)


def _check_marked_cells(doc, world: World) -> None:
    """A cell drawn with a mark other than '.' must belong to a region (catches typos)."""
    for y in range(world.height, 0, -1):
        row_index = world.height - y
        for x in range(1, world.width + 1):
            ch = world.char((x, y))
            if ch not in (OBSTACLE, FREE) and not world.regions_at((x, y)):
                raise _fail(doc, ("grid", row_index),
                            f"cell [{x}, {y}] is marked '{ch}' but belongs to no region")


def _action_model(doc, data) -> ActionModel:
    spec = data.get("actions")
    if spec is None:
        raise _fail(doc, (), "missing key 'actions' (the action model)")
    _expect(doc, ("actions",), spec, dict, "'actions' must be a mapping")
    _no_unknown(doc, ("actions",), spec, _ACTION_KEYS)
    initial = _name(doc, ("actions", "initial_mode"), spec.get("initial_mode"), "'initial_mode'")
    default = _name(doc, ("actions", "default"), spec.get("default", "default"), "'default'")
    edges = _edges(doc, spec, default)
    default_mode = _name(doc, ("actions", "default_mode"), spec.get("default_mode", initial), "'default_mode'")
    modes = {m for e in edges for m in (e[0], e[2])} | {initial, default_mode}
    blocked = spec.get("no_default_from", []) or []
    _expect(doc, ("actions", "no_default_from"), blocked, list, "'no_default_from' must be a list of modes")
    for i, mode in enumerate(blocked):
        if mode not in modes:
            raise _fail(doc, ("actions", "no_default_from", i), f"unknown mode '{mode}'")
    edges += tuple((m, default, default_mode) for m in sorted(modes) if m not in blocked)
    only_in = _only_in(doc, spec, {e[1] for e in edges}, data)
    return ActionModel(initial, default, edges, only_in)


def _edges(doc, spec, default: str) -> tuple[tuple[str, str, str], ...]:
    raw = spec.get("transitions", []) or []
    _expect(doc, ("actions", "transitions"), raw, list, "'transitions' must be a list of [mode, action, mode]")
    edges = []
    for i, edge in enumerate(raw):
        path = ("actions", "transitions", i)
        if not (isinstance(edge, list) and len(edge) == 3):
            raise _fail(doc, path, f"a transition is [mode, action, next mode], got {edge!r}")
        edge = tuple(_name(doc, path + (j,), v, "a mode or action") for j, v in enumerate(edge))
        if edge[1] == default:
            raise _fail(doc, path + (1,), f"'{default}' edges come from default_mode/no_default_from")
        edges.append(edge)
    return tuple(edges)


def _only_in(doc, spec, actions: set[str], data) -> tuple[tuple[str, frozenset[str]], ...]:
    raw = spec.get("only_in", {}) or {}
    _expect(doc, ("actions", "only_in"), raw, dict, "'only_in' must map actions to lists of regions")
    region_names = set((data.get("regions") or {}).keys())
    out = []
    for action, regions in raw.items():
        path = ("actions", "only_in", action)
        if action not in actions:
            raise _fail(doc, path, f"unknown action '{action}'")
        _expect(doc, path, regions, list, f"'{action}' needs a list of regions")
        for i, region in enumerate(regions):
            if region not in region_names:
                raise _fail(doc, path + (i,), f"unknown region '{region}'")
        out.append((action, frozenset(regions)))
    return tuple(out)


def _groups(doc, data, model: ActionModel) -> tuple[RobotGroup, ...]:
    raw = data.get("groups")
    if raw is None:
        return (RobotGroup("robot", model.actions),)
    _expect(doc, ("groups",), raw, dict, "'groups' must map group names to `all` or lists of actions")
    if not raw:
        raise _fail(doc, ("groups",), "'groups' is empty")
    out = []
    for name, actions in raw.items():
        path = ("groups", name)
        _name(doc, path, name, "a group name")
        if actions == "all":
            out.append(RobotGroup(name, model.actions))
            continue
        _expect(doc, path, actions, list, f"group '{name}' needs `all` or a list of actions")
        for i, action in enumerate(actions):
            if action not in model.actions:
                raise _fail(doc, path + (i,), f"unknown action '{action}'")
        out.append(RobotGroup(name, frozenset(actions) | {model.default}))
    return tuple(out)

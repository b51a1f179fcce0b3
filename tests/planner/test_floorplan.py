"""Bigger office floors: the generator, the bundled 4x floor, and planning on them."""

from __future__ import annotations

import pytest

from hltl.planner import bundled_world, make_problem, parse_world, plan, robots_at
from hltl.planner.floorplan import floor_data, floor_yaml, parse_wings


def test_the_bundled_four_times_floor_is_the_generators():
    from importlib import resources

    text = resources.files("hltl.samples").joinpath("worlds", "office_2x2.yaml").read_text(encoding="utf-8")
    assert text == floor_yaml(2, 2)


@pytest.mark.parametrize("columns, rows", [(1, 1), (2, 1), (2, 2), (3, 2)])
def test_a_floor_has_every_wing_of_the_office_and_every_cell_reachable(columns, rows):
    office, floor = bundled_world("office"), parse_world(floor_yaml(columns, rows))
    wings = columns * rows
    assert len(floor.unlabelled_cells) >= wings * len(office.unlabelled_cells)
    regions = dict(floor.regions)
    assert len([n for n in regions if n.startswith("d")]) == 14 * wings
    assert len(regions["g"]) == wings and len(regions["public"]) == 3 * wings
    start = floor.free_cells[0]
    seen, stack = {start}, [start]
    while stack:
        for near in floor.moves(stack.pop()):
            if near not in seen:
                seen.add(near)
                stack.append(near)
    assert seen == set(floor.free_cells)  # the wings are connected


def test_the_first_wing_keeps_the_office_names_in_the_top_left():
    data = floor_data(2, 2)
    office = bundled_world("office")
    height = len(data["grid"])
    for name, cells in dict(office.regions).items():
        if name[0] in "dm" and name[1:].isdigit():
            (x, y), = cells
            assert data["regions"][name] == [[x, y + height - 7]]


def test_one_robot_per_wing_plans_scenario_1_on_the_floor():
    from hltl.grammar.check import load_spec_file

    floor = bundled_world("office_2x2")
    spec = load_spec_file("samples/specs/scenario1.hltl")
    result = plan(make_problem(floor, spec, robots_at(floor, floor.sample_starts(4, 0))))
    assert result.status == "solved" and result.verified


@pytest.mark.parametrize("text, wings", [("2x2", (2, 2)), (" 3 X 1 ", (3, 1))])
def test_wings_are_read_as_columns_by_rows(text, wings):
    assert parse_wings(text) == wings


@pytest.mark.parametrize("text", ["0x2", "2", "2x", "axb"])
def test_bad_wings_are_refused(text):
    with pytest.raises(ValueError, match="2x2"):
        parse_wings(text)


def test_hltl_world_generate_writes_a_world_file(tmp_path):
    from hltl.tui.cli import main

    out = tmp_path / "floor.yaml"
    assert main(["world", "generate", "--wings", "2x1", "-o", str(out)]) == 0
    assert parse_world(out.read_text()).name == "office_2x1"
    assert main(["world", "generate", "--wings", "0x1"]) == 2

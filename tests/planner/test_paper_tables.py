"""The paper's tables measured again: each cell is our measurement beside the paper's figure."""

from __future__ import annotations

import pytest

from hltl.planner.bench import paper_tables as pt
from hltl.planner.planning import PlanOptions, plan
from hltl.planner.problem import make_problem
from hltl.planner.scenario import bundled_scenarios, load_scenario
from tests.planner.office_by_hand import scenario1_optimum, scenario2_optimum


def _column(table, label: str, column: str) -> pt.Figure:
    row = dict(table.rows)[label]
    return row[table.columns.index(column)]


def _planned_cost(name: str, robots: int, seed: int, heuristics=None) -> int:
    scenario = load_scenario(bundled_scenarios()[name])
    options = PlanOptions() if heuristics is None else PlanOptions(heuristics=heuristics)
    result = plan(make_problem(scenario.world, scenario.spec, scenario.team(count=robots, seed=seed)), options)
    assert result.verified
    return result.plan.total_cost


@pytest.mark.slow  # over 2 s: make test-slow
def test_the_heuristics_table_measures_each_setting_and_sets_the_papers_means_beside_them():
    table = pt.heuristics(names=("scenario1",), seeds=[0], timeout=0.5)
    assert [label for label, _ in table.rows] == ["1"]
    assert table.columns[:2] == ("t none", "t all") and table.columns[-1] == "c optimum"
    t_all, c_all = _column(table, "1", "t all"), _column(table, "1", "c all")
    assert (t_all.paper, c_all.paper) == (2.5, 77.4)
    assert c_all.ours == _planned_cost("scenario1", 2, 0)  # the same plan as `hltl plan`
    assert t_all.ours is not None and 0 < t_all.ours < 0.5 and t_all.note == ""
    none = _column(table, "1", "c none")  # Dijkstra cannot finish 2 robots in half a second
    assert none.ours is None and none.note == "1/1 timeout" and none.paper == 63.7
    assert table.verified and table.ok


def _starts(name: str, robots: int, seed: int):
    return load_scenario(bundled_scenarios()[name]).world.sample_starts(robots, seed)


@pytest.mark.slow  # the paper's table measured again: tens of plans
def test_the_heuristics_table_optimum_is_the_one_worked_out_by_hand():
    """Scenarios 1 and 2 with 2 robots: 'c optimum' equals the optimum computed from the formulas
    with grid distances alone (tests/planner/office_by_hand.py), no plan is cheaper, and the
    gaps in the notes are measured from it."""
    table = pt.heuristics(names=("scenario1", "scenario2"), seeds=[0, 1], timeout=1.5)  # room for a loaded machine
    world = load_scenario(bundled_scenarios()["scenario1"]).world
    for label, name, by_hand in [("1", "scenario1", scenario1_optimum), ("2", "scenario2", scenario2_optimum)]:
        optima = [by_hand(world, _starts(name, 2, seed)) for seed in (0, 1)]
        assert _column(table, label, "c optimum").ours == sum(optima) / 2
        for h in pt.HEURISTIC_RUNS:
            cost = _column(table, label, f"c {h}")
            if cost.note == "":  # both seeds planned: the mean of two costs, each at least its optimum
                assert cost.ours >= sum(optima) / 2
            elif cost.ours is not None:  # a seed ran out of time: the mean is over the seeds that finished
                assert cost.ours >= min(optima)
    gap_note = next(note for note in table.notes if note.startswith("Mean gap"))
    assert "all +" in gap_note and "(4 runs)" in gap_note
    assert " -" not in gap_note  # no plan cheaper than its seed's optimum


def test_the_comparison_table_costs_scenario1_at_its_hand_worked_optimum():
    """With 6 robots the planner's plan for scenario 1 is optimal (seeds 0 and 3): the cell is
    the optimum worked out by hand, and the formula lengths are the operators counted in the
    spec text."""
    import re

    table = pt.comparison(names=("scenario1",), seeds=[0, 3], timeout=20.0)
    world = load_scenario(bundled_scenarios()["scenario1"]).world
    optima = [scenario1_optimum(world, _starts("scenario1", 6, seed)) for seed in (0, 3)]
    assert _column(table, "1", "c hier").ours == sum(optima) / 2
    assert _column(table, "1", "c std").ours >= sum(optima) / 2
    operators = re.compile(r"->|<->|[&|!]|\b[FGXU]\b")
    text = (pt_root() / "samples/specs/scenario1.hltl").read_text()
    body = [line.split("#")[0] for line in text.splitlines()]
    macro = next(line.split(":=")[1] for line in body if ":=" in line)
    formulas = [line.split("=", 1)[1].replace("notpublic", macro) for line in body if " = " in line]
    counted = [len(operators.findall(f)) for f in formulas]
    assert _column(table, "1", "l hier").ours == sum(counted)
    assert _column(table, "1", "l std").ours == sum(counted[1:]) + 1  # the leaves joined by one '&'


def pt_root():
    from pathlib import Path

    return Path(__file__).resolve().parents[2]

@pytest.mark.slow  # the paper's table measured again: tens of plans

def test_the_granularity_table_plans_every_flattening_and_sizes_grow_as_the_paper_says():
    table = pt.granularity(seeds=[0], timeout=20.0)
    labels = [label for label, _ in table.rows]
    assert labels == ["none", "phi3_6", "phi3_6, phi2_1", "phi3_6, phi2_1, phi2_2",
                      "phi3_6, phi2_1, phi2_2, phi2_3"]
    sizes = [_column(table, label, "A hier").ours for label in labels]
    assert sizes[0] == (78, 167)  # the hierarchical totals `hltl compare` reports
    assert sizes[-1][1] > 10 * sizes[0][1]  # one flat leaf per scenario: many more transitions
    assert _column(table, labels[-1], "t hier").paper == "timeout"  # where the paper gave up
    assert all(_column(table, label, "c hier").ours is not None for label in labels)
    assert _column(table, "none", "c hier").ours == _planned_cost("scenario123", 6, 0)
    assert table.verified


def test_the_comparison_table_has_the_flat_and_hierarchical_sizes_and_plans():
    table = pt.comparison(names=("scenario1",), seeds=[0], timeout=20.0)
    row = dict(table.rows)["1"]
    assert [f.ours for f in row[:4]] == [21, 23, (20, 97), (15, 28)]
    assert [f.paper for f in row[:4]] == [18, 19, (17, 39), (12, 13)]
    assert _column(table, "1", "c std").ours == _planned_cost("flat1", 6, 0)
    assert _column(table, "1", "c hier").ours == _planned_cost("scenario1", 6, 0)
    assert table.verified


def test_a_flat_automaton_past_its_limit_says_how_far_it_got_and_is_not_planned():
    table = pt.comparison(names=("scenario123",), seeds=[0], timeout=20.0, max_states=100)
    a_std, t_std = _column(table, "1∧2∧3", "A std"), _column(table, "1∧2∧3", "t std")
    assert a_std.ours is None and a_std.note.startswith("> ") and a_std.note.endswith(" states")
    assert t_std.ours is None and t_std.note == a_std.note
    assert _column(table, "1∧2∧3", "c hier").ours == _planned_cost("scenario123", 6, 0)


@pytest.mark.slow  # over 2 s: make test-slow
def test_the_scalability_table_has_one_column_per_team_size():
    table = pt.scalability(names=("scenario123",), team_sizes=(10, 30), seeds=[0], timeout=20.0)
    assert table.columns == ("t x10", "t x30", "c x10", "c x30")
    assert _column(table, "1∧2∧3", "t x30").paper == "about 200 s"  # the one figure the paper states
    assert _column(table, "1∧2∧3", "c x30").ours == _planned_cost("scenario123", 30, 0)


@pytest.mark.parametrize("figure, text", [
    (pt.Figure("s", 0.0123, 2.5), "12.3 ms (2.5 s)"),
    (pt.Figure("s", None, "timeout", "3/3 timeout"), "3/3 timeout (timeout)"),
    (pt.Figure("cost", 81.25, None, "1/3 timeout"), "81.2, 1/3 timeout"),
    (pt.Figure("size", (15, 28), (12, 13)), "15/28 (12/13)"),
    (pt.Figure("count", 21, 18), "21 (18)"),
])
def test_figures_read_ours_first_and_the_papers_in_parentheses(figure, text):
    from hltl.tui.paper_view import figure_text

    assert figure_text(figure).plain == text

@pytest.mark.slow  # the paper's table measured again: tens of plans

def test_hltl_bench_paper_writes_the_table_as_json(capsys):
    import json

    from hltl.tui.cli import main

    code = main(["bench", "paper", "--table", "scalability", "--repeat", "1", "--json"])
    out = capsys.readouterr().out
    assert code == 0
    (table,) = json.loads(out)
    assert table["key"] == "scalability" and table["verified"] is True
    assert [row[0] for row in table["rows"]] == ["1", "2", "3", "1∧2", "1∧3", "2∧3", "1∧2∧3"]
    assert all(figure["ours"] is not None for _, figures in table["rows"] for figure in figures)


def test_hltl_bench_paper_refuses_a_table_it_does_not_have(capsys):
    from hltl.tui.cli import main

    assert main(["bench", "paper", "--table", "tab:heur"]) == 2
    assert "invalid choice: 'tab:heur'" in capsys.readouterr().err


@pytest.mark.parametrize("width, parts", [(80, 3), (200, 1)])
def test_a_wide_table_is_printed_in_parts_that_fit_the_terminal(width, parts):
    from rich.console import Console

    from hltl.tui.paper_view import paper_tables

    figure = pt.Figure("s", 0.0123, 242.0)
    columns = tuple(f"t {n}" for n in range(11))
    table = pt.PaperTable("t", "T", columns, (("1'", (figure,) * 11),), ("a note",), True)
    printed = paper_tables(table, width)
    assert len(printed) == parts
    assert [c.header for part in printed for c in part.columns[1:]] == list(columns)  # each once, in order
    console = Console(width=width, record=True)
    for part in printed:
        console.print(part)
    lines = console.export_text().splitlines()
    assert max(len(line) for line in lines) <= width
    assert sum(line.count("12.3 ms") for line in lines) == 11  # no cell cut or folded
    assert sum(line.count("(242.0 s)") for line in lines) == 11  # the paper's under ours
    assert "…" not in console.export_text()
    assert printed[-1].caption is not None and all(p.caption is None for p in printed[:-1])

"""The plan screen: plans in the background, shows and steps through the plan, reports
what went wrong without a traceback, and cancels; the rich views it shares with the CLI."""

from __future__ import annotations

import pytest

import asyncio
import io
import re
import threading
import time
from contextlib import contextmanager
from dataclasses import replace

from rich.console import Console

from hltl.tui.app import Launch, make_app
from hltl.tui.screens.message import ErrorDialog
from hltl.tui.plan_form import PlanRequest, read_form, task_defaults
from hltl.tui.screens.plan import PlanScreen, Planned, Refused
from hltl.tui.screens.study import StudyScreen
from tests.cli import python


def run(app, steps, seen=None):
    """Drive ``app`` through ``steps``; messages the screens handle go to ``seen``."""
    hook = None if seen is None else seen.append

    async def scenario():
        async with app.run_test(size=(160, 50), message_hook=hook) as pilot:
            await steps(app, pilot)
        return app
    return asyncio.run(scenario())


async def until(pilot, condition, seconds=30.0):
    """Let the app work until ``condition()`` holds (a bound, not a sleep)."""
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, "the app did not get there in time"
        await pilot.pause(0.02)


def fill(app, **values: str) -> None:
    """Type into the plan form: field id -> text."""
    for name, value in values.items():
        app.screen.query_one(f"#plan-{name}").value = value


def press_while_busy(app, key: str) -> None:
    """A key press that does not wait for the process to go idle, as ``pilot.press`` does
    (up to 2 s each time, and a searching worker keeps the process busy)."""
    app.simulate_key(key)


def text(widget) -> str:
    """What a Static shows, as plain text."""
    console = Console(width=150, file=io.StringIO(), record=True)
    console.print(widget.content)
    return console.export_text()


def status(app) -> str:
    return text(app.screen.query_one("#plan-status"))


def expanded_so_far(app) -> int:
    """The expansions the status line reports for the running search (0 before any)."""
    found = re.search(r"([\d,]+) expanded", status(app))
    return int(found.group(1).replace(",", "")) if found else 0


def results(seen, kind):
    return [m for m in seen if isinstance(m, kind)]


@contextmanager
def runs_held(monkeypatch):
    """Plan runs wait before they read their task until the block ends (as a slow start would)."""
    go, build = threading.Event(), PlanRequest.build

    def held(request):
        go.wait(30)
        return build(request)
    monkeypatch.setattr(PlanRequest, "build", held)
    try:
        yield
    finally:
        go.set()


def statuses(screen) -> list[tuple[float, str]]:
    """From now on, every status line the screen shows, with when it showed it."""
    shown, show = [], screen._status

    def logged(line: str) -> None:
        shown.append((time.monotonic(), line))
        show(line)
    screen._status = logged
    return shown


def cancelled(seen) -> bool:
    """A run has come back cancelled (each message is seen twice: it bubbles to the app)."""
    return any(m.result.status == "cancelled" for m in results(seen, Planned))


def planning(app) -> bool:
    """A plan worker has started."""
    return any(worker.group == "plan" and worker.is_running for worker in app.workers)


def quick(app) -> None:
    """A form that plans scenario 1 in well under a second."""
    fill(app, robots="2")


@pytest.mark.slow  # over 3 s: make test-slow
def test_scenario1_plans_verified_and_steps_through_time():
    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.press("ctrl+g")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: results(seen, Planned))
        screen = app.screen
        found["status"], found["summary"] = status(app), text(screen.query_one("#plan-summary"))
        found["timeline"] = text(screen.query_one("#plan-timeline"))
        found["map0"] = text(screen.query_one("#plan-map"))
        await pilot.press("]", "]", "right")
        found["t3"], found["map3"] = screen.t, text(screen.query_one("#plan-map"))
        found["instant"] = text(screen.query_one("#plan-instant"))
        await pilot.press("end")
        found["end"] = screen.t
        await pilot.press("[")
        found["back"] = screen.t
        await pilot.press("home", "left")
        found["home"] = screen.t

    run(make_app(Launch(mode="plan")), steps, seen)
    result = results(seen, Planned)[-1].result
    assert result.status == "solved" and result.verified
    assert len(result.plan.robots) == 6
    assert "solved" in found["status"] and "verified" in found["status"]
    assert "verified" in found["summary"] and "robot costs" in found["summary"]
    assert "timeline" in found["timeline"] and "phi2_1" in found["timeline"]
    assert found["map0"].count("█") > 50
    assert found["t3"] == 3 and found["map3"] != found["map0"]
    assert "t = 3 of" in found["instant"] and "phi2_2" in found["instant"]
    assert found["end"] == result.plan.horizon and found["back"] == found["end"] - 1
    assert found["home"] == 0


@pytest.mark.slow  # over 2 s: make test-slow
def test_editor_spec_naming_an_unknown_proposition_is_reported_and_the_app_goes_on():
    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.pause()
        app.plan_spec("root = F a\na = F (d5 & teleport)\n", "bad.hltl", "office")
        await until(pilot, lambda: isinstance(app.screen, ErrorDialog) and app.screen.query("#dialog-text"))
        found["dialog"] = text(app.screen.query_one("#dialog-text"))
        await pilot.press("escape")
        await until(pilot, lambda: not isinstance(app.screen, ErrorDialog))  # popped a moment later
        found["mode"], found["panel"] = app.current_mode, text(app.screen.query_one("#plan-problem"))
        fill(app, source="scenario1", robots="2")
        await pilot.press("ctrl+g")
        await until(pilot, lambda: results(seen, Planned))

    run(make_app(Launch(mode="plan")), steps, seen)
    assert "bad.hltl:2:" in found["dialog"] and "teleport" in found["dialog"]
    assert found["mode"] == "plan" and "teleport" in found["panel"]
    assert results(seen, Refused) and results(seen, Planned)[-1].result.status == "solved"


def test_infeasible_spec_says_so_in_the_panel():
    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.pause()
        fill(app, robots="1", heuristics="none")
        app.plan_spec("root = F a\na = F (d5 & d7)\n", "never.hltl", "office")
        await until(pilot, lambda: results(seen, Planned))
        found["panel"], found["status"] = text(app.screen.query_one("#plan-problem")), status(app)

    run(make_app(Launch(mode="plan")), steps, seen)
    assert results(seen, Planned)[-1].result.status == "infeasible"
    assert "No plan exists" in found["panel"] and "infeasible" in found["status"]


def test_escape_cancels_a_long_run_quickly():
    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.pause()
        fill(app, robots="3", heuristics="none")
        press_while_busy(app, "ctrl+g")
        await until(pilot, lambda: expanded_so_far(app) > 0)  # the search itself is running
        asked = time.monotonic()
        press_while_busy(app, "escape")
        await until(pilot, lambda: results(seen, Planned), seconds=5)
        found["seconds"], found["status"] = time.monotonic() - asked, status(app)

    run(make_app(Launch(mode="plan")), steps, seen)
    assert results(seen, Planned)[-1].result.status == "cancelled"
    assert found["status"].startswith("cancelled") and found["seconds"] < 3


def test_invalid_form_values_are_marked_next_to_the_form():
    found = {}

    async def steps(app, pilot):
        await pilot.pause()
        screen = app.screen
        fill(app, robots="0", heuristics="fast", timeout="soon")
        await pilot.press("ctrl+g")
        found["errors"] = text(screen.query_one("#plan-form-errors"))
        found["invalid"] = [w.id for w in screen.query(".-invalid")]
        found["workers"] = len(app.workers)

    run(make_app(Launch(mode="plan")), steps)
    assert "robots must be at least 1" in found["errors"]
    assert "unknown heuristic(s) fast" in found["errors"] and "timeout must be" in found["errors"]
    assert found["invalid"] == ["plan-robots", "plan-heuristics", "plan-timeout"]
    assert found["workers"] == 0


def test_read_form_accepts_what_the_cli_accepts():
    values, errors = read_form({"robots": " 4", "seed": "-2", "heuristics": "order,bound", "timeout": "1.5"})
    assert errors == {}
    assert values == {"robots": 4, "seed": -2, "heuristics": frozenset({"order", "bound"}), "timeout": 1.5,
                      "starts": None, "weight": None, "omega": None}
    assert set(read_form({"robots": "x", "seed": "1.5", "heuristics": "all", "timeout": "inf"})[1]) == \
        {"robots", "seed", "timeout"}
    values, errors = read_form({"starts": "3,2; 20,2", "weight": "1.5", "omega": "0.5"})
    assert errors == {} and (values["starts"], values["weight"], values["omega"]) == (((3, 2), (20, 2)), 1.5, 0.5)
    errors = read_form({"starts": "3 2", "weight": "-1", "omega": "2"})[1]
    assert set(errors) == {"starts", "weight", "omega"}
    assert "cells look like" in errors["starts"] and "between 0 and 1" in errors["omega"]


def test_given_start_cells_and_weight_reach_the_planner():
    base = task_defaults("scenario1")[0]
    settings = base.override(robots=6, seed=1, objective="minmax", timeout=10.0, starts=((3, 2), (20, 2)),
                             weight=1.5, omega=0.25)
    request = PlanRequest("scenario1", settings)
    problem, options = request.build()
    assert [r.start for r in problem.robots] == [(3, 2), (20, 2)]
    assert (options.weight, options.omega, options.objective) == (1.5, 0.25, "minmax")
    assert "2 robots at given cells" in request.describe()


# --- the rich views both faces use ---------------------------------------------------

def small_plan():
    from hltl.grammar import load_spec
    from hltl.planner import bundled_world, make_problem, plan, robots_at

    world = bundled_world("office")
    spec = load_spec("root = F a\na = F (d5 & default)")
    problem = make_problem(world, spec, robots_at(world, [(25, 6)]))
    return problem, plan(problem)


def cell_of(rendered: str, world, cell) -> str:
    x, y = cell
    return rendered.splitlines()[world.height - y][2 + x]


def test_map_marks_the_start_or_where_the_robot_is_at_t():
    from hltl.tui.plan_view import grid_map, instant

    problem, result = small_plan()
    plan, world = result.plan, problem.world
    end = plan.steps[-1][0].cell
    at_start = grid_map(plan, world).plain
    at_end = grid_map(plan, world, at=plan.horizon).plain
    assert cell_of(at_start, world, (25, 6)) == "1" and cell_of(at_start, world, end) != "1"
    assert cell_of(at_end, world, end) == "1" and cell_of(at_end, world, (25, 6)) != "1"
    assert grid_map(plan, world, at=0).plain == at_start
    shown = Console(width=120, file=io.StringIO(), record=True)
    shown.print(instant(plan, plan.horizon))
    row = shown.export_text()
    assert "d5" in row and f"{end[0]},{end[1]}" in row and f"t = {plan.horizon} of" in row


def test_cli_prints_what_the_views_draw():
    from hltl.tui.cli.plan import show_result
    from hltl.tui.plan_view import grid_map, summary, timeline

    problem, result = small_plan()
    printed, drawn = (Console(width=120, file=io.StringIO(), record=True) for _ in range(2))
    show_result(result, problem, {"map", "gantt"}, console=printed)
    for view in (summary(result), grid_map(result.plan, problem.world), timeline(result.plan, problem.spec)):
        drawn.print(view)
    assert printed.export_text() == drawn.export_text()


def test_views_import_no_textual():
    code = "import sys, hltl.tui.plan_view, hltl.tui.cli.plan; print('textual' in sys.modules)"
    done = python("-c", code)
    assert done.stdout.strip() == "False", done.stderr


def test_names_are_shown_as_written_not_as_markup():
    from hltl.grammar import load_spec
    from hltl.tui.plan_view import summary, timeline
    from textual.widgets._select import SelectCurrent

    problem, result = small_plan()
    robots = tuple(replace(robot, name="[bold]r0") for robot in result.plan.robots)
    odd = replace(result, plan=replace(result.plan, robots=robots))
    shown = Console(width=120, file=io.StringIO(), record=True)
    shown.print(summary(odd), timeline(odd.plan, load_spec("root = F a\na = F (d5 & default)")))
    printed = shown.export_text()
    assert "[bold]r0=" in printed and "[bold]r0 " in printed
    found = {}

    async def steps(app, pilot):
        await pilot.pause()
        fill(app, robots="1")
        app.plan_spec("root = F a\na = F (d5 & default)\n", "notes/[bold]spec.hltl", "office")
        await pilot.pause()
        found["source"] = app.screen.query_one("#plan-source").query_one(SelectCurrent).query_one("#label")
        found["source"] = found["source"].render().plain

    run(make_app(Launch(mode="plan")), steps)
    assert found["source"] == "[bold]spec.hltl (editor)"


# --- sharing the engine, dialogs, cancelling, errors that are bugs ---------------------

@pytest.mark.slow  # over 2 s: make test-slow
def test_a_plan_builds_in_diagrams_of_its_own_so_a_busy_editor_never_holds_it_up():
    from hltl.planner.automata import SHARED, clear_cache

    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.pause()
        quick(app)
        fill(app, timeout="5")
        shown = statuses(app.screen)
        clear_cache()  # the shared diagrams hold no automaton the plan could reuse
        with SHARED.lock:  # as a long build of the editor's would hold them, all the plan long
            await pilot.press("ctrl+g")
            await until(pilot, lambda: results(seen, Planned), seconds=30)
        found["shown"] = [line for _, line in shown]

    run(make_app(Launch(mode="plan")), steps, seen)
    assert results(seen, Planned)[-1].result.status == "solved"
    assert not any(line.startswith("waiting") for line in found["shown"])


@pytest.mark.slow  # over 3 s: make test-slow
def test_a_refusal_that_ends_on_another_screen_stays_in_the_panel_without_a_dialog(tmp_path, monkeypatch):
    seen, found, notices = [], {}, []

    async def steps(app, pilot):
        await pilot.pause()
        notify = app.notify
        app.notify = lambda message, **how: (notices.append(message), notify(message, **how))
        with runs_held(monkeypatch):
            app.plan_spec("root = F a\na = F (d5 & teleport)\n", "bad.hltl", "office")
            await until(pilot, lambda: planning(app))
            app.switch_mode("study")  # in front of a participant, say
            await pilot.pause()
        await until(pilot, lambda: results(seen, Refused))
        await pilot.pause()
        found["away"] = type(app.screen)
        app.switch_mode("plan")
        await pilot.pause()
        found["back"], found["panel"] = type(app.screen), text(app.screen.query_one("#plan-problem"))

    run(make_app(Launch(mode="plan", store=str(tmp_path / "results.sqlite"))), steps, seen)
    assert found["away"] is StudyScreen and found["back"] is PlanScreen
    assert "teleport" in found["panel"]
    assert len(notices) == 1 and notices[0].startswith("Cannot plan bad.hltl")


@pytest.mark.slow  # over 3 s: make test-slow
def test_cancelling_keeps_the_previous_plan_at_the_same_instant(monkeypatch):
    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.pause()
        quick(app)
        await pilot.press("ctrl+g")
        await until(pilot, lambda: results(seen, Planned))
        await pilot.press("]", "]")
        screen = app.screen
        before = [text(screen.query_one(f"#plan-{part}")) for part in ("title", "summary", "map", "instant")]
        with runs_held(monkeypatch):
            fill(app, robots="3")
            press_while_busy(app, "ctrl+g")
            await until(pilot, lambda: planning(app))
            press_while_busy(app, "escape")
            # the run stays held until the app has taken the key: released first, a quick plan
            # could finish before the key is read (it did once in CI), and nothing is cancelled
            await until(pilot, lambda: status(app).startswith("cancelling"))
            await pilot.pause(0.6)  # two ticks of the running clock: they overwrote it once
            found["still cancelling"] = status(app).startswith("cancelling")
        await until(pilot, lambda: cancelled(seen))
        await pilot.pause()
        found["same"] = before == [text(screen.query_one(f"#plan-{part}"))
                                   for part in ("title", "summary", "map", "instant")]
        found["t"], found["status"] = screen.t, status(app)
        found["stale"] = screen.query_one("#plan-result").has_class("-stale")
        found["panel"] = screen.query_one("#plan-problem").display

    run(make_app(Launch(mode="plan")), steps, seen)
    assert found["same"] and found["t"] == 2 and not found["stale"] and not found["panel"]
    assert found["still cancelling"]
    assert found["status"].startswith("cancelled") and "the plan shown is the previous one" in found["status"]


def test_a_planner_bug_is_an_internal_error_not_a_refusal(monkeypatch):
    from hltl import planner

    def broken(*args, **kwargs):
        raise ValueError("a planner bug")

    monkeypatch.setattr(planner, "plan", broken)
    seen, found = [], {}

    async def steps(app, pilot):
        await pilot.pause()
        quick(app)
        await pilot.press("ctrl+g")
        await until(pilot, lambda: isinstance(app.screen, ErrorDialog) and app.screen.query("#dialog-text"))
        found["title"] = text(app.screen.query_one("#dialog-title"))
        found["dialog"] = text(app.screen.query_one("#dialog-text"))

    run(make_app(Launch(mode="plan")), steps, seen)
    assert "internal error" in found["title"] and "a planner bug" in found["dialog"]
    assert not results(seen, Refused)

"""``hltl plan``: task allocation and planning for a team of robots on a world.

    hltl plan SCENARIO.yaml [options]
    hltl plan [--world WORLD] SPEC.hltl [options]    (the world: --world, else the spec's @world line)

Defaults come from ``hltl.planner.settings``, the same the app's plan form starts from.

Exit codes: 0 a verified plan, 1 errors in the input (or a plan that failed
verification: status "unverified"), 2 usage errors, 3 no plan (infeasible, out of
time, node budget or cancelled).
"""

from __future__ import annotations

import sys

from hltl.tui.cli.common import (EXIT_INPUT, EXIT_OK, EXIT_USAGE, positive_int, positive_seconds,
                                 print_json)

# Shown in --help without importing the planner (slow); a test holds them to planner.settings.
DEFAULTS_SAID = {"robots": 6, "seed": 0, "timeout": 120, "omega": 0.9}

EXIT_NO_PLAN = 3
SHOW = ("map", "gantt")


SUMMARY = "allocate and plan tasks for a robot team"
DETAILS = ("Search the hierarchical team models for a plan that satisfies the spec, "
           "verify it, and show it (map, timeline) or write it as JSON.")
EPILOG = "exit codes: 0 verified plan, 1 input errors, 2 usage, 3 no plan found"


def arguments(parser) -> None:
    parser.add_argument("file", metavar="SCENARIO.yaml|SPEC.hltl",
                        help="a scenario file, or a spec file together with --world")
    parser.add_argument("--world", metavar="WORLD",
                        help="with a spec file: a bundled world (office) or a world file; overrides its @world line")
    parser.add_argument("--robots", type=positive_int, metavar="N",
                        help=f"number of robots, sampled with --seed (default: the scenario's, else "
                             f"{DEFAULTS_SAID['robots']})")
    parser.add_argument("--seed", type=int, metavar="S",
                        help=f"seed for sampling start cells (default: the scenario's, else {DEFAULTS_SAID['seed']})")
    parser.add_argument("--starts", metavar='"x,y x,y ..."', help="explicit start cells")
    parser.add_argument("--heuristics", metavar="all|none|order,switch,automaton,distance|bound",
                        help="heuristics to use (default: all); 'bound' alone (or with order, "
                             "switch) is an admissible A* estimate: optimal like 'none', faster")
    parser.add_argument("--weight", type=float, metavar="W", help="automaton guidance weight")
    parser.add_argument("--objective", choices=("sum", "minmax"), help="cost to minimise")
    parser.add_argument("--omega", type=float, metavar="W", help=f"min-max mix (default: the scenario's, else {DEFAULTS_SAID['omega']})")
    parser.add_argument("--timeout", type=positive_seconds, metavar="SEC",
                        help=f"time budget for automata and search (default: the scenario's, else "
                             f"{DEFAULTS_SAID['timeout']} s)")
    parser.add_argument("--json", action="store_true", help="write the result as JSON")
    parser.add_argument("--show", default="map,gantt", metavar="map,gantt",
                        help="what to draw besides the summary (default: map,gantt; 'none')")


def run(args) -> int:
    import time
    from dataclasses import replace

    started = time.perf_counter()
    try:  # bad input raises HltlError; main() prints it and exits 1
        problem, options = _problem(args)
    except ValueError as error:
        print(f"hltl plan: {error}", file=sys.stderr)
        return EXIT_USAGE
    from hltl.planner import plan
    from hltl.planner.plan import result_json

    loading = time.perf_counter() - started  # the budget covers reading the files too
    result = plan(problem, replace(options, timeout=max(options.timeout - loading, 0.001)))
    if args.json:
        print_json(result_json(result, problem.robots))
    else:
        show_result(result, problem, _shows(args.show))
    if result.status == "solved":
        return EXIT_OK
    return EXIT_INPUT if result.status == "unverified" else EXIT_NO_PLAN


def _shows(text: str) -> set[str]:
    parts = {p.strip() for p in text.split(",") if p.strip()} - {"none"}
    unknown = parts - set(SHOW)
    if unknown:
        raise ValueError(f"--show takes {', '.join(SHOW)} or none, not {', '.join(sorted(unknown))}")
    return parts


def _problem(args):
    """The problem and options: the shared defaults, the scenario's, then the options given."""
    from hltl.planner import make_problem, parse_heuristics
    from hltl.planner.scenario import load_scenario
    from hltl.planner.settings import settings_for

    _shows(args.show)
    _check_numbers(args)
    args.file = _bundled_scenario(args.file)
    if args.file.endswith((".yaml", ".yml")):
        if args.world:
            raise ValueError("--world goes with a spec file, not a scenario")
        scenario = load_scenario(args.file)
        world, spec, base = scenario.world, scenario.spec, settings_for(scenario)
    else:
        (world, spec), base = _spec_on_world(args.file, args.world), settings_for(None)
    starts = _starts(args.starts)
    if starts and args.robots and args.robots != len(starts):
        raise ValueError(f"--robots {args.robots} but --starts gives {len(starts)} cells")
    heuristics = parse_heuristics(args.heuristics) if args.heuristics is not None else None
    settings = base.override(robots=args.robots, seed=args.seed, starts=starts, heuristics=heuristics,
                             objective=args.objective, weight=args.weight, omega=args.omega,
                             timeout=args.timeout)
    return make_problem(world, spec, settings.team(world)), settings.options()


def _spec_on_world(path: str, given: str | None):
    """The world and the spec checked against it, as the editor and the plan screen decide."""
    from hltl.grammar.errors import SpecError
    from hltl.grammar.textfile import read_text
    from hltl.planner.world_check import check_spec_text

    checked = check_spec_text(read_text(path), path, world=given)
    if not checked.ok:
        raise SpecError(checked.analysis.diagnostics)
    if checked.choice.world is None:
        said = " (it says @world none)" if checked.choice.origin == "@world" else ""
        raise ValueError(f"{path} names no world to plan on{said}: give --world WORLD, or an @world line")
    return checked.choice.world, checked.analysis.spec


def _check_numbers(args) -> None:
    """Option values that make no sense are usage errors, not silently used."""
    if args.omega is not None and not 0 <= args.omega <= 1:
        raise ValueError(f"--omega must lie between 0 and 1, not {args.omega:g}")
    if args.weight is not None and args.weight < 0:
        raise ValueError(f"--weight must not be negative, not {args.weight:g}")


def _bundled_scenario(name: str) -> str:
    """A path as given, or the bundled scenario of that name (``hltl plan scenario1``)."""
    from pathlib import Path

    from hltl.planner.scenario import bundled_scenarios

    path = Path(name)
    bundled = bundled_scenarios()
    if not path.exists() and path.suffix in ("", ".yaml", ".yml") and path.stem in bundled:
        return str(bundled[path.stem])
    return name


def _starts(text: str | None):
    from hltl.planner.problem import parse_cells

    if not text:
        return None
    try:
        return parse_cells(text)
    except ValueError as error:
        raise ValueError(f"--starts: {error}") from None


def show_result(result, problem, shows: set[str], console=None) -> None:
    """The summary, then the map and timeline asked for (drawn by ``hltl.tui.plan_view``)."""
    from rich.console import Console

    from hltl.tui.plan_view import grid_map, summary, timeline

    console = console or Console(highlight=False)
    console.print(summary(result))
    plan = result.plan
    if plan is None:
        return
    if "map" in shows:
        console.print(grid_map(plan, problem.world))
    if "gantt" in shows:
        console.print(timeline(plan, problem.spec))

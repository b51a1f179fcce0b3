"""``hltl bench KIND``: speed benchmarks (medians over repeats), rendered as a table or JSON.

Kinds: ``automata`` (planner.automata.bench), ``plan`` (planner.bench; seeds = --repeat,
--quick skips 30 robots), ``optimum`` (scenario 1's optimal costs against the planner's;
seeds = --repeat).  Each kind is a function
returning results with ``name``, ``median_s``, ``target_s``, ``ok``; add one
to ``KINDS`` to extend.
"""

from __future__ import annotations

import sys

from hltl_tui.cli.common import EXIT_INPUT, EXIT_OK, positive_int, positive_seconds, print_json


def _automata(args):
    from planner.automata import bench

    def progress(message: str) -> None:
        if not args.json:
            print(f"… {message}", file=sys.stderr, flush=True)

    return bench.run(repeat=args.repeat, big_repeat=args.big_repeat, flat=not args.quick,
                     limit_s=args.limit, progress=progress)


def _plan(args):
    from planner import bench

    def progress(message: str) -> None:
        if not args.json:
            print(f"… {message}", file=sys.stderr, flush=True)

    return bench.target_results(seeds=range(args.repeat), quick=args.quick, progress=progress)


def _optimum(args):
    from planner import bench

    def progress(message: str) -> None:
        if not args.json:
            print(f"… {message}", file=sys.stderr, flush=True)

    return bench.optimum_results(seeds=range(args.repeat), progress=progress)


KINDS = {"automata": _automata, "plan": _plan, "optimum": _optimum}


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "bench", help="speed benchmarks (medians over repeats)",
        description="Run a benchmark and compare medians with the targets. Exit 1 when a target "
        "is missed.")
    parser.add_argument("kind", choices=sorted(KINDS), help="what to measure")
    parser.add_argument("--repeat", type=positive_int, default=5, metavar="N", help="repeats of small builds")
    parser.add_argument("--big-repeat", type=positive_int, default=3, metavar="N",
                        help="repeats of the big flat builds (1∧2, 1∧3, 2∧3)")
    parser.add_argument("--limit", type=positive_seconds, default=120.0, metavar="S",
                        help="time limit for flat scenario 1∧2∧3")
    parser.add_argument("--quick", action="store_true", help="skip the flat formulas")
    parser.add_argument("--json", action="store_true", help="print results as JSON")
    parser.set_defaults(handler=run)


def run(args) -> int:
    results = KINDS[args.kind](args)
    if args.json:
        print_json([r.as_dict() for r in results])
    else:
        _table(results)
    return EXIT_OK if all(r.ok for r in results) else EXIT_INPUT


def _table(results) -> None:
    import os

    from rich.console import Console
    from rich.table import Table

    table = Table("benchmark", "median", "target", "states", "", "note",
                  caption=f"{os.cpu_count()} CPUs; cold builds")
    table.columns[0].no_wrap = True
    for r in results:
        states = "-" if r.states is None else str(r.states)
        target = "-" if r.target_s is None else _seconds(r.target_s)
        verdict = "[green]ok[/]" if r.ok else "[red]slow[/]"
        table.add_row(r.name, _seconds(r.median_s), target, states, verdict, r.note)
    Console(highlight=False).print(table)


def _seconds(value: float) -> str:
    return f"{value * 1000:.1f} ms" if value < 1 else f"{value:.2f} s"

"""``hltl bench KIND``: speed benchmarks (medians over repeats), rendered as a table or JSON.

Kinds: ``automata`` (hltl.planner.bench.automata; with ``--family`` the benchmark families of
hltl.planner.bench.families against MONA, hltl.planner.bench.automata_families: formulas, CSV and PNG in
--out), ``plan`` (hltl.planner.bench.plans; seeds = --repeat,
--quick skips 30 robots), ``optimum`` (proven optima of scenarios 1-3 and 1'-3' with 2
robots, 1-3 with 6, against the planner's costs, hltl.planner.bench.optimum; seeds = --repeat, --timeout per proof),
``paper`` (hltl.planner.bench.paper_tables: the paper's tables measured again, --table picks one),
``scale`` (hltl.planner.bench.scale: robots, tasks and floors past the paper's sizes; seeds = --repeat
(3), --quick for CI, --jobs K processes or --dask ADDRESS, CSV and PNGs in --out), ``world-lint``
(hltl.planner.bench.world_lint: the lint's check on the world's moves per leaf, office and 4x floor), ``lsp``
(hltl.tui.lsp.bench: keystroke to diagnostics through ``hltl lsp``, scenario 1∧2∧3 and 500 lines).  Each kind is a function returning results with ``as_dict`` and
``ok``: target rows (``name``, ``median_s``, ``target_s``) or paper tables; add one to
``KINDS`` to extend.
"""

from __future__ import annotations

import sys

from hltl.tui.cli.common import (EXIT_INPUT, EXIT_OK, EXIT_USAGE, positive_int, positive_seconds, print_json,
                                   seed_number)

PAPER_TABLES = ("heuristics", "comparison", "granularity", "scalability")
DEFAULT_REPEAT = {"paper": 3, "scale": 3}  # seeds; 5 for the other kinds
DEFAULT_TIMEOUT = {"optimum": 60.0, "scale": 60.0, "families": 60.0}  # seconds; 20 for the other kinds
DEFAULT_OUT = {"scale": "bench-scale", "families": "bench-automata"}


def _progress(args):
    """Progress lines on stderr (so --json output stays clean)."""
    def progress(message: str) -> None:
        if not args.json:
            print(f"… {message}", file=sys.stderr, flush=True)
    return progress


def _automata(args):
    if args.family is not None or args.files is not None:
        return _families(args)
    from hltl.planner.bench import automata

    return automata.run(repeat=args.repeat, big_repeat=args.big_repeat, flat=not args.quick,
                     limit_s=args.limit, progress=_progress(args))


def _families(args):
    from pathlib import Path

    import matplotlib

    from hltl.planner.bench import automata_families, families

    matplotlib.use("Agg")  # files only: no window, whatever display this machine has
    if args.files is not None:
        from hltl.planner.bench import community

        todo = community.from_files(Path(args.files), args.size)
    else:
        todo = families.instances(args.family, args.size, seed=args.seed, count=args.count, variables=args.vars)

    def progress(done: int, total: int, row) -> None:
        mona = "" if row.mona_status == "skipped" else f"; MONA {row.mona_status}, {row.mona_s:.2f} s, {row.mona_states}"
        _progress(args)(f"{done}/{total} {row.name}: {row.ours_status}, {row.ours_s:.2f} s, "
                        f"{row.ours_states} states{mona}")

    rows = automata_families.measure(todo, timeout=args.timeout, mona=not args.no_mona, progress=progress)
    if args.files is not None:
        return [automata_families.report(todo, rows, Path(args.out), "community")]
    stem = args.family if args.family != "random-conjunction" else f"random-conjunction-m{args.vars}"
    return [automata_families.report(todo, rows, Path(args.out), f"{stem}-seed{args.seed}")]


def sizes(text: str) -> tuple[int, ...]:
    """An argparse ``type=`` for sizes: ``8``, ``2,4,8``, ``3-10`` or ``2-20:2`` (a step), mixed by commas."""
    import argparse

    out = []
    for part in text.split(","):
        bounds, _, step = part.partition(":")
        low, _, high = bounds.partition("-")
        try:
            low_, high_, step_ = int(low), int(high or low), int(step or 1)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not sizes: {text!r} (e.g. 8, 2,4,8, 3-10 or 2-20:2)") from None
        if low_ < 1 or high_ < low_ or step_ < 1:
            raise argparse.ArgumentTypeError(f"sizes must be whole numbers from 1 up, not {part!r}")
        out += range(low_, high_ + 1, step_)
    return tuple(dict.fromkeys(out))


def _plan(args):
    from hltl.planner.bench import plans

    return plans.target_results(seeds=range(args.repeat), quick=args.quick, progress=_progress(args))


def _optimum(args):
    from hltl.planner.bench import plans

    return plans.optimum_results(seeds=range(args.repeat), timeout=args.timeout, progress=_progress(args))


def _paper(args):
    from hltl.planner.bench.paper_tables import TABLES

    names = PAPER_TABLES if args.table == "all" else (args.table,)
    return [TABLES[name](seeds=range(args.repeat), timeout=args.timeout, progress=_progress(args))
            for name in names]


def _scale(args):
    from pathlib import Path

    from hltl.planner.bench import scale

    def progress(done: int, total: int, result) -> None:
        _progress(args)(f"{done}/{total} {result.sweep}: {result.world}, {result.robots} robots, "
                        f"{result.leaves} leaves: {result.status}, {result.runtime_s:.3f} s")

    todo = scale.trials(quick=args.quick, seeds=range(args.repeat), timeout=args.timeout)
    results = scale.run_trials(todo, jobs=args.jobs, dask_address=args.dask, progress=progress)
    return [scale.report(results, Path(args.out))]


def _lsp(args):
    from hltl.tui.lsp.bench import run

    return run(repeat=args.repeat, progress=_progress(args))


def _world_lint(args):
    from hltl.planner.bench import world_lint

    return world_lint.run(repeat=args.repeat, progress=_progress(args))


KINDS = {"automata": _automata, "plan": _plan, "optimum": _optimum, "paper": _paper, "scale": _scale,
         "world-lint": _world_lint, "lsp": _lsp}


SUMMARY = "speed benchmarks (medians over repeats)"
DETAILS = ("Run a benchmark and compare medians with the targets; 'paper' measures the "
           "paper's tables again, our figures beside the paper's. Exit 1 when a target is missed or "
           "a plan fails verification.")


def arguments(parser) -> None:
    parser.add_argument("kind", choices=sorted(KINDS), help="what to measure")
    parser.add_argument("--repeat", type=positive_int, default=None, metavar="N",
                        help="repeats of small builds; seeds for plan, optimum (5) and paper (3)")
    parser.add_argument("--big-repeat", type=positive_int, default=3, metavar="N",
                        help="repeats of the big flat builds (1∧2, 1∧3, 2∧3)")
    parser.add_argument("--limit", type=positive_seconds, default=600.0, metavar="S",
                        help="time limit for flat scenario 1∧2∧3 (default 600 s; it builds in minutes)")
    parser.add_argument("--quick", action="store_true", help="skip the flat formulas")
    parser.add_argument("--table", choices=(*PAPER_TABLES, "all"), default="all",
                        help="paper: which of the paper's tables (default: all; heuristics takes longest)")
    parser.add_argument("--timeout", type=positive_seconds, default=None, metavar="S",
                        help="paper: time limit per plan (default 20 s); optimum: per proof (60 s)")
    parser.add_argument("--jobs", type=positive_int, default=1, metavar="K",
                        help="scale: trials in K local processes at once (default 1)")
    parser.add_argument("--dask", metavar="ADDRESS",
                        help="scale: send the trials to this Dask scheduler (needs the 'dask' extra)")
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="scale: where scale.csv and the PNG plots go (default: bench-scale); "
                        "automata --family: the formulas, CSV and PNG (default: bench-automata)")
    parser.add_argument("--family", choices=("random-conjunction", "gf", "u", "counter"), default=None,
                        help="automata: a benchmark family against MONA (60 s per formula by default)")
    parser.add_argument("--files", default=None, metavar="DIR",
                        help="automata: the community's benchmark files under DIR (*.ltlf, Lydia's syntax; e.g. "
                        "samples/benchmarks/community) against MONA, 60 s each; --size keeps those sizes")
    parser.add_argument("--size", type=sizes, default=None, metavar="SIZES",
                        help="automata --family: n (L for random-conjunction): 8, 2,4,8, 3-10 or 2-20:2")
    parser.add_argument("--seed", type=seed_number, default=0, metavar="S",
                        help="automata --family random-conjunction: the first seed (default 0)")
    parser.add_argument("--count", type=positive_int, default=1, metavar="K",
                        help="automata --family random-conjunction: formulas per size, seeds S.. S+K-1")
    parser.add_argument("--vars", type=positive_int, default=20, metavar="M",
                        help="automata --family random-conjunction: candidate variables (default 20)")
    parser.add_argument("--no-mona", action="store_true", help="automata --family: ours only")
    parser.add_argument("--json", action="store_true", help="print results as JSON")


def run(args) -> int:
    if (args.family is not None or args.files is not None) and args.kind != "automata":
        args._parser.error("--family and --files are for 'hltl bench automata'")
    if args.family is not None and args.files is not None:
        args._parser.error("--family or --files, not both")
    if args.files is not None and not _has_formulas(args.files):
        args._parser.error(f"--files: no *.ltlf files under {args.files!r}")
    if args.family is not None and args.size is None:
        args._parser.error("--family needs --size (e.g. --size 2-16:2)")
    if args.family is not None and args.family == "random-conjunction" and args.vars < 4:
        args._parser.error("--vars: a random conjunction's cases take 4 distinct variables, so at least 4")
    mode = "families" if args.family is not None or args.files is not None else args.kind
    if args.repeat is None:
        args.repeat = DEFAULT_REPEAT.get(args.kind, 5)
    if args.timeout is None:
        args.timeout = DEFAULT_TIMEOUT.get(mode, 20.0)
    if args.out is None:
        args.out = DEFAULT_OUT.get(mode, "bench-scale")
    if args.dask and not _has_distributed():
        print("hltl bench: --dask needs dask.distributed: pip install 'hltl-tui[dask]'", file=sys.stderr)
        return EXIT_USAGE
    results = KINDS[args.kind](args)
    if args.json:
        print_json([r.as_dict() for r in results])
    elif args.kind == "paper":
        _paper_tables(results)
    elif args.kind == "scale":
        _scale_report(results[0])
    elif args.family is not None or args.files is not None:
        _family_report(results[0])
    else:
        _table(results)
    return EXIT_OK if all(r.ok for r in results) else EXIT_INPUT


def _has_formulas(folder: str) -> bool:
    from pathlib import Path

    return Path(folder).is_dir() and any(Path(folder).rglob("*.ltlf"))


def _has_distributed() -> bool:
    import importlib.util

    return importlib.util.find_spec("distributed") is not None


def _scale_report(report) -> None:
    from hltl.planner.bench.scale import PLURAL

    _table(report.rows)
    for fit in report.growth:
        print(f"growth against {PLURAL[fit['per']]}: runtime ~ {fit['factor']:.3g} * n^{fit['exponent']:.2f} s; "
              f"straight line {1000 * fit['slope_s']:.2f} ms per {fit['per']}")
    print(f"rows: {report.csv}; plots: {', '.join(report.plots)}")


def _family_report(report) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table("family", "size", "ours solved", "median", "max", "states", "MONA solved", "MONA median",
                  "sizes equal", "goal", caption="60 s a formula unless --timeout; minimal complete DFAs "
                  "(sink included); a fresh process each")
    for s in report.rows:
        goal = "-" if s.goal is None else ("[green]met[/]" if s.goal else "[red]missed[/]")
        equal = "-" if not s.both else (f"{s.equal}/{s.both}" if s.equal == s.both else f"[red]{s.equal}/{s.both}[/]")
        table.add_row(s.family, str(s.size), f"{s.ours_solved}/{s.total}", _maybe(s.ours_median_s),
                      _maybe(s.ours_max_s), "-" if s.states is None else f"{s.states:,}",
                      f"{s.mona_solved}/{s.total}", _maybe(s.mona_median_s), equal, goal)
    Console(highlight=False).print(table)
    print(f"formulas: {report.formulas}; rows: {report.csv}; plot: {report.plot}")


def _maybe(value) -> str:
    return "-" if value is None else _seconds(value)


def _paper_tables(tables) -> None:
    from rich.console import Console

    from hltl.tui.paper_view import paper_tables

    console = Console(highlight=False)
    for table in tables:
        for part in paper_tables(table, console.width):
            console.print(part)
        if not table.ok:
            console.print("[red]a plan behind this table failed verification[/]")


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

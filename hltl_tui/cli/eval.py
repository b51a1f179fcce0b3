"""``hltl eval FILE --trace TRACE.yaml``: does a trace satisfy the spec? Output words as a timeline."""

from __future__ import annotations

from hltl.grammar.textfile import read_text
from hltl.tui.cli.common import EXIT_OK, print_json


SUMMARY = "evaluate a spec on a trace or state-specification sequence"
DETAILS = ("Compute the output word of every specification (the paper's Alg. 1) on a "
           "trace (one robot's label sets, seen by every leaf) or a state-specification sequence "
           "(per instant and robot: labels and the leaf worked on), and say whether the root holds.")


def arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help=".hltl spec file")
    parser.add_argument("--trace", required=True, metavar="TRACE.yaml",
                        help="a list of label lists, {trace: [...]}, or {steps: [[{labels, leaf}, ...], ...]}")
    parser.add_argument("--json", action="store_true", help="machine-readable output")


def run(args) -> int:
    from hltl.grammar.check import load_spec_file
    from hltl.grammar.semantics import output_words
    from hltl.grammar.trace_file import read_trace

    spec = load_spec_file(args.file)
    trace = read_trace(read_text(args.trace), args.trace, spec.leaves)
    formulas = {name: spec.formula(name) for name in spec.names}
    children = {name: spec.children(name) for name in spec.names}
    words = output_words(formulas, children, spec.root, trace.sequence)
    satisfied = any(words[spec.root])
    if args.json:
        print_json({
            "file": args.file, "satisfied": satisfied, "horizon": len(trace.sequence),
            "satisfied_at": {name: [t for t, v in enumerate(words[name]) if v] for name in spec.post_order()},
        })
    else:
        _print_timeline(spec, trace, words, satisfied)
    return EXIT_OK


def _print_timeline(spec, trace, words, satisfied: bool) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table(title="output words (● satisfied at t)", show_lines=False, box=None, pad_edge=False)
    table.add_column("t", style="bold")
    horizon = len(trace.sequence)
    for t in range(horizon):
        table.add_column(str(t), justify="center")
    if trace.single:
        table.add_row("obsv", *("{" + ",".join(sorted(obs)) + "}" for obs in trace.observations()))
    else:
        robots = len(trace.sequence[0]) if horizon else 0
        for r in range(robots):
            table.add_row(f"robot {r + 1}", *(_pair(step[r]) for step in trace.sequence))
    for name in spec.post_order():
        style = "bold" if name == spec.root else ""
        table.add_row(f"[{style}]{name}[/]" if style else name,
                      *("[green]●[/]" if v else "[dim]·[/]" for v in words[name]))
    console = Console(highlight=False)
    console.print(table)
    verdict = "[green]satisfied[/]" if satisfied else "[red]not satisfied[/]"
    first = next((t for t, v in enumerate(words[spec.root]) if v), None)
    console.print(f"{spec.root}: {verdict}" + (f" at t = {first}" if first is not None else ""))


def _pair(pair) -> str:
    labels = ",".join(sorted(pair.labels))
    return f"{{{labels}}}" + (f"@{pair.leaf}" if pair.leaf else "")

"""``hltl check FILE...``: validate specs; report levels, leaves and lengths, and semantic warnings."""

from __future__ import annotations

import argparse
from dataclasses import replace

from grammar.textfile import read_text
from hltl_tui.cli.common import (EXIT_INPUT, EXIT_OK, positive_seconds, print_error, print_json,
                                 print_warnings, vocabulary_of)


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "check", help="validate .hltl spec files",
        description="Parse and check hierarchical specs against the rules of H-LTL_f; "
        "print each spec's hierarchy with levels, leaves and formula lengths.")
    parser.add_argument("files", nargs="+", metavar="FILE", help=".hltl spec files")
    add_vocabulary_options(parser)
    parser.add_argument("--json", action="store_true", help="machine-readable output")
    parser.add_argument("--lint-timeout", type=positive_seconds, default=1.0, metavar="S",
                        help="seconds each semantic check may take before it is skipped (default 1)")
    parser.set_defaults(handler=run)


def add_vocabulary_options(parser: argparse.ArgumentParser) -> None:
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--vocabulary", metavar="P,Q,...", type=_vocabulary,
                       help="the known atomic propositions; others are errors")
    group.add_argument("--world", metavar="WORLD.yaml", type=_world,
                       help="take the known atomic propositions from a world file")


def _vocabulary(value: str) -> str:
    """The option's text, refused when it names nothing: that would turn the check off."""
    if not any(name.strip() for name in value.split(",")):
        raise argparse.ArgumentTypeError("names no propositions, which would turn the check off; "
                                         "give them as P,Q,... or leave the option out")
    return value


def _world(value: str) -> str:
    """The option's text, refused when empty: that too would turn the check off."""
    if not value.strip():
        raise argparse.ArgumentTypeError("is empty; give a world file or a bundled world's name")
    return value


def run(args) -> int:
    vocabulary = vocabulary_of(args)
    lint = _linter(args)
    reports = [_check_file(path, vocabulary, lint, show=not args.json) for path in args.files]
    if args.json:
        print_json(reports[0] if len(reports) == 1 else reports)
    return EXIT_OK if all(r["ok"] for r in reports) else EXIT_INPUT


def _linter(args):
    """``(spec, text) -> warnings`` under the options' world and time limit."""
    from planner.reasoning.lint import LINT_LIMITS, lint
    from planner.world_format import find_world

    world = find_world(args.world) if args.world else None
    limits = replace(LINT_LIMITS, seconds=args.lint_timeout)
    return lambda spec, text: lint(spec, world=world, limits=limits, source=text)


def _check_file(path: str, vocabulary, lint, show: bool) -> dict:
    from grammar import HltlError, analyse

    warnings = ()
    try:
        text = read_text(path)
        analysis = analyse(text, path, vocabulary)
    except HltlError as error:
        analysis_errors = error.diagnostics
        spec = None
    else:
        analysis_errors, spec = analysis.diagnostics, analysis.spec
        if analysis.ok:
            warnings = lint(spec, text)
    if show and analysis_errors:
        print_error(HltlError(analysis_errors))
    elif show:
        _print_tree(path, spec)
        print_warnings(warnings)
    return summary(path, spec, analysis_errors, warnings)


def summary(path: str, spec, diagnostics, warnings=()) -> dict:
    """The ``--json`` record of one file."""
    from grammar import length
    from grammar.printer import to_ascii

    specs = {}
    if spec is not None:
        specs = {
            name: {
                "level": spec.level(name),
                "leaf": spec.is_leaf(name),
                "children": list(spec.children(name)),
                "length": length(spec.formula(name)),
                "formula": to_ascii(spec.definition(name).formula),
            }
            for name in spec.names
        }
    return {
        "file": path,
        "ok": spec is not None and not diagnostics,
        "root": spec.root if spec is not None else None,
        "specs": specs,
        "errors": [d.as_dict() for d in diagnostics],
        "warnings": [w.as_dict() for w in warnings],
    }


def _print_tree(path: str, spec) -> None:
    from rich.console import Console
    from rich.markup import escape
    from rich.tree import Tree

    from grammar import length
    from grammar.printer import to_unicode

    def label(name: str) -> str:
        kind = "leaf" if spec.is_leaf(name) else "non-leaf"
        formula = escape(to_unicode(spec.definition(name).formula))
        return (f"[bold]{name}[/]  [dim]L{spec.level(name)} · {kind} · length "
                f"{length(spec.formula(name))}[/]\n{formula}")

    def grow(node: Tree, name: str) -> None:
        for kid in spec.children(name):
            grow(node.add(label(kid)), kid)

    total = sum(length(spec.formula(n)) for n in spec.names)
    tree = Tree(f"[green]✓[/] {escape(path)}  [dim]{len(spec.names)} specs, {len(spec.leaves)} leaves, "
                f"{spec.depth} levels, total length {total}[/]")
    grow(tree.add(label(spec.root)), spec.root)
    Console(highlight=False).print(tree)

"""``hltl check FILE...``: validate specs; report levels, leaves and lengths."""

from __future__ import annotations

import argparse

from grammar.textfile import read_text
from hltl_tui.cli.common import EXIT_INPUT, EXIT_OK, print_error, print_json, vocabulary_of


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "check", help="validate .hltl spec files",
        description="Parse and check hierarchical specs against the rules of H-LTL_f; "
        "print each spec's hierarchy with levels, leaves and formula lengths.")
    parser.add_argument("files", nargs="+", metavar="FILE", help=".hltl spec files")
    add_vocabulary_options(parser)
    parser.add_argument("--json", action="store_true", help="machine-readable output")
    parser.set_defaults(handler=run)


def add_vocabulary_options(parser: argparse.ArgumentParser) -> None:
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--vocabulary", metavar="P,Q,...", type=_vocabulary,
                       help="the known atomic propositions; others are errors")
    group.add_argument("--world", metavar="WORLD", type=_world,
                       help="take the known atomic propositions from a world: a bundled name (office) or a file")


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
    reports = [_check_file(path, vocabulary, show=not args.json) for path in args.files]
    if args.json:
        print_json(reports[0] if len(reports) == 1 else reports)
    return EXIT_OK if all(r["ok"] for r in reports) else EXIT_INPUT


def _check_file(path: str, vocabulary, show: bool) -> dict:
    from grammar import HltlError, analyse

    try:
        analysis = analyse(read_text(path), path, vocabulary)
    except HltlError as error:
        analysis_errors = error.diagnostics
        spec = None
    else:
        analysis_errors, spec = analysis.diagnostics, analysis.spec
    if show and analysis_errors:
        print_error(HltlError(analysis_errors))
    elif show:
        _print_tree(path, spec)
    return summary(path, spec, analysis_errors)


def summary(path: str, spec, diagnostics) -> dict:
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
    }


def _print_tree(path: str, spec) -> None:
    from rich.console import Console
    from rich.markup import escape
    from rich.tree import Tree

    from grammar import length
    from grammar.printer import to_unicode

    def label(name: str) -> str:
        kind = "leaf" if spec.is_leaf(name) else "composite"  # the app's word too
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

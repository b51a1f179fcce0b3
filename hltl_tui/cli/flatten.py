"""``hltl flatten FILE``: print the spec with (some of) its composite nodes flattened."""

from __future__ import annotations

from hltl.tui.cli.common import EXIT_OK


SUMMARY = "flatten a hierarchical spec into standard formulas"
DETAILS = ("Collapse the subtrees of the given composite nodes (default: the whole spec) "
           "into leaves, as the paper derives its standard formulas. Prints the resulting spec in "
           "the .hltl format, so the output can be checked or compiled again.")


def arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE")
    parser.add_argument("--nodes", metavar="A,B", help="composite specs to flatten (default: the root)")
    parser.add_argument("--unicode", action="store_true", help="print with Unicode operators")
    parser.add_argument("--expand", action="store_true", help="expand macros in the output")


def run(args) -> int:
    from hltl.grammar.check import load_spec_file
    from hltl.grammar.flatten import flatten

    spec = load_spec_file(args.file)
    nodes = [n.strip() for n in args.nodes.split(",") if n.strip()] if args.nodes else None
    result = flatten(spec, nodes)
    flat = result.spec
    if args.expand:
        from dataclasses import replace

        flat = replace(flat, definitions=tuple(replace(d, formula=flat.formula(d.name))
                                               for d in flat.definitions), macros=())
    for note in result.notes:
        print(f"# {note}")
    print(flat.to_text("unicode" if args.unicode else "ascii"), end="")
    return EXIT_OK

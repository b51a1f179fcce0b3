"""``hltl explain``: every spec of a file read in plain English, the hierarchy from the root down.

    hltl explain FILE [--spec NAME] [--world W] [--json]
    hltl explain --formula "F a & G !b"

Names are read by their kind in the file's world (its ``@world`` line, or ``--world``).
"""

from __future__ import annotations

from hltl_tui.cli.common import EXIT_OK, print_json


SUMMARY = "read specs in plain English"
DETAILS = ("Read every spec of FILE (or one formula) in English: patterns of the library by "
           "their names, anything else operator by operator, never more or less than the formula says.")


def arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", nargs="?", help="a .hltl spec")
    parser.add_argument("--formula", metavar="TEXT", help="read this formula instead of a file")
    parser.add_argument("--spec", metavar="NAME", help="only this spec of FILE")
    parser.add_argument("--world", metavar="WORLD", help="read names as this world's (overrides @world)")
    parser.add_argument("--json", action="store_true", help='a list of {"spec", "english"}')


def run(args) -> int:
    if (args.file is None) == (args.formula is None):
        args._parser.error("give either FILE or --formula TEXT")
    if args.formula is not None and args.spec:
        args._parser.error("--spec needs FILE, not --formula")
    readings = _formula(args) if args.formula is not None else _file(args)
    if args.json:
        print_json([r.as_dict() for r in readings])
    else:
        for reading in readings:
            print(reading.english if reading.spec is None else f"{reading.spec}: {reading.english}")
    return EXIT_OK


def _formula(args):
    from grammar import parse_formula
    from grammar.authoring.english import Reading, read_formula

    vocabulary = None
    if args.world:
        from planner.vocabulary import vocabulary as of_world
        from planner.world_format import find_world

        vocabulary = of_world(find_world(args.world))
    return (Reading(None, read_formula(parse_formula(args.formula), vocabulary)),)


def _file(args):
    from grammar import Diagnostic, HltlError, SpecError
    from grammar.authoring.english import read_spec
    from grammar.check import did_you_mean
    from grammar.textfile import read_text
    from planner.vocabulary import check_spec_text

    checked = check_spec_text(read_text(args.file), args.file, world=args.world)
    if not checked.ok:
        raise SpecError(checked.analysis.diagnostics)
    spec = checked.analysis.spec
    readings = read_spec(spec, checked.choice.vocabulary)
    if args.spec is None:
        return readings
    if args.spec not in spec.names:
        raise HltlError(Diagnostic(f"no spec named '{args.spec}'{did_you_mean(args.spec, spec.names)} "
                                   f"(specs: {', '.join(spec.names)})", args.file))
    return tuple(r for r in readings if r.spec == args.spec)

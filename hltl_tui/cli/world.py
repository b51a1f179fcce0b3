"""``hltl world generate``: bigger office floors for planning at scale.

    hltl world generate --wings 2x2 [-o FILE]

Writes a world file (``hltl.planner.floorplan``): the office's wing repeated across and
down, desks and meeting rooms numbered on, the first wing as in the office.
"""

from __future__ import annotations

import sys

from hltl.tui.cli.common import EXIT_OK, EXIT_USAGE


SUMMARY = "make world files (bigger office floors)"
DETAILS = "Make world files for the planner."


def arguments(parser) -> None:
    commands = parser.add_subparsers(dest="world_command", metavar="generate")
    generate = commands.add_parser(
        "generate", help="an office floor of several wings",
        description="Write an office floor of COLUMNSxROWS wings, each laid out like the paper's office "
        "(desks and meeting rooms numbered on; the first wing keeps the office's names).")
    generate.add_argument("--wings", default="2x2", metavar="COLUMNSxROWS",
                          help="wings across and down (default 2x2: four times the office)")
    generate.add_argument("-o", "--out", metavar="FILE", help="write here instead of to standard output")
    generate.set_defaults(handler=_generate)


def _generate(args) -> int:
    from pathlib import Path

    from hltl.planner.floorplan import floor_yaml, parse_wings

    try:
        columns, rows = parse_wings(args.wings)
    except ValueError as error:
        print(f"hltl world generate: {error}", file=sys.stderr)
        return EXIT_USAGE
    text = floor_yaml(columns, rows)
    if args.out:
        Path(args.out).write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)
    return EXIT_OK

"""What ``hltl example``, ``equiv`` and ``hierarchize`` share: their operands, world and limits.

Not a command itself: formulas and spec files read against a world's vocabulary, the
``--world``/``--timeout``/``--max-states`` options, and letters printed as people read them.
"""

from __future__ import annotations

import argparse

from grammar.check import load_spec_file
from hltl_tui.cli.common import positive_int, positive_seconds

EXIT_NONE = 3  # no answer: no example exists, or the limits were met before deciding


def add_file_or_formula(parser: argparse.ArgumentParser, file_help: str) -> None:
    """``FILE`` or ``--formula TEXT`` (checked by ``common.file_or_formula``), and ``--json``."""
    parser.add_argument("file", metavar="FILE", nargs="?", help=file_help)
    parser.add_argument("--formula", metavar="TEXT", help="a formula instead of a file")
    parser.add_argument("--json", action="store_true", help="machine-readable output")


def add_world_and_limits(parser: argparse.ArgumentParser, timeout: float) -> None:
    parser.add_argument("--world", metavar="WORLD", type=_non_empty,
                        help="a world file or bundled world (office): letters are what one robot's "
                        "step can produce, and propositions must be the world's")
    parser.add_argument("--timeout", type=positive_seconds, default=timeout, metavar="S",
                        help=f"stop after S seconds (default {timeout:g})")
    parser.add_argument("--max-states", type=positive_int, default=100_000, metavar="N",
                        help="stop an automaton or a search above N states (default 100000)")


def _non_empty(value: str) -> str:
    if not value.strip():
        raise argparse.ArgumentTypeError("is empty; give a world file or a bundled world's name")
    return value


def world_of(args):
    from planner.world_format import find_world

    return find_world(args.world) if args.world else None


def limits_of(args):
    from planner.reasoning import Limits

    return Limits(seconds=args.timeout, max_states=args.max_states)


def read_formula(text: str, world=None):
    """The formula ``text``; with a world, a proposition it does not know is an input error."""
    from grammar import Diagnostic, HltlError, parse_formula
    from grammar.check import did_you_mean

    formula = parse_formula(text)
    if world is not None:
        from grammar import formula as f

        unknown = sorted(f.atoms(formula) - world.propositions)
        if unknown:
            hint = did_you_mean(unknown[0], world.propositions)
            raise HltlError(Diagnostic(f"unknown proposition '{unknown[0]}' in world "
                                       f"'{world.name}'{hint}", "<formula>"))
    return formula


def read_spec(path: str, world=None):
    return load_spec_file(path, None if world is None else world.propositions)


def spec_named(spec, name: str | None, path: str) -> str:
    """``name`` (default: the root), which must be one of the spec's."""
    from grammar import Diagnostic, HltlError

    if name is None:
        return spec.root
    if name not in spec.names:
        raise HltlError(Diagnostic(f"no spec named '{name}' (specs: {', '.join(spec.names)})", path))
    return name


def letter_text(letter) -> str:
    return "{" + ", ".join(sorted(letter)) + "}"


def trace_data(trace) -> list[list[str]] | None:
    return None if trace is None else [sorted(letter) for letter in trace]

"""What ``hltl example``, ``equiv`` and ``hierarchize`` share: their operands, world and limits.

Not a command itself: formulas and spec files read against a world's vocabulary, the
``--world``/``--timeout``/``--max-states`` options, and letters printed as people read them.
"""

from __future__ import annotations

import argparse

from hltl.tui.cli.common import positive_int, positive_seconds

EXIT_NONE = 3  # no answer: no example exists, or the limits were met before deciding


def add_file_or_formula(parser: argparse.ArgumentParser, file_help: str) -> None:
    """``FILE`` or ``--formula TEXT`` (checked by ``common.file_or_formula``), and ``--json``."""
    parser.add_argument("file", metavar="FILE", nargs="?", help=file_help)
    parser.add_argument("--formula", metavar="TEXT", help="a formula instead of a file")
    parser.add_argument("--json", action="store_true", help="machine-readable output")


def add_world_and_limits(parser: argparse.ArgumentParser, timeout: float) -> None:
    parser.add_argument("--world", metavar="WORLD", type=_non_empty,
                        help="a world file or bundled world (office), or none: letters are what one "
                        "robot's step can produce, and propositions must be the world's (default: a "
                        "file's @world line)")
    parser.add_argument("--timeout", type=positive_seconds, default=timeout, metavar="S",
                        help=f"stop after S seconds (default {timeout:g})")
    parser.add_argument("--max-states", type=positive_int, default=100_000, metavar="N",
                        help="stop an automaton or a search above N states (default 100000)")


def _non_empty(value: str) -> str:
    if not value.strip():
        raise argparse.ArgumentTypeError("is empty; give a world file or a bundled world's name")
    return value


def world_of(args):
    """The ``--world`` given: a bundled name or a world file; ``none`` (or nothing) is no world."""
    return world_named(args.world)


def world_named(value: str | None):
    """The world ``value`` names on the command line, as ``hltl check --world`` reads it."""
    if not value:
        return None
    from hltl.planner.world_check import choose_world

    return choose_world("", "<command line>", world=value).world


def vocabulary_named(value: str | None):
    """The names and kinds of the world ``value`` (``--world``), or None without one."""
    world = world_named(value)
    if world is None:
        return None
    from hltl.planner.world_check import vocabulary

    return vocabulary(world)


def budget_of(args):
    """The budget ``--timeout`` and ``--max-states`` give, counted from now."""
    from hltl.grammar.budget import Budget

    return Budget(args.timeout, args.max_states)


def read_formula(text: str, world=None):
    """The formula ``text``; with a world, a proposition it does not know is an input error."""
    from hltl.grammar import Diagnostic, HltlError, parse_formula
    from hltl.grammar.check import did_you_mean

    formula = parse_formula(text)
    if world is not None:
        from hltl.grammar import formula as f

        unknown = sorted(f.atoms(formula) - world.propositions)
        if unknown:
            hint = did_you_mean(unknown[0], world.propositions)
            raise HltlError(Diagnostic(f"unknown proposition '{unknown[0]}' in world "
                                       f"'{world.name}'{hint}", "<formula>"))
    return formula


def read_spec(path: str, world: str | None = None):
    """The spec in ``path``, checked as ``hltl check`` checks it: against ``world`` (``--world``),
    else its ``@world`` line; what ``hltl check`` refuses is refused here too."""
    from hltl.grammar import SpecError
    from hltl.grammar.textfile import read_text
    from hltl.planner.world_check import check_spec_text

    checked = check_spec_text(read_text(path), str(path), world=world)
    if not checked.ok:
        raise SpecError(checked.analysis.diagnostics)
    return checked.analysis.spec, checked.choice


def spec_named(spec, name: str | None, path: str) -> str:
    """``name`` (default: the root), which must be one of the spec's."""
    from hltl.grammar import Diagnostic, HltlError
    from hltl.grammar.check import did_you_mean

    if name is None:
        return spec.root
    if name not in spec.names:
        raise HltlError(Diagnostic(f"no spec named '{name}'{did_you_mean(name, spec.names)} "
                                   f"(specs: {', '.join(spec.names)})", path))
    return name


def letter_text(letter) -> str:
    return "{" + ", ".join(sorted(letter)) + "}"


def trace_data(trace) -> list[list[str]] | None:
    return None if trace is None else [sorted(letter) for letter in trace]

"""State, time and repeat limits on the command line: one validator each, shared by every command."""

from __future__ import annotations

import argparse
import json

import pytest

from hltl.tui.cli import main
from hltl.tui.cli.common import positive_int, positive_seconds

SPEC = "samples/specs/scenario3.hltl"
COMMANDS = {  # a command line each option is given to
    "automaton": ["automaton", "--formula", "F a"],
    "compare": ["compare", SPEC],
    "plan": ["plan", "samples/scenarios/scenario1.yaml"],
    "bench": ["bench", "automata", "--quick"],
    "check": ["check", SPEC],
    "example": ["example", SPEC],
    "equiv": ["equiv", SPEC, SPEC],
    "hierarchize": ["hierarchize", SPEC],
}
COUNTS = [("automaton", "--max-states"), ("compare", "--max-states"), ("plan", "--robots"),
          ("bench", "--repeat"), ("bench", "--big-repeat"), ("example", "--max-states"),
          ("equiv", "--max-states"), ("hierarchize", "--max-states")]
SECONDS = [("automaton", "--timeout"), ("compare", "--timeout"), ("plan", "--timeout"),
           ("bench", "--limit"), ("check", "--lint-timeout"), ("example", "--timeout"),
           ("equiv", "--timeout"), ("hierarchize", "--timeout")]


def _usage_error(capsys, argv: list[str]) -> str:
    """The one-line message of a command line argparse refuses (exit 2)."""
    assert main(argv) == 2
    return capsys.readouterr().err.strip().splitlines()[-1]


@pytest.mark.parametrize("command, option", COUNTS)
@pytest.mark.parametrize("value", ["0", "-3", "2.5", "many"])
def test_a_count_below_one_or_not_whole_is_a_usage_error(capsys, command, option, value):
    message = _usage_error(capsys, [*COMMANDS[command], option, value])
    assert message.startswith(f"hltl {command}: error: argument {option}: ")
    assert "at least 1" in message or "not a whole number" in message


@pytest.mark.parametrize("command, option", SECONDS)
@pytest.mark.parametrize("value", ["0", "-1", "nan", "inf", "soon"])
def test_seconds_not_positive_and_finite_are_a_usage_error(capsys, command, option, value):
    message = _usage_error(capsys, [*COMMANDS[command], option, value])
    assert message.startswith(f"hltl {command}: error: argument {option}: ")
    assert "positive number of seconds" in message or "not a number" in message


def test_the_validators_return_the_value():
    assert positive_int("1") == 1 and positive_int("100000") == 100_000
    assert positive_seconds("0.25") == 0.25 and positive_seconds("8") == 8.0
    with pytest.raises(argparse.ArgumentTypeError):
        positive_seconds("-0.0")


def test_sensible_limits_are_used(capsys):
    assert main(["automaton", "--formula", "F a & F b", "--max-states", "5", "--timeout", "2.5",
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["states"] == 4
    assert main(["automaton", "--formula", "F a & F b & F c", "--max-states", "1"]) == 1
    assert "> 1 states (stopped by the state limit" in capsys.readouterr().err
    assert main(["compare", SPEC, "--max-states", "50", "--timeout", "30", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["A_std"]["states"] is None and row["A_std"]["states_reached"] == 50
    assert row["A_std"]["stopped_by"] == "states"

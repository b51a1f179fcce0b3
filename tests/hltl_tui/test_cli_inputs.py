"""Bad command-line inputs: each is refused with a clear message, never run as something else."""

from __future__ import annotations

import json

import pytest

from hltl.tui.cli.common import print_json
from tests.cli import hltl


def _strict(text: str):
    """json.loads that refuses NaN and Infinity, as other JSON readers do."""
    def refuse(constant):
        raise ValueError(f"{constant} is not JSON")

    return json.loads(text, parse_constant=refuse)


def test_print_json_writes_nan_and_infinities_as_null(capsys):
    print_json({"mean": float("nan"), "standard": float("inf"), "rows": [1.5, (float("-inf"),)]})
    assert _strict(capsys.readouterr().out) == {"mean": None, "standard": None, "rows": [1.5, [None]]}


@pytest.mark.parametrize("option, value", [("--vocabulary", ""), ("--vocabulary", " , "), ("--world", "")])
def test_an_empty_vocabulary_is_a_usage_error_not_the_check_turned_off(option, value):
    result = hltl("check", "samples/specs/scenario1.hltl", option, value, check_rc=2)
    assert f"argument {option}:" in result.stderr
    assert "names no propositions" in result.stderr or "is empty" in result.stderr


def test_a_misspelt_key_in_a_trace_file_is_refused_not_run_without_it(tmp_path):
    trace = tmp_path / "t.yaml"
    trace.write_text("steps:\n  - [{labels: a, lef: phi2_1}]\n")
    result = hltl("eval", "samples/specs/expressiveness.hltl", "--trace", str(trace), check_rc=1)
    assert "not satisfied" not in result.stdout
    assert "t.yaml:2:18: error: steps[0][0]: unknown key 'lef' (did you mean 'leaf'?)" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("command", [
    ("check", "samples/specs/flat1.hltl"), ("plan", "samples/specs/scenario1.hltl"),
    ("example", "--formula", "F d5"), ("explain", "--formula", "F d5"), ("pattern", "avoid", "l=d5"),
])
def test_a_misspelt_world_on_the_command_line_gets_a_did_you_mean(command):
    result = hltl(*command, "--world", "offce", check_rc=1)
    assert "Traceback" not in result.stderr
    assert result.stderr.startswith("offce: error: no bundled world 'offce'; did you mean 'office'? "
                                    "(bundled: office, office_2x2; or a world file)"), result.stderr

"""Bad command-line inputs: each is refused with a clear message, never run as something else."""

from __future__ import annotations

import json

from hltl_tui.cli.common import print_json


def _strict(text: str):
    """json.loads that refuses NaN and Infinity, as other JSON readers do."""
    def refuse(constant):
        raise ValueError(f"{constant} is not JSON")

    return json.loads(text, parse_constant=refuse)


def test_print_json_writes_nan_and_infinities_as_null(capsys):
    print_json({"mean": float("nan"), "standard": float("inf"), "rows": [1.5, (float("-inf"),)]})
    assert _strict(capsys.readouterr().out) == {"mean": None, "standard": None, "rows": [1.5, [None]]}

"""Trace files for ``hltl eval``: a misspelt key is an error, not a run with that key left out."""

from __future__ import annotations

import pytest

from hltl.grammar.errors import HltlError
from hltl.grammar.trace_file import read_trace

LEAVES = ("phi2_1", "phi2_2")


@pytest.mark.parametrize("text, where, words", [
    ("steps:\n  - [{labels: [a], lef: phi2_1}]\n", (2, 20), "unknown key 'lef'; did you mean 'leaf'?"),
    ("steps:\n  - [{label: a, leaf: phi2_1}]\n", (2, 7), "unknown key 'label'; did you mean 'labels'?"),
    ("trce: [[a]]\n", (1, 1), "unknown key 'trce'; did you mean 'trace'?"),
    ("steps: [[{labels: a}]]\nwhen: now\n", (2, 1), "unknown key 'when' (expected trace, steps)"),
    ("steps: [[{labels: a}]]\ntrace: [[a]]\n", (2, 1), "give 'trace' or 'steps', not both"),
])
def test_unknown_keys_are_refused_where_they_are_written(text, where, words):
    with pytest.raises(HltlError) as info:
        read_trace(text, "t.yaml", LEAVES)
    (diagnostic,) = info.value.diagnostics
    assert (diagnostic.line, diagnostic.column) == where and words in diagnostic.message


def test_spec_still_names_the_leaf_as_plan_json_writes_it():
    trace = read_trace("steps: [[{labels: [a], spec: phi2_1}]]\n", "t.yaml", LEAVES)
    assert trace.sequence[0][0].leaf == "phi2_1"

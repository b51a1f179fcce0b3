"""Edits for the author: where a formula goes at the cursor, a new task wired into its parent."""

from __future__ import annotations

import pytest

from hltl.grammar import analyse, load_spec
from hltl.grammar.authoring.edits import definition_at, insertion, new_task
from hltl.grammar.authoring.fixes import apply
from hltl.grammar.authoring.patterns import instantiate, pattern

DELIVER = instantiate(pattern("deliver"), {"from": "p", "to": "d10", "action": "carry"})


def test_the_definition_under_the_cursor():
    text = "# a note\nroot = F a\na = F (x &\n  y)\n\nb = F z\n"
    assert [definition_at(text, row) for row in range(6)] == [None, "root", "a", "a", None, "b"]


def test_a_formula_is_parenthesised_only_after_other_formula_text():
    visit = instantiate(pattern("visit"), {"l": ("a", "b")})
    assert insertion("task = ", (0, 7), visit) == "F a & F b"
    assert insertion("task = G c -> ", (0, 14), visit) == "(F a & F b)"
    assert insertion("task = G c & ", (0, 13), DELIVER) == "F (p & (carry U (d10 & X !carry)))"


@pytest.mark.parametrize("text, row, parent", [
    ("L1: root = F a & F b\nL2: a = F d5\n    b = F g\n", 1, "root"),      # a leaf: its parent
    ("L1: root = F a & F b\nL2: a = F d5\n    b = F g  # g\n", 0, "root"),  # the root itself
    ("root = F a\na = F d5", 1, "root"),                                   # no newline at the end
])
def test_a_new_task_is_wired_into_the_parent_and_the_file_checks(text, row, parent):
    fix, name = new_task(text, load_spec(text), row, DELIVER)
    fixed = apply(text, fix)
    spec = analyse(fixed).spec
    assert spec is not None and spec.parent(name) == parent and name == "task"
    assert fixed.rstrip().endswith("task = F (p & (carry U (d10 & X !carry)))")


def test_a_new_task_beside_a_single_leaf_gets_a_new_root_over_both():
    text = "L1: a = F d5\n"
    fix, name = new_task(text, load_spec(text), 0, DELIVER)
    fixed = apply(text, fix)
    spec = analyse(fixed).spec
    assert spec is not None and spec.children(spec.root) == ("a", name)
    assert fixed.startswith("L1: root = F a & F task\nL2: a = F d5\n")

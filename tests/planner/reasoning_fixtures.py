"""Shared by the reasoning tests: a small world, sample specs, brute-force trace enumeration."""

from __future__ import annotations

import itertools
from pathlib import Path

from hltl.grammar import formula as f
from hltl.grammar import load_spec
from hltl.grammar.semantics import StateSpec, holds, satisfies
from hltl.planner import parse_world
from hltl.planner.reasoning.alphabet import letter_key

SPECS = Path(__file__).resolve().parents[2] / "samples" / "specs"

# Three cells in a row and two between them: desks d1, d2 and a garbage room g at the right
# end; 'dispose' may start only in g (so never next to d1); the one group cannot carry.
LAB = """\
name: lab
grid:
  - "*.*.*"
regions:
  d1: [[1, 1]]
  d2: [[3, 1]]
  g: [[5, 1]]
actions:
  initial_mode: x
  transitions:
    - [x, carry, c]
    - [c, carry, c]
    - [x, dispose, x]
  only_in:
    dispose: [g]
groups:
  movers: [dispose]
"""


def lab_world(groups: str = "movers: [dispose]"):
    return parse_world(LAB.replace("movers: [dispose]", groups), filename="lab.yaml")


def sample(name: str):
    path = SPECS / f"{name}.hltl"
    return load_spec(path.read_text(encoding="utf-8"), str(path))


def all_letters(atoms) -> list[frozenset[str]]:
    atoms = sorted(atoms)
    subsets = (frozenset(c) for n in range(len(atoms) + 1) for c in itertools.combinations(atoms, n))
    return sorted(subsets, key=letter_key)


def least_trace(accepts, letters, max_length: int):
    """The first non-empty trace (shortest, then letter by letter) ``accepts`` takes, or None."""
    for length in range(1, max_length + 1):
        for trace in itertools.product(letters, repeat=length):
            if accepts(list(trace)):
                return trace
    return None


def least_satisfying(formula: f.Formula, letters, max_length: int, violating: bool = False):
    return least_trace(lambda t: holds(formula, t) != violating, letters, max_length)


def run_satisfies(spec, steps, root: str | None = None) -> bool:
    """``hltl.grammar.semantics.satisfies`` on a run of one state-specification per instant."""
    formulas = {n: spec.formula(n) for n in spec.names}
    children = {n: spec.children(n) for n in spec.names}
    sequence = [[StateSpec(step.letter, step.spec)] for step in steps]
    return satisfies(formulas, children, root or spec.root, sequence)

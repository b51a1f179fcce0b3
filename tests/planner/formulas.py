"""Hypothesis strategies for LTL_f formulas and traces (shared by the automata tests)."""

from __future__ import annotations

from hypothesis import strategies as st

from hltl.grammar import formula as f

ATOMS = ("a", "b", "c")

_UNARY = (f.Not, f.Next, f.WeakNext, f.Eventually, f.Always)
_BINARY = (f.Until, f.Release, f.WeakUntil, f.Implies, f.Equiv)


def formulas(atoms=ATOMS, max_leaves: int = 12, constants: bool = True):
    """Random formulas over ``atoms`` using every operator of the language."""
    leaves = [st.sampled_from([f.Atom(a) for a in atoms])]
    if constants:
        leaves.append(st.sampled_from([f.TRUE, f.FALSE, f.LAST]))
    base = st.one_of(*leaves)

    def extend(children):
        return st.one_of(
            st.builds(lambda op, x: op(x), st.sampled_from(_UNARY), children),
            st.builds(lambda op, x, y: op(x, y), st.sampled_from(_BINARY), children, children),
            st.builds(lambda xs: f.And(tuple(xs)), st.lists(children, min_size=2, max_size=3)),
            st.builds(lambda xs: f.Or(tuple(xs)), st.lists(children, min_size=2, max_size=3)),
        )

    return st.recursive(base, extend, max_leaves=max_leaves)


def traces(atoms=ATOMS, max_size: int = 7):
    """Random finite traces (the empty one included) over ``atoms``."""
    letter = st.frozensets(st.sampled_from(atoms))
    return st.lists(letter, max_size=max_size)


_TASKS = (  # mission patterns of the office scenarios, over literals x and y
    lambda x, y: f.Eventually(x),
    lambda x, y: f.Eventually(f.And((x, f.Eventually(y)))),
    lambda x, y: f.Always(f.Implies(x, y)),
    lambda x, y: f.Until(x, y),
    lambda x, y: f.Eventually(f.And((x, f.Next(y)))),
    lambda x, y: f.Eventually(f.And((x, f.Until(y, f.Not(y))))),
)


def task_conjunctions(atoms=("a", "b", "c", "d"), max_tasks: int = 4):
    """Conjunctions of task patterns: automata with some structure (random formulas mostly
    collapse to a few states), like the flat scenarios in small."""
    literal = st.builds(lambda a, positive: f.Atom(a) if positive else f.Not(f.Atom(a)),
                        st.sampled_from(atoms), st.booleans())
    task = st.builds(lambda pattern, x, y: pattern(x, y), st.sampled_from(_TASKS), literal, literal)
    return st.lists(task, min_size=2, max_size=max_tasks).map(lambda xs: f.And(tuple(xs)))

"""Formula nodes: hash-consed, immutable, with the helpers the other modules share."""

from __future__ import annotations

import gc
import pickle

import pytest

from hltl.grammar import formula as f
from hltl.grammar import parse_formula


def test_equal_formulas_are_the_same_object():
    make = lambda: f.Until(f.Not(f.Atom("a")), f.And((f.Atom("b"), f.Eventually(f.Atom("c")))))
    assert make() is make()
    assert parse_formula("!a U (b & F c)") is make()


def test_the_intern_table_is_weak():
    key = (f.Atom, ("only_here_for_this_test",))
    node = f.Atom("only_here_for_this_test")
    assert f._TABLE.get(key) is node
    del node
    gc.collect()
    assert f._TABLE.get(key) is None


def test_nodes_are_immutable():
    node = f.Atom("a")
    with pytest.raises(AttributeError):
        node.name = "b"


def test_pickling_keeps_sharing():
    node = parse_formula("F (a & X b)")
    assert pickle.loads(pickle.dumps(node)) is node


def test_constructors_reject_non_formulas():
    with pytest.raises(TypeError):
        f.Not("a")
    with pytest.raises(TypeError):
        f.And((f.Atom("a"),))


def test_helpers():
    node = parse_formula("F (a & X b) & G (a -> c)")
    assert f.atoms(node) == {"a", "b", "c"}
    assert f.conjuncts(node) == (parse_formula("F (a & X b)"), parse_formula("G (a -> c)"))
    assert f.substitute(node, {"a": f.TRUE}) is parse_formula("F (true & X b) & G (true -> c)")
    order = list(f.subformulas(node))
    assert order[-1] is node and len(order) == len(set(order))
    assert all(order.index(child) < order.index(n) for n in order for child in n.children)

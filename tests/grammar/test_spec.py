"""The spec model: the hierarchy tree, levels, leaves, paths and printing."""

from __future__ import annotations

from hltl.grammar import load_spec
from tests.conftest import ROOT


def scenario3():
    return load_spec((ROOT / "samples/specs/scenario3.hltl").read_text(), "scenario3.hltl")


def test_tree_queries():
    spec = scenario3()
    assert spec.root == "phi1_1"
    assert spec.children("phi1_1") == ("phi2_1", "phi2_2", "phi2_3")
    assert spec.leaves == ("phi2_2", "phi2_3", "phi3_1", "phi3_2", "phi3_3")
    assert spec.parent("phi3_2") == "phi2_1" and spec.parent("phi1_1") is None
    assert spec.level("phi3_3") == 3 and spec.depth == 3
    assert spec.path_to_root("phi3_1") == ("phi3_1", "phi2_1", "phi1_1")
    order = spec.post_order()
    assert order[-1] == "phi1_1" and order.index("phi3_1") < order.index("phi2_1")


def test_networkx_tree():
    tree = scenario3().tree
    assert tree.number_of_nodes() == 7 and tree.number_of_edges() == 6
    assert tree.nodes["phi3_1"] == {"level": 3, "leaf": True}


def test_to_text_reads_back_to_the_same_spec():
    spec = scenario3()
    for notation in ("ascii", "unicode"):
        again = load_spec(spec.to_text(notation))
        assert again.names == spec.names
        assert all(again.formula(n) is spec.formula(n) for n in spec.names)

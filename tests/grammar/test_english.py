"""English readings: the bundled specs and the study's formulas read as written down by hand,
and random formulas read without error and without losing or inventing a name."""

from __future__ import annotations

import re

import pytest
import yaml
from hypothesis import given

from hltl.grammar import formula as f
from hltl.grammar import load_spec
from hltl.grammar.authoring.english import read_formula, read_spec
from hltl.grammar.authoring.patterns import instantiate, recognise
from hltl.grammar.parser import parse_formula
from tests.conftest import ROOT, SPECS
from tests.grammar.strategies import formulas

EXPECTED = yaml.safe_load((ROOT / "tests" / "grammar" / "data" / "readings.yaml").read_text(encoding="utf-8"))


def study_formulas():
    """(key, form, text) of every formula of the bundled study, keyed as in readings.yaml."""
    from hltl.studies.study_file import bundled_study

    for item in bundled_study().items:
        pairs = item.forms or (((item.form, item.formula),) if item.formula else ())
        for form, text in pairs:
            yield (item.id if item.id.endswith(f".{form}") else f"{item.id}.{form}"), form, text


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.stem)
def test_every_bundled_spec_reads_as_written_by_hand(path):
    from hltl.planner.world_check import check_spec_text

    checked = check_spec_text(path.read_text(encoding="utf-8"), str(path))
    found = {r.spec: r.english for r in read_spec(checked.analysis.spec, checked.choice.vocabulary)}
    assert found == EXPECTED["samples"][path.stem]


def test_every_formula_of_the_study_reads_as_written_by_hand():
    found = {}
    for key, form, text in study_formulas():
        if form == "hierarchical":
            found[key] = {r.spec: r.english for r in read_spec(load_spec(text))}
        else:
            found[key] = read_formula(parse_formula(text))
    assert found == EXPECTED["study"]


def test_the_hierarchy_is_read_from_the_root_down():
    spec = load_spec((ROOT / "samples" / "specs" / "scenario12.hltl").read_text())
    assert [r.spec for r in read_spec(spec)] == ["phi1_1", "phi2_1", "phi3_1", "phi3_2", "phi2_2", "phi3_3",
                                                  "phi3_4", "phi3_5"]


def test_the_issues_examples():
    assert read_formula(parse_formula("F phi2_1 & F phi2_2"), specs={"phi2_1", "phi2_2"}) == \
        "Do *phi2_1* and *phi2_2*, in any order."
    assert read_formula(parse_formula("F (p & carry U (d10 & X !carry))")).startswith("Deliver from p to d10 with carry")


NAMES = ("a", "b", "c", "d5", "carry")


def _named(text: str) -> set[str]:
    return set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text)) & set(NAMES)


@given(formulas(atom_names=NAMES, max_leaves=10))
def test_any_formula_is_read_without_error_and_names_exactly_its_propositions(formula):
    reading = read_formula(formula)
    assert reading and reading.endswith(".")
    assert _named(reading) == f.atoms(formula)


@given(formulas(atom_names=NAMES, max_leaves=10))
def test_the_recogniser_only_fires_on_the_filled_template(formula):
    for node in f.subformulas(formula):
        match = recognise(node)
        if match is not None:
            assert instantiate(match.pattern, dict(match.values)) is node

"""Semantic warnings: every kind on a fixture, the most basic kind only, none on the samples."""

from __future__ import annotations

from dataclasses import replace

import pytest

from hypothesis import given

from hltl.grammar import Definition, Spec, load_spec
from hltl.grammar.budget import Budget, Stopped
from hltl.planner import bundled_world
from hltl.planner.automata import clear_cache
from hltl.planner.reasoning.examples import example
from hltl.planner.reasoning.lint import KINDS, LINT_BUDGET, lint, notes
from tests.planner.formulas import formulas
from tests.planner.reasoning_fixtures import SPECS, lab_world, sample

OFFICE = bundled_world("office")


def kinds(text: str, world=None, **options) -> list[tuple[str, str, int, int]]:
    spec = load_spec(text, "t.hltl")
    return [(w.spec, w.kind, w.line, w.column) for w in lint(spec, world=world, source=text, **options)]


@pytest.mark.parametrize("text, world, expected", [
    ("s = F (y & !y)", None, [("s", "unsatisfiable", 1, 1)]),
    ("s = F (y & !y)", OFFICE, [("s", "unsatisfiable", 1, 1)]),  # the most basic kind only
    ("s = F (d5 & d7)", OFFICE, [("s", "unsatisfiable-in-world", 1, 1)]),
    ("s = F (dispose & k)", OFFICE, [("s", "unsatisfiable-in-world", 1, 1)]),
    ("s = F (d1 & carry & X (d1 & carry))", lab_world(), [("s", "unreachable-by-team", 1, 1)]),
    ("s = G (x | !x)", None, [("s", "valid", 1, 1)]),
    ("s = F (x & X y) & F x", None, [("s", "redundant-conjunct", 1, 19)]),
    ("s = G !a & F b\n  & G !a", None, [("s", "redundant-conjunct", 2, 5)]),  # the repeat, not both
    ("s = F (g & dispose) & G (carry -> !d2)", lab_world(), [("s", "vacuous", 1, 23)]),
    ("s = F (x & ((y & !y) -> z))", None, [("s", "vacuous", 1, 5)]),
    # issue 21, section 2: a leaf that completes at once; every implication shape; a valid conjunct
    ("r = F a & F guard\na = F x\nguard = G (y -> !z)", None, [("guard", "completes-immediately", 3, 1)]),
    ("s = G (carry -> !public)", OFFICE, [("s", "completes-immediately", 1, 1)]),
    ("s = F x & F (y & (!(b & !b) | z))", None, [("s", "vacuous", 1, 11)]),
    ("s = F d5 & G (!(d5 & d7) | F camera)", OFFICE, [("s", "vacuous", 1, 12)]),
    ("s = F d5 & (d5 & d7 -> F camera)", OFFICE, [("s", "vacuous", 1, 13)]),
    ("s = F d5 & G (d5 & X d7 -> F camera)", OFFICE, [("s", "vacuous", 1, 12)]),  # on the world's moves
    ("s = F x & G (x | !x)", None, [("s", "valid", 1, 11)]),  # not "implied by conjunct 1"
    ("s = F x & G (!(a & !a) | F c)", None, [("s", "valid", 1, 11)]),
])
def test_every_kind_on_a_fixture(text, world, expected):
    assert kinds(text, world) == expected


# issue 21, section 3: what passes letter by letter but no run of the world allows (`hltl plan`
# answers infeasible for each of these one-leaf files)
@pytest.mark.parametrize("text, because", [
    ("s = F (d5 & X d7)", "d7 is 8 steps from d5, and it is asked for at the instant after d5 "
                          "(its least trace letter by letter, from instant 0: {} {d5} {d7})"),
    ("s = F (g & dispose) & G !carrybin", "'dispose' needs mode 'bf' first, which only 'carrybin' leads into"),
    ("s = F (m1 & photo) & G !camera", "'photo' needs mode 'a' first, which only 'camera' leads into"),
    ("s = d5", "it asks for {d5} at instant 0, when no robot works yet"),
])
def test_a_leaf_no_run_of_the_world_satisfies(text, because):
    (warning,) = lint(load_spec(text, "t.hltl"), world=OFFICE)
    assert (warning.kind, warning.spec) == ("unsatisfiable-in-world", "s")
    assert warning.message.startswith("no run the world 'office' allows satisfies 's': " + because)


def test_in_a_hierarchy_another_leaf_may_leave_the_robot_ready():
    """A leaf entered after other leaves' work starts from any state that work can leave (here
    mode bf at g, after a_task's carrybin): `hltl plan` solves this, so nothing is reported."""
    text = "r = F (a_task & X F b_task)\na_task = F (carrybin & g)\nb_task = F (g & dispose) & G !carrybin"
    assert kinds(text, OFFICE) == []


def test_a_run_no_single_group_can_make_is_unreachable_by_the_team():
    two = lab_world("movers: [dispose]\n  carriers: [carry]")
    text = "s = F (d2 & carry & F (g & dispose))"  # in order: no decomposition state between them
    (warning,) = lint(load_spec(text), world=two)
    assert warning.kind == "unreachable-by-team"
    assert warning.message == ("no run of the robot groups of 'lab' satisfies 's': 'movers' lacks 'carry'; "
                               "'carriers' lacks 'dispose', and a robot takes over from another only at a "
                               "decomposition state")
    assert kinds("s = F (d2 & carry) & F (g & dispose)", two) == []  # either order: they take over
    assert kinds(text, lab_world("movers: all")) == []


def test_warnings_say_what_and_where():
    text = "r = F a & F b\na = F x & G !y & F (x & X z)\nb = F q\n  & G !y & F x"
    found = lint(load_spec(text, "t.hltl"), source=text)
    (warning,) = found
    assert (warning.severity, warning.spec, warning.kind) == ("warning", "a", "redundant-conjunct")
    assert warning.message == ("conjunct 1 'F x' is implied by conjunct 3 'F (x & X z)'; "
                               "without it 'a' means the same")
    assert warning.as_dict() == {"line": 2, "column": 5, "message": warning.message, "fixes": [],
                                 "spec": "a", "kind": "redundant-conjunct"}
    assert warning.render().splitlines()[1:] == ["    a = F x & G !y & F (x & X z)", "        ^"]


def test_a_redundant_conjunct_names_only_the_conjuncts_it_needs():
    found = lint(load_spec("s = F a & G b & F c & F (a & X c)"))
    assert [w.column for w in found] == [5, 17]
    assert all("implied by conjunct 4 'F (a & X c)';" in w.message for w in found)


def test_world_kinds_are_for_leaves_and_vacuity_uses_the_team():
    text = "r = F a & F b\na = F (d1 & X X d2)\nb = F (g & dispose) & G (carry -> !d2)"
    assert kinds(text, lab_world()) == [("b", "vacuous", 3, 23)]
    assert kinds(text, lab_world("movers: all")) == []


def test_a_check_past_its_limit_is_skipped_and_says_which_limit():
    clear_cache()  # built automata are reused whatever the limits
    (warning,) = lint(load_spec("s = F (x & X y) & G (z -> X w)"), budget=Budget(max_states=1))
    assert warning.kind == "skipped" and "the state limit (1 states)" in warning.message
    with pytest.raises(Stopped) as stop:
        lint(load_spec("s = F x"), budget=Budget(cancel=lambda: True))
    assert stop.value.cancelled


def test_kinds_are_the_issues_list():
    assert KINDS == ("unsatisfiable", "unsatisfiable-in-world", "unreachable-by-team", "valid",
                     "completes-immediately", "redundant-conjunct", "vacuous", "skipped")


def test_a_leaf_that_needs_something_to_happen_does_not_complete_immediately():
    assert kinds("r = F a & F b\na = F x & G (y -> !z)\nb = F y") == []
    assert kinds("s = F a | G !b") == [("s", "completes-immediately", 1, 1)]  # {} satisfies G !b


def test_a_safety_conjunct_in_a_leaf_with_siblings_gets_an_information_note():
    text = "r = F a & F b\na = F x & G !y\nb = F y"
    (note,) = notes(load_spec(text, "t.hltl"), text)
    assert (note.severity, note.spec, note.kind, note.line, note.column) == ("note", "a", "ends-with-leaf", 2, 11)
    assert note.message == "'G !y' binds only until 'a' completes (Alg. 1), not while 'b' goes on"
    assert notes(load_spec("a = F x & G !y")) == () and kinds(text) == []  # a note, not a warning


# Which bundled samples get the note (the paper's scenarios keep safety constraints in leaves)
NOTED = {"scenario1": ["phi2_1"], "scenario1_seq": ["phi2_1"], "scenario2": ["phi2_1", "phi2_2", "phi2_3"],
         "scenario2_seq": ["phi2_1", "phi2_2", "phi2_3"], "scenario3": ["phi2_2", "phi3_1", "phi3_2", "phi3_3"],
         "scenario3_seq": ["phi2_2", "phi3_1", "phi3_2", "phi3_3"],
         "scenario12": ["phi3_1", "phi3_3", "phi3_4", "phi3_5"],
         "scenario13": ["phi3_1", "phi3_4", "phi4_1", "phi4_2", "phi4_3"],
         "scenario23": ["phi3_1", "phi3_2", "phi3_3", "phi3_5", "phi4_1", "phi4_2", "phi4_3"],
         **{name: ["phi3_1", "phi3_3", "phi3_4", "phi3_5", "phi3_7", "phi4_1", "phi4_2", "phi4_3"]
            for name in ("scenario123", "scenario1or2and3", "scenario1or2or3")}}


def test_the_bundled_scenarios_that_get_the_ends_with_leaf_note():
    found = {p.stem: sorted({n.spec for n in notes(sample(p.stem))}) for p in sorted(SPECS.glob("*.hltl"))}
    assert {name: specs for name, specs in found.items() if specs} == NOTED


@pytest.mark.parametrize("name", [p.stem for p in sorted(SPECS.glob("*.hltl"))])
def test_no_bundled_sample_gets_a_warning(name):
    spec = sample(name)
    roomy = replace(LINT_BUDGET, seconds=30.0)  # all take well under the default; not on a busy machine
    assert lint(spec, budget=roomy) == ()
    if spec.atoms <= OFFICE.propositions:
        assert lint(spec, world=OFFICE, budget=roomy) == ()


@given(formulas(max_leaves=6))
def test_the_spec_kinds_agree_with_examples(formula):
    warnings = lint(Spec((Definition("s", formula, 1, 1),)))
    found = {w.kind for w in warnings}
    assert ("unsatisfiable" in found) == (example(formula).reason == "unsatisfiable")
    if "unsatisfiable" not in found:  # the spec valid, not one conjunct of it
        spec_valid = any(w.kind == "valid" and w.message.startswith("every trace") for w in warnings)
        assert spec_valid == (example(formula, violating=True).reason == "valid")
    assert found <= set(KINDS) - {"unsatisfiable-in-world", "unreachable-by-team", "skipped"}


@pytest.mark.slow
@pytest.mark.parametrize("text, infeasible", [
    ("s = F (d5 & X d7)", True),
    ("s = F (g & dispose) & G !carrybin", True),
    ("s = F (m1 & photo) & G !camera", True),
    ("r = F (a_task & X F b_task)\na_task = F (carrybin & g)\nb_task = F (g & dispose) & G !carrybin", False),
])
def test_the_world_kinds_agree_with_the_planner(text, infeasible):
    """What the lint reports on the world's moves `hltl plan` finds no plan for, and what it lets
    pass (a leaf entered in the state other leaves' work left the robot in) it solves."""
    from hltl.planner import PlanOptions, make_problem, plan, robots_at

    spec = load_spec(text)
    problem = make_problem(OFFICE, spec, robots_at(OFFICE, OFFICE.sample_starts(2, 0)))
    result = plan(problem, PlanOptions(timeout=60.0))
    assert result.status == ("infeasible" if infeasible else "solved")
    assert bool(lint(spec, world=OFFICE)) == infeasible


def test_findings_are_remembered_and_placed_where_the_spec_now_is():
    """The language server lints the same specs on every keystroke: the second time is read back,
    at the positions of the text as it is now."""
    text = "r = F a & F guard\na = F (x & X y) & F x\nguard = G (y -> !z)"
    first = kinds(text)
    assert first == [("a", "redundant-conjunct", 2, 19), ("guard", "completes-immediately", 3, 1)]
    assert kinds("# a line above\n" + text) == [(n, k, line + 1, column) for n, k, line, column in first]


def test_a_cancelled_lint_leaves_nothing_behind():
    text = "s = F (cancelled & X y) & F cancelled"  # a formula of its own: not remembered yet
    with pytest.raises(Stopped):
        kinds(text, budget=Budget(seconds=1.0, max_states=50_000, cancel=lambda: True))
    assert kinds(text, budget=Budget(seconds=1.0, max_states=50_000)) == [("s", "redundant-conjunct", 1, 27)]

"""The benchmark families (hltl.planner.bench.families) across the range: our minimal sizes
against MONA's where it finishes, our automata against ``hltl.grammar.semantics`` on random
traces at every size, the fold orders and the symbolic count against the explicit one.

Quick tests use small sizes; the slow ones take two formulas per family at the 60 s limit.
"""

from __future__ import annotations

import os
import random
import shutil

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hltl.grammar import formula as f
from hltl.grammar import semantics
from hltl.grammar.budget import Budget
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import ltlf_to_dfa
from hltl.planner.automata import terms as t
from hltl.planner.automata.compose import ORDERS, fold
from hltl.planner.automata.conjunction import minimal_size
from hltl.planner.automata.construction import Construction
from hltl.planner.automata.implication import implies
from hltl.planner.automata.minimise import minimise
from hltl.planner.automata.mtbdd import Manager
from hltl.planner.automata.progression import explore
from hltl.planner.bench import families
from hltl.planner.bench.families import CASES, counter, gf, instances, rc, u
from tests.planner.formulas import formulas

SMALL = [gf(n) for n in (1, 2, 4, 6)] + [u(n) for n in (1, 2, 5, 8)] + [counter(n) for n in (1, 2, 3)] + [
    rc(length, m, seed) for length in (3, 5) for m in (4, 10) for seed in range(2)]
HAVE_MONA = shutil.which("mona") is not None
if not HAVE_MONA and os.environ.get("HLTL_REQUIRE_MONA"):
    pytest.fail("HLTL_REQUIRE_MONA is set but mona is not on PATH", pytrace=False)
needs_mona = pytest.mark.skipif(not HAVE_MONA, reason="mona not on PATH (apt-get install mona)")


def random_traces(formula: f.Formula, rng: random.Random, count: int = 40, longest: int = 10):
    atoms = sorted(f.atoms(formula))
    letter = lambda: frozenset(a for a in atoms if rng.random() < 0.5)  # noqa: E731
    return [[letter() for _ in range(rng.randint(0, longest))] for _ in range(count)]


def agrees_with_semantics(formula: f.Formula, rng: random.Random, count: int = 40) -> None:
    dfa = ltlf_to_dfa(formula)
    for word in random_traces(formula, rng, count):
        assert dfa.accepts(word) == semantics.holds(formula, word), (formula, word)


def parts_of(formula: f.Formula, work: Construction):
    term = t.nnf(formula)
    return [minimise(explore(c, work), work) for c in (term.args if term.op == t.OP_AND else (term,))]


# --- the generators ---------------------------------------------------------------------------

def test_families_are_deterministic_by_seed_and_parse():
    assert rc(6, 20, 3) == rc(6, 20, 3)
    assert len({rc(6, 20, seed).text for seed in range(10)}) == 10
    for instance in SMALL + [counter(10), gf(16), u(20), rc(10, 40, 0)]:
        assert isinstance(parse_formula(instance.text), f.Formula), instance.name


def test_shapes_of_the_deterministic_families():
    assert gf(3).text == "G p1 & F p2 & F p3"
    assert u(3).text == "p1 U (p2 U (p3))"
    assert f.atoms(parse_formula(counter(4).text)) == {"inc", *(f"b{i}" for i in range(4)),
                                                        *(f"c{i}" for i in range(4))}
    assert [i.size for i in instances("gf", (2, 5))] == [2, 5]
    with pytest.raises(ValueError, match="unknown family"):
        instances("nim", (2,))


def test_random_conjunctions_draw_the_cases_over_m_variables():
    assert len(CASES) >= 12
    for name, template in CASES.items():
        assert isinstance(parse_formula(template), f.Formula), name
    instance = rc(10, 7, 1)
    formula = parse_formula(instance.text)
    assert isinstance(formula, f.And) and len(formula.operands) >= 10
    assert f.atoms(formula) <= {f"p{i}" for i in range(1, 8)}
    with pytest.raises(ValueError, match="below 4"):
        rc(3, 3, 0)


# --- our automata on every size against the independent evaluator -----------------------------

@pytest.mark.parametrize("instance", SMALL, ids=lambda i: i.name)
def test_small_instances_agree_with_semantics(instance):
    agrees_with_semantics(parse_formula(instance.text), random.Random(instance.name))


def test_minimal_sizes_of_the_deterministic_families():
    """GF(n): 2^(n-1) live states; U(n): n (from n = 2); an n-bit counter: 2^(n+1) (MONA's counts too, in
    the benchmark's run: 2^(n+1) + 1 with the sink)."""
    assert [ltlf_to_dfa(parse_formula(gf(n).text)).num_states for n in (1, 3, 6)] == [1, 4, 32]
    assert [ltlf_to_dfa(parse_formula(u(n).text)).num_states for n in (2, 4, 12)] == [2, 4, 12]
    assert [ltlf_to_dfa(parse_formula(counter(n).text)).num_states for n in (1, 2)] == [4, 8]


def test_nested_untils_explore_only_their_minimal_states():
    """Implied disjuncts are absorbed: progression of U(n) reaches n states, not 2^(n-1)."""
    work = Construction(Manager())
    assert explore(t.nnf(parse_formula(u(14).text)), work).size == 14


# --- implication ------------------------------------------------------------------------------

@settings(max_examples=100, deadline=None)
@given(formulas(max_leaves=5), formulas(max_leaves=5), st.randoms(use_true_random=False))
def test_syntactic_implication_is_sound(left, right, rng):
    """Whenever ``implies`` says so, no trace (the empty one included) satisfies one but not
    the other; the pairs ``x`` / ``y U x`` make sure some examples do imply."""
    for c, d in ((left, right), (left, f.Until(right, left)), (left, f.Or((right, f.Eventually(left))))):
        if implies(t.nnf(c), t.nnf(d)):
            for word in [[]] + random_traces(f.And((c, d)), rng, 30, 6):
                assert not semantics.holds(c, word) or semantics.holds(d, word), (c, d, word)


def test_implication_recognises_the_shapes_of_progression():
    a, b, x = (t.lit(n) for n in "abx")
    inner = t.mk_until(b, x)
    assert implies(inner, t.mk_until(a, inner)) and implies(x, t.mk_until(a, inner))
    assert implies(t.mk_until(a, x), t.mk_eventually(x))
    assert not implies(t.mk_eventually(x), t.mk_until(a, x))
    assert not implies(t.mk_always(x), t.mk_until(a, t.mk_always(x)))  # G x holds on the empty suffix


# --- the fold orders and the symbolic count ---------------------------------------------------

@pytest.mark.parametrize("instance", [rc(6, 8, s) for s in range(3)] + [counter(3), gf(5)], ids=lambda i: i.name)
def test_every_order_gives_the_minimal_automaton(instance):
    formula = parse_formula(instance.text)
    expected = ltlf_to_dfa(formula).num_states
    for order in ORDERS:
        work = Construction(Manager())
        assert fold(parts_of(formula, work), work, order).size == expected, order


@pytest.mark.parametrize("instance", SMALL + [gf(10), counter(4), rc(8, 10, 5)], ids=lambda i: i.name)
def test_symbolic_count_equals_the_explicit_one(instance):
    formula = parse_formula(instance.text)
    dfa = ltlf_to_dfa(formula)
    size = minimal_size(formula, symbolic_from=1)  # every product symbolic
    assert (size.states, size.complete) == (dfa.num_states, dfa.complete()[0])
    assert size.method == ("symbolic" if isinstance(formula, f.And) else "explicit")


@settings(max_examples=40, deadline=None)
@given(st.integers(3, 6), st.integers(4, 12), st.integers(0, 10_000))
def test_symbolic_count_on_random_conjunctions(length, variables, seed):
    formula = parse_formula(rc(length, variables, seed).text)
    dfa = ltlf_to_dfa(formula)
    size = minimal_size(formula, symbolic_from=1)
    assert (size.states, size.complete) == (dfa.num_states, dfa.complete()[0])


def test_symbolic_count_past_the_explicit_reach():
    """GF(24): 2^23 minimal states, counted without numbering them."""
    size = minimal_size(parse_formula(gf(24).text), Budget(seconds=30))
    assert (size.states, size.complete, size.method) == (2 ** 23, 2 ** 23 + 1, "symbolic")


# --- against MONA -----------------------------------------------------------------------------

@pytest.mark.mona
@needs_mona
@pytest.mark.parametrize("instance", [gf(4), u(6), counter(2), rc(4, 10, 0), rc(5, 20, 1)],
                         ids=lambda i: i.name)
def test_small_instances_sizes_equal_monas(instance):
    from hltl.planner.bench.mona import run_mona

    formula = parse_formula(instance.text)
    theirs = run_mona(formula, 10.0)
    assert theirs.status == "solved", theirs
    assert ltlf_to_dfa(formula).complete()[0] == theirs.states


# --- two formulas per family at the 60 s limit ------------------------------------------------

SLOW = [gf(16), gf(20), u(20), u(30), counter(9), counter(10), rc(10, 40, 0), rc(10, 20, 1)]


@pytest.mark.slow  # over 2 s: make test-slow
@pytest.mark.parametrize("instance", SLOW, ids=lambda i: i.name)
def test_big_instances_within_the_limit(instance):
    """Solved within 60 s; sizes equal MONA's where it finishes in 20 s; where the automaton
    is explicit, it agrees with the semantics on random traces."""
    from hltl.planner.bench.mona import available, run_mona

    formula = parse_formula(instance.text)
    size = minimal_size(formula, Budget(seconds=60))
    if available():
        theirs = run_mona(formula, 20.0)
        if theirs.status == "solved":
            assert size.complete == theirs.states
    if size.method == "explicit":
        agrees_with_semantics(formula, random.Random(instance.name), count=20)
    assert families.instances(instance.family, (instance.size,), seed=instance.seed,
                              variables=instance.variables or 20)[0].text == instance.text


# --- the benchmark's command ------------------------------------------------------------------

@pytest.mark.slow  # over 2 s (a fresh process per formula): make test-slow
def test_bench_families_writes_formulas_rows_and_plot(tmp_path, capsys):
    import csv

    from hltl.tui.cli import main

    assert main(["bench", "automata", "--family", "u", "--size", "2,3", "--no-mona", "--out", str(tmp_path)]) == 0
    rows = list(csv.DictReader(open(tmp_path / "u-seed0.csv", encoding="utf-8")))
    assert [(r["name"], r["ours_status"], r["ours_states"]) for r in rows] == [("u-2", "solved", "3"),
                                                                               ("u-3", "solved", "4")]
    assert (tmp_path / "u-seed0.formulas").read_text(encoding="utf-8").splitlines()[1] == "u-3\tp1 U (p2 U (p3))"
    assert (tmp_path / "u-seed0.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("args,message", [
    (["--family", "gf"], "--family needs --size"),
    (["--family", "gf", "--size", "3-1"], "sizes must be whole numbers"),
    (["--family", "random-conjunction", "--size", "3", "--vars", "3"], "at least 4"),
])
def test_bench_families_usage_errors(args, message, capsys):
    from hltl.tui.cli import main

    assert main(["bench", "automata", *args]) == 2
    assert message in capsys.readouterr().err

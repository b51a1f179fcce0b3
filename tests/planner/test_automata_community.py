"""The community's benchmark files (samples/benchmarks/community, WhiteMech's finite-synthesis-datasets):
read in Lydia's syntax, classified by path, and sized as MONA sizes them."""

from __future__ import annotations

import os
import random
import shutil
from pathlib import Path

import pytest

from hltl.grammar import formula as f
from hltl.grammar import semantics
from hltl.grammar.parser import parse_formula
from hltl.planner.automata import ltlf_to_dfa
from hltl.planner.bench.community import classify, from_files

SAMPLE = Path(__file__).resolve().parents[2] / "samples" / "benchmarks" / "community"
HAVE_MONA = shutil.which("mona") is not None
if not HAVE_MONA and os.environ.get("HLTL_REQUIRE_MONA"):
    pytest.fail("HLTL_REQUIRE_MONA is set but mona is not on PATH", pytrace=False)


@pytest.mark.parametrize("path,expected", [
    ("Random/Lydia/case_07_50/03.ltlf", ("rc-lydia", 7)),
    ("Random/Syft/syft_2/004.ltlf", ("rc-syft", 2)),
    ("Single-Counter/single/counter_15.ltlf", ("counter", 15)),
    ("Double-Counter/double/counters_01.ltlf", ("double-counter", 1)),
    ("Nim/nim_1/nim_1_3.ltlf", ("nim", 1)),
    ("Elsewhere/x.ltlf", ("elsewhere", 0)),
])
def test_paths_name_the_family_and_size(path, expected):
    assert classify(path) == expected


def test_the_shipped_sample_reads_whole():
    todo = from_files(SAMPLE)
    by_family: dict[str, list[int]] = {}
    for instance in todo:
        by_family.setdefault(instance.family, []).append(instance.size)
        assert parse_formula(instance.text) is not None  # printed back in our syntax
    assert by_family["gf"] == list(range(1, 21)) and by_family["u"] == list(range(1, 21))
    assert sorted(set(by_family["rc-lydia"])) == list(range(4, 11))
    assert {"counter", "double-counter", "nim", "rc-syft"} <= set(by_family)
    assert len({i.name for i in todo}) == len(todo)  # names are the files' (and lines') paths
    assert [i.size for i in from_files(SAMPLE, sizes=(3,))] == [3, 3]  # gf 3, u 3


def test_x_bang_is_strong_and_a_bare_x_weak_as_lydia_writes_them(tmp_path):
    (tmp_path / "a.ltlf").write_text("G (p -> X[!] q) && (r -> X s)", encoding="utf-8")
    (instance,) = from_files(tmp_path)
    assert parse_formula(instance.text) == parse_formula("G (p -> X q) & (r -> N s)")


def test_a_folder_without_formulas_is_an_error(tmp_path):
    (tmp_path / "x.part").write_text(".inputs: a\n.outputs: b\n", encoding="utf-8")
    with pytest.raises(ValueError, match="no benchmark formulas"):
        from_files(tmp_path)


SMALL = ["Patterns/GFand/gfand:5", "Patterns/Uright/uright:6", "Double-Counter/double/counters_01",
         "Random/Lydia/case_04_50/01", "Random/Lydia/case_04_50/02", "Random/Lydia/case_06_50/04",
         "Nim/nim_1/nim_1_3"]  # 17.7 kB: MONA reads it once ltlf2dfa's comment line is dropped


@pytest.mark.mona
@pytest.mark.skipif(not HAVE_MONA, reason="mona not on PATH (apt-get install mona)")
@pytest.mark.parametrize("name", SMALL)
def test_small_community_formulas_size_as_mona_does(name):
    from hltl.planner.bench.mona import run_mona

    (instance,) = [i for i in from_files(SAMPLE) if i.name == name]
    formula = parse_formula(instance.text)
    theirs = run_mona(formula, 30.0)
    assert theirs.status == "solved", theirs
    dfa = ltlf_to_dfa(formula)
    assert dfa.complete()[0] == theirs.states
    rng = random.Random(name)
    atoms = sorted(f.atoms(formula))
    for _ in range(30):
        word = [frozenset(a for a in atoms if rng.random() < 0.5) for _ in range(rng.randint(0, 8))]
        assert dfa.accepts(word) == semantics.holds(formula, word), word


@pytest.mark.slow  # a fresh process per formula: make test-slow
def test_bench_files_writes_formulas_rows_and_plot(tmp_path):
    import csv

    from hltl.tui.cli import main

    folder = tmp_path / "in"
    (folder / "Random" / "Lydia" / "case_04_50").mkdir(parents=True)
    (folder / "Random" / "Lydia" / "case_04_50" / "02.ltlf").write_text(
        (SAMPLE / "Random" / "Lydia" / "case_04_50" / "02.ltlf").read_text(encoding="utf-8"), encoding="utf-8")
    (folder / "notes.part").write_text(".inputs: p164\n", encoding="utf-8")
    out = tmp_path / "out"
    assert main(["bench", "automata", "--files", str(folder), "--no-mona", "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "community.csv", encoding="utf-8")))
    assert [(r["family"], r["size"], r["name"], r["ours_status"]) for r in rows] == [
        ("rc-lydia", "4", "Random/Lydia/case_04_50/02", "solved")]
    assert (out / "community.png").read_bytes()[:4] == b"\x89PNG"


def test_bench_files_usage_errors(tmp_path, capsys):
    from hltl.tui.cli import main

    assert main(["bench", "automata", "--files", str(tmp_path)]) == 2
    assert "no *.ltlf files" in capsys.readouterr().err
    assert main(["bench", "automata", "--files", str(SAMPLE), "--family", "gf", "--size", "2"]) == 2
    assert "not both" in capsys.readouterr().err


# --- counters past MONA's reach ---------------------------------------------------------------

def single_counter(n: int) -> str:
    """The Single-Counter family's n-bit file, as its generator writes it (checked against the two
    files of the sample below): the counter starts at its inputs, counts `inc` through a carry chain,
    and must overflow to zero if `inc` comes at least every second instant."""
    parts = [f"((counter{i} <-> initcounter{i}))" for i in range(n)]
    parts.append("(G (carry0 <-> inc))")
    parts += [f"(G (carry{i} <-> (counter{i - 1} && carry{i - 1})))" for i in range(1, n)]
    parts += [f"(G ((X[!] counter{i} -> !(counter{i} <-> carry{i})) && (X[!] !counter{i} -> (counter{i} <-> carry{i}))))"
              for i in range(n)]
    parts.append("((G ((!inc -> X[!] inc)) -> F (" + " && ".join(f"!counter{i}" for i in range(n)) + ")))")
    return " && ".join(parts)


@pytest.mark.parametrize("bits", [9, 15])
def test_the_single_counter_generator_writes_the_communitys_files(bits):
    path = SAMPLE / "Single-Counter" / "single" / f"counter_{bits:02d}.ltlf"
    assert single_counter(bits) == path.read_text(encoding="utf-8")


@pytest.mark.mona
@pytest.mark.skipif(not HAVE_MONA, reason="mona not on PATH (apt-get install mona)")
def test_single_counters_grow_as_mona_counts_them():
    """MONA's minimal sizes of the 1- to 9-bit counters are 3 * 2^n, and ours equal them: the law
    the 15-bit test below holds ours to, past MONA's memory."""
    from hltl.grammar.budget import Budget
    from hltl.planner.automata.conjunction import minimal_size
    from hltl.planner.bench.mona import run_mona

    for bits in range(1, 10):
        formula = parse_formula(single_counter(bits), syntax="spot")
        theirs = run_mona(formula, 30.0)
        assert theirs.status == "solved" and theirs.states == 3 * 2 ** bits, (bits, theirs)
        assert minimal_size(formula, Budget(seconds=60)).complete == theirs.states, bits


@pytest.mark.slow  # 25 s here: make test-slow
def test_the_15_bit_counter_within_the_limit():
    """Past 12 bits (issue 25: untested before): the community's 15-bit counter, which MONA cannot
    build in 8 GB, sized within 60 s at 3 * 2^15 as MONA's law for 1-9 bits says."""
    from hltl.grammar.budget import Budget
    from hltl.planner.automata.conjunction import minimal_size

    formula = parse_formula(single_counter(15), syntax="spot")
    assert minimal_size(formula, Budget(seconds=60)).complete == 3 * 2 ** 15


# --- two files per family at the 60 s limit ---------------------------------------------------

SLOW = ["Random/Lydia/case_07_50/03", "Random/Lydia/case_09_50/02", "Random/Syft/syft_2/002",
        "Random/Syft/syft_2/004", "Single-Counter/single/counter_09", "Double-Counter/double/counters_01",
        "Nim/nim_1/nim_1_3", "Patterns/GFand/gfand:20", "Patterns/Uright/uright:20"]


@pytest.mark.slow  # about a minute in all: make test-slow
@pytest.mark.parametrize("name", SLOW)
def test_community_files_within_the_limit(name):
    """Solved within 60 s; sizes equal MONA's where it finishes in 20 s (MONA in a child process
    capped at 8 GB, as the benchmark runs it); an explicit automaton agrees with the semantics."""
    from hltl.grammar.budget import Budget
    from hltl.planner.automata.conjunction import minimal_size
    from hltl.planner.bench.automata_families import _mona, in_child
    from hltl.planner.bench.mona import available

    (instance,) = [i for i in from_files(SAMPLE) if i.name == name]
    formula = parse_formula(instance.text)
    size = minimal_size(formula, Budget(seconds=60))
    if available():
        theirs = in_child(_mona, (instance.text, 20.0), 20.0)
        if theirs.get("status") == "solved":
            assert size.complete == theirs["states"], (name, theirs)
    if size.method == "explicit":
        rng = random.Random(name)
        atoms = sorted(f.atoms(formula))
        dfa = ltlf_to_dfa(formula)
        for _ in range(20):
            word = [frozenset(a for a in atoms if rng.random() < 0.5) for _ in range(rng.randint(0, 8))]
            assert dfa.accepts(word) == semantics.holds(formula, word), word


# --- the symbolic count within its time limit -------------------------------------------------

def test_the_symbolic_count_gives_the_same_sizes_in_its_child_process():
    """With a time limit the symbolic count runs in a forked child (conjunction._symbolic_within):
    the same sizes as in-process; a spent limit stops (the slow test below stops inside the child)."""
    from hltl.grammar.budget import Budget, Stopped
    from hltl.planner.automata.conjunction import minimal_size
    from hltl.planner.bench.families import counter, gf, rc

    methods = set()
    for instance in (gf(12), gf(14), counter(6), rc(8, 10, 5)):
        formula = parse_formula(instance.text)
        inside, forked = minimal_size(formula), minimal_size(formula, Budget(seconds=60))
        assert forked == inside, instance.name
        methods.add(forked.method)
    assert "symbolic" in methods
    with pytest.raises(Stopped) as stop:
        minimal_size(parse_formula(gf(12).text), Budget(seconds=1e-9))
    assert stop.value.reason == "time"


@pytest.mark.slow  # 3 s: make test-slow
def test_the_limit_holds_on_a_long_cudd_call():
    """A Lydia conjunction of nine bounded responses: one CUDD call of its equivalence runs for
    seconds, so in-process it came back 14 s past a 10 s limit; now within the limit + 1 s."""
    import time

    from hltl.grammar.budget import Budget, Stopped
    from hltl.planner.automata.conjunction import minimal_size

    (instance,) = [i for i in from_files(SAMPLE) if i.name == "Random/Lydia/case_09_50/05"]
    started = time.perf_counter()
    with pytest.raises(Stopped):
        minimal_size(parse_formula(instance.text), Budget(seconds=3))
    assert time.perf_counter() - started < 4

"""``hltl bench automata --family …``: the benchmark families against MONA, in the same run.

Each formula of :mod:`families` is compiled by us and by MONA (through ltlf2dfa, when both
are installed), one after the other, each in a fresh process under the same wall-time
limit (killed a few seconds past it, so a formula that does not stop cannot hold the run);
the rows say whether each solved it, in how long, the minimal complete DFA's states (the
sink included, MONA's count) and our peak memory.  Faces write the formulas, the CSV and a
PNG (:func:`report`); nothing here prints or picks a matplotlib backend.

The issue's goals (60 s per formula, this machine): GF(n) to n = 16, U(n) to 20, counters
to 10 bits, every random conjunction with L ≤ 10 that MONA solves and 80 % of RC(3..10, m ≤ 40).
"""

from __future__ import annotations

import csv
import multiprocessing
import statistics
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path

from hltl.planner.automata.conjunction import SYMBOLIC_FROM
from hltl.planner.bench.families import Instance

__all__ = ["Row", "Summary", "FamilyReport", "run_ours", "measure", "summarise", "report", "GOALS"]

GOALS = {"gf": 16, "u": 20, "counter": 10, "random-conjunction": 10}  # largest size to solve
# The community's random conjunctions (``community.from_files``) are held to the random conjunctions'
# goal; their double counters and Nim games have none (rows only).
GOAL_OF = {"rc-lydia": "random-conjunction", "rc-syft": "random-conjunction"}
RC_SHARE = 0.8  # of the random conjunctions to solve
_GRACE = 5.0  # seconds past the limit before a child that did not stop is killed
_MEMORY = 8 << 30  # bytes of address space a child may take (the machine is shared)


@dataclass(frozen=True)
class Row:
    family: str
    size: int
    seed: int
    variables: int
    name: str
    chars: int
    ours_status: str  # solved | timeout | stopped | killed | failed
    ours_s: float
    ours_states: int | None  # minimal complete DFA (sink included), as MONA counts
    ours_peak_mb: float | None
    ours_method: str | None  # explicit | symbolic, when solved
    mona_status: str  # solved | timeout | failed | skipped
    mona_s: float | None
    mona_states: int | None
    note: str = ""

    @property
    def equal(self) -> bool | None:
        """Whether the two sizes agree; None unless both solved."""
        if self.ours_states is None or self.mona_states is None:
            return None
        return self.ours_states == self.mona_states

    def as_dict(self) -> dict:
        return asdict(self) | {"equal": self.equal}


def run_ours(text: str, timeout: float, symbolic_from: int | None = SYMBOLIC_FROM) -> dict:
    """Parse ``text`` and size its minimal DFA under a ``timeout`` budget (``conjunction``:
    explicit, symbolic past ``symbolic_from`` pairs); the minimal complete size.  (Run in a
    child process: its peak memory is the compile's.)"""
    import resource

    from hltl.grammar.budget import Budget, Stopped
    from hltl.grammar.parser import parse_formula
    from hltl.planner.automata.conjunction import minimal_size

    minimal_size(parse_formula("a & b"), symbolic_from=1)  # parser, dd: loaded once per process, not timed
    started = time.perf_counter()
    try:
        size = minimal_size(parse_formula(text), Budget(seconds=timeout), symbolic_from=symbolic_from)
    except Stopped as stop:
        status = "timeout" if stop.reason == "time" else "stopped"
        return {"status": status, "seconds": time.perf_counter() - started, "states": None, "note": str(stop)}
    seconds = time.perf_counter() - started
    peak = max(resource.getrusage(who).ru_maxrss for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)) / 1024
    # (the symbolic count runs in a forked child under a time limit: conjunction._symbolic_within)
    return {"status": "solved", "seconds": seconds, "states": size.complete, "peak_mb": peak,
            "method": size.method}


def _child(connection, task, args) -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (_MEMORY, _MEMORY))
    try:
        connection.send(task(*args))
    except MemoryError:
        connection.send({"status": "failed", "note": "out of memory"})
    except Exception as error:  # reported in the row: one formula's failure must not end the run
        connection.send({"status": "failed", "note": f"{type(error).__name__}: {error}"[:200]})


def in_child(task, args: tuple, timeout: float) -> dict:
    """``task(*args)`` in a fresh process; {"status": "killed"} when it outlives ``timeout`` + grace."""
    context = multiprocessing.get_context("spawn")
    receive, send = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(send, task, args), daemon=True)
    started = time.perf_counter()
    process.start()
    send.close()
    try:
        if receive.poll(timeout + _GRACE):
            return receive.recv()
        return {"status": "killed", "seconds": time.perf_counter() - started}
    except EOFError:  # the child died (the memory limit, a signal)
        return {"status": "failed", "seconds": time.perf_counter() - started,
                "note": f"died, exit {process.exitcode}"}
    finally:
        if process.is_alive():
            process.kill()
        process.join()
        receive.close()


def _mona(text: str, timeout: float) -> dict:
    from hltl.grammar.parser import parse_formula
    from hltl.planner.bench.mona import run_mona

    run_mona(parse_formula("a"), timeout)  # ltlf2dfa's parser loads once per process, as ours
    return asdict(run_mona(parse_formula(text), timeout))


def measure(todo: list[Instance], *, timeout: float = 60.0, mona: bool = True, progress=None,
            symbolic_from: int | None = SYMBOLIC_FROM) -> list[Row]:
    """One row per instance: ours, then MONA's (``mona=False`` or not installed: skipped)."""
    from hltl.planner.bench.mona import available

    mona = mona and available()
    rows = []
    for k, instance in enumerate(todo, start=1):
        ours = in_child(run_ours, (instance.text, timeout, symbolic_from), timeout)
        theirs = in_child(_mona, (instance.text, timeout), timeout) if mona else {"status": "skipped"}
        if theirs.get("status") == "killed":
            theirs["status"] = "timeout"
        row = Row(instance.family, instance.size, instance.seed, instance.variables, instance.name,
                  len(instance.text), ours["status"], ours.get("seconds", timeout), ours.get("states"),
                  ours.get("peak_mb"), ours.get("method"), theirs["status"], theirs.get("seconds"), theirs.get("states"),
                  "; ".join(n for n in (ours.get("note", ""), theirs.get("note", "")) if n))
        rows.append(row)
        if progress is not None:
            progress(k, len(todo), row)
    return rows


@dataclass(frozen=True)
class Summary:
    """One family and size: solved counts, median and max times, sizes against MONA's."""

    family: str
    size: int
    total: int
    ours_solved: int
    ours_median_s: float | None  # over the formulas solved
    ours_max_s: float | None
    states: int | None  # largest minimal complete DFA solved
    mona_solved: int
    mona_median_s: float | None
    both: int  # solved by both
    equal: int  # of those, with equal sizes
    goal: bool | None  # the goal for this size (None: no goal set)

    @property
    def ok(self) -> bool:
        return self.equal == self.both and self.goal is not False

    def as_dict(self) -> dict:
        return asdict(self) | {"ok": self.ok}


def summarise(rows: list[Row]) -> list[Summary]:
    """Per family and size, in the order first met."""
    groups: dict[tuple[str, int], list[Row]] = {}
    for row in rows:
        groups.setdefault((row.family, row.size), []).append(row)
    out = []
    for (family, size), runs in groups.items():
        ours = [r.ours_s for r in runs if r.ours_status == "solved"]
        theirs = [r.mona_s for r in runs if r.mona_status == "solved"]
        both = [r for r in runs if r.equal is not None]
        out.append(Summary(family, size, len(runs), len(ours), _median(ours), max(ours, default=None),
                           max((r.ours_states for r in runs if r.ours_states is not None), default=None),
                           len(theirs), _median(theirs), len(both), sum(r.equal for r in both),
                           _goal(family, size, runs)))
    return out


def _goal(family: str, size: int, runs: list[Row]) -> bool | None:
    family = GOAL_OF.get(family, family)
    if family not in GOALS or size > GOALS[family]:
        return None
    solved = sum(r.ours_status == "solved" for r in runs)
    if family != "random-conjunction":
        return solved == len(runs)
    mona_only = any(r.mona_status == "solved" and r.ours_status != "solved" for r in runs)
    return not mona_only and solved >= RC_SHARE * len(runs)


def _median(values: list[float]) -> float | None:
    return statistics.median(values) if values else None


@dataclass(frozen=True)
class FamilyReport:
    rows: tuple[Summary, ...]
    runs: tuple[Row, ...]
    formulas: str
    csv: str
    plot: str

    @property
    def ok(self) -> bool:
        return all(s.ok for s in self.rows)

    def as_dict(self) -> dict:
        return {"rows": [s.as_dict() for s in self.rows], "formulas": self.formulas, "csv": self.csv,
                "plot": self.plot, "ok": self.ok}


def write_formulas(todo: list[Instance], path: Path) -> Path:
    """One line per formula: its name, a tab, its text (``parse_formula`` reads the text)."""
    path.write_text("".join(f"{i.name}\t{i.text}\n" for i in todo), encoding="utf-8")
    return path


def write_csv(rows: list[Row], path: Path) -> Path:
    names = [f.name for f in fields(Row)] + ["equal"]
    with open(path, "w", newline="", encoding="utf-8") as out:
        writer = csv.DictWriter(out, fieldnames=names)
        writer.writeheader()
        writer.writerows(r.as_dict() for r in rows)
    return path


def plot(rows: list[Row], path: Path) -> Path:
    """Time against size, ours and MONA's, one panel per family (unsolved at the limit, hollow);
    a ``Figure`` of its own, so no backend is chosen here."""
    from matplotlib.figure import Figure

    families = list(dict.fromkeys(r.family for r in rows))
    columns = min(len(families), 4)
    lines = -(-len(families) // columns)
    figure = Figure(figsize=(5 * columns, 4 * lines))
    axes = figure.subplots(lines, columns, squeeze=False).ravel()
    for ax in axes[len(families):]:
        ax.set_visible(False)
    for ax, family in zip(axes, families):
        mine = [r for r in rows if r.family == family]
        for label, status, seconds, marker in (("ours", "ours_status", "ours_s", "o"),
                                               ("MONA", "mona_status", "mona_s", "s")):
            solved = [r for r in mine if getattr(r, status) == "solved"]
            unsolved = [r for r in mine if getattr(r, status) not in ("solved", "skipped")]
            line = ax.scatter([r.size for r in solved], [getattr(r, seconds) for r in solved],
                              marker=marker, label=label)
            if unsolved:
                ax.scatter([r.size for r in unsolved], [getattr(r, seconds) or 0 for r in unsolved],
                           marker=marker, facecolors="none", edgecolors=line.get_facecolor(),
                           label=f"{label}: not solved")
        ax.set_yscale("log")
        ax.set_title(family)
        ax.set_xlabel("size (L for random conjunctions)")
        ax.set_ylabel("seconds")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    return path


def report(todo: list[Instance], rows: list[Row], out: Path, stem: str) -> FamilyReport:
    """The summaries, and the formulas, CSV and PNG written to ``out`` as ``stem``.*."""
    out.mkdir(parents=True, exist_ok=True)
    return FamilyReport(tuple(summarise(rows)), tuple(rows),
                        str(write_formulas(todo, out / f"{stem}.formulas")),
                        str(write_csv(rows, out / f"{stem}.csv")), str(plot(rows, out / f"{stem}.png")))

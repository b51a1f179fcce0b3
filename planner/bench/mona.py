"""MONA through ltlf2dfa, as the benchmarks' reference: the minimal DFA size of a formula.

ltlf2dfa translates LTL_f to a MONA program; we write that program to a file of our own
(ltlf2dfa's ``to_dfa`` writes one fixed file inside its package and stops MONA at 30 s) and
run ``mona -s -u`` under our own time limit, reading the state count from its statistics.
MONA's automaton is minimal and complete with one extra initial state (the one ltlf2dfa
drops), so ``states - 1`` is the minimal complete DFA's count: ours plus its sink.
Both ``ltlf2dfa`` (test dependency group) and the ``mona`` binary are optional.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass

from hltl.grammar import formula as f

__all__ = ["to_ltlf2dfa", "available", "MonaRun", "run_mona"]

# ltlf2dfa has no W: a W b = (a U b) | G a.  N is WX.
_UNARY = {f.Not: "!", f.Next: "X", f.WeakNext: "WX", f.Eventually: "F", f.Always: "G"}
_BINARY = {f.Until: "U", f.Release: "R", f.Implies: "->", f.Equiv: "<->"}
_CONSTANT = {f.TrueF: "true", f.FalseF: "false", f.Last: "last"}


def to_ltlf2dfa(node: f.Formula, names: dict[str, str]) -> str:
    """Fully parenthesised ltlf2dfa syntax; atoms renamed to p0, p1, ... (recorded in ``names``)."""
    if isinstance(node, f.Atom):
        return names.setdefault(node.name, f"p{len(names)}")
    if isinstance(node, f.Constant):
        return _CONSTANT[type(node)]
    if type(node) in _UNARY:
        return f"{_UNARY[type(node)]}({to_ltlf2dfa(node.operand, names)})"
    if isinstance(node, f.WeakUntil):
        a, b = to_ltlf2dfa(node.left, names), to_ltlf2dfa(node.right, names)
        return f"(({a}) U ({b})) | G({a})"
    if type(node) in _BINARY:
        a, b = to_ltlf2dfa(node.left, names), to_ltlf2dfa(node.right, names)
        return f"({a}) {_BINARY[type(node)]} ({b})"
    joiner = " & " if isinstance(node, f.And) else " | "
    return joiner.join(f"({to_ltlf2dfa(op, names)})" for op in node.operands)


def available() -> bool:
    """Whether MONA can be run: the ``mona`` binary on PATH and ltlf2dfa importable."""
    import importlib.util

    return shutil.which("mona") is not None and importlib.util.find_spec("ltlf2dfa") is not None


@dataclass(frozen=True)
class MonaRun:
    status: str  # solved | timeout | failed
    seconds: float  # translation and MONA together, wall time
    states: int | None  # the minimal complete DFA's states (sink included), when solved
    note: str = ""


def run_mona(formula: f.Formula, timeout: float) -> MonaRun:
    """MONA's minimal complete DFA size for ``formula``, within ``timeout`` seconds of wall time
    (MONA's whole process group is killed at the limit)."""
    from ltlf2dfa.base import MonaProgram
    from ltlf2dfa.parser.ltlf import LTLfParser

    started = time.perf_counter()
    program = MonaProgram(LTLfParser()(to_ltlf2dfa(formula, {}))).mona_program()
    if program.startswith("#"):  # ltlf2dfa's first line repeats the formula as a comment: one MONA token,
        program = program.split("\n", 1)[1]  # "too large, exceeds YYLMAX" past about 10 kB (Nim games)
    with tempfile.TemporaryDirectory(prefix="hltl-mona-") as folder:
        path = os.path.join(folder, "formula.mona")
        with open(path, "w", encoding="utf-8") as out:
            out.write(program)
        left = max(0.1, timeout - (time.perf_counter() - started))
        process = subprocess.Popen(["mona", "-s", "-u", path], stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, start_new_session=True)
        try:
            output, _ = process.communicate(timeout=left)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
            return MonaRun("timeout", time.perf_counter() - started, None)
    seconds = time.perf_counter() - started
    if process.returncode == 0 and "Formula is unsatisfiable" in output:
        return MonaRun("solved", seconds, 1)  # the sink alone (MONA adds no initial state then)
    found = re.findall(r"Automaton has (\d+) states? ", output)
    if process.returncode != 0 or not found:
        return MonaRun("failed", seconds, None, output.strip().splitlines()[-1][:200] if output.strip() else
                       f"exit {process.returncode}")
    return MonaRun("solved", seconds, int(found[-1]) - 1)

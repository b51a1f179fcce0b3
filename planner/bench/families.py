"""The LTL_f benchmark families of the synthesis literature, deterministic by seed.

So that we measure what the community measures (Lydia, MONA through ltlf2dfa):

* ``gf(n)``  = ``G p1 & F p2 & … & F pn``: its minimal DFA has 2^(n-1) live states;
* ``u(n)``   = ``p1 U (p2 U (… U pn))``;
* ``rc(L, m, seed)``: the conjunction of ``L`` basic cases drawn at random from :data:`CASES`,
  each case's variables replaced by distinct ones drawn from ``p1 … pm``;
* ``counter(n)``: an n-bit counter that starts at zero, counts each request ``inc`` with a
  carry chain (``c0 <-> inc``, ``c(i+1) <-> ci & bi``, bit ``i`` flips at the next instant
  exactly when ``ci``) and must reach all ones.

Every generator returns :class:`Instance` values (the family, its size, seed and text); the
text parses with ``hltl.grammar.parser.parse_formula``.  Nothing here compiles anything.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

__all__ = ["Instance", "CASES", "FAMILIES", "gf", "u", "rc", "counter", "instances"]


@dataclass(frozen=True)
class Instance:
    family: str  # gf | u | random-conjunction | counter
    size: int  # n, or L for random conjunctions
    seed: int  # 0 for the deterministic families
    text: str
    variables: int = 0  # m, the candidates of a random conjunction (0 elsewhere)
    source: str = ""  # a community file's path (``community.from_files``): then its name

    @property
    def name(self) -> str:
        if self.source:
            return self.source
        if self.family == "random-conjunction":
            return f"rc-L{self.size}-m{self.variables}-s{self.seed}"
        return f"{self.family}-{self.size}"


# The basic cases: a name and a template over the placeholders a, b, c, d (Dwyer's patterns and
# Declare's templates as the LTL_f synthesis benchmarks use them).  Listed in docs/automata.md.
CASES: dict[str, str] = {
    "response": "G (a -> F b)",
    "bounded response": "G (a -> (X b & X X b & X X X b))",
    "precedence": "!b U a",
    "request-grant with mutual exclusion": "G (a -> F c) & G (b -> F d) & G !(c & d)",
    "finite-trace fairness": "G F a",
    "conditional fairness": "G F a -> G F b",
    "existence": "F a",
    "absence": "G !a",
    "invariance": "G (a -> b)",
    "chain response": "G (a -> X b)",
    "weak chain response": "G (a -> N b)",
    "alternate response": "G (a -> X (!a U b))",
    "responded existence": "F a -> F b",
    "co-existence": "F a <-> F b",
    "not co-existence": "!(F a & F b)",
    "succession": "G (a -> F b) & (!b U a)",
    "ordered eventualities": "F (a & X F b)",
    "exactly once": "!a U (a & N G !a)",
    "release": "a R b",
    "stability": "F G a",
}
_PLACEHOLDERS = ("a", "b", "c", "d")


def gf(n: int) -> Instance:
    """``G p1 & F p2 & … & F pn`` (n ≥ 1)."""
    _at_least(n, 1, "gf")
    return Instance("gf", n, 0, " & ".join(["G p1", *(f"F p{i}" for i in range(2, n + 1))]))


def u(n: int) -> Instance:
    """``p1 U (p2 U (… U pn))`` (n ≥ 1)."""
    _at_least(n, 1, "u")
    text = f"p{n}"
    for i in range(n - 1, 0, -1):
        text = f"p{i} U ({text})"
    return Instance("u", n, 0, text)


def rc(length: int, variables: int, seed: int) -> Instance:
    """The conjunction of ``length`` basic cases drawn with ``seed``, over ``p1 … p{variables}``."""
    _at_least(length, 1, "random-conjunction")
    _at_least(variables, len(_PLACEHOLDERS), "random-conjunction's variables")
    rng = random.Random(f"rc/{length}/{variables}/{seed}")  # str seeds are stable across runs
    names = sorted(CASES)
    parts = []
    for _ in range(length):
        template = CASES[rng.choice(names)]
        chosen = rng.sample(range(1, variables + 1), len(_PLACEHOLDERS))
        parts.append(_substitute(template, {p: f"p{v}" for p, v in zip(_PLACEHOLDERS, chosen)}))
    return Instance("random-conjunction", length, seed, " & ".join(f"({p})" for p in parts), variables)


def counter(n: int) -> Instance:
    """An n-bit counter from zero, incremented on ``inc`` through a carry chain, reaching all ones."""
    _at_least(n, 1, "counter")
    parts = [" & ".join(f"!b{i}" for i in range(n)), "G (c0 <-> inc)"]
    parts += [f"G (c{i + 1} <-> (c{i} & b{i}))" for i in range(n - 1)]
    parts += [f"G (!last -> (X b{i} <-> !(b{i} <-> c{i})))" for i in range(n)]
    parts.append("F (" + " & ".join(f"b{i}" for i in range(n)) + ")")
    return Instance("counter", n, 0, " & ".join(f"({p})" for p in parts))


FAMILIES = ("random-conjunction", "gf", "u", "counter")


def instances(family: str, sizes, *, seed: int = 0, count: int = 1, variables: int = 20) -> list[Instance]:
    """The instances of ``family`` at each of ``sizes``: ``count`` seeds from ``seed`` for random
    conjunctions (over ``variables`` candidates), one formula per size elsewhere."""
    if family == "random-conjunction":
        return [rc(size, variables, seed + k) for size in sizes for k in range(count)]
    make = {"gf": gf, "u": u, "counter": counter}.get(family)
    if make is None:
        raise ValueError(f"unknown family {family!r}: one of {', '.join(FAMILIES)}")
    return [make(size) for size in sizes]


def _substitute(template: str, names: dict[str, str]) -> str:
    """``template`` with each placeholder word replaced (operators are capitals or symbols)."""
    import re

    return re.sub(r"\b[abcd]\b", lambda m: names[m.group(0)], template)


def _at_least(value: int, low: int, what: str) -> None:
    if value < low:
        raise ValueError(f"{what}: size {value} is below {low}")

"""The community's own benchmark files as :class:`~hltl.planner.bench.families.Instance` values.

``hltl bench automata --files DIR`` reads a folder laid out as WhiteMech's
finite-synthesis-datasets (the LTL_f synthesis benchmarks of Lydia, Syft and their papers; the
copy we ship is ``samples/benchmarks/community``, its README says where each file comes from):

* ``*.ltlf`` files hold one formula each; other files without a suffix (``Patterns/GFand/gfand``)
  one formula a line; ``*.part``, ``*.md`` and ``README*`` are skipped;
* the formulas are in Lydia's syntax, which is Spot's for next: ``X[!]`` is strong next and a bare
  ``X`` weak next (``hltl.grammar.parser.parse_formula(..., syntax="spot")``); ``&&`` and ``||``
  are ours too.  Each text is read so and printed back in our syntax, so the rows' formulas (and
  the ``.formulas`` file) read back with ``parse_formula`` as they are;
* the family and size come from the path: ``Random/Lydia/case_LL_*`` is ``rc-lydia`` of length L,
  ``Random/Syft/syft_K`` is ``rc-syft`` with K conjuncts, ``Patterns/GFand`` and ``Patterns/Uright``
  are ``gf`` and ``u`` of n = the line's number, ``Single-Counter/…/counter_NN`` is ``counter`` of
  NN bits, ``Double-Counter/…/counters_NN`` is ``double-counter`` of NN bits, ``Nim/…/nim_H_T`` is
  ``nim`` with H heaps (of T tokens); any other file is its top folder's name, size 0.

Nothing here compiles anything; :mod:`automata_families` measures the instances.
"""

from __future__ import annotations

import re
from pathlib import Path

from hltl.planner.bench.families import Instance

__all__ = ["from_files", "classify"]

_SKIP_SUFFIXES = {".part", ".md", ".txt", ".csv", ".png", ".formulas"}
_RULES = (  # (pattern on the path relative to the folder, family, the size's group)
    (re.compile(r"(?:^|/)Random/Lydia/case_(\d+)_"), "rc-lydia"),
    (re.compile(r"(?:^|/)Random/Syft/syft_(\d+)/"), "rc-syft"),
    (re.compile(r"(?:^|/)Single-Counter/[^/]*/counter_(\d+)"), "counter"),
    (re.compile(r"(?:^|/)Double-Counter/[^/]*/counters_(\d+)"), "double-counter"),
    (re.compile(r"(?:^|/)Nim/[^/]*/nim_(\d+)_\d+"), "nim"),
)
_PER_LINE = {"gfand": "gf", "uright": "u"}  # pattern files: one formula a line, n = the line


def classify(relative: str) -> tuple[str, int]:
    """The family and size of a file at ``relative`` (a POSIX path inside the benchmark folder)."""
    for pattern, family in _RULES:
        found = pattern.search(relative)
        if found:
            return family, int(found.group(1))
    return relative.split("/", 1)[0].lower(), 0


def from_files(folder: Path, sizes=None) -> list[Instance]:
    """Every formula under ``folder`` (sorted by family, size, path), each read in Lydia's (Spot's)
    syntax and given in ours; ``sizes`` keeps only those sizes.  Raises ``FormulaSyntaxError`` on a
    formula we cannot read and ``ValueError`` when the folder holds no formula."""
    from hltl.grammar.parser import parse_formula
    from hltl.grammar.printer import to_ascii

    folder = Path(folder)
    found: list[tuple[str, int, str, str]] = []  # family, size, name, text in Lydia's syntax
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        relative = path.relative_to(folder).as_posix()
        if path.suffix in _SKIP_SUFFIXES or path.name.upper().startswith("README"):
            continue
        if path.suffix == ".ltlf":
            family, size = classify(relative)
            found.append((family, size, relative.removesuffix(".ltlf"), path.read_text(encoding="utf-8")))
        elif path.suffix == "" and path.name in _PER_LINE:
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
                if line.strip():
                    found.append((_PER_LINE[path.name], n, f"{relative}:{n}", line))
    if not found:
        raise ValueError(f"no benchmark formulas under {folder} (*.ltlf files, or Patterns/GFand/gfand-style lists)")
    wanted = None if sizes is None else set(sizes)
    out = []
    for family, size, name, text in sorted(found, key=lambda x: (x[0], x[1], x[2])):
        if wanted is not None and size not in wanted:
            continue
        ours = to_ascii(parse_formula(text, syntax="spot"))
        out.append(Instance(family, size, 0, ours, source=name))
    return out

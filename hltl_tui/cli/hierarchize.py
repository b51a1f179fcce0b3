"""``hltl hierarchize``: propose a hierarchical spec for a standard formula.

    hltl hierarchize FILE [--world W] [--json]        a flat spec (a hierarchy: its flattening)
    hltl hierarchize --formula F [--world W] [--json]

Prints a valid .hltl file whose comment header gives the automaton sizes before and after,
whether its flattening is equivalent to the input, and whether the proposal (read as `hltl
eval` reads it, Alg. 1) means the same as the formula read as a spec file and as the formula
on whole traces (yes, no or undecided, with a witness), and which safety constraints now end
with a leaf.  Where a safety constraint sits in some leaves only, a second proposal follows
as comments (JSON ``binding``): every leaf keeps every safety constraint, so it binds until
the root completes.  Exit 0 whenever a
proposal is printed.
"""

from __future__ import annotations

from hltl.tui.cli.common import EXIT_OK, file_or_formula, print_json
from hltl.tui.cli.operands import (add_file_or_formula, add_world_and_limits, budget_of, read_formula,
                                   read_spec, trace_data, world_of)


SUMMARY = "propose a hierarchical spec for a standard formula"
DETAILS = ("Propose an H-LTL_f spec for a standard formula: eventualities become leaves "
           "under a root F a & F b & ..., safety constraints go with the leaves that use their "
           "propositions, orderings become sequencing where the flattening stays equivalent. The "
           "header gives automaton sizes before and after, whether the proposal's flattening is "
           "equivalent to the input, whether the proposal (Alg. 1) means the same as the formula read "
           "as a spec file and as the formula on whole traces (each with a witness when not), and "
           "which safety constraints now bind only until a leaf completes.")


def arguments(parser) -> None:
    add_file_or_formula(parser, "a .hltl spec (flat, or flattened first)")
    add_world_and_limits(parser, timeout=10.0)


def run(args) -> int:
    from hltl.planner.reasoning.hierarchize import hierarchize

    file_or_formula(args)
    formula, macros, source, world, directive = _input(args)
    found = hierarchize(formula, macros=macros, world=world, budget=budget_of(args), source=source)
    text = with_directive(found.text, directive)
    if args.json:
        print_json({**_as_data(found), "text": text})
    else:
        print(text, end="")
    return EXIT_OK


def _input(args):
    """(formula as written, macros, its name in the header, the world, the input's ``@world``
    value or None): a file's world is ``--world``, else its ``@world`` line, as ``hltl check``
    decides it."""
    if args.formula is not None:
        world = world_of(args)
        return read_formula(args.formula, world), (), f"the formula '{args.formula}'", world, None
    from hltl.grammar.flatten import flatten

    spec, choice = read_spec(args.file, args.world)
    flat = flatten(spec).spec if not spec.is_leaf(spec.root) else spec
    directive = choice.value if choice.origin == "@world" else None
    return flat.definition(flat.root).formula, spec.macros, args.file, choice.world, directive


def with_directive(text: str, directive: str | None) -> str:
    """The proposal with the input's ``@world`` line after its comment header, so the file it
    is saved as is checked against the same world.

    >>> print(with_directive("# header\\nroot = F a\\n", "office"), end="")
    # header
    @world office
    root = F a
    """
    if directive is None:
        return text
    lines = text.splitlines(keepends=True)
    header = next((k for k, line in enumerate(lines) if not line.startswith("#")), len(lines))
    return "".join(lines[:header] + [f"@world {directive}\n"] + lines[header:])


def _as_data(found) -> dict:
    data = _proposal_data(found)
    if found.binding is not None:
        data["binding"] = _proposal_data(found.binding)
    return data


def _proposal_data(found) -> dict:
    spec = found.spec
    return {
        "text": found.text,
        "root": spec.root,
        "specs": {name: {"level": spec.level(name), "leaf": spec.is_leaf(name),
                         "children": list(spec.children(name)), "formula": _ascii(spec, name)}
                  for name in spec.names},
        "states_before": found.states_before,
        "states_after": found.states_after,
        "equivalent": found.equivalence.equivalent,
        "verdict": found.verdict,
        "witness": trace_data(found.equivalence.witness),
        "same_as_spec_file": _relation(found.as_spec_file),
        "same_on_whole_traces": _relation(found.on_whole_traces),
        "bindings": list(found.bindings),
        "notes": list(found.notes),
    }


def _relation(found) -> dict:
    """One relation of the proposal (Alg. 1) to the input: yes/no/undecided and the witness."""
    return {"equivalent": found.equivalent, "witness": trace_data(found.witness),
            "satisfied_by": {"first": "proposal", "second": "input"}.get(found.satisfied_by)}


def _ascii(spec, name: str) -> str:
    from hltl.grammar.printer import to_ascii

    return to_ascii(spec.definition(name).formula)

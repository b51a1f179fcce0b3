"""Automata benchmark script: ``python benchmarks/automata.py [hltl bench options]``.

The same as ``hltl bench automata``; the code lives in ``planner.automata.bench``.
"""

import sys

from hltl_tui.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", "automata", *sys.argv[1:]]))

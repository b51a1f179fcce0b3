"""``python -m hltl.tui.cli`` runs the ``hltl`` command."""

import sys

from hltl.tui.cli import main

sys.exit(main())

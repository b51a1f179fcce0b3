"""``python -m hltl_tui.cli`` runs the ``hltl`` command."""

import sys

from hltl_tui.cli import main

sys.exit(main())

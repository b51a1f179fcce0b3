"""The faces of H-LTL_f Studio: the ``hltl`` command line and the Textual app."""

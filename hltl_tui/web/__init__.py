"""The participant's web face: ``hltl serve study`` as HTML pages rendered on the server.

Starlette routes (:mod:`hltl.tui.web.app`) drive the same engine as the terminal
(``hltl.studies.runner``, ``hltl.studies.session``, the same store, codes and completion
links); Jinja2 templates draw each step as plain HTML forms (POST, then redirect) and a
small script of ours adds keys, the countdown and the browser's own timing.  uvicorn
runs it (:mod:`hltl.tui.web.server`), with ``--workers N`` sharing the database.
"""

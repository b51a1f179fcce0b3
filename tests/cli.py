"""Running ``hltl`` in the tests.

:func:`hltl` calls ``main(argv)`` in this process: what a command prints and the code it returns,
without a fresh interpreter's second of start-up. :func:`python` is the one way to start a process,
kept for what only a process shows: ``python -m``'s exit code, ctrl+c, a typed stdin, the modules an
import loads, a server's lifetime.
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import subprocess
import sys
from dataclasses import dataclass
from unittest import mock

from hltl.tui.cli import main
from tests.conftest import ROOT

WIDE = {"COLUMNS": "200"}  # rich wraps messages at 80 columns otherwise
ENV = {**os.environ, **WIDE}


@dataclass(frozen=True)
class Ran:
    """What one in-process ``hltl`` run returned and printed (named as ``subprocess`` names them)."""

    returncode: int
    stdout: str
    stderr: str


def hltl(*args, check_rc: int | None = 0, cwd=ROOT) -> Ran:
    """``hltl ARGS`` through ``main(argv)`` in ``cwd``; assert its exit code unless ``check_rc`` is None.

    The working directory and the standard streams are put back afterwards, stdin is empty (a command
    that would wait for a person reads end-of-file at once), and a command that changes the
    environment or the logging handlers, state the next test would inherit, fails here.
    """
    out, err = io.StringIO(), io.StringIO()
    handlers = list(logging.root.handlers)
    with contextlib.chdir(cwd), mock.patch.dict(os.environ, WIDE), \
            mock.patch.object(sys, "stdin", io.StringIO()), \
            contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        environment = dict(os.environ)
        code = main([str(arg) for arg in args])
        assert dict(os.environ) == environment, "the command changed the environment: run it as a process"
    assert logging.root.handlers == handlers, "the command added a logging handler: run it as a process"
    ran = Ran(code, out.getvalue(), err.getvalue())
    if check_rc is not None:
        assert ran.returncode == check_rc, ran
    return ran


def hltl_command(*args) -> list[str]:
    """The argv of ``hltl ARGS`` as a process of its own (for ``subprocess.Popen``)."""
    return [sys.executable, "-m", "hltl.tui.cli", *map(str, args)]


def python(*argv, check_rc: int | None = None, cwd=ROOT, stdin: str | None = None,
           timeout: float = 120) -> subprocess.CompletedProcess:
    """``python ARGV`` in a fresh interpreter (``-c CODE`` or ``-m MODULE ...``), its output as text;
    assert its exit code unless ``check_rc`` is None."""
    done = subprocess.run([sys.executable, *map(str, argv)], input=stdin, capture_output=True, text=True,
                          cwd=cwd, env=ENV, timeout=timeout)
    if check_rc is not None:
        assert done.returncode == check_rc, (done.returncode, done.stdout, done.stderr)
    return done


def hltl_process(*args, **options) -> subprocess.CompletedProcess:
    """``hltl ARGS`` as a process of its own (see :func:`python` for the options)."""
    return python(*hltl_command(*args)[1:], **options)

"""A real PostgreSQL server for the store tests: a throw-away cluster on a loopback port.

Debian's ``postgresql`` package provides ``initdb`` and ``pg_ctl`` (CI installs it).
PostgreSQL refuses to run as root and CI runs as root, so as root the cluster lives in a
folder owned by the ``postgres`` user the package creates (pytest's temporary folders are
root-only) and its programs run as that user.  The cluster is removed afterwards.
Without the programs the tests are skipped, unless ``HLTL_REQUIRE_POSTGRES`` is set (CI),
which makes that a failure.
"""

from __future__ import annotations

import glob
import itertools
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
from pathlib import Path

import pytest

__all__ = ["Cluster", "postgres_programs"]


def postgres_programs() -> Path | None:
    """The folder holding initdb and pg_ctl (PATH first, then Debian's versioned folders)."""
    found = shutil.which("initdb")
    if found and shutil.which("pg_ctl"):
        return Path(found).resolve().parent
    for folder in sorted(glob.glob("/usr/lib/postgresql/*/bin"), reverse=True):
        if (Path(folder) / "initdb").exists():
            return Path(folder)
    return None


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Cluster:
    """initdb, pg_ctl start on 127.0.0.1, a fresh database per test, pg_ctl stop, removal."""

    def __init__(self, programs: Path):
        self.programs = programs
        self.folder = Path(tempfile.mkdtemp(prefix="hltl-pg-", dir="/tmp"))
        self.data, self.port = self.folder / "data", _free_port()
        self._numbers = itertools.count()
        self.user = None
        if os.geteuid() == 0:
            self.user = pwd.getpwnam("postgres")
            os.chown(self.folder, self.user.pw_uid, self.user.pw_gid)

    def _run(self, *args: str, timeout: float = 120) -> None:
        command = [str(self.programs / args[0]), *args[1:]]
        if self.user is not None:
            command = ["runuser", "-u", "postgres", "--", *command]
        result = subprocess.run(command, capture_output=True, text=True, timeout=timeout, cwd=self.folder)
        if result.returncode != 0:
            raise RuntimeError(f"{args[0]} failed: {result.stdout}\n{result.stderr}")

    def start(self) -> "Cluster":
        self._run("initdb", "-D", str(self.data), "-A", "trust", "-U", "postgres", "-E", "UTF8", "--no-sync")
        options = f"-c listen_addresses=127.0.0.1 -p {self.port} -k {self.folder} -c max_connections=200"
        self._run("pg_ctl", "-D", str(self.data), "-l", str(self.folder / "log"), "-o", options, "-w",
                  "-t", "60", "start")
        return self

    def url(self, database: str = "postgres") -> str:
        return f"postgresql://postgres@127.0.0.1:{self.port}/{database}"

    def new_database(self) -> str:
        """The URL of a database made now, empty, for one test."""
        import psycopg

        name = f"study_{next(self._numbers)}"
        with psycopg.connect(self.url(), autocommit=True) as connection:
            connection.execute(f"CREATE DATABASE {name}")
        return self.url(name)

    def stop(self) -> None:
        try:
            self._run("pg_ctl", "-D", str(self.data), "-m", "immediate", "-w", "stop", timeout=60)
        finally:
            shutil.rmtree(self.folder, ignore_errors=True)


def cluster_or_skip():
    """A started cluster; a skip without PostgreSQL (a failure under HLTL_REQUIRE_POSTGRES)."""
    programs = postgres_programs()
    missing = "PostgreSQL's initdb/pg_ctl not found (apt-get install postgresql)"
    if programs is None:
        if os.environ.get("HLTL_REQUIRE_POSTGRES"):
            pytest.fail(f"HLTL_REQUIRE_POSTGRES is set but {missing}", pytrace=False)
        pytest.skip(missing)
    try:
        import psycopg  # noqa: F401
    except ImportError:
        if os.environ.get("HLTL_REQUIRE_POSTGRES"):
            pytest.fail("HLTL_REQUIRE_POSTGRES is set but psycopg is not installed", pytrace=False)
        pytest.skip("psycopg not installed (pip install 'hltl-tui[postgres]')")
    return Cluster(programs).start()

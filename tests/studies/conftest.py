"""Fixtures for the studies tests: the bundled study, answers files, the CLI in a subprocess."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from hltl.studies.study_file import bundled_study

CLI = "import sys; from hltl.tui.cli import main; sys.exit(main(sys.argv[1:]))"
ENV = {**os.environ, "COLUMNS": "200"}  # rich wraps messages at 80 columns otherwise


def hltl_command(*args) -> list[str]:
    return [sys.executable, "-c", CLI, *map(str, args)]


def hltl(*args, check_rc: int | None = 0, timeout: float = 60) -> subprocess.CompletedProcess:
    """Run ``hltl ARGS`` in a fresh interpreter; assert its exit code unless ``check_rc`` is None."""
    result = subprocess.run(hltl_command(*args), capture_output=True, text=True, timeout=timeout, env=ENV)
    if check_rc is not None:
        assert result.returncode == check_rc, (result.returncode, result.stdout, result.stderr)
    return result


def script_for(study, *, seconds: float = 5.0) -> dict:
    """A participant who prefers the hierarchical form and answers everything right."""
    return {
        item.id: {"answer": "hierarchical" if item.kind == "preference" else item.correct,
                  "seconds": seconds}
        for item in study.items
    }


@pytest.fixture(scope="session")
def study():
    return bundled_study()


@pytest.fixture
def answers_file(tmp_path, study):
    path = tmp_path / "answers.json"
    path.write_text(json.dumps(script_for(study)), encoding="utf-8")
    return path


@pytest.fixture(params=["sqlite", "postgresql"])
def store_target(request, tmp_path):
    """A fresh, empty study database of each kind: an SQLite path, a PostgreSQL URL
    (``postgres_cluster`` is in tests/conftest.py: the served-study tests use it too)."""
    if request.param == "sqlite":
        return str(tmp_path / "study.db")
    return request.getfixturevalue("postgres_cluster").new_database()

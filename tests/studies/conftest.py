"""Fixtures for the studies tests: the bundled study, answers files, a store of each kind."""

from __future__ import annotations

import json

import pytest

from hltl.studies.study_file import bundled_study
from tests.cli import ENV, hltl_command  # noqa: F401  (tests/hltl_tui/served.py imports them from here)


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

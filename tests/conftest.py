"""Shared test fixtures and hypothesis profiles."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parent.parent
SPECS = sorted((ROOT / "samples" / "specs").glob("*.hltl"))

settings.register_profile(
    "default", deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True,
)
settings.register_profile("thorough", deadline=None, max_examples=1000)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


@pytest.fixture(scope="session")
def postgres_cluster():
    """One PostgreSQL server for the whole run (started on first use, removed at the end)."""
    from tests.studies.postgres import cluster_or_skip

    cluster = cluster_or_skip()
    yield cluster
    cluster.stop()

"""Shared test fixtures and hypothesis profiles."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parent.parent
SPECS = sorted((ROOT / "samples" / "specs").glob("*.hltl"))

# Every property test's example count comes from here, none from its own @settings: "default"
# (make test) runs Hypothesis' usual 100, the same examples every run; "ci" (.ci/run) at least as
# many as any test ever asked for; "thorough" a long random search, by hand.
settings.register_profile(
    "default", max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow],
    derandomize=True, database=None,
)
settings.register_profile("ci", settings.get_profile("default"), max_examples=400)
settings.register_profile("thorough", deadline=None, suppress_health_check=[HealthCheck.too_slow],
                          max_examples=1000)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


@pytest.fixture(scope="session")
def postgres_cluster():
    """One PostgreSQL server for the whole run (started on first use, removed at the end)."""
    from tests.studies.postgres import cluster_or_skip

    cluster = cluster_or_skip()
    yield cluster
    cluster.stop()

"""Load with a real tool: Locust (headless, on loopback) runs simulated participants through
a 20-item study against one ``hltl serve study``, with SQLite and with PostgreSQL: nothing
lost or duplicated, every session completed, and the server's time from an answer's arrival
to its commit measured (Locust's own end-to-end figures print beside it, ``-s``).
300 participants in the slow suite (``HLTL_LOAD_TEST_USERS`` to try another count; the times and
the server's and Locust's CPU per request printed, not asserted: a benchmark, not a timed test);
``make test`` runs 10 who think 0.05 s (nothing timed)."""

from __future__ import annotations

import csv
import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

from hltl.studies.store import Store

from tests.hltl_tui.served import Server, read_answers

LOCUSTFILE = Path(__file__).with_name("locustfile.py")
ITEMS = 20
SLOW_USERS = int(os.environ.get("HLTL_LOAD_TEST_USERS", "300"))
PROXY = ("--trusted-proxy", "127.0.0.1")  # Locust's participants bring their own addresses in X-Forwarded-For


def load_study() -> str:
    """A consent page and 20 items: ten choice items, each in both forms."""
    items = "\n".join(
        f"  - {{id: c{k}, kind: choice, forms: {{standard: F p, hierarchical: \"root = F a\\na = F p\"}}, "
        f"options: [p happens, q happens], correct: 0}}" for k in range(ITEMS // 2))
    ids = ", ".join(f"c{k}" for k in range(ITEMS // 2))
    return ("study: {id: load, title: Load study, version: 1, completion: {code: DONE}}\n"
            "propositions: [p, q]\npages:\n  - {id: consent, kind: consent, title: Hello, text: Do you agree}\n"
            f"items:\n{items}\ngroups:\n  - {{id: g, items: [{ids}], shuffle: true}}\nflow: [consent, g]\n")


def swarm(server: Server, users: int, folder: Path, seconds: int, think: float, *, meanwhile=None) -> dict[str, dict]:
    """Run Locust headless against ``server`` (``meanwhile()`` runs as it does); its figures per
    request name (from its CSV)."""
    prefix = folder / "locust"
    env = {**os.environ, "HLTL_LOAD_USERS": str(users), "HLTL_LOAD_THINK": str(think)}
    locust = subprocess.Popen([sys.executable, "-m", "locust", "-f", str(LOCUSTFILE), "--headless", "--host",
                               server.url.rstrip("/"), "-u", str(users), "-r", str(max(users // 10, 10)),
                               "-t", f"{seconds}s", "--csv", str(prefix), "--only-summary", "--loglevel", "WARNING"],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        if meanwhile is not None:
            meanwhile()
        locust.wait(timeout=seconds + 120)
    finally:
        if locust.poll() is None:
            locust.kill()
            locust.wait()
    with open(f"{prefix}_stats.csv", newline="") as stats:
        return {f"{row['Type']} {row['Name']}": row for row in csv.DictReader(stats)}


def check_load(tmp_path: Path, db, users: int, seconds: int, *, think: float = 2.0) -> dict[str, dict]:
    study = tmp_path / "load.yaml"
    study.write_text(load_study(), encoding="utf-8")
    with Server(study, db, max_sessions=users, extra=PROXY) as server:
        before = server.cpu_seconds(), children_cpu_seconds()
        figures = swarm(server, users, tmp_path, seconds, think)
        cpu = {"server": server.cpu_seconds() - before[0], "Locust": children_cpu_seconds() - before[1]}
    report(figures, users, db, cpu)  # first: the figures say why when the checks below fail
    answers = read_answers(db)
    assert len(answers) == users * ITEMS and len({(row[0], row[1]) for row in answers}) == users * ITEMS
    with Store(db, create=False) as store:
        assert [s["status"] for s in store.sessions()] == ["completed"] * users
    assert all(int(row["Failure Count"]) == 0 for row in figures.values()), figures
    return figures


def children_cpu_seconds() -> float:
    """The CPU time of this process's children that ended (and were waited for) so far: over a
    swarm, Locust's (the server still runs)."""
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def report(figures: dict[str, dict], users: int, db, cpu: dict[str, float] | None = None) -> None:
    """The figures per request name (``commit answer``: the server's own, from its Server-Timing;
    the rest Locust's, end to end), the server's and Locust's CPU per HTTP request, and the
    machine's load."""
    kind = "PostgreSQL" if str(db).startswith("postgresql") else "SQLite"
    print(f"\n{kind}, {users} participants (load average {os.getloadavg()[0]:.1f}):")
    for name, row in figures.items():
        print(f"  {name:22} n={row['Request Count']:>6} failures={row['Failure Count']} p50={row['50%']} ms "
              f"p95={row['95%']} ms p99={row['99%']} ms")
    requests = sum(int(row["Request Count"]) for name, row in figures.items() if name.split()[0] in ("GET", "POST"))
    for who, seconds in (cpu or {}).items():
        print(f"  {who} CPU {seconds:.1f} s for {requests} requests: {seconds / max(requests, 1) * 1000:.2f} ms per request")


@pytest.fixture(params=["sqlite", "postgresql"])
def db(request, tmp_path):
    if request.param == "postgresql":
        return request.getfixturevalue("postgres_cluster").new_database()
    return tmp_path / "load.db"


def test_ten_quick_participants_lose_and_duplicate_nothing(tmp_path):
    check_load(tmp_path, tmp_path / "load.db", 10, 120, think=0.05)


@pytest.mark.slow
def test_three_hundred_participants_lose_and_duplicate_nothing(tmp_path, db):
    # Bounded; about 90 s on an idle 2-core machine. The commit times print (-s) and are a
    # measurement, not an assertion: on the 2 cores Locust itself shares, p95 depends on what
    # else runs (docs/studies.md, "Speed").
    check_load(tmp_path, db, SLOW_USERS, 900)


@pytest.mark.slow
def test_a_server_killed_half_way_loses_nothing_and_everyone_resumes_from_their_link(tmp_path, db):
    """kill -9 once half the answers are in, a new server on the same port: the participants'
    refused connections are waited out and retried, every session completes, nothing is lost
    (SQLite, and PostgreSQL with its writes sent as one query each on several connections)."""
    import time

    users = 100
    study = tmp_path / "load.yaml"
    study.write_text(load_study(), encoding="utf-8")
    server = Server(study, db, extra=PROXY).start()
    kept = []

    def kill_half_way() -> None:
        deadline = time.monotonic() + 240
        while len(read_answers(db)) < users * ITEMS // 2:
            assert time.monotonic() < deadline, "half the answers did not come in time"
            time.sleep(0.2)
        server.kill()
        kept.extend(read_answers(db))
        time.sleep(2.0)  # participants meet refused connections meanwhile
        kept.append(Server(study, db, port=server.port, extra=PROXY).start())

    try:
        figures = swarm(server, users, tmp_path, 400, 1.0, meanwhile=kill_half_way)
    finally:
        for running in kept[-1:]:
            if isinstance(running, Server):
                running.stop()
    before = kept[:-1]
    answers = read_answers(db)
    assert set(before) <= set(answers) and len(before) >= users * ITEMS // 2
    assert len(answers) == users * ITEMS and len({(row[0], row[1]) for row in answers}) == users * ITEMS
    with Store(db, create=False) as store:
        assert [s["status"] for s in store.sessions()] == ["completed"] * users
    report(figures, users, db)
    assert all(int(row["Failure Count"]) == 0 for row in figures.values()), figures

"""``hltl study report``: the page a study's authors send, from the bundled study's scripted
participants (``fixtures.record_paper_participants``: P1-P4 complete it, P4 below the accuracy
threshold, P5 still running) plus one who declined (D1) and one screened out (X1, with a
timed-out answer), in SQLite and PostgreSQL stores.

Checked on the page itself: the flow counts equal the store's, every table is there with
its method and its missing figures shown as a dash and a note (never NaN), the methods
paragraph names the methods and the installed versions, the figures are embedded PNGs with
alternative texts, and nothing on the page points outside it.  Chromium prints it to PDF and
axe-core finds no accessibility violation (the slow suite: chromium must be installed there).
"""

from __future__ import annotations

import base64
import io
import platform
import re
from collections import Counter
from html import unescape
from html.parser import HTMLParser
from importlib.metadata import version

import pytest
from PIL import Image

from hltl.studies.analysis import analyze
from hltl.studies.estimates import Estimate, Table
from hltl.studies.randomise import realise
from hltl.studies.report import recorded, render_report
from hltl.studies.session import Answer
from hltl.studies.store import Store
from hltl.tui.cli.study import report_tables

from tests.cli import hltl
from tests.studies.fixtures import MINIMAL, record_paper_participants

CRITERIA = {"min_accuracy": 0.5, "max_attention_failures": None}
FLOW = {"Started a session": 7, "Declined consent": 1, "Still running": 1, "Screened out": 1, "Completed": 4,
        "Excluded after completing": 1, "Analysed": 3}  # by hand, from the module's docstring


def fill(target, study) -> None:
    """The paper's scripted participants, one who declined and one screened out."""
    with Store(target) as store:
        record_paper_participants(store, study)
        declined = store.new_session("D1", study, 1, realise(study, 1))
        store.finish(declined, "declined")
        screened = store.new_session("X1", study, 2, realise(study, 2))
        item = study.item("attention1")
        store.record(screened, Answer(item.id, item.kind, None, None, None, 0, "0", False, 4.0))
        item = study.item("task1")
        store.record(screened, Answer(item.id, item.kind, item.task, None, None, 1, None, None, 61.0, timed_out=True),
                     ends="screened_out")


class Page(HTMLParser):
    """The page's elements as (tag, attributes), its text, and its flow table's counts."""

    def __init__(self, html: str):
        super().__init__()
        self.tags: list[tuple[str, dict]] = []
        self.text: list[str] = []
        self.feed(html)

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        self.text.append(data)

    def all(self, tag: str) -> list[dict]:
        return [attrs for name, attrs in self.tags if name == tag]

    @property
    def words(self) -> str:
        return re.sub(r"\s+", " ", "".join(self.text))


def flow_counts(html: str) -> dict[str, int]:
    table = html.split('id="flow-table"', 1)[1].split("</table>", 1)[0]
    rows = re.findall(r'<th scope="row" class="depth-\d">([^<]+)</th><td class="number" data-count="(\d+)">', table)
    return {label: int(count) for label, count in rows}


@pytest.fixture(scope="module")
def database(tmp_path_factory, study):
    db = tmp_path_factory.mktemp("report") / "study.db"
    fill(db, study)
    return db


@pytest.fixture(scope="module")
def made(database, tmp_path_factory):
    """``hltl study report`` once, as without chromium (the PDF is the slow test's): its folder and output."""
    out = tmp_path_factory.mktemp("report") / "out"
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr("hltl.studies.printing.chromium", lambda: None)
        ran = hltl("study", "report", "--db", database, "--out", out)
    return out, ran


@pytest.fixture(scope="module")
def page(made) -> str:
    return (made[0] / "report.html").read_text(encoding="utf-8")


def test_the_flow_counts_are_the_stores(page, database, study):
    with Store(database, create=False) as store:
        statuses = Counter(row["status"] for row in store.sessions())
        report = analyze(recorded(store, study).frame(), **CRITERIA)
    counts = flow_counts(page)
    assert counts == FLOW
    assert counts["Started a session"] == sum(statuses.values())
    assert (counts["Declined consent"], counts["Still running"], counts["Screened out"], counts["Completed"]) == (
        statuses["declined"], statuses["running"], statuses["screened_out"], statuses["completed"])
    assert counts["Analysed"] == report["valid_participants"]
    excluded = page.split('id="excluded"', 1)[1].split("</table>", 1)[0]
    assert re.findall(r"<code>(\w+)</code>", excluded) == ["P4", "X1"]  # the one rule: screen-outs too
    assert "objective accuracy below 50 %" in excluded and "screened out" in excluded
    assert "1 answer timed out." in page


def test_the_command_says_what_it_wrote_and_that_there_is_no_pdf_without_chromium(made):
    out, ran = made
    assert ran.stdout.splitlines() == [f"wrote {out / name}" for name in
                                       ("preferences.png", "objective.png", "report.html")] + [
        "no PDF: chromium is not installed (apt-get install chromium); wrote the HTML only"]
    assert not (out / "report.pdf").exists()


def test_every_table_the_analysis_gives_is_on_the_page_with_its_method(page, database, study):
    with Store(database, create=False) as store:
        tables = report_tables(recorded(store, study).frame(), **CRITERIA)
    shown = Page(page)
    captions = [unescape(caption) for caption in re.findall(r"<caption>([^<]+)</caption>", page)]
    methods = shown.words.split("Methods", 1)[1]
    assert len(tables) >= 3
    for table in tables:
        assert table.question in captions
        for row in table.rows:
            assert row.label in shown.words and row.method in methods



GIVEN = (
    Table("Preference (section 1)", (
        Estimate("share preferring hierarchical", "Wilson interval", 20, 0.7, 0.48, 0.85, 0.0004),
        Estimate("odds ratio", "logistic GLMM (participant intercept)", 140, None,
                 note="did not converge; see GEE"),
        Estimate("ratio of geometric means", "MixedLM", 80, float("nan"), note=""),
    )),
    Table("Preference (section 1)", (Estimate("share preferring hierarchical", "Wilson interval", 22, 0.68,
                                              0.46, 0.84, 0.2),), sensitivity=True),
    Table("An empty question", ()),
)


def test_given_tables_are_rendered_generically_and_a_missing_figure_is_a_dash_and_its_note(database, study):
    with Store(database, create=False) as store:
        data = recorded(store, study)
    html = render_report(study, data, GIVEN, {}, **CRITERIA)
    cells = re.findall(r'<tr( class="missing")?><th scope="row">([^<]+)</th><td>([^<]+)</td>\s*<td class="number">'
                       r'([^<]+)</td><td class="number">([^<]+)</td><td class="number">([^<]+)</td>\s*'
                       r'<td class="number">([^<]+)</td><td class="note">([^<]*)</td>', html)
    assert [tuple(map(unescape, row)) for row in cells] == [
        ("", "share preferring hierarchical", "Wilson interval", "20", "0.700", "0.480 to 0.850", "< 0.001", ""),
        (' class="missing"', "odds ratio", "logistic GLMM (participant intercept)", "140", "\u2014", "\u2014",
         "\u2014", "did not converge; see GEE"),
        (' class="missing"', "ratio of geometric means", "MixedLM", "80", "\u2014", "\u2014", "\u2014",
         "not a finite number"),
        ("", "share preferring hierarchical", "Wilson interval", "22", "0.680", "0.460 to 0.840", "0.200", ""),
    ]
    assert "<caption>Preference (section 1) (sensitivity: without the exclusions)</caption>" in html
    assert "No estimate in this table." in html
    assert not re.search(r"\bnan\b", Page(html).words, flags=re.IGNORECASE)
    methods = Page(html).words.split("Methods", 1)[1]
    assert ("The tables' estimates were computed with: Wilson interval; logistic GLMM (participant intercept); "
            "MixedLM." in methods)
    assert "Intervals are 95 %." in methods and "also computed without the exclusions" in methods
    assert "no interval" not in methods  # no descriptive rows here: nothing to excuse


def test_the_methods_paragraph_names_the_rule_the_methods_and_the_versions(page):
    methods = Page(page).words.split("Methods", 1)[1]
    assert ("A participant was excluded if their session was screened out (ended at a failed attention check), "
            "or if their objective accuracy (the share of their choice answers that are right; a timed-out answer "
            "is wrong) was below 50 %.") in methods
    for name in ("pandas", "matplotlib", "hltl-tui"):
        assert f"{name} {version(name)}" in methods
    assert f"Python {platform.python_version()}" in methods
    assert re.search(r"scipy (\d+\.\d+|not installed)", methods) and re.search(
        r"statsmodels (\d+\.\d+|not installed)", methods)


def test_the_figures_are_embedded_pngs_with_alternative_texts_that_give_their_numbers(page):
    images = Page(page).all("img")
    assert len(images) == 2
    for image in images:
        kind, data = image["src"].split(",", 1)
        assert kind == "data:image/png;base64"
        with Image.open(io.BytesIO(base64.b64decode(data))) as png:
            assert png.format == "PNG" and png.width > 800
    preferences, objective = (image["alt"] for image in images)
    assert "3 analysed participants" in preferences and "task1 3" in preferences and "task4 1" in preferences
    assert "obj3 33.3 %" in objective and "obj1 80.0 s" in objective
    assert len(Page(page).all("figcaption")) == 2


def test_the_page_needs_nothing_from_outside(page):
    assert not re.search(r"https?://", page)
    shown = Page(page)
    assert shown.all("link") == [] and shown.all("script") == [] and shown.all("iframe") == []
    for tag, attrs in shown.tags:
        for name in ("src", "href"):
            assert attrs.get(name) is None or attrs[name].startswith(("data:", "#")), (tag, attrs)
    assert "@import" not in page and "url(" not in page


def test_the_page_has_the_structure_a_screen_reader_needs(page):
    shown = Page(page)
    assert shown.all("html") == [{"lang": "en"}]
    assert len(shown.all("h1")) == 1 and len(shown.all("h2")) == 5 and shown.all("title")
    headers = shown.all("th")
    assert headers and all(attrs.get("scope") in ("col", "row") for attrs in headers)
    assert len(shown.all("caption")) == len(shown.all("table"))
    assert all(attrs.get("alt") for attrs in shown.all("img"))


def test_study_texts_are_text_not_markup(tmp_path):
    from hltl.studies.study_file import load_study

    study = load_study(MINIMAL.replace("title: T", "title: \"<b>Bold</b> & <script>x</script>\""),
                       filename="m.yaml", folder=str(tmp_path))
    with Store(tmp_path / "m.db") as store:
        store.new_session("A", study, 0, realise(study, 0))
        data = recorded(store, study)
    html = render_report(study, data, (), {}, **CRITERIA)
    assert "&lt;b&gt;Bold&lt;/b&gt; &amp; &lt;script&gt;x&lt;/script&gt;" in html and "<script>" not in html
    assert "No statistical table was computed." in html and "No figure: no answers to draw." in html


def test_it_refuses_to_overwrite_and_names_what_is_wrong(made, database, tmp_path):
    out, _ = made
    again = hltl("study", "report", "--db", database, "--out", out, check_rc=1)
    assert "exists already; give --force to replace it" in again.stderr and len(again.stderr.splitlines()) <= 3
    (tmp_path / "file").write_text("x")
    named = hltl("study", "report", "--db", database, "--out", tmp_path / "file", check_rc=1)
    assert "is a file, not a folder" in named.stderr
    missing = hltl("study", "report", "--db", tmp_path / "none.db", "--out", tmp_path / "o", check_rc=1)
    assert "Traceback" not in missing.stderr and missing.stderr.strip()
    (tmp_path / "other.yaml").write_text(MINIMAL, encoding="utf-8")
    other = hltl("study", "report", tmp_path / "other.yaml", "--db", database, "--out", tmp_path / "o", check_rc=1)
    assert "no session of the study 's'" in other.stderr and "ran another study file" in other.stderr
    assert not (tmp_path / "o" / "report.html").exists()


@pytest.mark.slow  # over 2 s (a server, a second database): make test-slow
def test_a_postgresql_store_gives_the_same_flow(postgres_cluster, study, tmp_path, monkeypatch):
    monkeypatch.setattr("hltl.studies.printing.chromium", lambda: None)
    url = postgres_cluster.new_database()
    fill(url, study)
    hltl("study", "report", "--db", url, "--out", tmp_path / "pg")
    html = (tmp_path / "pg" / "report.html").read_text(encoding="utf-8")
    assert flow_counts(html) == FLOW
    assert "0.857" in html or "share preferring hierarchical" in html


# --- in chromium (the slow suite; CI installs chromium) --------------------------------------------


BROWSER_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--no-first-run", "--disable-dev-shm-usage"]  # root needs --no-sandbox


def _chromium_or_fail():
    from hltl.studies.printing import chromium

    found = chromium()
    if found is None:
        pytest.fail("chromium is not installed: the report's PDF and browser tests need it "
                    "(apt-get install chromium; .ci/run installs it)", pytrace=False)
    return found


@pytest.mark.slow  # over 2 s: make test-slow
def test_chromium_prints_the_report_to_pdf(database, tmp_path):
    from pypdf import PdfReader

    _chromium_or_fail()
    ran = hltl("study", "report", "--db", database, "--out", tmp_path)
    assert f"wrote {tmp_path / 'report.pdf'}" in ran.stdout.splitlines()
    pdf = tmp_path / "report.pdf"
    assert pdf.read_bytes().startswith(b"%PDF-")
    reader = PdfReader(pdf)
    text = re.sub(r"\s+", " ", " ".join(p.extract_text() for p in reader.pages))
    assert len(reader.pages) >= 3
    for words in ("Flow of participants", "Excluded after completing", "Methods", f"pandas {version('pandas')}"):
        assert words in text, words
    assert sum(len(p.images) for p in reader.pages) >= 2  # the two figures


@pytest.mark.slow  # over 2 s: make test-slow
def test_axe_finds_no_violation_on_the_page_in_chromium(page, tmp_path):
    from axe_playwright_python.sync_playwright import Axe
    from playwright.sync_api import sync_playwright

    browser_path = _chromium_or_fail()
    (tmp_path / "report.html").write_text(page, encoding="utf-8")
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=str(browser_path), args=BROWSER_ARGS)
        try:
            tab = browser.new_page(viewport={"width": 1280, "height": 900})
            requests = []
            tab.on("request", lambda request: requests.append(request.url))
            tab.goto((tmp_path / "report.html").as_uri())
            result = Axe().run(tab).response
            widths = tab.evaluate("[document.documentElement.scrollWidth, innerWidth]")
        finally:
            browser.close()
    assert len(result["passes"]) > 10  # axe did look
    assert [(v["id"], v["help"]) for v in result["violations"]] == []
    assert all(url.startswith(("file:", "data:")) for url in requests), requests
    assert widths[0] <= widths[1]


def test_the_text_analysis_says_a_screened_out_participant_was_screened_out(database):
    """It printed ``X1: `` with no reason: the words followed the figures, not the rule's reasons."""
    said = hltl("study", "analyze", "--db", database).stdout
    assert "  X1: screened out (the study ended their session at a failed attention check)\n" in said, said
    assert "  P4: objective accuracy 12.5 % (below 50 %)\n" in said, said

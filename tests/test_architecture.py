"""The shape ARCHITECTURE.md asks for: one installed namespace, and imports that only point down.

The dependency direction is read from every import statement; the namespace is tested as a user
meets it, from a folder of their own that holds a ``grammar.py`` and a ``samples/`` folder.
"""

from __future__ import annotations

import ast
import importlib.metadata
import re
import subprocess
import sys
import tomllib

import pytest

from tests.conftest import ROOT

PACKAGES = {"grammar": "hltl.grammar", "planner": "hltl.planner", "studies": "hltl.studies",
            "hltl_tui": "hltl.tui", "samples": "hltl.samples"}  # folder -> installed name
FORBIDDEN = {
    "grammar": {"hltl.planner", "hltl.studies", "hltl.tui", "textual", "rich"},
    "planner": {"hltl.studies", "hltl.tui", "textual", "rich"},
    "studies": {"hltl.planner", "hltl.tui", "textual", "rich"},
}
GENERIC = ("grammar", "planner", "studies", "samples", "hltl_tui")


def imported_modules(path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
    return names


def reaches(module: str, forbidden: set[str]) -> set[str]:
    """The forbidden packages ``module`` is (or is inside of)."""
    return {name for name in forbidden if module == name or module.startswith(name + ".")}


def reaches_any(modules: set[str], package: str) -> bool:
    """Whether one of ``modules`` is ``package`` or inside it."""
    return any(reaches(module, {package}) for module in modules)


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_packages_import_only_downwards(package):
    offenders = {}
    for path in (ROOT / package).rglob("*.py"):
        bad = set().union(*(reaches(m, FORBIDDEN[package]) for m in imported_modules(path)))
        if bad:
            offenders[str(path.relative_to(ROOT))] = sorted(bad)
    assert offenders == {}


def test_the_code_imports_the_packages_by_their_installed_names_only():
    offenders = {}
    for folder in PACKAGES:
        for path in (ROOT / folder).rglob("*.py"):
            generic = {m for m in imported_modules(path) if m.split(".")[0] in GENERIC}
            if generic:
                offenders[str(path.relative_to(ROOT))] = sorted(generic)
    assert offenders == {}


def test_the_wheel_installs_one_namespace():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]
    assert all(name == "hltl" or name.startswith("hltl.") for name in config["packages"])
    assert config["package-dir"] == {name: folder for folder, name in PACKAGES.items()}
    assert set(config["package-data"]) <= set(PACKAGES.values())
    folders = {str(path.parent.relative_to(ROOT)).replace("/", ".")
               for folder in PACKAGES for path in (ROOT / folder).rglob("__init__.py")}
    listed = {name.removeprefix("hltl.") for name in config["packages"]}
    installed = {folder.replace(folder.split(".")[0], PACKAGES[folder.split(".")[0]].removeprefix("hltl."), 1)
                 for folder in folders}
    assert installed <= listed  # every code package travels in the wheel


def test_a_grammar_module_and_a_samples_folder_where_the_user_works_change_nothing(tmp_path):
    (tmp_path / "grammar.py").write_text("raise SystemExit('the user grammar.py was imported')\n")
    (tmp_path / "planner.py").write_text("raise SystemExit('the user planner.py was imported')\n")
    (tmp_path / "samples").mkdir()
    spec = ROOT / "samples" / "specs" / "scenario1.hltl"
    done = subprocess.run([sys.executable, "-m", "hltl.tui.cli", "check", str(spec)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "user" not in done.stdout + done.stderr


def test_importing_every_module_loads_nothing_outside_the_namespace(tmp_path):
    code = ("import importlib, pkgutil, sys\n"
            "for package in ('hltl.grammar', 'hltl.planner', 'hltl.studies', 'hltl.tui'):\n"
            "    path = importlib.import_module(package).__path__\n"
            "    for info in pkgutil.walk_packages(path, prefix=package + '.'):\n"
            "        if not info.name.endswith('__main__'):\n"
            "            importlib.import_module(info.name)\n"
            f"print(sorted({{m for m in sys.modules if m.split('.')[0] in {GENERIC!r}}}))\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                          timeout=120, check=True)
    assert done.stdout.strip() == "[]"


def declared_distributions() -> set[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    requirements = list(project["dependencies"])
    for extra in project.get("optional-dependencies", {}).values():
        requirements += extra
    return {canonical(re.split(r"[\s\[<>=!~;]", requirement, maxsplit=1)[0]) for requirement in requirements}


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def test_every_third_party_import_of_the_code_is_declared():
    distributions = importlib.metadata.packages_distributions()
    imported = set()
    for folder in PACKAGES:
        for path in (ROOT / folder).rglob("*.py"):
            imported |= {module.split(".")[0] for module in imported_modules(path)}
    third_party = {name for name in imported if name not in sys.stdlib_module_names and name != "hltl"}
    undeclared = {name: distributions.get(name) for name in third_party
                  if not {canonical(d) for d in distributions.get(name, [name])} & declared_distributions()}
    assert undeclared == {}


# --- package faces: an __init__ imports nothing heavy ----------------------------------------

def loaded_after(code: str) -> set[str]:
    """The modules a fresh interpreter holds after running ``code``."""
    done = subprocess.run([sys.executable, "-c", f"{code}\nimport sys\nprint(' '.join(sorted(sys.modules)))"],
                          cwd=ROOT, capture_output=True, text=True, timeout=60, check=True)
    return set(done.stdout.splitlines()[-1].split())


FACES = sorted(str(path.parent.relative_to(ROOT)).replace("/", ".") for folder in PACKAGES
               for path in (ROOT / folder).rglob("__init__.py"))
HEAVY = ("lark", "numpy", "pandas", "matplotlib", "networkx", "yaml", "textual", "rich")


def installed_name(folder: str) -> str:
    top, _, rest = folder.partition(".")
    return PACKAGES[top] + (f".{rest}" if rest else "")


@pytest.mark.parametrize("folder", FACES)
def test_importing_a_package_runs_its_face_alone(folder):
    package = installed_name(folder)
    loaded = loaded_after(f"import {package}")
    ancestors = {".".join(package.split(".")[:n]) for n in range(1, package.count(".") + 2)}
    ours = {name for name in loaded if name == "hltl" or name.startswith("hltl.")}
    assert ours <= ancestors | {"hltl.grammar", "hltl.grammar.lazy"}  # the lazy faces' helper
    assert {name.split(".")[0] for name in loaded} & set(HEAVY) == set()


def test_the_engine_builds_an_automaton_without_the_planner():
    loaded = loaded_after("from hltl.grammar import parse_formula\n"
                          "from hltl.planner.automata import ltlf_to_dfa\n"
                          "assert ltlf_to_dfa(parse_formula('F a & G !b')).num_states == 2")
    planner = {name for name in loaded if name.startswith("hltl.planner.")}
    assert planner and all(name.startswith("hltl.planner.automata") for name in planner), sorted(planner)


@pytest.mark.parametrize("statement, absent", [
    ("from hltl.grammar import HltlError", ("lark", "hltl.grammar.parser", "hltl.grammar.check")),
    ("from hltl.planner import WorldError", ("lark", "hltl.planner.search", "hltl.planner.heuristics.registry")),
    ("from hltl.planner import bundled_world", ("hltl.planner.search", "hltl.planner.heuristics.registry",
                                                "hltl.planner.automata.compile")),
    ("from hltl.studies import StudyError", ("yaml", "pandas", "hltl.studies.study_file")),
    ("from hltl.planner.heuristics import Heuristic", ("hltl.planner.heuristics.registry", "hltl.planner.search")),
])
def test_a_name_from_a_face_loads_its_own_module_only(statement, absent):
    loaded = loaded_after(statement)
    assert {name for name in absent if name in loaded} == set()


@pytest.mark.parametrize("package", ["hltl.grammar", "hltl.planner", "hltl.planner.automata",
                                     "hltl.planner.heuristics", "hltl.planner.reasoning", "hltl.studies"])
def test_every_name_a_face_exports_is_there(package):
    import importlib

    face = importlib.import_module(package)
    assert face.__all__ and set(face.__all__) <= set(dir(face))
    assert all(getattr(face, name) is not None for name in face.__all__)
    with pytest.raises(AttributeError, match="no attribute 'misspelt'"):
        face.misspelt  # noqa: B018


def test_a_submodule_never_takes_the_name_of_an_export_it_shares():
    # hltl.planner.plan (a module) beside plan (the function); reasoning.equivalence likewise
    import hltl.planner.plan
    import hltl.planner.reasoning.equivalence
    from hltl.planner import plan
    from hltl.planner.reasoning import equivalence

    assert callable(plan) and plan.__module__ == "hltl.planner.planning"
    assert callable(equivalence) and equivalence.__module__ == "hltl.planner.reasoning.equivalence"
    assert hltl.planner.plan is plan


def test_the_experiments_are_the_bench_package_and_the_library_never_imports_it():
    bench = {path.stem for path in (ROOT / "planner" / "bench").glob("*.py")} - {"__init__"}
    assert bench == {"automata", "plans", "optimum", "paper_tables", "scale", "world_lint", "slow_formulas",
                     "families", "automata_families", "mona", "community"}
    offenders = {str(path.relative_to(ROOT)) for folder in ("grammar", "planner", "studies")
                 for path in (ROOT / folder).rglob("*.py") if "bench" not in path.relative_to(ROOT).parts
                 if reaches_any(imported_modules(path), "hltl.planner.bench")}
    assert offenders == set()


def test_library_code_never_chooses_a_matplotlib_backend():
    """The faces choose it; figures are ``matplotlib.figure.Figure`` objects, which need none."""
    offenders = set()
    for folder in ("grammar", "planner", "studies"):
        for path in (ROOT / folder).rglob("*.py"):
            tree = ast.parse(path.read_text(encoding="utf-8"))
            calls = {ast.unparse(node.func) for node in ast.walk(tree) if isinstance(node, ast.Call)}
            if "matplotlib.use" in calls or reaches_any(imported_modules(path), "matplotlib.pyplot"):
                offenders.add(str(path.relative_to(ROOT)))
    assert offenders == set()


# --- the Textual rule (docs/app.md) ---------------------------------------------------------

TEXTUAL_ALLOWED = {"app.py", "studio.py", "palette.py", "keymap.py", "user_keys.py",
                   "screens", "widgets"}  # the app's own modules, under hltl_tui/


def test_only_the_apps_modules_import_textual():
    importers = {str(path.relative_to(ROOT / "hltl_tui")) for path in (ROOT / "hltl_tui").rglob("*.py")
                 if reaches_any(imported_modules(path), "textual")}
    assert importers and {name.split("/")[0] for name in importers} <= TEXTUAL_ALLOWED, sorted(importers)


@pytest.mark.parametrize("argv", [["--help"], ["check", "samples/specs/scenario1.hltl"]])
def test_the_command_line_never_loads_textual(argv):
    loaded = loaded_after("from hltl.tui.cli import main\n"
                          f"try:\n    main({argv!r})\nexcept SystemExit:\n    pass")
    assert "hltl.tui.cli.check" in loaded  # --help builds every command's parser
    assert {name for name in loaded if name.split(".")[0] == "textual"} == set()


def test_the_command_lines_help_loads_no_library_it_does_not_print_with():
    loaded = loaded_after("from hltl.tui.cli import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass")
    assert {name.split(".")[0] for name in loaded} & set(HEAVY) == set()

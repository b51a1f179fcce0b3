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

"""Dependencies point one way: the core (geometry and stages, planner) never imports the I/O
layer or the front ends, even lazily inside a function; the application layer (app, and argv
for the front ends that read argv) sits under the front ends (cli, batch, server), which never
import each other; only the program (main) imports them; nothing imports in a circle. Library
messages name options by their Python names (`` `name` ``), never by a flag."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "boustro"
CORE = ["region", "geo", "geometry", "skeleton", "freespace", "frame", "decompose", "sweep",
        "paths", "route", "turns", "wind", "camera", "flight", "check", "planner", "model",
        "trim", "sorties", "angle", "terrain", "corners", "directions",
        "errors"]
IO = ("formats", "render", "mission", "cli", "report", "server", "web", "batch", "sitl", "app",
      "argv", "main", "files")
#: The front ends, the program over them, and the layer under them that reads argv.
FRONT_ENDS = ("cli", "batch", "server")
ABOVE_APP = (*FRONT_ENDS, "main", "argv", "web", "__main__")


def modules() -> list[str]:
    """The package's modules by their top-level name (a subpackage is one module)."""
    return sorted({f.relative_to(PACKAGE).parts[0].removesuffix(".py")
                   for f in PACKAGE.rglob("*.py")})


def imported(module: str) -> set[str]:
    """Every boustro module ``module`` (a file, or every file of a subpackage) imports, at the
    top or inside a function, by top-level name (itself left out)."""
    files = [PACKAGE / f"{module}.py"] if (PACKAGE / f"{module}.py").exists() else sorted(
        (PACKAGE / module).rglob("*.py"))
    out: set[str] = set()
    for f in files:
        inner = f.parent != PACKAGE
        out |= _imports(ast.parse(f.read_text()), inner)
    return out - {module}


def _imports(tree: ast.AST, inner: bool) -> set[str]:
    # Imports under ``if TYPE_CHECKING:`` name types for annotations and never run.
    typing_only = {id(n) for block in ast.walk(tree) if isinstance(block, ast.If)
                   and isinstance(block.test, ast.Name) and block.test.id == "TYPE_CHECKING"
                   for stmt in block.body for n in ast.walk(stmt)}
    out: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.ImportFrom) and node.level:
            # ``from . import x`` / ``from .x import y``; in a subpackage, ``from ..x``.
            top = node.level == 2 or (node.level == 1 and not inner)
            if not top:
                continue
            name = (node.module or "").split(".")[0]
            out |= {name} if name else {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("boustro."):
            out.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            out |= {a.name.split(".")[1] for a in node.names if a.name.startswith("boustro.")}
    return out


@pytest.mark.parametrize("module", CORE)
def test_core_module_imports_no_io(module):
    assert not imported(module) & set(IO), module


@pytest.mark.parametrize("module", FRONT_ENDS)
def test_no_front_end_imports_another_or_the_program(module):
    assert not imported(module) & {*FRONT_ENDS, "main"}, module


def test_only_the_front_end_layer_imports_app_and_nothing_below_imports_it():
    users = {m for m in modules() if "app" in imported(m)}
    assert users and users <= set(ABOVE_APP), users
    below = [m for m in modules() if m not in ABOVE_APP]
    assert {m: imported(m) & set(ABOVE_APP) for m in below
            if imported(m) & set(ABOVE_APP)} == {}


def test_the_program_alone_imports_the_front_ends():
    importers = {m for m in modules() for f in FRONT_ENDS if f in imported(m)}
    assert importers == {"main"}


def test_no_import_circle():
    graph = {m: imported(m) for m in modules()}

    def reach(start: str) -> set[str]:
        seen, todo = set(), [start]
        while todo:
            for nxt in graph.get(todo.pop(), ()):
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return seen

    assert [m for m in graph if m in reach(m)] == []
    # The pictures are one of the formats' writers: formats -> render, never back.
    assert "render" in graph["formats"] and "formats" not in graph["render"]


def test_the_checker_sees_a_subpackages_imports_of_the_package():
    tree = ast.parse("from ..render import x\nfrom .kml import y\nfrom . import wkt\n")
    assert _imports(tree, inner=True) == {"render"}
    assert _imports(ast.parse("from . import cli\nfrom .app import z\n"), False) == {
        "cli", "app"}
    typed = "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .flight import L\n"
    assert _imports(ast.parse(typed), False) == set()


def test_the_checker_sees_a_lazy_import(tmp_path, monkeypatch):
    # The oracle itself: a function-level import of the I/O layer is found.
    (tmp_path / "probe.py").write_text("def f():\n    from .formats import read_rings\n")
    monkeypatch.setattr(__import__(__name__), "PACKAGE", tmp_path)
    assert "formats" in imported("probe")


def test_units_stay_small():
    """No function over 80 lines of code, no class over 200 (a unit that outgrows a screen
    has a seam); a docstring's lines (its contract and examples) are not code."""
    big = []
    for f in sorted(PACKAGE.rglob("*.py")):
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.FunctionDef | ast.ClassDef):
                limit = 200 if isinstance(node, ast.ClassDef) else 80
                first = node.body[0]
                doc = (first.end_lineno - first.lineno + 1 if isinstance(first, ast.Expr)
                       and isinstance(first.value, ast.Constant)
                       and isinstance(first.value.value, str) else 0)
                if node.end_lineno - node.lineno + 1 - doc > limit:
                    big.append(f"{f.name}:{node.name}")
    assert big == []


def test_every_module_declares_its_public_names():
    """``__all__`` in every module: each name in it is defined there (or imported to be
    re-exported), and every public function, class and constant defined there is in it."""
    wrong = {}
    for f in sorted(PACKAGE.rglob("*.py")):
        if f.name == "__main__.py":
            continue
        tree = ast.parse(f.read_text())
        declared = None
        defined, imported_names = set(), set()
        for node in tree.body:
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
                defined.add(node.name)
            elif isinstance(node, ast.Assign | ast.AnnAssign):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                for t in targets:
                    names = [t] if isinstance(t, ast.Name) else getattr(t, "elts", [])
                    for n in names:
                        if isinstance(n, ast.Name) and n.id == "__all__":
                            declared = set(ast.literal_eval(node.value))
                        elif isinstance(n, ast.Name):
                            defined.add(n.id)
            elif isinstance(node, ast.ImportFrom):
                imported_names |= {a.asname or a.name for a in node.names}
        public = {n for n in defined if not n.startswith("_")}
        if "__getattr__" in defined:  # names made on first use (the package's lazy ones)
            imported_names |= declared or set()
        if declared is None or declared - defined - imported_names or public - declared:
            wrong[str(f.relative_to(PACKAGE))] = (None if declared is None else sorted(
                (declared - defined - imported_names) | (public - declared)))
    assert wrong == {}, wrong


"""Dependencies point one way: the core (geometry and stages, planner) never imports the I/O
layer or the front ends, even lazily inside a function."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "boustro"
CORE = ["region", "geo", "geometry", "skeleton", "freespace", "frame", "decompose", "sweep",
        "paths", "route", "turns", "wind", "camera", "flight", "check", "planner", "model",
        "trim", "sorties", "angle", "terrain", "corners",
        "errors"]
IO = ("formats", "render", "mission", "cli", "report", "server", "web", "batch", "sitl")


def imported(module: str) -> set[str]:
    """Every boustro module ``module`` imports, at the top or inside a function."""
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level:
            out.add((node.module or "").split(".")[0])
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("boustro."):
            out.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            out |= {a.name.split(".")[1] for a in node.names if a.name.startswith("boustro.")}
    return out


@pytest.mark.parametrize("module", CORE)
def test_core_module_imports_no_io(module):
    assert not imported(module) & set(IO), module


def test_the_checker_sees_a_lazy_import(tmp_path, monkeypatch):
    # The oracle itself: a function-level import of the I/O layer is found.
    (tmp_path / "probe.py").write_text("def f():\n    from .formats import read_rings\n")
    monkeypatch.setattr(__import__(__name__), "PACKAGE", tmp_path)
    assert "formats" in imported("probe")


def test_units_stay_small():
    """No function over 80 lines, no class over 200 (a unit that outgrows a screen has a
    seam)."""
    big = []
    for f in sorted(PACKAGE.rglob("*.py")):
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.FunctionDef | ast.ClassDef):
                limit = 200 if isinstance(node, ast.ClassDef) else 80
                if node.end_lineno - node.lineno + 1 > limit:
                    big.append(f"{f.name}:{node.name}")
    assert big == []

"""The examples in the docstrings run (each is a small case worked by hand in its docstring):
every module of the package, and the public stages have one."""

from __future__ import annotations

import doctest
import importlib
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "boustro"
MODULES = sorted(
    ".".join(("boustro", *f.relative_to(PACKAGE).with_suffix("").parts)).removesuffix(
        ".__init__")
    for f in PACKAGE.rglob("*.py") if f.name != "__main__.py")
#: The stages a user scripts: each shows how in an example.
WITH_EXAMPLES = ["boustro.region_from_polygon", "boustro.planner.plan",
                 "boustro.angle.choose_angle", "boustro.wind.flight_time",
                 "boustro.flight.launch_for", "boustro.sorties.split_sorties",
                 "boustro.skeleton.offsets.offset", "boustro.app.plan_survey"]


@pytest.mark.parametrize("name", MODULES)
def test_the_examples_in_the_docstrings_hold(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, name


@pytest.mark.parametrize("path", WITH_EXAMPLES)
def test_the_public_stages_have_an_example(path):
    module, _, name = path.rpartition(".")
    doc = getattr(importlib.import_module(module), name).__doc__ or ""
    assert ">>> " in doc and "Examples\n" in doc.replace("    ", "")

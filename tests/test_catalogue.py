"""The catalogue of bad and awkward inputs (tests/data/catalogue.json, written by
tests/data/make_catalogue.py): each gives its named error with exit code 2 and one line on
stderr, or a valid plan; and the two generated giants."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import boustro
from boustro import errors
from boustro.formats import read_rings
from boustro.main import main
from boustro.planner import north_of
from boustro.region import prepare_region

DATA = Path(__file__).resolve().parent / "data"
ENTRIES = json.loads((DATA / "catalogue.json").read_text())["entries"]


def option(opts: list[str], name: str, default: float | None = None) -> float | None:
    return float(opts[opts.index(name) + 1]) if name in opts else default


@pytest.mark.parametrize("entry", ENTRIES, ids=[e["file"] for e in ENTRIES])
def test_catalogue_entry(entry, tmp_path: Path, capsys):
    src = DATA / entry["file"]
    out = tmp_path / entry.get("output", "plan.geojson")
    code = main(["plan", str(src), "-o", str(out), *entry["options"]])
    captured = capsys.readouterr()
    if entry.get("plan"):
        assert code == 0, captured.err
        doc = json.loads(out.read_text())
        assert doc["properties"]["self_check"] == "passed"
        assert doc["properties"]["min_fence_clearance_m"] >= 3 - 1e-3
        if "warning" in entry:
            assert entry["warning"] in captured.err
        return
    assert code == 2
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and entry["match"] in lines[0], captured.err
    assert "Traceback" not in captured.err
    assert list(tmp_path.iterdir()) == []  # nothing written, not even a partial file
    if "output" in entry:
        return  # an error of the command line, not of the library
    cls = getattr(errors, entry["error"])
    with pytest.raises(cls, match=entry["match"].replace("(", r"\(").replace(")", r"\)")):
        region, frame = prepare_region(read_rings(src),
                                       "local" if "--crs" in entry["options"] else "auto")
        opts = entry["options"]
        boustro.plan(region, boustro.Settings(option(opts, "--spacing"),
                                              margin=option(opts, "--margin", 5.0)),
                     north=north_of(region, frame))


def test_a_100000_vertex_boundary_is_refused_by_name():
    ang = np.linspace(0, 2 * np.pi, 100_000, endpoint=False)
    outer = np.column_stack([1000 * np.cos(ang), 1000 * np.sin(ang)])
    with pytest.raises(errors.InvalidRegion, match="100,000 vertices, more than boustro plans"):
        boustro.region_from_polygon(outer)


def test_a_thousand_zones_plan_safely():
    zones = []
    for i in range(1000):
        cx, cy = 30 + 60 * (i % 32), 30 + 60 * (i // 32)
        zones.append([(cx - 8, cy - 8), (cx + 8, cy - 8), (cx + 8, cy + 8), (cx - 8, cy + 8)])
    region = boustro.region_from_polygon([(0, 0), (1920, 0), (1920, 1920), (0, 1920)], zones)
    p = boustro.plan(region, boustro.Settings(10, margin=5, angle=0))
    assert p.check.ok and p.check.min_zone_clearance >= 5 - 1e-3
    # By the legs alone (camera on), 97.6 % measured: the rest lies beside each zone's margin
    # square, where the connections around it (camera off) fly.
    assert p.check.coverage >= 0.97

"""The command: exit codes, one-line errors, no partial files, the output's structure."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from boustro.cli import main
from conftest import shared


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "boustro.cli", *args], capture_output=True,
                          text=True, check=False)


def test_plan_writes_geojson_with_all_layers_and_summary(tmp_path: Path, capsys):
    out = tmp_path / "plan.geojson"
    code = main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out),
                 "--spacing", "10", "--margin", "5", "--angle", "90"])
    assert code == 0
    doc = json.loads(out.read_text())
    assert doc["type"] == "FeatureCollection"
    kinds = {f["properties"]["kind"] for f in doc["features"]}
    assert {"path", "leg", "connection", "cell", "free_space", "boundary", "exclusion"} <= kinds
    s = doc["properties"]
    assert s["self_check"] == "passed"
    assert s["coverage"] >= 0.99
    assert s["angle_deg"] == pytest.approx(90.0)
    assert s["min_zone_clearance_m"] >= 5 - 1e-3
    # Output in the input's CRS: lon/lat near 23.8 E, 61.5 N.
    lon, lat = doc["features"][0]["geometry"]["coordinates"][0]
    assert 23.79 < lon < 23.81 and 61.49 < lat < 61.51
    printed = capsys.readouterr().out
    assert "coverage of free space" in printed and "safety check" in printed


def test_local_input_keeps_its_crs(tmp_path: Path):
    out = tmp_path / "plan.geojson"
    assert main(["plan", str(shared("cases", "b_convex.local.geojson")), "-o", str(out),
                 "--spacing", "10", "-q"]) == 0
    doc = json.loads(out.read_text())
    assert "+proj=tmerc" in doc["crs_proj4"]
    xs = [c[0] for f in doc["features"] if f["properties"]["kind"] == "leg"
          for c in f["geometry"]["coordinates"]]
    assert min(xs) > -1000 and max(xs) < 1000  # metres, not degrees


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["missing.geojson"], "no such file"),
        (["{case}", "--spacing", "0"], "--spacing"),
        (["{case}", "--spacing", "-5"], "--spacing"),
        (["{case}", "--margin", "nan"], "--margin"),
        (["{case}", "--spacing", "10", "--margin", "400"], "no free space"),
        (["{case}", "--crs", "EPSG:999999"], "--crs"),
    ],
)
def test_bad_input_is_one_line_and_exit_code_2(tmp_path: Path, args, needle):
    case = str(shared("cases", "a_L_2holes.geojson"))
    out = tmp_path / "plan.geojson"
    argv = ["plan", *[a.replace("{case}", case) for a in args], "-o", str(out)]
    if "--spacing" not in argv:
        argv += ["--spacing", "10"]
    r = run(*argv)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0]
    assert "Traceback" not in r.stderr
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_bad_files_name_the_problem(tmp_path: Path):
    broken = tmp_path / "broken.geojson"
    broken.write_text('{"type": "FeatureCollection", "features": [')
    r = run("plan", str(broken), "-o", str(tmp_path / "o.geojson"), "--spacing", "10")
    assert r.returncode == 2 and "not valid JSON" in r.stderr
    bowtie = tmp_path / "bowtie.geojson"
    bowtie.write_text(json.dumps({"type": "Polygon", "coordinates": [
        [[0, 0], [10, 10], [10, 0], [0, 10], [0, 0]]]}))
    r = run("plan", str(bowtie), "-o", str(tmp_path / "o.geojson"), "--spacing", "1",
            "--crs", "local")
    assert r.returncode == 2
    assert "ring 0 (outer)" in r.stderr and "crosses itself at (5, 5)" in r.stderr


def test_unknown_output_extension_and_missing_folder(tmp_path: Path):
    case = str(shared("cases", "a_L_2holes.geojson"))
    r = run("plan", case, "-o", str(tmp_path / "plan.xyz"), "--spacing", "10")
    assert r.returncode == 2 and "unknown output extension" in r.stderr
    r = run("plan", case, "-o", str(tmp_path / "nope" / "plan.geojson"), "--spacing", "10")
    assert r.returncode == 2 and "does not exist" in r.stderr


def test_help_speaks_to_a_surveyor():
    r = run("plan", "--help")
    assert r.returncode == 0
    for word in ("exclusion", "--spacing", "--margin", "--angle", "clockwise from north"):
        assert word in r.stdout


def test_safety_check_failure_is_exit_code_3_and_writes_nothing(tmp_path: Path, monkeypatch):
    import boustro.planner as planner
    from boustro.types import CheckReport

    def failing(*a, **k):
        return CheckReport(False, ("the path comes 1.000 m from exclusion zone z",), 1.0, 5.0,
                           1.0, 1.0, 1.0)

    monkeypatch.setattr(planner, "check_plan", failing)
    out = tmp_path / "plan.geojson"
    code = main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out),
                 "--spacing", "10"])
    assert code == 3
    assert not out.exists()

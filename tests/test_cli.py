"""The command: exit codes, one-line errors, no partial files, the output's structure."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from boustro.main import main
from conftest import shared


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "boustro", *args], capture_output=True,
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
    from boustro.model import CheckReport

    def failing(*a, **k):
        return CheckReport(False, ("the path comes 1.000 m from exclusion zone z",), 1.0, 5.0,
                           1.0, 1.0, 1.0)

    monkeypatch.setattr(planner, "check_plan", failing)
    out = tmp_path / "plan.geojson"
    code = main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out),
                 "--spacing", "10"])
    assert code == 3
    assert not out.exists()


def test_a_fault_of_ours_is_one_line_exit_1_and_writes_nothing(tmp_path: Path, monkeypatch,
                                                               capsys):
    import boustro.cli as cli

    def broken(*a, **k):
        raise ValueError("boom")

    monkeypatch.setattr(cli, "plan_survey", broken)
    out = tmp_path / "plan.geojson"
    args = ["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out), "--spacing",
            "10"]
    assert main(args) == 1
    err = capsys.readouterr().err
    assert err.startswith("boustro: internal error: ValueError: boom (a fault in boustro")
    assert "Traceback" not in err and err.count("\n") == 1
    assert not out.exists()
    with pytest.raises(ValueError, match="boom"):  # --debug shows where
        main([*args, "--debug"])


CASES = ["a_L_2holes", "b_convex", "c_comb3", "d_5holes"]


def _field_lonlat(name: str):
    """The case's field in lon/lat, from its RFC 7946 file (the oracle: not the planner)."""
    from shapely.geometry import shape

    doc = json.loads(shared("cases", f"{name}.geojson").read_text())
    return shape(doc["features"][0]["geometry"])


@pytest.mark.parametrize("name", CASES)
def test_missions_from_metric_input_lie_on_the_field_in_lonlat(tmp_path: Path, name):
    from pymavlink import mavwp
    from shapely.geometry import Point

    out_plan, out_wp = tmp_path / "m.plan", tmp_path / "m.waypoints"
    assert main(["plan", str(shared("cases", f"{name}.local.geojson")), "-o", str(out_plan),
                 "-o", str(out_wp), "--spacing", "10", "--margin", "5", "--altitude", "50",
                 "--angle", "0", "-q"]) == 0
    # The outline without its holes, grown by 1 m: every waypoint is over the field.
    field = _field_lonlat(name)
    outline = type(field)(field.exterior.coords).buffer(1 / 111_000)
    doc = json.loads(out_plan.read_text())
    lat, lon, _ = doc["mission"]["plannedHomePosition"]
    assert outline.covers(Point(lon, lat)), (lon, lat)
    positions = [(it["params"][5], it["params"][4]) for it in doc["mission"]["items"]
                 if it["frame"] == 3]
    assert positions and all(outline.covers(Point(p)) for p in positions)
    loader = mavwp.MAVWPLoader()
    assert loader.load(str(out_wp)) > 0
    wps = [loader.wp(i) for i in range(loader.count()) if loader.wp(i).frame == 3]
    assert wps and all(outline.covers(Point(w.y, w.x)) for w in wps)
    assert all(61.4 < w.x < 61.6 and 23.7 < w.y < 23.9 for w in wps)


def test_local_metres_without_a_place_refuse_missions_and_write_nothing(tmp_path: Path,
                                                                        capsys):
    src = tmp_path / "field.txt"
    src.write_text("0 0\n200 0\n200 120\n0 120\n")
    out = tmp_path / "out"
    out.mkdir()
    code = main(["plan", str(src), "--crs", "local", "-o", str(out / "m.plan"), "-o",
                 str(out / "m.geojson"), "--spacing", "10", "--altitude", "50"])
    assert code == 2
    err = capsys.readouterr().err
    assert "--crs" in err and "--origin" in err and len(err.strip().splitlines()) == 1
    assert list(out.iterdir()) == []
    # Placed by its origin, the mission is there.
    assert main(["plan", str(src), "--crs", "local", "--origin", "23.8,61.5", "-o",
                 str(out / "m.plan"), "--spacing", "10", "--altitude", "50", "-q"]) == 0
    items = json.loads((out / "m.plan").read_text())["mission"]["items"]
    for it in items:
        if it["frame"] == 3:
            lat, lon = it["params"][4:6]
            # 200 x 120 m east and north of the origin.
            assert 23.8 <= lon <= 23.8 + 200 / 53_000 and 61.5 <= lat <= 61.5 + 120 / 111_000


def test_origin_only_places_local_metres(tmp_path: Path, capsys):
    code = main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--origin", "23.8,61.5",
                 "-o", str(tmp_path / "m.geojson"), "--spacing", "10"])
    assert code == 2 and "--origin" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_every_option_is_checked_before_anything_is_written(tmp_path: Path, capsys):
    case = str(shared("cases", "a_L_2holes.geojson"))
    code = main(["plan", case, "-o", str(tmp_path / "m.geojson"), "--spacing", "10",
                 "--endurance", "-1"])
    assert code == 2
    assert "--endurance" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []
    code = main(["plan", case, "-o", str(tmp_path / "m.geojson"), "--spacing", "10",
                 "--report", str(tmp_path / "missing" / "r.json")])
    assert code == 2 and list(tmp_path.iterdir()) == []


def test_wrote_lines_always_show_unless_quiet(tmp_path: Path, capsys):
    case = str(shared("cases", "b_convex.geojson"))
    out = tmp_path / "m.geojson"
    assert main(["plan", case, "-o", str(out), "--spacing", "10"]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    assert main(["plan", case, "-o", str(out), "--spacing", "10", "-q"]) == 0
    assert capsys.readouterr().out == ""


def _polygon_file(tmp_path: Path, outer, *holes) -> Path:
    def ring(pts):
        return [list(map(float, p)) for p in [*pts, pts[0]]]

    p = tmp_path / "field.json"
    doc = {"type": "FeatureCollection", "crs_proj4": "+proj=tmerc +lat_0=61.5 +lon_0=23.8 "
           "+k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs",
           "features": [{"type": "Feature", "properties": {},
                         "geometry": {"type": "Polygon",
                                      "coordinates": [ring(outer), *map(ring, holes)]}}]}
    p.write_text(json.dumps(doc))
    return p


def test_a_hole_around_its_outer_ring_is_refused_by_name(tmp_path: Path, capsys):
    src = _polygon_file(tmp_path, [(0, 0), (100, 0), (100, 100), (0, 100)],
                        [(-20, -20), (120, -20), (120, 120), (-20, 120)])
    out = tmp_path / "out"
    out.mkdir()
    code = main(["plan", str(src), "-o", str(out / "m.geojson"), "--spacing", "10",
                 "--margin", "2"])
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert "ring 1 (hole 1)" in err and "is not inside" in err and "ring 0 (outer)" in err
    assert len(err.splitlines()) == 1 and list(out.iterdir()) == []


def test_a_building_drawn_as_a_hole_on_the_boundary_is_cut_out_with_a_warning(
        tmp_path: Path, capsys):
    from shapely.geometry import LineString, MultiLineString, box

    src = _polygon_file(tmp_path, [(0, 0), (100, 0), (100, 100), (0, 100)],
                        [(0, 40), (20, 40), (20, 60), (0, 60)])
    out = tmp_path / "m.geojson"
    assert main(["plan", str(src), "-o", str(out), "--spacing", "10", "--margin", "5",
                 "--angle", "0"]) == 0
    assert "touches the boundary" in capsys.readouterr().err
    doc = json.loads(out.read_text())
    path = MultiLineString([LineString(f["geometry"]["coordinates"]) for f in doc["features"]
                            if f["properties"]["kind"] == "path"])
    # By hand: the building is the box (0, 40)-(20, 60); the path keeps 5 m from it.
    assert path.distance(box(0, 40, 20, 60)) >= 5 - 1e-3
    assert box(0, 0, 100, 100).buffer(1e-3).covers(path)


def _without(monkeypatch, *modules: str) -> None:
    """Import as if ``modules`` were not installed (and boustro's modules that import them
    at the top were not imported yet)."""
    for m in modules:
        monkeypatch.setitem(sys.modules, m, None)
    monkeypatch.delitem(sys.modules, "boustro.server", raising=False)


@pytest.mark.parametrize("modules,argv,message", [
    (("starlette", "uvicorn"), ["serve"],
     "boustro serve needs the web extra: pip install 'boustro[web]'"),
    (("pyogrio", "pyogrio.raw"), ["plan", "{data}/field.gpkg", "-o", "{tmp}/p.geojson",
                                  "--spacing", "10"],
     "needs the gis extra: pip install 'boustro[gis]'"),
    (("rasterio",), ["plan", "{case}", "-o", "{tmp}/p.geojson", "--spacing", "10",
                     "--altitude", "40", "--dem", "{data}/dem.tif"],
     "needs the terrain extra: pip install 'boustro[terrain]'"),
    (("rasterio",), ["plan", "{case}", "-o", "{tmp}/p.png", "--spacing", "10",
                     "--background", "{data}/dem.tif"],
     "needs the background extra: pip install 'boustro[background]'"),
])
def test_a_missing_extra_is_one_line_naming_it(tmp_path: Path, monkeypatch, capsys, modules,
                                               argv, message):
    (tmp_path / "field.gpkg").write_bytes(b"not read")
    (tmp_path / "dem.tif").write_bytes(b"not read")
    case = str(shared("cases", "a_L_2holes.geojson"))
    _without(monkeypatch, *modules)
    argv = [a.format(data=tmp_path, tmp=tmp_path, case=case) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("boustro: error: ") and message in err[0]
    assert "internal error" not in err[0]
    assert not (tmp_path / "p.geojson").exists() and not (tmp_path / "p.png").exists()


def test_batch_on_dask_without_the_extra_names_it(tmp_path: Path, monkeypatch, capsys):
    _without(monkeypatch, "dask", "dask.distributed")
    fields = tmp_path / "fields.geojson"
    fields.write_text(shared("cases", "b_convex.geojson").read_text())
    assert main(["batch", str(fields), "-o", str(tmp_path / "out"), "--scheduler",
                 "tcp://127.0.0.1:1", "--spacing", "20"]) == 2
    err = capsys.readouterr().err
    assert "boustro batch --scheduler needs the dask extra: pip install 'boustro[dask]'" in err

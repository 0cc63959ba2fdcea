"""``boustro batch``: 40 generated fields with 5 bad ones through a process pool and through
a dask.distributed LocalCluster started here (the same summary from both), resume after an
interrupted batch, and exit codes; the GIS readers on the way (Shapefile in UTM and Web
Mercator with and without .prj, a GeoPackage with two layers, GML), and the real Dutch parcel
of tests/data/fields/test1.xml written as a Shapefile in RD New and as GML, planned at its real
place."""

from __future__ import annotations

import csv
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Point, Polygon

from boustro.main import main
from fieldgen import UTM34, fields, write

pyogrio_raw = pytest.importorskip("pyogrio.raw")
DATA = Path(__file__).resolve().parent / "data"


def _summary(outdir: Path) -> list[dict]:
    with (outdir / "summary.csv").open(newline="") as f:
        return list(csv.DictReader(f))


#: The batch's plan options: a fixed angle, so each field is one plan (the angle search is
#: test_angle's); what is tested here is the batch around the plans.
PLAN = ["--id-field", "name", "--formats", "geojson,plan", "--spacing", "20", "--altitude", "50",
        "--angle", "0", "-q"]


def test_a_batch_with_bad_fields_in_a_pool_and_on_a_dask_cluster(tmp_path: Path):
    # 40 fields: more than the 16 tasks two workers hold at once, so results come back while
    # others wait to be submitted (the thousand-field run is bench-batch's).
    src = write(tmp_path / "fields.geojson", 40, bad=5, size=(100.0, 180.0))
    out = tmp_path / "pool"
    assert main(["batch", str(src), "-o", str(out), "--workers", "2", *PLAN]) == 0
    rows = _summary(out)
    assert [r["id"] for r in rows] == [f"f{k:04d}" for k in range(40)]
    bad = [r for r in rows if r["status"] == "error"]
    assert [r["id"] for r in bad] == [f"f{k:04d}" for k in range(5)]
    assert all("crosses itself" in r["error"] for r in bad)
    assert "feature 3 (f0003)" in bad[3]["error"]  # the index in the file, not in the task
    assert (out / "f0030.plan").exists() and (out / "f0030.geojson").exists()
    assert not (out / "f0001.plan").exists()
    assert all(float(r["path_length_m"]) > 0 for r in rows if r["status"] == "planned")
    layer = pyogrio_raw.read(out / "summary.gpkg")
    assert len(layer[2]) == 40
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        assert main(["batch", str(src), "-o", str(tmp_path / "dask"),
                     "--scheduler", cluster.scheduler_address, *PLAN]) == 0
    assert _summary(tmp_path / "dask") == rows


def test_resume_plans_only_what_an_interrupted_batch_left(tmp_path: Path):
    src = write(tmp_path / "fields.geojson", 12, bad=1)
    out = tmp_path / "out"
    args = ["batch", str(src), "-o", str(out), "--id-field", "name", "--spacing", "20",
            "--angle", "0", "--workers", "1", "-q"]
    assert main(args) == 0
    rows = _summary(out)
    # Interrupted: only the first 6 rows were written, and field f0003's file is gone too.
    with (out / "summary.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows[:6])
    kept = (out / "f0002.geojson").stat().st_mtime_ns
    assert main([*args, "--resume"]) == 0
    assert _summary(out) == rows
    assert (out / "f0002.geojson").stat().st_mtime_ns == kept  # not planned again
    assert (out / "f0009.geojson").exists()


def test_no_field_planned_is_exit_1(tmp_path: Path):
    src = write(tmp_path / "bad.geojson", 3, bad=3)
    assert main(["batch", str(src), "-o", str(tmp_path / "out"), "--spacing", "20",
                 "--workers", "1", "-q"]) == 1


def test_bad_plan_options_stop_the_batch_before_any_work(tmp_path: Path, capsys):
    src = write(tmp_path / "f.geojson", 3)
    with pytest.raises(SystemExit) as e:
        main(["batch", str(src), "-o", str(tmp_path / "out"), "--spacing", "ten"])
    assert e.value.code == 2 and not (tmp_path / "out").exists()


# -- GIS files -------------------------------------------------------------------------------

def _write_layer(path: Path, geoms, names, crs, layer=None, driver=None) -> None:
    pyogrio_raw.write(path, shapely.to_wkb(np.array(geoms, dtype=object)),
                      [np.array(names, dtype=object)], ["name"], layer=layer, driver=driver,
                      geometry_type="Polygon", crs=crs)


def _utm_field() -> Polygon:
    return shapely.geometry.shape(fields(1)["features"][0]["geometry"])


@pytest.mark.parametrize("crs", ["EPSG:32634", "EPSG:3857"])
def test_shapefiles_in_utm_and_web_mercator(tmp_path: Path, crs):
    from pyproj import Transformer

    poly = shapely.transform(_utm_field(), Transformer.from_crs(
        UTM34, crs, always_xy=True).transform, interleaved=False)
    shp = tmp_path / "f.shp"
    _write_layer(shp, [poly], ["a"], crs)
    out = tmp_path / "p.geojson"
    assert main(["plan", str(shp), "-o", str(out), "--spacing", "20", "-q"]) == 0
    area = json.loads(out.read_text())["properties"]["region_area_m2"]
    # The same field on the ground: Web Mercator's metres are stretched, boustro's are not.
    assert area == pytest.approx(_utm_field().area, rel=2e-3)
    shp.with_suffix(".prj").unlink()
    assert main(["plan", str(shp), "-o", str(out), "--spacing", "20", "-q"]) == 2
    assert main(["plan", str(shp), "-o", str(out), "--spacing", "20", "--crs", crs,
                 "-q"]) == 0


def test_a_geopackage_with_two_layers(tmp_path: Path):
    gpkg = tmp_path / "farm.gpkg"
    _write_layer(gpkg, [_utm_field()], ["north"], "EPSG:32634", layer="parcels")
    _write_layer(gpkg, [shapely.box(0, 0, 1, 1)], ["x"], "EPSG:32634", layer="other")
    out = tmp_path / "p.geojson"
    assert main(["plan", str(gpkg), "--layer", "parcels", "-o", str(out), "--spacing", "20",
                 "-q"]) == 0
    assert json.loads(out.read_text())["properties"]["region_area_m2"] == pytest.approx(
        _utm_field().area, rel=1e-6)


def _dutch_parcel() -> Polygon:
    """The gml:Polygon of tests/data/fields/test1.xml (EPSG:4258, lon,lat pairs)."""
    root = ET.parse(DATA / "fields" / "test1.xml").getroot()
    text = root.find(".//Field//{http://www.opengis.net/gml}coordinates").text
    return Polygon([tuple(map(float, p.split(","))) for p in text.split()])


@pytest.mark.parametrize("kind", ["shapefile-rd-new", "gml"])
def test_the_dutch_parcel_plans_at_its_real_place(tmp_path: Path, kind):
    from pymavlink import mavwp
    from pyproj import Transformer

    parcel = _dutch_parcel()
    if kind == "gml":
        src = tmp_path / "parcel.gml"
        _write_layer(src, [parcel], ["parcel"], "EPSG:4258", driver="GML")
    else:
        rd = shapely.transform(parcel, Transformer.from_crs("EPSG:4258", "EPSG:28992",
                                                            always_xy=True).transform,
                               interleaved=False)
        src = tmp_path / "parcel.shp"
        _write_layer(src, [rd], ["parcel"], "EPSG:28992")
        assert src.with_suffix(".prj").exists()
    out = tmp_path / "p.waypoints"
    assert main(["plan", str(src), "-o", str(out), "--spacing", "20", "--altitude", "40",
                 "-q"]) == 0
    loader = mavwp.MAVWPLoader()
    loader.load(str(out))
    pts = [Point(w.y, w.x) for w in (loader.wp(i) for i in range(1, loader.count()))
           if w.command == 16]
    assert len(pts) > 10
    grown = parcel.buffer(1e-6)  # about 0.1 m
    assert all(grown.covers(p) for p in pts)


def test_zones_from_another_file_in_another_crs(tmp_path: Path):
    # The field in UTM 34N metres; a shed in its middle given in lon/lat, with its own margin.
    from pyproj import Transformer

    field = shapely.geometry.shape(fields(2)["features"][1]["geometry"])  # one with no shed
    shp = tmp_path / "field.shp"
    _write_layer(shp, [field], ["f"], "EPSG:32634")
    c = field.centroid
    shed = shapely.box(c.x - 10, c.y - 10, c.x + 10, c.y + 10)
    ll = shapely.transform(shed, Transformer.from_crs("EPSG:32634", "EPSG:4326",
                                                      always_xy=True).transform,
                           interleaved=False)
    zones = tmp_path / "sheds.geojson"
    zones.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"margin": 8},
         "geometry": shapely.geometry.mapping(ll)}]}))
    out = tmp_path / "p.geojson"
    assert main(["plan", str(shp), "--zones", str(zones), "-o", str(out), "--spacing", "10",
                 "-q"]) == 0
    props = json.loads(out.read_text())["properties"]
    assert props["min_zone_clearance_m"] >= 8 - 1e-3  # its own margin, not the default 5
    assert props["region_area_m2"] == pytest.approx(field.area - shed.area, rel=1e-3)


def test_kml_multigeometry_is_two_fields_and_a_zone(tmp_path: Path):
    kml = tmp_path / "two.kml"
    ring = "{0},61.500 {1},61.500 {1},61.501 {0},61.501 {0},61.500"
    kml.write_text(
        '<kml xmlns="http://www.opengis.net/kml/2.2"><Document><Placemark><MultiGeometry>'
        f"<Polygon><outerBoundaryIs><LinearRing><coordinates>{ring.format(23.800, 23.802)}"
        "</coordinates></LinearRing></outerBoundaryIs></Polygon>"
        f"<Polygon><outerBoundaryIs><LinearRing><coordinates>{ring.format(23.804, 23.806)}"
        "</coordinates></LinearRing></outerBoundaryIs><innerBoundaryIs><LinearRing>"
        "<coordinates>23.8045,61.5003 23.8045,61.5006 23.8050,61.5006 23.8050,61.5003 "
        "23.8045,61.5003</coordinates></LinearRing></innerBoundaryIs></Polygon>"
        "</MultiGeometry></Placemark></Document></kml>")
    out = tmp_path / "p.geojson"
    assert main(["plan", str(kml), "-o", str(out), "--spacing", "10", "-q"]) == 0
    doc = json.loads(out.read_text())
    assert doc["properties"]["parts"] == 2
    assert len([f for f in doc["features"] if f["properties"]["kind"] == "exclusion"]) == 1


@pytest.mark.parametrize("ext,driver", [(".fgb", "FlatGeobuf"), (".geojsonl", "GeoJSONSeq")])
def test_flatgeobuf_and_geojsonseq(tmp_path: Path, ext, driver):
    src = tmp_path / f"f{ext}"
    _write_layer(src, [_utm_field()], ["f"], "EPSG:32634", driver=driver)
    out = tmp_path / "p.geojson"
    assert main(["plan", str(src), "-o", str(out), "--spacing", "20", "-q"]) == 0
    # GeoJSONSeq is lon/lat (RFC 8142), which GDAL writes to 6 decimals (about 0.1 m).
    assert json.loads(out.read_text())["properties"]["region_area_m2"] == pytest.approx(
        _utm_field().area, rel=1e-6 if driver == "FlatGeobuf" else 2e-3)


def test_a_fault_of_ours_in_one_field_is_its_row_not_the_batchs_end(tmp_path: Path, monkeypatch):
    import boustro.app as app
    from boustro.app import SurveyOptions
    from boustro.batch import plan_one

    def broken(*a, **k):
        raise ValueError("boom")

    monkeypatch.setattr(app, "plan_survey", broken)
    field = {"type": "Feature", "properties": {"name": "f"}, "geometry": {
        "type": "Polygon", "coordinates": [[[0, 0], [100, 0], [100, 80], [0, 80], [0, 0]]]}}
    row = plan_one(("f", 3, json.dumps(field), SurveyOptions(crs="local", spacing=20),
                    str(tmp_path), ["geojson"]))
    assert row["status"] == "error"
    assert row["error"].startswith("internal error: ValueError: boom (a fault in boustro")
    assert not list(tmp_path.iterdir())


def _poly(ring, **props) -> dict:
    ring = [list(map(float, p)) for p in ring]
    return {"type": "Feature", "properties": props,
            "geometry": {"type": "Polygon", "coordinates": [ring + ring[:1]]}}


def _park(tmp_path: Path) -> tuple[Path, list[Polygon]]:
    """A concave park (local metres placed at 23.8 E, 61.5 N) with 22 buildings as
    ``kind: exclusion`` features, two of them on its edge, and a building outside it."""
    outer = [(0, 0), (300, 0), (300, 120), (180, 120), (180, 220), (0, 220)]
    buildings = []
    for i in range(20):
        x, y = 20 + 50 * (i % 5), 20 + 45 * (i // 5)
        if x > 160 and y > 100:
            x, y = x - 120, y + 0  # keep them in the park's west arm
        buildings.append([(x, y), (x + 14, y), (x + 14, y + 10), (x, y + 10)])
    buildings += [[(290, 50), (310, 50), (310, 60), (290, 60)],  # on the east edge
                  [(-10, 100), (8, 100), (8, 112), (-10, 112)]]  # on the west edge
    outside = [(400, 400), (420, 400), (420, 420), (400, 420)]
    feats = [_park_field := _poly(outer, name="park")]
    feats += [_poly(b, kind="exclusion", name=f"building {i}") for i, b in enumerate(buildings)]
    feats.append(_poly(outside, kind="exclusion", name="far shed"))
    src = tmp_path / "park.geojson"
    src.write_text(json.dumps({"type": "FeatureCollection", "features": feats,
                               "crs_proj4": "+proj=tmerc +lat_0=61.5 +lon_0=23.8 +k=1 +x_0=0 "
                                            "+y_0=0 +ellps=WGS84 +units=m +no_defs"}))
    assert _park_field["properties"]["name"] == "park"
    return src, [Polygon(b) for b in buildings]


def test_a_park_with_its_buildings_as_features_is_one_field_that_keeps_every_margin(
        tmp_path: Path, capsys):
    src, buildings = _park(tmp_path)
    out = tmp_path / "out"
    assert main(["batch", str(src), "-o", str(out), "--id-field", "name", "--formats",
                 "geojson,plan", "--spacing", "10", "--altitude", "40", "--angle", "0",
                 "--workers", "1", "-q"]) == 0
    assert "1 zone lie in or touch no field" in capsys.readouterr().err
    (row,) = _summary(out)
    assert row["id"] == "park" and row["status"] == "planned"
    doc = json.loads((out / "park.geojson").read_text())
    path = shapely.union_all([shapely.geometry.shape(f["geometry"]) for f in doc["features"]
                              if f["properties"]["kind"] == "path"])
    assert min(b.distance(path) for b in buildings) >= 5 - 1e-3
    fences = json.loads((out / "park.plan").read_text())["geoFence"]["polygons"]
    assert sum(not f["inclusion"] for f in fences) == 22  # every building, none far away
    # The same plan as `boustro plan` on the whole file.
    alone = tmp_path / "plan.geojson"
    assert main(["plan", str(src), "-o", str(alone), "--spacing", "10", "--angle", "0",
                 "-q"]) == 0
    want = json.loads(alone.read_text())["properties"]
    got = doc["properties"]
    for key in ("path_length_m", "legs", "coverage", "min_zone_clearance_m"):
        assert got[key] == want[key], key


def test_nested_rings_and_zones_files_plan_as_plan_does(tmp_path: Path):
    # Two fields; the first holds a pond given as a plain polygon (a zone by nesting) with an
    # island in it (surveyed again); a zones file adds a shed to the second.
    a = [(0, 0), (200, 0), (200, 150), (0, 150)]
    pond = [(60, 40), (140, 40), (140, 110), (60, 110)]
    island = [(90, 65), (110, 65), (110, 85), (90, 85)]
    b = [(300, 0), (450, 0), (450, 150), (300, 150)]
    crs = "+proj=tmerc +lat_0=61.5 +lon_0=23.8 +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m"
    src = tmp_path / "two.geojson"
    src.write_text(json.dumps({"type": "FeatureCollection", "crs_proj4": crs, "features": [
        _poly(a, name="a"), _poly(pond, name="pond"), _poly(island, name="island"),
        _poly(b, name="b")]}))
    zones = tmp_path / "sheds.geojson"
    zones.write_text(json.dumps({"type": "FeatureCollection", "crs_proj4": crs, "features": [
        _poly([(350, 50), (380, 50), (380, 80), (350, 80)], name="shed")]}))
    out = tmp_path / "out"
    opts = ["--spacing", "10", "--angle", "0", "-q"]
    assert main(["batch", str(src), "-o", str(out), "--id-field", "name", "--workers", "1",
                 "--zones", str(zones), *opts]) == 0
    rows = {r["id"]: r for r in _summary(out)}
    assert set(rows) == {"a", "b"} and all(r["status"] == "planned" for r in rows.values())
    for name, feats in (("a", [_poly(a), _poly(pond), _poly(island)]), ("b", [_poly(b)])):
        one = tmp_path / f"{name}.geojson"
        one.write_text(json.dumps({"type": "FeatureCollection", "crs_proj4": crs,
                                   "features": feats}))
        alone = tmp_path / f"{name}-plan.geojson"
        assert main(["plan", str(one), "-o", str(alone), "--zones", str(zones), *opts]) == 0
        want = json.loads(alone.read_text())["properties"]
        got = json.loads((out / f"{name}.geojson").read_text())["properties"]
        for key in ("path_length_m", "legs", "coverage", "min_zone_clearance_m"):
            assert got[key] == want[key], (name, key)
    got_b = json.loads((out / "b.geojson").read_text())["properties"]
    assert got_b["min_zone_clearance_m"] >= 5 - 1e-3  # the shed is b's zone


def test_a_repeated_id_gets_a_suffix_and_the_batch_goes_on(tmp_path: Path, capsys):
    src = tmp_path / "dup.geojson"
    sq = [(0, 0), (100, 0), (100, 100), (0, 100)]
    src.write_text(json.dumps({"type": "FeatureCollection", "crs_proj4": UTM34, "features": [
        _poly([(500000 + x, 6800000 + y) for x, y in sq], name="x"),
        _poly([(500300 + x, 6800000 + y) for x, y in sq], name="x")]}))
    out = tmp_path / "out"
    assert main(["batch", str(src), "-o", str(out), "--id-field", "name", "--spacing", "20",
                 "--angle", "0", "--workers", "1", "-q"]) == 0
    assert [r["id"] for r in _summary(out)] == ["x", "x-2"]
    assert all(r["status"] == "planned" for r in _summary(out))
    err = capsys.readouterr().err
    assert "--id-field 'name' repeats" in err and "feature 1 ('x' -> x-2)" in err


def test_a_real_park_with_its_buildings_is_one_field_that_keeps_every_margin(tmp_path: Path):
    """Kaisaniemen puisto, Helsinki, with the 22 OpenStreetMap buildings in or touching it
    as ``kind: exclusion`` features (tests/data/osm): one field, its path 5 m from each
    building (shapely, in TM35FIN metres), each building an exclusion fence of its .plan."""
    from pyproj import Transformer
    from shapely.geometry import shape

    doc = json.loads((Path(__file__).parent / "data" / "osm" /
                      "helsinki_parks.geojson").read_text())
    feats = [f for f in doc["features"] if "Kaisaniemen puisto" in (
        f["properties"].get("name"), f["properties"].get("park"))]
    src = tmp_path / "kaisaniemi.geojson"
    src.write_text(json.dumps({"type": "FeatureCollection", "features": feats}))
    out = tmp_path / "out"
    assert main(["batch", str(src), "-o", str(out), "--id-field", "name", "--formats",
                 "geojson,plan", "--spacing", "15", "--altitude", "40", "--workers", "1",
                 "-q"]) == 0
    (row,) = _summary(out)
    assert row["id"] == "Kaisaniemen puisto" and row["status"] == "planned"
    to = Transformer.from_crs("EPSG:4326", "EPSG:3067", always_xy=True).transform

    def tm35(g):
        return shapely.transform(g, lambda c: np.column_stack(to(*c.T)))

    buildings = [tm35(shape(f["geometry"])) for f in feats
                 if f["properties"]["kind"] == "exclusion"]
    plan = json.loads((out / "Kaisaniemen_puisto.geojson").read_text())
    path = tm35(shapely.union_all([shape(f["geometry"]) for f in plan["features"]
                                   if f["properties"]["kind"] == "path"]))
    assert len(buildings) == 22
    assert min(b.distance(path) for b in buildings) >= 5 - 1e-2
    fences = json.loads((out / "Kaisaniemen_puisto.plan").read_text())["geoFence"]["polygons"]
    assert sum(not f["inclusion"] for f in fences) == 22 + 1  # and the park's own hole

"""GIS files through GDAL (boustro.formats.gdal): a GeoPackage and a Shapefile written from
a shared case plan as the case's GeoJSON does; a layer without a CRS, a missing layer and a
filter are handled by name. The files are made here with pyogrio from tests/data."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import shape

from boustro.main import main
from conftest import shared

pyogrio_raw = pytest.importorskip("pyogrio.raw")


def _write(path: Path, crs: str | None, layer: str = "fields", extra: bool = False) -> None:
    """a_L_2holes (its local metres) as one polygon feature with holes, named "L"; with
    ``extra`` a second feature ("far", a square 10 km away) that a filter must drop."""
    doc = json.loads(shared("cases", "a_L_2holes.local.geojson").read_text())
    geoms = [shape(doc["features"][0]["geometry"])]
    names = ["L"]
    if extra:
        geoms.append(shapely.box(10_000, 0, 10_100, 100))
        names.append("far")
    pyogrio_raw.write(path, shapely.to_wkb(np.array(geoms, dtype=object)),
                      [np.array(names, dtype=object)], ["name"], layer=layer,
                      geometry_type="Polygon", crs=crs)


def _legs(out: Path) -> int:
    return json.loads(out.read_text())["properties"]["legs"]


@pytest.fixture(scope="module")
def case_crs() -> str:
    return json.loads(shared("cases", "a_L_2holes.local.geojson").read_text())["crs_proj4"]


def _plan(src: Path, tmp: Path, *more: str) -> tuple[int, Path]:
    out = tmp / f"{src.stem}.geojson"
    code = main(["plan", str(src), "-o", str(out), "--spacing", "10", "--angle", "0", "-q",
                 *more])
    return code, out


def test_geopackage_plans_like_the_geojson(tmp_path: Path, case_crs: str):
    gpkg = tmp_path / "site.gpkg"
    _write(gpkg, case_crs)
    code, out = _plan(gpkg, tmp_path)
    ref_code, ref = _plan(shared("cases", "a_L_2holes.local.geojson"), tmp_path)
    assert code == ref_code == 0
    assert _legs(out) == _legs(ref)
    a, b = (json.loads(p.read_text())["properties"]["path_length_m"] for p in (out, ref))
    assert a == pytest.approx(b, rel=1e-6)


def test_where_and_layer_pick_the_features(tmp_path: Path, case_crs: str):
    gpkg = tmp_path / "two.gpkg"
    _write(gpkg, case_crs, layer="parcels", extra=True)
    code, out = _plan(gpkg, tmp_path, "--layer", "parcels", "--where", "name = 'L'")
    assert code == 0 and json.loads(out.read_text())["properties"]["region_area_m2"] == \
        pytest.approx(14050, rel=1e-3)


def test_a_missing_layer_is_named(tmp_path: Path, case_crs: str, capsys):
    gpkg = tmp_path / "site.gpkg"
    _write(gpkg, case_crs)
    code, out = _plan(gpkg, tmp_path, "--layer", "nope")
    assert code == 2 and not out.exists()
    assert "no layer 'nope' (layers: fields)" in capsys.readouterr().err


def test_shapefile_without_prj_needs_crs(tmp_path: Path, case_crs: str, capsys):
    shp = tmp_path / "site.shp"
    _write(shp, case_crs)
    shp.with_suffix(".prj").unlink()
    code, out = _plan(shp, tmp_path)
    assert code == 2 and not out.exists()
    assert "--crs" in capsys.readouterr().err
    code, out = _plan(shp, tmp_path, "--crs", case_crs)
    assert code == 0 and _legs(out) > 0


# GeoJSON and KML through GDAL when it is installed, boustro's own readers otherwise: the
# same rings either way.

def _own(path: Path, monkeypatch) -> object:
    from boustro.formats import gdal, read_rings

    with monkeypatch.context() as m:
        m.setattr(gdal, "available", lambda: False)
        return read_rings(path)


def _same_rings(a, b, labels: bool = True) -> None:
    assert a.crs == b.crs and a.home == b.home
    assert len(a.rings) == len(b.rings)
    for ra, rb in zip(a.rings, b.rings, strict=True):
        assert np.array_equal(ra.coords, rb.coords)
        assert (ra.kind, ra.margin, ra.hole, ra.group) == (rb.kind, rb.margin, rb.hole, rb.group)
        assert not labels or ra.label == rb.label


GEOJSON = [("cases", "a_L_2holes.geojson"), ("cases", "d_5holes.local.geojson"),
           ("awkward", "nested_depth_4.geojson"), ("awkward", "antimeridian.geojson"),
           ("awkward", "zone_touching_the_boundary.geojson")]


@pytest.mark.parametrize("parts", GEOJSON, ids=[p[1] for p in GEOJSON])
def test_geojson_through_gdal_reads_as_boustros_own_reader(parts, monkeypatch):
    from boustro.formats import gdal, read_rings

    path = Path(__file__).parent / "data" / parts[0] / parts[1]
    text = path.read_text()
    assert gdal.read_geojson(path, text) is not None  # GDAL did read it
    _same_rings(read_rings(path), _own(path, monkeypatch))


def test_a_geojsons_crs_proj4_member_is_honoured_through_gdal():
    # GDAL reads the local case as lon/lat (it knows no crs_proj4); boustro takes the member.
    from boustro.formats import gdal

    path = Path(__file__).parent / "data" / "cases" / "a_L_2holes.local.geojson"
    assert pyogrio_raw.read(path)[0]["crs"] == "EPSG:4326"
    rings = gdal.read_geojson(path, path.read_text())
    assert rings.crs == json.loads(path.read_text())["crs_proj4"]


def test_bad_geojson_still_gets_boustros_message_with_gdal(tmp_path: Path):
    from boustro.errors import InputError
    from boustro.formats import read_rings

    bad = tmp_path / "bad.geojson"
    bad.write_text('{"type": "FeatureCollection", "features": [\n  {"type": "Feature",, }]}')
    with pytest.raises(InputError, match=r"not valid JSON \(line 2, column 22"):
        read_rings(bad)


def test_our_geojson_output_carries_its_crs_for_gdal(tmp_path: Path):
    # A plan of the local case written to GeoJSON: GDAL (as QGIS would) reads it in the
    # input's transverse Mercator, not as lon/lat.
    from pyproj import CRS

    src = Path(__file__).parent / "data" / "cases" / "a_L_2holes.local.geojson"
    out = tmp_path / "p.geojson"
    assert main(["plan", str(src), "-o", str(out), "--spacing", "10", "-q"]) == 0
    crs = CRS.from_user_input(pyogrio_raw.read(out)[0]["crs"])
    assert crs.equals(CRS.from_user_input(json.loads(src.read_text())["crs_proj4"]))


def _kml_ring(x0: float, x1: float, y0: float = 61.500, y1: float = 61.501) -> str:
    return f"{x0},{y0} {x1},{y0} {x1},{y1} {x0},{y1} {x0},{y0}"


def _placemark(name: str, ring: str, desc: str = "", extra: str = "") -> str:
    return (f"<Placemark><name>{name}</name><description>{desc}</description><MultiGeometry>"
            f"<Polygon><outerBoundaryIs><LinearRing><coordinates>{ring}</coordinates>"
            f"</LinearRing></outerBoundaryIs></Polygon>{extra}</MultiGeometry></Placemark>")


def test_kml_folders_are_all_read_through_gdal(tmp_path: Path, monkeypatch):
    # GDAL gives one layer per folder: the field at the document's top, the zone in a folder
    # "Zones" and a second field in another (its MultiGeometry with a point, which is no ring):
    # all three read, as boustro's own reader reads every placemark.
    from boustro.formats import gdal, read_rings

    kml = tmp_path / "site.kml"
    kml.write_text(
        '<kml xmlns="http://www.opengis.net/kml/2.2"><Document><name>site</name>'
        + _placemark("Field", _kml_ring(23.800, 23.802))
        + "<Folder><name>Zones</name>"
        + _placemark("Pond", _kml_ring(23.8005, 23.8010, 61.5003, 61.5006), "no-fly zone")
        + "</Folder><Folder><name>More</name>"
        + _placemark("East", _kml_ring(23.804, 23.806),
                     extra="<Point><coordinates>23.805,61.5005</coordinates></Point>")
        + "</Folder></Document></kml>")
    assert len(pyogrio_raw.read(kml, layer="site")[2]) == 1  # one layer holds one placemark
    rings = gdal.read_kml(kml)
    assert [r.kind for r in rings.rings] == [None, "exclusion", None]
    assert [r.label.split(",")[0] for r in rings.rings] == [
        "feature 0 (Field)", "feature 1 (Pond)", "feature 2 (East)"]
    _same_rings(read_rings(kml), _own(kml, monkeypatch), labels=False)
    out = tmp_path / "p.geojson"
    assert main(["plan", str(kml), "-o", str(out), "--spacing", "10", "-q"]) == 0
    doc = json.loads(out.read_text())
    assert doc["properties"]["parts"] == 2
    assert len([f for f in doc["features"] if f["properties"]["kind"] == "exclusion"]) == 1

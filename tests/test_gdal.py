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

from boustro.cli import main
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

"""Writes the catalogue of bad and awkward inputs (run once; the files are committed).

Each entry of ``catalogue.json`` names a file, the options to plan it with and the expected
outcome: ``{"plan": true}`` for a valid plan, or ``{"error": CLASS, "match": TEXT}``.
Coordinates are lon/lat near 23.8 E, 61.5 N unless the entry says ``"crs": "local"``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

HERE = Path(__file__).resolve().parent
LON, LAT = 23.8, 61.5
M_LAT = 1 / 111_400  # degrees of latitude per metre, near 61.5 N
M_LON = 1 / (111_400 * math.cos(math.radians(LAT)))


def ll(x: float, y: float, lon0: float = LON, lat0: float = LAT) -> list[float]:
    m_lon = 1 / (111_400 * math.cos(math.radians(lat0)))
    lon = (lon0 + x * m_lon + 180.0) % 360.0 - 180.0
    return [round(lon, 9), round(lat0 + y * M_LAT, 9)]


def rect(x0, y0, x1, y1, **kw):
    return [ll(x0, y0, **kw), ll(x1, y0, **kw), ll(x1, y1, **kw), ll(x0, y1, **kw),
            ll(x0, y0, **kw)]


def poly(*rings, **props):
    return {"type": "Feature", "properties": props,
            "geometry": {"type": "Polygon", "coordinates": list(rings)}}


def fc(*features):
    return {"type": "FeatureCollection", "features": list(features)}


FIELD = rect(0, 0, 200, 120)
ENTRIES: list[dict] = []


def add(folder: str, name: str, doc, expect: dict, options: list[str] | None = None,
        text: str | None = None, ext: str = ".geojson") -> None:
    path = HERE / folder / f"{name}{ext}"
    if text is None:
        text = json.dumps(doc, allow_nan=True)
    path.write_text(text)
    ENTRIES.append({"file": f"{folder}/{name}{ext}", "options": options or ["--spacing", "10"],
                    **expect})


def main() -> None:
    # -- bad: a named error -------------------------------------------------------------------
    bow = [ll(0, 0), ll(200, 120), ll(200, 0), ll(0, 120), ll(0, 0)]
    add("bad", "self_intersecting_boundary", fc(poly(bow)),
        {"error": "InvalidRegion", "match": "crosses itself"})
    add("bad", "bowtie_zone", fc(poly(FIELD, [ll(50, 50), ll(80, 80), ll(80, 50), ll(50, 80),
                                              ll(50, 50)])),
        {"error": "InvalidRegion", "match": "ring 1 (hole 1), vertex"})
    add("bad", "ring_of_two_points", fc(poly([ll(0, 0), ll(10, 10), ll(0, 0)])),
        {"error": "InvalidRegion", "match": "fewer than 3 distinct points"})
    add("bad", "zero_area_ring", fc(poly([ll(0, 0), ll(10, 0), ll(20, 0), ll(0, 0)])),
        {"error": "InvalidRegion", "match": "zero area"})
    nan = rect(0, 0, 200, 120)
    add("bad", "nan_coordinate", None, {"error": "InvalidRegion", "match": "NaN or infinite"},
        text=json.dumps(fc(poly(nan))).replace(str(nan[2][1]), "NaN", 1))
    add("bad", "infinite_coordinate", None,
        {"error": "InvalidRegion", "match": "NaN or infinite"},
        text=json.dumps(fc(poly(nan))).replace(str(nan[1][0]), "Infinity", 1))
    add("bad", "empty_feature_collection", fc(), {"error": "InputError", "match": "no Polygon"})
    add("bad", "zone_covering_the_field", fc(poly(FIELD), poly(rect(-10, -10, 210, 130),
                                                               kind="exclusion")),
        {"error": "InvalidRegion", "match": "nothing left to survey"})
    add("bad", "margin_larger_than_the_field", fc(poly(FIELD)),
        {"error": "InfeasiblePlan", "match": "no free space"},
        options=["--spacing", "10", "--margin", "70"])
    add("bad", "spacing_zero", fc(poly(FIELD)),
        {"error": "InvalidSettings", "match": "spacing: must be"}, options=["--spacing", "0"])
    add("bad", "spacing_negative", fc(poly(FIELD)),
        {"error": "InvalidSettings", "match": "spacing: must be"}, options=["--spacing", "-10"])
    swapped = [[c[1], c[0]] for c in rect(0, 0, 200, 120, lon0=120.5, lat0=31.2)]
    add("bad", "lat_lon_swapped", fc(poly(swapped)),
        {"error": "InvalidRegion", "match": "swapped"})
    add("bad", "truncated_json", None, {"error": "InputError", "match": "not valid JSON"},
        text=json.dumps(fc(poly(FIELD)))[:-25])
    add("bad", "not_json", None, {"error": "InputError", "match": "not valid JSON"},
        text="this is not a region\n")
    add("bad", "kml_without_polygon", None, {"error": "InputError", "match": "no Polygon"},
        ext=".kml", text='<?xml version="1.0"?><kml xmlns="http://www.opengis.net/kml/2.2">'
        "<Document><Placemark><name>pin</name><Point><coordinates>23.8,61.5</coordinates>"
        "</Point></Placemark></Document></kml>")
    add("bad", "unknown_output_extension", fc(poly(FIELD)),
        {"error": "InputError", "match": "unknown output extension", "output": "plan.xyz"})
    add("bad", "output_folder_missing", fc(poly(FIELD)),
        {"error": "InputError", "match": "does not exist", "output": "missing/plan.geojson"})
    add("bad", "rings_crossing", fc(poly(rect(0, 0, 100, 100)), poly(rect(50, 50, 150, 150))),
        {"error": "InvalidRegion", "match": "crosses"})
    add("bad", "metres_read_as_degrees",
        fc(poly([[0, 0], [40, 0], [40, 30], [0, 30], [0, 0]])),
        {"error": "InfeasiblePlan", "match": "metres read as degrees"})
    # -- awkward: a valid plan ------------------------------------------------------------------
    add("awkward", "zone_outside_the_boundary",
        fc(poly(FIELD), poly(rect(300, 0, 320, 20), kind="exclusion")), {"plan": True,
                                                                          "warning": "outside"})
    add("awkward", "spacing_larger_than_the_field", fc(poly(FIELD)), {"plan": True},
        options=["--spacing", "500"])
    add("awkward", "duplicate_and_collinear_points",
        fc(poly([ll(0, 0), ll(0, 0), ll(50, 0), ll(100, 0), ll(200, 0), ll(200, 0),
                 ll(200, 60), ll(200, 120), ll(0, 120), ll(0, 60), ll(0, 0)])), {"plan": True})
    add("awkward", "zero_width_spike",
        fc(poly([ll(0, 0), ll(200, 0), ll(200, 60), ll(260, 60), ll(200, 60), ll(200, 120),
                 ll(0, 120), ll(0, 0)])), {"plan": True})
    add("awkward", "rings_touching_at_a_point",
        fc(poly(FIELD, [ll(0, 60), ll(30, 50), ll(30, 70), ll(0, 60)])), {"plan": True})
    depth4 = fc(poly(rect(0, 0, 200, 200)), poly(rect(20, 20, 180, 180)),
                poly(rect(40, 40, 160, 160)), poly(rect(60, 60, 140, 140)),
                poly(rect(80, 80, 120, 120)))
    add("awkward", "nested_depth_4", depth4, {"plan": True})
    add("awkward", "antimeridian", fc(poly(rect(0, 0, 300, 200, lon0=179.999, lat0=-16.5))),
        {"plan": True})
    add("awkward", "near_the_pole", fc(poly(rect(0, 0, 300, 200, lon0=10.0, lat0=89.97))),
        {"plan": True})
    add("awkward", "zone_touching_the_boundary",
        fc(poly(FIELD), poly(rect(-20, 40, 40, 80), kind="exclusion", margin=8)),
        {"plan": True, "warning": "notch"})
    add("awkward", "local_metres_txt", None, {"plan": True},
        options=["--spacing", "10", "--crs", "local"], ext=".txt",
        text="0 0\n200 0\n200 120\n0 120\n\n60 40\n100 40\n100 80\n60 80\n")
    (HERE / "catalogue.json").write_text(json.dumps({"entries": ENTRIES}, indent=1))


if __name__ == "__main__":
    main()

"""Pictures and the map page: the files are what they say (PNG size, SVG that parses with the
layers drawn, an HTML page with its layers, switcher and summary, nothing fetched)."""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest

import boustro
from boustro.formats import read_rings
from boustro.main import main
from boustro.planner import north_of
from boustro.region import prepare_region
from boustro.render import html_page, layers_from_geojson, layers_of, leaflet_page, write_picture
from conftest import shared


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


@pytest.fixture(scope="module", params=["a_L_2holes", "b_convex", "c_comb3", "d_5holes"])
def case_layers(request):
    region, frame = prepare_region(read_rings(shared("cases", f"{request.param}.geojson")))
    n = north_of(region, frame)
    p = boustro.plan(region, boustro.Settings(10, margin=5), north=n)
    return p, layers_of(p, n)


def test_png_and_svg_of_the_shared_cases(case_layers, tmp_path: Path):
    p, layers = case_layers
    write_picture(layers, tmp_path / "plan.png")
    w, h = png_size(tmp_path / "plan.png")
    assert w >= 1000 and h >= 400
    write_picture(layers, tmp_path / "plan.svg")
    root = ET.parse(tmp_path / "plan.svg").getroot()
    ns = "{http://www.w3.org/2000/svg}"
    paths = root.iter(f"{ns}path")
    assert sum(1 for _ in paths) > len(p.legs)  # legs, zones, cells, boundary all drawn
    text = (tmp_path / "plan.svg").read_text()
    assert "legs" in text and "coverage" in text  # the title with the key numbers


def test_leaflet_page_inlines_leaflet_and_holds_every_layer(case_layers):
    page = leaflet_page(case_layers[1])
    assert page is not None  # Leaflet ships in the package
    p, _ = case_layers
    assert "<script src=" not in page and "<link" not in page  # nothing loaded from outside
    for name in ("Boundary", "Free space", "Cells", "Exclusion zones", "Legs", "Connections",
                 "Transitions"):
        assert f'"{name}"' in page
    assert page.count('"info": "leg ') == len(p.legs)
    assert 'id="summary"' in page


def test_svg_page_is_self_contained_with_layers_and_summary(case_layers):
    p, layers = case_layers
    page = html_page(layers)
    for key in ("boundary", "free", "cells", "zones", "legs", "connections", "transitions"):
        assert f'id="layer-{key}"' in page and f'data-layer="{key}"' in page
    assert page.count('class="leg"') == len(p.legs)
    assert 'id="summary"' in page and "path length" in page and "coverage of free space" in page
    assert "http://" not in page.replace("http://www.w3.org", "") and "https://" not in page


def test_show_redraws_a_plan_written_earlier(tmp_path: Path):
    out = tmp_path / "plan.geojson"
    assert main(["plan", str(shared("cases", "d_5holes.geojson")), "-o", str(out),
                 "--spacing", "10", "--angle", "0", "-q"]) == 0
    layers = layers_from_geojson(json.loads(out.read_text()))
    assert len(layers.zones) == 5 and len(layers.legs) > 10
    assert main(["show", str(out), "-o", str(tmp_path / "again.png")]) == 0
    assert png_size(tmp_path / "again.png")[0] >= 1000


def test_report_numbers(tmp_path: Path):
    rep = tmp_path / "report.json"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o",
                 str(tmp_path / "p.geojson"), "--camera", "dji-phantom-4-pro", "--altitude", "60",
                 "--report", str(rep), "--endurance", "5", "-q"]) == 0
    r = json.loads(rep.read_text())
    assert r["region_area_m2"] == pytest.approx(14050, rel=1e-3)
    # Each rounded to 0.1 m2.
    assert r["covered_area_m2"] + r["uncovered_area_m2"] == pytest.approx(r["free_area_m2"],
                                                                          abs=0.15)
    assert r["photos"] >= r["legs"]
    # One battery per sortie, each sortie within 5 min less the 20 % reserve (240 s), so at
    # least ceil(total / 240) of them; and the photos of the sorties add up.
    import math

    assert r["batteries"] == len(r["sorties"]) >= math.ceil(r["estimated_time_s"] / 240)
    assert all(s["time_s"] <= 240 for s in r["sorties"]) and len(r["sorties"]) >= 2
    assert sum(s["photos"] for s in r["sorties"]) == r["photos"]


def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.skipif(_chromium() is None, reason="no Chromium installed")
def test_map_page_in_headless_chromium(tmp_path: Path):
    region, frame = prepare_region(read_rings(shared("cases", "a_L_2holes.geojson")))
    p = boustro.plan(region, boustro.Settings(10, margin=5))
    page = tmp_path / "map.html"
    write_picture(layers_of(p), page, frame.to_source)
    leaflet = leaflet_page(layers_of(p)) is not None
    shot = tmp_path / "shot.png"
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'profile'}"]
    dom = subprocess.run([_chromium(), *flags, "--virtual-time-budget=3000", "--dump-dom",
                          page.as_uri()], capture_output=True, text=True, timeout=120,
                         check=False)
    assert dom.returncode == 0, dom.stderr[-2000:]
    if leaflet:  # the layers were drawn by Leaflet as SVG paths with our class names
        assert dom.stdout.count("boustro-legs") == len(p.legs)
        assert dom.stdout.count("boustro-zones") == len(p.region.zones)
        assert "leaflet-control-layers" in dom.stdout
    else:
        assert dom.stdout.count('class="leg"') == len(p.legs)
        assert 'id="layer-zones"' in dom.stdout
    r = subprocess.run([_chromium(), *flags, "--enable-logging=stderr", f"--screenshot={shot}",
                        "--window-size=1200,800", "--virtual-time-budget=3000", page.as_uri()],
                       capture_output=True, text=True, timeout=120, check=False)
    assert r.returncode == 0 and png_size(shot) == (1200, 800)
    console = [ln for ln in r.stderr.splitlines() if ":CONSOLE" in ln]
    assert not [ln for ln in console if "Uncaught" in ln or "Error" in ln], console


def test_picture_over_a_georeferenced_background(tmp_path: Path):
    rasterio = pytest.importorskip("rasterio")
    import numpy as np
    from rasterio.transform import from_bounds

    # A 200 x 100 px lon/lat image over the a_L_2holes field: left half red, right half blue.
    tif = tmp_path / "ortho.tif"
    data = np.zeros((3, 100, 200), np.uint8)
    data[0, :, :100] = 255
    data[2, :, 100:] = 255
    with rasterio.open(tif, "w", driver="GTiff", width=200, height=100, count=3, dtype="uint8",
                       crs="EPSG:4326",
                       transform=from_bounds(23.798, 61.4995, 23.806, 61.5015, 200, 100)) as dst:
        dst.write(data)
    out = tmp_path / "plan.png"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out),
                 "--spacing", "10", "--background", str(tif), "-q"]) == 0
    assert png_size(out)[0] >= 1000
    from boustro.render import load_background

    _region, frame = prepare_region(read_rings(shared("cases", "a_L_2holes.geojson")))
    bg = load_background(tif, frame.local)
    x0, x1, y0, y1 = bg.extent
    # The image's bounds, projected: about 8e-3 deg of longitude at 61.5 N is ~425 m.
    assert 380 < x1 - x0 < 470 and 200 < y1 - y0 < 245
    assert bg.rgb[:, : bg.rgb.shape[1] // 3, 0].mean() > 200  # west third red
    assert bg.rgb[:, -bg.rgb.shape[1] // 3 :, 2].mean() > 200  # east third blue


def test_map_page_summary_reads_in_a_pilots_units():
    from boustro.render import _summary_html

    rows = _summary_html({"estimated_time_s": 823.9, "coverage": 0.99488, "path_length_m": 1526.0,
                          "self_check": "passed", "legs": 16, "turns": 37})
    assert "13.7 min" in rows and "99.5 %" in rows and "1526 m" in rows
    assert "0.99488" not in rows and "823.9" not in rows and "self_check" not in rows

"""Terrain following (boustro.terrain, boustro.formats.dem): the vertical simplification on
ground given as a function, DEMs made here with rasterio (a plane, a cone hill higher than the
altitude) in EPSG:4326 and UTM, the exports' altitude frames, and the issue's check: the
height above the ground along every segment of the .waypoints, sampled every metre from the
hill's own formula by this test (not the planner's DEM reader), stays within the band."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
from pyproj import Transformer

from boustro.errors import InfeasiblePlan, InvalidSettings
from boustro.main import main
from boustro.terrain import Following, Terrain, follow
from conftest import shared

rasterio = pytest.importorskip("rasterio")
from rasterio.transform import from_origin  # noqa: E402

HILL = (23.8010, 61.5008)  # the cone's apex, inside a_L_2holes
M_PER_DEG = 111_320.0


def cone(lon, lat, height: float = 80.0, radius: float = 120.0, base: float = 100.0):
    """The hill: ``base`` m AMSL, a cone ``height`` m high and ``radius`` m round at HILL."""
    dx = (np.asarray(lon) - HILL[0]) * M_PER_DEG * math.cos(math.radians(HILL[1]))
    dy = (np.asarray(lat) - HILL[1]) * M_PER_DEG
    return base + np.clip(height * (1 - np.hypot(dx, dy) / radius), 0, None)


def lonlat_dem(path: Path, z=cone, nodata_box=None) -> Path:
    """A DEM in EPSG:4326 around a_L_2holes, about 1 m cells, cell centres sampled from ``z``."""
    res_x, res_y = 1 / (M_PER_DEG * math.cos(math.radians(61.5))), 1 / M_PER_DEG
    x0, y0, w, h = 23.7975, 61.5030, 450, 650
    lon = x0 + (np.arange(w) + 0.5) * res_x
    lat = y0 - (np.arange(h) + 0.5) * res_y
    grid = z(*np.meshgrid(lon, lat)).astype("float32")
    if nodata_box is not None:
        r0, r1, c0, c1 = nodata_box
        grid[r0:r1, c0:c1] = -9999
    with rasterio.open(path, "w", driver="GTiff", width=w, height=h, count=1, dtype="float32",
                       crs="EPSG:4326", transform=from_origin(x0, y0, res_x, res_y),
                       nodata=-9999) as dst:
        dst.write(grid, 1)
    return path


def _plan(tmp: Path, *more: str, out: str = "m.waypoints") -> tuple[int, Path]:
    target = tmp / out
    code = main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(target),
                 "--spacing", "10", "--altitude", "60", "--home", "23.7995,61.4998", "-q",
                 *more])
    return code, target


def _flat(z: float = 50.0) -> Terrain:
    return Terrain(lambda p: np.full(len(p), z), 1.0)


def test_flat_ground_adds_no_waypoints_and_flies_level():
    path = (np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 50.0]]),)
    prof = follow(path, _flat(), Following(40.0, tolerance=2.0))
    (part,) = prof.parts
    assert part[:, :2].tolist() == path[0].tolist()  # the path's own vertices, nothing added
    assert part[:, 2].tolist() == [90.0, 90.0, 90.0]  # 50 m ground + 40 m


def test_a_plane_slope_needs_no_extra_waypoints():
    # Ground z = 10 + 0.2 x: ground + altitude is linear along any straight segment.
    ground = Terrain(lambda p: 10 + 0.2 * np.asarray(p)[:, 0], 1.0)
    prof = follow((np.array([[0.0, 0.0], [200.0, 0.0]]),), ground, Following(50.0, 1.0))
    assert prof.parts[0][:, 2].tolist() == pytest.approx([60.0, 100.0])
    assert prof.agl().min() == pytest.approx(50.0) and prof.agl().max() == pytest.approx(50.0)


def test_a_hill_is_followed_within_the_band_and_fewer_waypoints_with_more_tolerance():
    def hill(p):
        x = np.asarray(p)[:, 0]
        return 100 + np.clip(80 * (1 - np.abs(x - 100) / 60), 0, None)  # a ridge, 80 m high

    terrain = Terrain(hill, 1.0)
    path = (np.array([[0.0, 0.0], [200.0, 0.0]]),)
    counts = []
    for tol in (1.0, 5.0, 15.0):
        prof = follow(path, terrain, Following(60.0, tol))
        agl = prof.agl()
        assert agl.min() >= 60 - tol - 1e-9 and agl.max() <= 60 + tol + 1e-9
        counts.append(len(prof.parts[0]))
    assert counts[0] >= counts[1] >= counts[2] > 2


def test_a_fractal_surface_is_followed_within_the_band():
    # Fractional Brownian terrain: octaves of random sine waves, amplitude halving as the
    # wavelength halves (from 400 m down to 3 m), 60 m of relief, fixed seed.
    rng = np.random.default_rng(3)
    waves = [(400 / 2**k, 30 / 2**k, rng.uniform(0, 2 * np.pi, 2), rng.normal(size=2))
             for k in range(8)]

    def surface(p):
        p = np.asarray(p)
        z = np.full(len(p), 200.0)
        for length, amp, phase, d in waves:
            u = p @ (d / np.linalg.norm(d))
            z += amp * np.sin(2 * np.pi * u / length + phase[0])
        return z

    path = (np.array([[0.0, 0.0], [300.0, 0.0], [300.0, 10.0], [0.0, 10.0], [0.0, 200.0]]),)
    prof = follow(path, Terrain(surface, 1.0), Following(50.0, 4.0))
    agl = prof.agl()
    assert agl.min() >= 46 - 1e-9 and agl.max() <= 54 + 1e-9
    assert len(prof.parts[0]) > len(path[0])


def test_following_settings_are_checked_by_name():
    with pytest.raises(InvalidSettings, match="min_clearance"):
        Following(50.0, min_clearance=60.0)
    with pytest.raises(InvalidSettings, match="tolerance"):
        Following(50.0, tolerance=-1.0)
    assert Following(60.0).band == pytest.approx(6.0)  # 10 % of the altitude
    assert Following(60.0, tolerance=50.0).band == pytest.approx(30.0)  # keeps half of it


def test_no_elevation_is_named():
    gap = Terrain(lambda p: np.where(np.asarray(p)[:, 0] > 50, np.nan, 0.0), 1.0)
    with pytest.raises(InfeasiblePlan, match=r"no elevation at \(5\d\.\d, 0\.0\) on flight 1"):
        follow((np.array([[0.0, 0.0], [100.0, 0.0]]),), gap, Following(40.0))


def test_waypoints_over_the_hill_keep_55_to_65_m_every_metre(tmp_path: Path):
    """The issue's check: a_L_2holes over an 80 m cone (higher than the 60 m altitude),
    tolerance 5: every metre of every segment of the .waypoints is 55-65 m above the hill."""
    from pymavlink import mavwp

    dem = lonlat_dem(tmp_path / "hill.tif")
    code, out = _plan(tmp_path, "--dem", str(dem), "--terrain-tolerance", "5")
    assert code == 0
    loader = mavwp.MAVWPLoader()
    loader.load(str(out))
    pts = [(w.y, w.x, w.z) for w in (loader.wp(i) for i in range(1, loader.count()))
           if w.frame == 0 and w.command in (16, 22)]
    assert len(pts) > 20
    agl = []
    for (lo0, la0, z0), (lo1, la1, z1) in itertools.pairwise(pts):
        metres = math.hypot((lo1 - lo0) * M_PER_DEG * math.cos(math.radians(la0)),
                            (la1 - la0) * M_PER_DEG)
        t = np.linspace(0, 1, max(2, math.ceil(metres) + 1))
        ground = cone(lo0 + t * (lo1 - lo0), la0 + t * (la1 - la0))
        agl.append(z0 + t * (z1 - z0) - ground)
    agl = np.concatenate(agl)
    assert agl.min() >= 55 and agl.max() <= 65, (agl.min(), agl.max())
    home = loader.wp(0)
    assert home.z == pytest.approx(float(cone(23.7995, 61.4998)), abs=0.5)  # ground at home


def test_plan_items_are_calculated_above_terrain(tmp_path: Path, mavsdk_system):
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    dem = lonlat_dem(tmp_path / "hill.tif")
    code, out = _plan(tmp_path, "--dem", str(dem), out="m.plan")
    assert code == 0
    doc = json.loads(out.read_text())
    wps = [it for it in doc["mission"]["items"] if it["command"] == 16]
    assert {it["AltitudeMode"] for it in wps} == {3} and {it["frame"] for it in wps} == {0}
    assert all(it["Altitude"] == 60 for it in wps)
    assert all(it["AMSLAltAboveTerrain"] == it["params"][6] for it in wps)
    assert doc["mission"]["plannedHomePosition"][2] == pytest.approx(100.0, abs=0.5)
    items = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(out)).mission_items
    assert {m.frame for m in items if m.command == 16} == {0}


def test_a_utm_dem_gives_the_same_ground(tmp_path: Path):
    from pyproj import Transformer

    from boustro.formats import read_rings
    from boustro.formats.dem import read_dem
    from boustro.region import prepare_region

    # A plane z = 200 + 0.1 (easting - e0) in UTM 34N around the field (23.8 E, 61.5 N):
    # bilinear interpolation of a plane is exact.
    to_utm = Transformer.from_crs("EPSG:4326", "EPSG:32634", always_xy=True)
    e0, n0 = (round(v) for v in to_utm.transform(23.8, 61.5))
    x0, y0 = e0 - 1000.0, n0 + 1000.0
    grid = (200 + 0.1 * (x0 + (np.arange(400) + 0.5) * 5 - e0))[None, :].repeat(400, 0)
    path = tmp_path / "utm.tif"
    with rasterio.open(path, "w", driver="GTiff", width=400, height=400, count=1,
                       dtype="float64", crs="EPSG:32634",
                       transform=from_origin(x0, y0, 5, 5)) as dst:
        dst.write(grid, 1)
    _, frame = prepare_region(read_rings(shared("cases", "a_L_2holes.geojson")))
    terrain = read_dem(path, frame)
    pts = np.array([[0.0, 0.0], [50.0, 80.0]])
    ll = frame.to_lonlat(pts)
    e, _ = to_utm.transform(ll[:, 0], ll[:, 1])
    assert terrain.ground(pts) == pytest.approx(200 + 0.1 * (np.asarray(e) - e0), abs=1e-6)
    assert terrain.resolution == pytest.approx(5.0)


@pytest.mark.parametrize("case", ["short", "nodata", "no-crs"])
def test_bad_dems_exit_2_with_one_line(tmp_path: Path, case, capsys):
    if case == "short":  # covers only the western half of the field
        dem = tmp_path / "short.tif"
        with rasterio.open(dem, "w", driver="GTiff", width=50, height=50, count=1,
                           dtype="float32", crs="EPSG:4326",
                           transform=from_origin(23.797, 61.503, 0.00006, 0.0001)) as dst:
            dst.write(np.full((50, 50), 100, "float32"), 1)
        match = "has no elevation at (23.8"  # named in the input's lon/lat
    elif case == "nodata":
        dem = lonlat_dem(tmp_path / "holey.tif", nodata_box=(200, 300, 150, 250))
        match = "has no elevation"
    else:
        dem = tmp_path / "nocrs.tif"
        with rasterio.open(dem, "w", driver="GTiff", width=10, height=10, count=1,
                           dtype="float32") as dst:
            dst.write(np.zeros((10, 10), "float32"), 1)
        match = "no CRS"
    code, out = _plan(tmp_path, "--dem", str(dem))
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and not out.exists()
    assert len(err) == 1 and match in err[0], err


def test_without_a_dem_flat_ground_is_stated(tmp_path: Path):
    code, out = _plan(tmp_path, out="m.geojson")
    assert code == 0
    props = json.loads(out.read_text())["properties"]
    assert "flat ground assumed" in props["terrain"]
    assert not [w for w in props["warnings"] if "terrain" in w or "ground" in w]


def test_dji_heights_are_relative_to_the_take_off_points_ground(tmp_path: Path):
    import zipfile
    from xml.etree import ElementTree as ET

    dem = lonlat_dem(tmp_path / "hill.tif")
    code, out = _plan(tmp_path, "--dem", str(dem), out="m.dji.kmz")
    assert code == 0
    code, wp = _plan(tmp_path, "--dem", str(dem))
    assert code == 0
    amsl = [float(line.split("\t")[10]) for line in wp.read_text().splitlines()[2:]
            if line.split("\t")[3] == "16"]
    ns = {"w": "http://www.dji.com/wpmz/1.0.2"}
    with zipfile.ZipFile(out) as z:
        root = ET.fromstring(z.read("wpmz/waylines.wpml"))
    assert root.find(".//w:executeHeightMode", ns).text == "relativeToStartPoint"
    heights = [float(e.text) for e in root.iterfind(".//w:executeHeight", ns)]
    ground = float(cone(23.7995, 61.4998))  # under home, where it takes off
    assert heights == pytest.approx([a - ground for a in amsl], abs=0.01)


def test_sorties_over_the_hill_are_timed_as_flown_and_fit_the_battery(tmp_path: Path):
    """Sorties of a_L_2holes over the cone at 4 m spacing: each sortie's time is what its
    .plan file flies over the hill (its waypoints at their AMSL altitudes, timed with the
    climbs held to 2.5 m/s and the descents to 1.5 m/s; the take-off and landing from 60 m),
    and each fits the 8 min battery's 384 s usable time less 4 % for the model's error over
    terrain."""
    from boustro.sorties import Battery
    from boustro.wind import Vehicle, Wind, profile_time

    dem = lonlat_dem(tmp_path / "hill.tif")
    rep = tmp_path / "r.json"
    code, _ = _plan(tmp_path, "--dem", str(dem), "--terrain-tolerance", "5",
                         "--spacing", "4", "--endurance", "8", "--report", str(rep),
                         out="m.plan")
    assert code == 0
    report = json.loads(rep.read_text())
    assert report["terrain"]["climbs_s"] > 0
    to = Transformer.from_crs("EPSG:4326", "EPSG:3067", always_xy=True)
    files = sorted(tmp_path.glob("m-*.plan"), key=lambda p: int(p.stem.split("-")[1]))
    assert len(files) == len(report["sorties"]) > 1
    for path, sortie in zip(files, report["sorties"], strict=True):
        doc = json.loads(path.read_text())
        lat, lon, ground = doc["mission"]["plannedHomePosition"]
        pts = [(*to.transform(lon, lat), ground + 60)]
        pts += [(*to.transform(it["params"][5], it["params"][4]), it["params"][6])
                for it in doc["mission"]["items"] if it["command"] == 16]
        pts.append(pts[0])
        flown = profile_time(np.array(pts), Wind(), Vehicle(5.0), climb_rate=2.5,
                             descent_rate=1.5, climb_accel=1.0) + Battery(8).vertical_s(60)
        assert sortie["time_s"] == pytest.approx(flown, rel=0.01)
        assert sortie["time_s"] <= 384 / 1.04 + 0.05  # less 4 % over a DEM

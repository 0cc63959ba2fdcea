"""The interactive planner (boustro.server, boustro.web): the JSON API through Starlette's
test client (good input, every bad entry of the catalogue, oversize bodies, files identical
to the command's), and the page in a real Chromium through Playwright: draw an L and a zone
with the mouse, see the plan, download the .plan, drag a vertex and see the plan change."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("starlette")
from starlette.testclient import TestClient

from boustro.main import main
from boustro.server import MAX_BODY, create_app
from browser import chromium, draw_l_with_zone, open_page
from conftest import shared

DATA = Path(__file__).resolve().parent / "data"
ENTRIES = json.loads((DATA / "catalogue.json").read_text())["entries"]
BAD = [e for e in ENTRIES if not e.get("plan") and "output" not in e]


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(create_app(workers=0))  # in this process: the tests patch what it runs


def _settings(options: list[str]) -> dict:
    """CLI options (``--spacing 10 --margin 5``) as the API's settings."""
    out, it = {}, iter(options)
    for flag in it:
        out[flag.lstrip("-").replace("-", "_")] = next(it)
    return out


def test_plan_is_the_commands_geojson(client, tmp_path: Path):
    region = json.loads(shared("cases", "a_L_2holes.geojson").read_text())
    r = client.post("/api/plan", json={"region": region, "settings": {"spacing": 10}})
    assert r.status_code == 200
    out = tmp_path / "cli.geojson"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out),
                 "--spacing", "10", "-q"]) == 0
    assert r.json() == json.loads(out.read_text())


@pytest.mark.parametrize("fmt,ext", [("plan", ".plan"), ("waypoints", ".waypoints"),
                                     ("csv", ".csv"), ("kml", ".kml")])
def test_exports_are_byte_identical_to_the_commands_files(client, tmp_path: Path, fmt, ext):
    # At a fixed angle: that the API and the command choose the same one by default is
    # test_plan_is_the_commands_geojson's; here it is the files.
    region = json.loads(shared("cases", "a_L_2holes.geojson").read_text())
    settings = {"spacing": 10, "altitude": 50, "home": [23.7995, 61.4998], "angle": 0}
    r = client.post(f"/api/export?format={fmt}", json={"region": region, "settings": settings})
    assert r.status_code == 200, r.text
    out = tmp_path / f"cli{ext}"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "-o", str(out),
                 "--spacing", "10", "--altitude", "50", "--home", "23.7995,61.4998",
                 "--angle", "0", "-q"]) == 0
    assert r.content == out.read_bytes()


@pytest.mark.parametrize("entry", BAD, ids=[e["file"] for e in BAD])
def test_bad_input_is_400_with_the_commands_message(client, entry):
    src = DATA / entry["file"]
    try:
        region = json.loads(src.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError):
        region = None
    if not isinstance(region, dict):  # not GeoJSON: the page sends the file to be read
        r = client.post(f"/api/read?name={src.name}", content=src.read_bytes())
        if r.status_code == 200:
            region = r.json()
    if isinstance(region, dict):  # (NaN and Infinity as JavaScript's JSON.stringify won't)
        body = json.dumps({"region": region, "settings": _settings(entry["options"])})
        r = client.post("/api/plan", content=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 400, r.text
    assert entry["match"] in r.json()["error"]
    assert client.post("/api/plan", json={"region": json.loads(
        shared("cases", "b_convex.geojson").read_text()), "settings": {"spacing": 20,
                                                                       "angle": 0}}
                       ).status_code == 200  # still answering


def test_a_fault_of_ours_is_500_with_a_message_the_page_shows(monkeypatch):
    import boustro.server as server

    def broken(*a, **k):
        raise ValueError("boom")

    monkeypatch.setattr(server, "plan_body", broken)
    region = json.loads(shared("cases", "a_L_2holes.geojson").read_text())
    # The app of the module patched (a test that hides an extra may have imported
    # boustro.server afresh since this file imported create_app).
    r = TestClient(server.create_app(workers=0), raise_server_exceptions=False).post(
        "/api/plan", json={"region": region, "settings": {"spacing": 10}})
    assert r.status_code == 500
    assert r.json()["error"].startswith("internal error: ValueError: boom (a fault in boustro")


def test_oversize_bodies_are_refused(client):
    r = client.post("/api/plan", content=b" " * (MAX_BODY + 1),
                    headers={"Content-Type": "application/json"})
    assert r.status_code == 413 and "over" in r.json()["error"]


@pytest.mark.parametrize("settings,match", [
    ({"spacing": 10, "bogus": 1}, "'bogus': not a setting"),
    ({"spacing": 10, "help": True}, "'help': not a setting"),
    ({"spacing": 10, "version": True}, "'version': not a setting"),
    ({"spacing": 10, "vehicle": "balloon"}, "vehicle: must be one of multirotor, fixed-wing"),
    ({"spacing": "ten"}, "spacing: must be a number, got 'ten'"),
    ({"spacing": 10, "sensor": [13.2]}, "sensor: must be a list of 2 numbers"),
    ({"spacing": 10, "portrait": "yes"}, "portrait: must be true or false"),
    ({"spacing": 10, "crs": "+proj=utm +zone=35 +init=/etc/x:1"}, "crs: a CRS that names"),
    ({"spacing": 10, "reserve": 2, "endurance": 8}, "reserve: must be a fraction"),
    ("spacing=10", "settings")])
def test_bad_settings_are_named(client, settings, match):
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    r = client.post("/api/plan", json={"region": region, "settings": settings})
    assert r.status_code == 400 and match in r.json()["error"]


#: Every spelling that once reached a file option through argparse: exact names, unique
#: abbreviations (argparse accepted them), ``key=value`` keys, dashes for underscores.
FILE_SPELLINGS = ["zones", "zone", "zon", "airspace", "airspac", "background", "backgr",
                  "dem", "de", "report", "repo", "output", "input", "layer", "where",
                  "terrain_profile", "terrain_prof", "terrain-profile", "dem={path}",
                  "zones={path}", "spacing=10 --zones={path}", "-o", "--zones", "o"]


@pytest.mark.parametrize("spelling", FILE_SPELLINGS)
def test_no_setting_names_a_file_and_none_is_opened(client, tmp_path: Path, monkeypatch,
                                                    spelling):
    # A zones file that would plan (a zone inside the convex case): read, it would give a plan.
    zones = tmp_path / "zones.geojson"
    zones.write_text(json.dumps({"type": "Feature", "properties": {"kind": "exclusion"},
                                 "geometry": {"type": "Polygon", "coordinates": [[
                                     [23.761, 61.4985], [23.7615, 61.4985], [23.7615, 61.4988],
                                     [23.761, 61.4985]]]}}))
    opened: list[str] = []
    real_open = open

    def watching(file, *a, **k):
        if str(tmp_path) in str(file):
            opened.append(str(file))
        return real_open(file, *a, **k)

    monkeypatch.setattr("builtins.open", watching)
    monkeypatch.setattr("io.open", watching)
    key = spelling.replace("{path}", str(zones))
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    r = client.post("/api/plan", json={"region": region,
                                       "settings": {"spacing": 20, key: str(zones)}})
    assert r.status_code == 400, r.text
    assert repr(key) in r.json()["error"] and "not a setting" in r.json()["error"]
    assert "features" not in r.json()  # no plan
    assert opened == []  # the file was never read
    # The file exists and says nothing about it: the message is the same for a missing one.
    r2 = client.post("/api/plan", json={"region": region, "settings": {
        "spacing": 20, key: str(tmp_path / "missing.geojson")}})
    assert r2.json()["error"] == r.json()["error"]


def test_a_region_whose_crs_names_a_file_is_refused(client):
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    region["crs_proj4"] = "+init=/etc/passwd:x"
    r = client.post("/api/plan", json={"region": region, "settings": {"spacing": 20}})
    assert r.status_code == 400 and "names a file" in r.json()["error"]


def test_settings_take_the_commands_types(client):
    # Numbers as JSON numbers or as the command's text, and lists for nargs options.
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    a = client.post("/api/plan", json={"region": region, "settings": {
        "spacing": 20, "angle": 0, "wind_speed": 3}}).json()
    b = client.post("/api/plan", json={"region": region, "settings": {
        "spacing": "20", "angle": "0", "wind_speed": "3"}}).json()
    assert a == b and a["properties"]["spacing_m"] == 20 and a["properties"]["angle_deg"] == 0
    cam = client.post("/api/plan", json={"region": region, "settings": {
        "sensor": [13.2, 8.8], "focal": 8.8, "image": [5472, 3648], "altitude": 80,
        "angle": 0}})
    assert cam.status_code == 200, cam.text


def test_a_mission_without_altitude_is_refused(client):
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    r = client.post("/api/export?format=plan", json={"region": region,
                                                     "settings": {"spacing": 10}})
    assert r.status_code == 400 and "altitude" in r.json()["error"]


def test_files_are_read_into_a_drawing(client):
    src = shared("cases", "a_L_2holes.geojson")
    r = client.post(f"/api/read?name={src.name}", content=src.read_bytes())
    assert r.status_code == 200
    boundary, *zones = r.json()["features"]
    assert boundary["geometry"]["type"] == "Polygon" and boundary["properties"] == {}
    # The L's two holes as zones of their own, which the page draws as zones.
    assert [z["properties"]["kind"] for z in zones] == ["exclusion", "exclusion"]
    kml = DATA / "bad" / "kml_without_polygon.kml"
    r = client.post(f"/api/read?name={kml.name}", content=kml.read_bytes())
    assert r.status_code == 400 and "no Polygon" in r.json()["error"]


# -- the page in a browser ------------------------------------------------------------------

@pytest.mark.skipif(chromium() is None, reason="no Chromium installed")
def test_draw_plan_download_and_drag_in_chromium(server_url, tmp_path: Path, mavsdk_system):
    sync_api = pytest.importorskip("playwright.sync_api")
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    errors: list[str] = []
    with sync_api.sync_playwright() as pw:
        browser, page = open_page(pw, server_url, errors)
        page.fill("#altitude", "50")
        draw_l_with_zone(page)
        summary = page.inner_text("#summary")
        assert "safety check\tpassed" in summary, summary
        plan = page.evaluate("window.boustro.plan")
        assert plan["properties"]["min_zone_clearance_m"] >= 5 - 1e-3
        assert plan["properties"]["launch_point"] == "given"
        assert page.locator("path.boustro-leg").count() == plan["properties"]["legs"] > 0
        latency = page.evaluate("window.boustro.latency")

        with page.expect_download() as dl:
            page.click("button[data-format=plan]")
        got = tmp_path / "page.plan"
        dl.value.save_as(got)
        body = page.evaluate("window.boustro.body")
        drawn = tmp_path / "drawing.geojson"
        drawn.write_text(json.dumps(body["region"]))
        cli_out = tmp_path / "cli.plan"
        argv = [f"--{k.replace('_', '-')}={v}" for k, v in body["settings"].items()]
        assert main(["plan", str(drawn), "-o", str(cli_out), *argv, "-q"]) == 0
        assert got.read_bytes() == cli_out.read_bytes()
        items = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(got)).mission_items
        assert items[0].command == 22 and items[-1].command == 21 and len(items) > 10
        assert (items[0].x, items[0].y) == (items[-1].x, items[-1].y)  # from home, back home

        before = plan["properties"]["path_length_m"]
        page.evaluate("window.boustro.map.pm.enableGlobalEditMode()")
        marker = page.locator(".marker-icon").first
        mb = marker.bounding_box()
        page.mouse.move(mb["x"] + mb["width"] / 2, mb["y"] + mb["height"] / 2)
        page.mouse.down()
        page.mouse.move(mb["x"] - 60, mb["y"] - 40, steps=5)
        page.mouse.up()
        page.wait_for_function(f"window.boustro.plans > 1 && !window.boustro.busy && "
                               f"window.boustro.plan.properties.path_length_m != {before}")
        browser.close()
    assert errors == []
    print(f"latency from the last edit to the plan on screen: {latency:.0f} ms")


def test_a_preview_is_the_route_without_a_mission_and_is_never_a_mission_file(client):
    region = json.loads(shared("cases", "a_L_2holes.geojson").read_text())
    settings = {"spacing": 10, "altitude": 50, "angle": 30, "preview": True}
    r = client.post("/api/plan", json={"region": region, "settings": settings})
    assert r.status_code == 200
    s = r.json()["properties"]
    assert s["preview"] is True and s["self_check"] == "passed" and "mission_items" not in s
    full = client.post("/api/plan", json={"region": region, "settings": {
        **settings, "preview": False}}).json()["properties"]
    assert full["mission_items"] and "preview" not in full
    r = client.post("/api/export?format=plan", json={"region": region, "settings": settings})
    assert r.status_code == 400 and "preview" in r.json()["error"]


def test_plans_are_made_in_worker_processes():
    import os

    with TestClient(create_app(workers=1), raise_server_exceptions=False) as c:
        region = json.loads(shared("cases", "a_L_2holes.geojson").read_text())
        r = c.post("/api/plan", json={"region": region, "settings": {"spacing": 10}})
        assert r.status_code == 200 and r.json()["features"]
        pool = c.app.state.planner.pool()
        assert pool is not None and pool.submit(os.getpid).result() != os.getpid()


def _field(*extra: dict) -> dict:
    """A 110 x 110 m square near 23.8 E, 61.5 N (lon/lat), with ``extra`` features."""
    square = [[23.8, 61.5], [23.802, 61.5], [23.802, 61.501], [23.8, 61.501], [23.8, 61.5]]
    return {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
                                                           "coordinates": [square]}},
        *extra]}


AIRSPACE = {"type": "Feature", "properties": {"kind": "airspace"}, "geometry": {
    "type": "Polygon", "coordinates": [[[23.7985, 61.4994], [23.8035, 61.4994],
                                        [23.8035, 61.5016], [23.7985, 61.5016],
                                        [23.7985, 61.4994]]]}}
HOME = {"type": "Feature", "properties": {"kind": "home"},
        "geometry": {"type": "Point", "coordinates": [23.7990, 61.4997]}}


def test_a_drawn_airspace_needs_a_home_and_bounds_the_flight(client):
    from shapely.geometry import LineString, shape

    r = client.post("/api/plan", json={"region": _field(AIRSPACE), "settings": {"spacing": 10}})
    assert r.status_code == 400 and "needs a launch point" in r.json()["error"]
    r = client.post("/api/plan", json={"region": _field(AIRSPACE, HOME),
                                       "settings": {"spacing": 10}})
    assert r.status_code == 200
    (path,) = [f["geometry"]["coordinates"] for f in r.json()["features"]
               if f["properties"]["kind"] == "path"]
    assert shape(AIRSPACE["geometry"]).buffer(1e-9).covers(LineString(path))


def test_an_airspace_that_is_no_polygon_is_named(client):
    bad = {"type": "Feature", "properties": {"kind": "airspace"},
           "geometry": {"type": "Point", "coordinates": [23.8, 61.5]}}
    r = client.post("/api/plan", json={"region": _field(bad, HOME), "settings": {"spacing": 10}})
    assert r.status_code == 400
    assert "feature 1" in r.json()["error"] and "airspace" in r.json()["error"]


def test_requests_for_the_same_plan_share_one_and_a_repeat_is_answered_at_once():
    """The planner's pool, faked: three requests at once for one body are planned once; a
    different body is planned on its own; the first body asked again later is not planned
    again."""
    import asyncio
    import threading
    import time
    from concurrent.futures import Future

    from boustro.server import Planner

    submitted: list[tuple] = []

    class Pool:
        def submit(self, fn, *args):
            submitted.append(args)
            f: Future = Future()
            threading.Timer(0.2, lambda: f.set_result({"planned": args})).start()
            return f

    class Client:
        async def is_disconnected(self):
            return False

    planner = Planner(workers=1)
    planner._pool = Pool()

    def plan(body):  # (only its name keys the work)
        return body

    async def main():
        same = await asyncio.gather(*(planner.run(Client(), plan, {"a": 1}) for _ in range(3)),
                                    planner.run(Client(), plan, {"a": 2}))
        t = time.perf_counter()
        again = await planner.run(Client(), plan, {"a": 1})
        return same, again, time.perf_counter() - t

    same, again, took = asyncio.run(main())
    assert sorted(map(str, submitted)) == sorted(map(str, [({"a": 1},), ({"a": 2},)]))
    assert same[:3] == [{"planned": ({"a": 1},)}] * 3 and same[3] == {"planned": ({"a": 2},)}
    assert again == same[0] and took < 0.1

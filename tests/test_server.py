"""The interactive planner (boustro.server, boustro.web): the JSON API through Starlette's
test client (good input, every bad entry of the catalogue, oversize bodies, files identical
to the command's), and the page in a real Chromium through Playwright: draw an L and a zone
with the mouse, see the plan, download the .plan, drag a vertex and see the plan change."""

from __future__ import annotations

import json
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("starlette")
from starlette.testclient import TestClient

from boustro.cli import main
from boustro.server import MAX_BODY, create_app
from conftest import shared

DATA = Path(__file__).resolve().parent / "data"
ENTRIES = json.loads((DATA / "catalogue.json").read_text())["entries"]
BAD = [e for e in ENTRIES if not e.get("plan") and "output" not in e]


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(create_app())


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
    r = TestClient(create_app(), raise_server_exceptions=False).post(
        "/api/plan", json={"region": region, "settings": {"spacing": 10}})
    assert r.status_code == 500
    assert r.json()["error"].startswith("internal error: ValueError: boom (a fault in boustro")


def test_oversize_bodies_are_refused(client):
    r = client.post("/api/plan", content=b" " * (MAX_BODY + 1),
                    headers={"Content-Type": "application/json"})
    assert r.status_code == 413 and "over" in r.json()["error"]


@pytest.mark.parametrize("settings,match", [
    ({"spacing": 10, "background": "/etc/passwd"}, "not available"),
    ({"spacing": 10, "bogus": 1}, "unrecognized arguments"),
    ({"spacing": 10, "vehicle": "balloon"}, "invalid choice"),
    ({"spacing": 10, "reserve": 2, "endurance": 8}, "--reserve"),
    ("spacing=10", "settings")])
def test_bad_settings_are_named(client, settings, match):
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    r = client.post("/api/plan", json={"region": region, "settings": settings})
    assert r.status_code == 400 and match in r.json()["error"]


def test_a_mission_without_altitude_is_refused(client):
    region = json.loads(shared("cases", "b_convex.geojson").read_text())
    r = client.post("/api/export?format=plan", json={"region": region,
                                                     "settings": {"spacing": 10}})
    assert r.status_code == 400 and "--altitude" in r.json()["error"]


def test_files_are_read_into_a_drawing(client):
    src = shared("cases", "a_L_2holes.geojson")
    r = client.post(f"/api/read?name={src.name}", content=src.read_bytes())
    assert r.status_code == 200
    (feature,) = r.json()["features"]
    assert feature["geometry"]["type"] == "Polygon"
    assert len(feature["geometry"]["coordinates"]) == 3  # the L and its two zones (holes)
    kml = DATA / "bad" / "kml_without_polygon.kml"
    r = client.post(f"/api/read?name={kml.name}", content=kml.read_bytes())
    assert r.status_code == 400 and "no Polygon" in r.json()["error"]


# -- the page in a browser ------------------------------------------------------------------

def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def server_url():
    import uvicorn

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    server = uvicorn.Server(uvicorn.Config(create_app(), host="127.0.0.1", port=port,
                                           log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    while not server.started:
        time.sleep(0.02)
    yield f"http://127.0.0.1:{port}/"
    server.should_exit = True
    thread.join(5)


@pytest.mark.skipif(_chromium() is None, reason="no Chromium installed")
def test_draw_plan_download_and_drag_in_chromium(server_url, tmp_path: Path, mavsdk_system):
    sync_api = pytest.importorskip("playwright.sync_api")
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=_chromium(), args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": 1200, "height": 800}, accept_downloads=True)
        errors: list[str] = []
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(server_url + "?tiles=off")  # no network in the test: no imagery
        page.evaluate("window.boustro.map.setView([61.5, 23.8], 18)")
        page.fill("#altitude", "50")
        box = page.locator("#map").bounding_box()
        x0, y0 = box["x"] + 250, box["y"] + 150

        def clicks(points):
            for dx, dy in points:
                page.mouse.click(x0 + dx, y0 + dy)
                page.wait_for_timeout(40)

        # An L of about 140 m x 140 m at zoom 18 (0.29 m per pixel), and a zone in it.
        page.click("#draw-boundary")
        clicks([(0, 0), (480, 0), (480, 240), (240, 240), (240, 480), (0, 480), (0, 0)])
        page.click("#draw-zone")
        clicks([(60, 60), (160, 60), (160, 160), (60, 160), (60, 60)])
        page.click("#place-home")
        clicks([(-60, 540)])  # south-west of the L, outside it
        page.wait_for_function("window.boustro.plans > 0 && !window.boustro.busy")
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

"""The planner's page (boustro.web, data/planner.html) is honest about its state, in a real
Chromium through Playwright: errors clear the plan and the summary, every file goes through
the server's readers, each tool disarms the others, the straight-RTL stretches are drawn and
a file's zones arrive as zones."""

from __future__ import annotations

from pathlib import Path

import pytest

from browser import L_FIELD, L_ZONE, chromium, clicks, draw_l_with_zone, open_page
from conftest import shared

pytest.importorskip("starlette")
sync_api = pytest.importorskip("playwright.sync_api")

pytestmark = pytest.mark.skipif(chromium() is None, reason="no Chromium installed")


@pytest.fixture(scope="module")
def pw():
    with sync_api.sync_playwright() as p:
        yield p


@pytest.fixture
def page(pw, server_url):
    errors: list[str] = []
    browser, page = open_page(pw, server_url, errors)
    page.page_errors = errors
    yield page
    browser.close()
    assert uncaught(page) == []


def uncaught(page) -> list[str]:
    """The page's errors, less the browser's note of each 400 the API answered."""
    return [e for e in page.page_errors if "status of 400" not in e]


def kinds(page) -> list[str]:
    """The kinds of the drawing's features, as the page sends them."""
    return [f["properties"].get("kind", "boundary") for f in
            page.evaluate("window.boustro.body.region.features")]


def wait_plan(page, n: int = 1) -> None:
    page.wait_for_function(f"window.boustro.plans >= {n} && !window.boustro.busy")


def test_an_error_clears_the_plan_and_the_summary(page):
    draw_l_with_zone(page, home=False)
    assert "safety check\tpassed" in page.inner_text("#summary")
    assert page.locator("path.boustro-leg").count() > 0
    page.fill("#margin", "500")  # the margins eat the whole field: a 400
    page.dispatch_event("#margin", "change")
    page.wait_for_function("window.boustro.errors.length > 0 && !window.boustro.busy")
    assert page.inner_text("#summary") == ""
    assert page.locator("path.boustro-leg").count() == 0
    assert "no free space" in page.inner_text("#messages")
    assert page.evaluate("window.boustro.plan") is None


def test_busy_shows_while_a_request_runs(page):
    release = []
    page.route("**/api/plan", lambda route: release.append(route))
    page.click("#draw-boundary")
    clicks(page, L_FIELD)
    page.wait_for_function("document.getElementById('busy').classList.contains('on')")
    page.wait_for_timeout(100)
    assert release and page.is_visible("#busy")
    release[0].continue_()
    wait_plan(page)
    assert not page.evaluate("document.getElementById('busy').classList.contains('on')")


def test_a_geojson_in_a_metric_crs_opens_where_it_is(page):
    page.set_input_files("#file", str(shared("cases", "a_L_2holes.local.geojson")))
    wait_plan(page)
    assert page.inner_text("#messages").count("error") == 0
    assert kinds(page) == ["boundary", "exclusion", "exclusion"]
    lon, lat = page.evaluate("window.boustro.body.region.features[0].geometry.coordinates[0][0]")
    assert 23.79 < lon < 23.81 and 61.49 < lat < 61.51  # near the origin its CRS names


def test_a_file_that_is_not_json_is_an_error_on_the_page(page, tmp_path: Path):
    bad = tmp_path / "broken.geojson"
    bad.write_text("{ this is not JSON")
    page.set_input_files("#file", str(bad))
    page.wait_for_function("window.boustro.errors.length > 0 && !window.boustro.busy")
    text = page.inner_text("#messages")
    assert "broken.geojson" in text and "JSON" in text
    assert uncaught(page) == []  # said on the page, not an uncaught error


def test_a_files_zones_are_zones(page):
    page.set_input_files("#file", str(shared("cases", "a_L_2holes.geojson")))
    wait_plan(page)
    assert kinds(page) == ["boundary", "exclusion", "exclusion"]
    zones = page.evaluate("""window.boustro.drawing().filter((l) => l.boustroKind === 'zone')
        .map((l) => [l.options.color, !!l.getPopup()])""")
    assert zones == [["#c0392b", True], ["#c0392b", True]]  # red, with the margin popup
    plan = page.evaluate("window.boustro.plan")
    assert plan["properties"]["self_check"] == "passed"


def test_place_home_is_disarmed_by_another_tool(page):
    page.click("#place-home")
    page.click("#draw-boundary")  # changed my mind: the first vertex is not home
    clicks(page, L_FIELD)
    wait_plan(page)
    assert "home" not in kinds(page)
    page.click("#place-home")
    page.click("#draw-zone")
    clicks(page, L_ZONE)
    wait_plan(page, 2)
    assert kinds(page) == ["boundary", "exclusion"]


def test_a_cancelled_zone_leaves_no_zone_behind(page):
    page.click("#draw-zone")
    page.evaluate("window.boustro.map.pm.disableDraw()")  # what the toolbar's Cancel does
    page.click(".leaflet-pm-icon-polygon")  # a polygon from Geoman's own toolbar
    clicks(page, L_FIELD)
    wait_plan(page)
    assert kinds(page) == ["boundary"]


def test_the_straight_rtl_stretches_the_warning_names_are_drawn(page):
    page.click("#draw-boundary")
    clicks(page, L_FIELD)
    page.click("#draw-zone")
    clicks(page, L_ZONE)
    page.click("#place-home")
    clicks(page, [(-100, 110)])  # west of the zone: from the east arm the line home crosses it
    wait_plan(page)
    plan = page.evaluate("window.boustro.plan")
    unsafe = [f for f in plan["features"] if f["properties"]["kind"] == "rtl_unsafe"]
    assert unsafe and "rtl_unsafe" in page.inner_text("#messages")
    assert page.locator("path.boustro-rtl_unsafe").count() == len(unsafe)


def test_with_a_camera_the_overlap_is_drawn_under_the_legs(page):
    page.select_option("#camera", "dji-phantom-4-pro")
    page.fill("#altitude", "37")
    draw_l_with_zone(page)
    wait_plan(page)
    plan = page.evaluate("window.boustro.plan")
    overlap = [f for f in plan["features"] if f["properties"]["kind"] == "overlap"]
    assert overlap and page.locator("path.boustro-overlap").count() == len(overlap)
    summary = page.inner_text("#summary")
    assert "the field seen by 5+" in summary
    # The camera's spacing, 37 x 13.2 / 8.8 x (1 - 0.8) = 11.1 m, shown to two decimals, not
    # as the float's 17 digits.
    spacing = plan["properties"]["spacing_m"]
    assert f"{round(spacing, 2):g} m" in summary and repr(spacing) not in summary
    # Drawn first: every overlap path comes before the first leg's in the map's SVG.
    order = page.evaluate("Array.from(document.querySelectorAll('path.boustro-overlap, "
                          "path.boustro-leg')).map(p => p.classList.contains('boustro-overlap'))")
    assert order[:len(overlap)] == [True] * len(overlap)


def change(page, selector: str, value: str) -> None:
    """Set a control as a pilot would and let the page plan again."""
    n = page.evaluate("window.boustro.plans")
    if page.locator(selector).evaluate("e => e.tagName") == "SELECT":
        page.select_option(selector, value)
    else:
        page.fill(selector, value)
        page.dispatch_event(selector, "change")
    wait_plan(page, n + 1)


def test_the_summary_gives_a_pilots_figures(page):
    """With a camera: the area in ha, the GSD, footprint and photo interval, the photos and
    the mission's items against the chosen autopilot's limit, as the API computed them."""
    page.select_option("#camera", "dji-phantom-4-pro")
    page.fill("#altitude", "40")
    draw_l_with_zone(page)
    change(page, "#autopilot", "px4")
    s = page.evaluate("window.boustro.plan.properties")
    text = page.inner_text("#summary")
    assert f"{s['region_area_m2'] / 10000:.2f} ha" in text
    assert f"{s['gsd_cm_px']:.2f} cm/px" in text and f"{s['trigger_distance_m']:.1f} m" in text
    assert " x ".join(f"{v:.0f}" for v in s["footprint_m"]) + " m" in text
    assert f"{s['mission_items'][0]} of 500 the autopilot holds" in text
    assert "take-off to touchdown" in text and f"{s['overlap']['count']};" in text


def test_without_a_camera_the_page_warns_that_no_photos_are_taken(page):
    draw_l_with_zone(page)
    assert "no camera: the mission takes no photos" in page.inner_text("#messages")


def test_endurance_cuts_sorties_on_the_page_and_in_the_download(page, tmp_path: Path):
    import json
    import zipfile

    draw_l_with_zone(page)
    change(page, "#endurance", "4")
    sorties = page.evaluate("window.boustro.plan.properties.sorties")
    assert len(sorties) >= 2
    assert f"sorties\t{len(sorties)}:" in page.inner_text("#summary")
    assert "% battery" in page.inner_text("#summary")
    page.fill("#name", "north field")
    with page.expect_download() as dl:
        page.click("button[data-format=plan]")
    got = tmp_path / dl.value.suggested_filename
    dl.value.save_as(got)
    assert got.name.startswith("north_field") and got.suffix == ".zip"
    with zipfile.ZipFile(got) as z:
        plans = [n for n in z.namelist() if n.endswith(".plan")]
        assert len(plans) == len(sorties)
        assert all(json.loads(z.read(n))["mission"]["items"] for n in plans)


def test_finish_and_turnaround_reach_the_mission(page, tmp_path: Path):
    import json

    draw_l_with_zone(page)
    change(page, "#finish", "rtl")
    change(page, "#turnaround", "0")
    kinds = {f["properties"]["kind"] for f in page.evaluate("window.boustro.plan.features")}
    assert "turnaround" not in kinds
    with page.expect_download() as dl:
        page.click("button[data-format=plan]")
    got = tmp_path / "m.plan"
    dl.value.save_as(got)
    assert json.loads(got.read_text())["mission"]["items"][-1]["command"] == 20  # RTL


def test_one_direction_is_a_control(page):
    draw_l_with_zone(page)
    change(page, "#directions", "one")
    assert page.evaluate("window.boustro.body.settings.directions") == "one"
    assert page.evaluate("window.boustro.plan.properties.cell_angles_deg") is None
    assert "cells' directions" not in page.inner_text("#summary")


def test_undo_and_redo_and_clear_asks_first(page):
    draw_l_with_zone(page, home=False)
    drawn = len(kinds(page))
    page.click("#place-home")
    clicks(page, [(-60, 540)])
    wait_plan(page, 2)
    assert "home" in kinds(page)
    page.click("#undo")
    page.wait_for_function("!window.boustro.busy")
    assert "home" not in kinds(page) and len(kinds(page)) == drawn
    page.click("#redo")
    page.wait_for_function("!window.boustro.busy")
    assert "home" in kinds(page)
    page.once("dialog", lambda d: d.dismiss())  # Clear asks; "no" keeps the drawing
    page.click("#clear")
    assert page.evaluate("window.boustro.drawing().length") == drawn + 1
    page.once("dialog", lambda d: d.accept())
    page.click("#clear")
    page.wait_for_function("window.boustro.drawing().length === 0")
    page.click("#undo")
    page.wait_for_function("window.boustro.drawing().length > 0")


def test_the_last_drawing_comes_back_and_the_map_has_a_legend_and_scale(page):
    assert "Draw or open a field" in page.inner_text("#hint")
    assert page.locator(".leaflet-control-scale").count() == 1
    assert "start" in page.inner_text(".legend") and "zone" in page.inner_text(".legend")
    draw_l_with_zone(page)
    assert page.locator(".boustro-start").count() >= 2  # the legend's and the flight's
    assert page.locator(".boustro-end").count() >= 2
    n = len(kinds(page))
    page.reload()
    page.wait_for_function(f"window.boustro.drawing().length === {n} && window.boustro.plans > 0"
                           " && !window.boustro.busy")
    assert page.inner_text("#hint") == ""


def test_a_tablet_keeps_most_of_the_width_for_the_map_and_the_panel_folds(pw, server_url):
    errors: list[str] = []
    browser, page = open_page(pw, server_url, errors, width=768, height=1024)
    try:
        assert page.locator("#map").bounding_box()["width"] >= 0.6 * 768
        page.click("#fold")
        assert page.locator("#side").is_hidden()
        assert page.locator("#map").bounding_box()["width"] >= 760
        page.click("#fold")
        assert page.locator("#side").is_visible()
    finally:
        browser.close()


def test_the_downloads_are_in_view_at_1280_by_720(pw, server_url):
    errors: list[str] = []
    browser, page = open_page(pw, server_url, errors, width=1280, height=720)
    try:
        for fmt in ("plan", "waypoints", "geojson"):
            box = page.locator(f"button[data-format={fmt}]").bounding_box()
            assert box["y"] + box["height"] <= 720
    finally:
        browser.close()


def test_each_leg_shows_its_direction_and_each_sortie_its_colour(page):
    draw_l_with_zone(page)
    legs = [f for f in page.evaluate("window.boustro.plan.features")
            if f["properties"]["kind"] == "leg"]
    # One arrow per leg (and the legend's one).
    assert page.locator(".leaflet-marker-pane .boustro-arrow").count() == len(legs)
    change(page, "#endurance", "6")
    n = len(page.evaluate("window.boustro.plan.properties.sorties"))
    palette = page.evaluate("FLIGHT_COLOURS")
    strokes = [p for p in page.evaluate("Array.from(document.querySelectorAll("
                                        "'path.boustro-path')).map(p => p.getAttribute('stroke'))")]
    # Sortie k in the palette's colour k (the palette cycles past its length).
    assert n >= 2 and strokes == [palette[k % len(palette)] for k in range(n)]


def test_an_airspace_drawn_like_a_zone_is_the_missions_fence(page, tmp_path: Path):
    import json

    from shapely.geometry import Point, Polygon

    draw_l_with_zone(page)
    page.click("#draw-airspace")
    clicks(page, [(-150, -60), (560, -60), (560, 620), (-150, 620), (-150, -60)])
    page.wait_for_function("window.boustro.body.region.features.some("
                           "f => f.properties.kind === 'airspace') && !window.boustro.busy")
    wait_plan(page, 2)
    assert "airspace" in kinds(page)
    (drawn,) = [f["geometry"]["coordinates"][0] for f in
                page.evaluate("window.boustro.body.region.features")
                if f["properties"].get("kind") == "airspace"]
    with page.expect_download() as dl:
        page.click("button[data-format=plan]")
    got = tmp_path / "m.plan"
    dl.value.save_as(got)
    fence = json.loads(got.read_text())["geoFence"]["polygons"]
    inclusion = [f["polygon"] for f in fence if f["inclusion"]]
    assert len(inclusion) == 1
    air = Polygon(drawn).buffer(1e-7)
    # The fence is the drawn airspace (QGroundControl's [lat, lon] order), not the field.
    assert all(air.covers(Point(lon, lat)) for lat, lon in inclusion[0])
    assert Polygon([(lon, lat) for lat, lon in inclusion[0]]).area > 0.9 * Polygon(drawn).area


def test_vtol_takes_off_and_lands_vertically_in_the_download(page, tmp_path: Path):
    import json

    draw_l_with_zone(page)
    change(page, "#vehicle", "vtol")
    change(page, "#turn_radius", "20")
    assert page.evaluate("window.boustro.body.settings.approach") == 200
    with page.expect_download() as dl:
        page.click("button[data-format=plan]")
    got = tmp_path / "m.plan"
    dl.value.save_as(got)
    items = json.loads(got.read_text())["mission"]["items"]
    commands = [it["command"] for it in items]
    assert commands[0] == 84 and commands[-1] == 85 and 189 in commands

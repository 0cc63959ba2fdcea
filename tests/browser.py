"""Driving the interactive planner in headless Chromium through Playwright: shared by the
server's page tests and the packaging test (which serves the page from a built wheel)."""

from __future__ import annotations

import shutil

#: Chromium's flags for a machine with no network but loopback (no background requests).
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]


def chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def open_page(pw, url: str, errors: list[str], width: int = 1200, height: int = 800):
    """A new page at ``url`` (no imagery), its console errors and page errors collected."""
    browser = pw.chromium.launch(executable_path=chromium(), args=FLAGS)
    page = browser.new_page(viewport={"width": width, "height": height}, accept_downloads=True)
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(url + "?tiles=off")  # no network in the test: no imagery
    page.evaluate("window.boustro.map.setView([61.5, 23.8], 18)")
    return browser, page


def clicks(page, points, origin=(250, 150)) -> None:
    """Clicks at ``points`` (pixels from ``origin`` inside the map)."""
    box = page.locator("#map").bounding_box()
    x0, y0 = box["x"] + origin[0], box["y"] + origin[1]
    for dx, dy in points:
        page.mouse.click(x0 + dx, y0 + dy)
        page.wait_for_timeout(40)


#: An L of about 140 m x 140 m at zoom 18 (0.29 m per pixel), a zone in it, and home
#: south-west of it, in map pixels.
L_FIELD = [(0, 0), (480, 0), (480, 240), (240, 240), (240, 480), (0, 480), (0, 0)]
L_ZONE = [(60, 60), (160, 60), (160, 160), (60, 160), (60, 60)]
L_HOME = [(-60, 540)]


def draw_l_with_zone(page, home: bool = True) -> None:
    """Draw :data:`L_FIELD` and :data:`L_ZONE` with the mouse (and place home), then wait for
    the plan."""
    page.click("#draw-boundary")
    clicks(page, L_FIELD)
    page.click("#draw-zone")
    clicks(page, L_ZONE)
    if home:
        page.click("#place-home")
        clicks(page, L_HOME)
    page.wait_for_function("window.boustro.plans > 0 && !window.boustro.busy")

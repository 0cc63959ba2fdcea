"""The web planner's latency, as a pilot sees it: in headless Chromium (Playwright), a field of
about 300 m with two zones and a launch point drawn with the mouse, then 20 edits (the zone
margin set to a value not asked for before, each time); for each, the time from the edit to
the first plan on screen (the quick plan: one plan at the last angle) and to the searched plan
replacing it. Then 20
concurrent ``POST /api/plan`` requests of the same field (threads, each its own connection):
their times, median and worst; and 20 at once that each differ (a zone margin of its own), so
that none shares another's plan. The server is ``boustro serve`` (one worker process per
core), started here.

Run: ``make bench-web`` (``python bench/web.py [--screenshot docs/planner.png]``; needs
Chromium and the web extra).
"""

from __future__ import annotations

import json
import os
import socket
import statistics
import subprocess
import sys
import time
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from browser import chromium, clicks, open_page  # noqa: E402

#: At zoom 17 (0.58 m a pixel at 61.5 degrees north): a 520 px square is about 300 m.
FIELD = [(0, 0), (520, 0), (520, 520), (0, 520), (0, 0)]
ZONES = [[(80, 300), (200, 300), (200, 400), (80, 400), (80, 300)],
         [(300, 300), (420, 300), (420, 400), (300, 400), (300, 300)]]
HOME = [(-40, 560)]


def serve() -> tuple[subprocess.Popen, str]:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    exe = ROOT / ".venv" / "bin" / "boustro"
    proc = subprocess.Popen([str(exe) if exe.exists() else "boustro", "serve", "--port",
                             str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/"
    deadline = time.monotonic() + 60
    while True:
        try:
            urllib.request.urlopen(url, timeout=1).read()
            return proc, url
        except OSError:
            if time.monotonic() > deadline:
                proc.kill()
                raise
            time.sleep(0.2)


def draw(page) -> None:
    page.wait_for_timeout(500)  # (the page's own zoom to 18 animates first)
    page.evaluate("window.boustro.map.setView([61.5, 23.8], 17, {animate: false})")
    page.wait_for_function("window.boustro.map.getZoom() === 17")
    page.click("#draw-boundary")
    clicks(page, FIELD, origin=(60, 60))
    for z in ZONES:
        # (the polygon before closed, adopted and planned before the next is begun)
        page.wait_for_function("window.boustro.plans > 0 && !window.boustro.busy",
                               timeout=60000)
        page.click("#draw-zone")
        clicks(page, z, origin=(60, 60))
    page.click("#place-home")
    clicks(page, HOME, origin=(60, 60))
    page.wait_for_function("window.boustro.plans > 0 && !window.boustro.busy", timeout=60000)
    zones = page.evaluate("window.boustro.body.region.features.filter("
                          "f => f.properties.kind === 'exclusion').length")
    assert zones == len(ZONES), f"{zones} zones drawn"


def edits(page, n: int = 20) -> tuple[list[float], list[float]]:
    """Edit to screen times of ``n`` edits, each a zone margin not asked for before (5.1,
    5.2, ... m), so that the server plans each (it keeps the answers to repeated ones)."""
    first, searched = [], []
    for k in range(n):
        plans = page.evaluate("window.boustro.plans")
        page.fill("#margin", f"{5.1 + 0.1 * k:.1f}")
        page.dispatch_event("#margin", "change")
        page.wait_for_function(f"window.boustro.plans > {plans} && !window.boustro.busy",
                               timeout=60000)
        first.append(page.evaluate("window.boustro.latency"))
        searched.append(page.evaluate("window.boustro.searched"))
    return first, searched


def concurrent(url: str, body: dict, n: int = 20, distinct: bool = False) -> list[float]:
    """Times of ``n`` requests at once: the same ``body`` each, or with ``distinct`` each
    with its own zone margin (5.00, 5.01, ... m), so that no two share a plan."""
    def data(k: int) -> bytes:
        if not distinct:
            return json.dumps(body).encode()
        return json.dumps({**body, "settings": {**body["settings"],
                                                "margin": 5.0 + 0.01 * k}}).encode()

    def one(k):
        t = time.perf_counter()
        req = urllib.request.Request(url + "api/plan", data=data(k),
                                     headers={"Content-Type": "application/json"})
        urllib.request.urlopen(req, timeout=300).read()
        return time.perf_counter() - t

    with ThreadPoolExecutor(n) as ex:
        return list(ex.map(one, range(n)))


def main() -> int:
    from playwright.sync_api import sync_playwright

    if chromium() is None:
        print("no Chromium", file=sys.stderr)
        return 2
    proc, url = serve()
    try:
        with sync_playwright() as pw:
            errors: list[str] = []
            browser, page = open_page(pw, url, errors, width=1280, height=900)
            draw(page)
            area = page.evaluate("window.boustro.plan.properties.region_area_m2")
            first, searched = edits(page)
            body = page.evaluate("window.boustro.body")
            if "--screenshot" in sys.argv:  # the README's picture: a camera and batteries
                page.fill("#margin", "5")  # (the edits left it at 7 m)
                page.select_option("#camera", "dji-phantom-4-pro")
                page.fill("#altitude", "60")
                page.fill("#endurance", "6")
                page.select_option("#autopilot", "px4")
                page.dispatch_event("#endurance", "change")
                page.wait_for_function("window.boustro.plan && window.boustro.plan.properties"
                                       ".sorties && !window.boustro.busy", timeout=60000)
                # Tall enough for the whole summary, the panel scrolled to its top.
                page.set_viewport_size({"width": 1280, "height": 1500})
                page.evaluate("document.getElementById('side').scrollTop = 0")
                page.wait_for_timeout(300)
                page.screenshot(path=sys.argv[sys.argv.index("--screenshot") + 1])
            browser.close()
        # A margin the edits did not ask for: the server plans it (once, for all 20).
        cold = {**body, "settings": {**body["settings"], "margin": 4.95}}
        times = concurrent(url, cold)
        apart = concurrent(url, body, distinct=True)
    finally:
        proc.terminate()
        proc.wait(timeout=10)
    print(f"A field of {area / 10000:.2f} ha, two zones and a launch point; {os.cpu_count()} "
          "cores, one worker process each.\n")
    print("| measure | median | worst |")
    print("|---|---|---|")
    print(f"| edit to the first plan on screen (ms) | {statistics.median(first):.0f} | "
          f"{max(first):.0f} |")
    print(f"| edit to the searched plan on screen (ms) | {statistics.median(searched):.0f} | "
          f"{max(searched):.0f} |")
    print(f"| 20 concurrent /api/plan requests of the field (s) | "
          f"{statistics.median(times):.2f} | {max(times):.2f} |")
    print(f"| 20 concurrent requests, each its own margin (s) | "
          f"{statistics.median(apart):.2f} | {max(apart):.2f} |")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("web", "The web planner's latency", main))

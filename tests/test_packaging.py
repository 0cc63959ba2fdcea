"""Every install route gives the same program: the wheel and the sdist built from the tree
carry Leaflet and Leaflet-Geoman with their licences, and the planner served from the wheel
alone (no checkout, no npm, no network) draws a field and a zone and plans them."""

from __future__ import annotations

import json
import shutil
import socket
import subprocess
import sys
import sysconfig
import tarfile
import time
import urllib.request
import zipfile
from pathlib import Path

import pytest

from browser import chromium, draw_l_with_zone, open_page

ROOT = Path(__file__).resolve().parents[1]
#: What the page and map pages inline, with the licences they ship under.
ASSETS = ["boustro/data/leaflet/leaflet.js", "boustro/data/leaflet/leaflet.css",
          "boustro/data/leaflet/LICENSE", "boustro/data/geoman/leaflet-geoman.js",
          "boustro/data/geoman/leaflet-geoman.css", "boustro/data/geoman/LICENSE",
          "boustro/data/planner.html", "boustro/data/cameras.json"]


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> tuple[Path, Path]:
    """The wheel and the sdist, built from a copy of the source tree (so the build's own
    files land there, not in the checkout)."""
    tmp = tmp_path_factory.mktemp("build")
    src = tmp / "src"
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(
        ".venv", ".git", "out", "build", "*.egg-info", "__pycache__", ".*cache", ".hypothesis",
        ".peers", "bench", "tests", "docs"))
    dist = tmp / "dist"
    for what in ("--wheel", "--sdist"):
        cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
               "-q", "-w", str(dist), str(src)] if what == "--wheel" else [
            sys.executable, "-c", "import sys; from setuptools import build_meta as b; "
            "print(b.build_sdist(sys.argv[1]))", str(dist)]
        r = subprocess.run(cmd, cwd=src, capture_output=True, text=True, check=False)
        assert r.returncode == 0, r.stderr
    (wheel,) = dist.glob("boustro-*.whl")
    (sdist,) = dist.glob("boustro-*.tar.gz")
    return wheel, sdist


def test_wheel_and_sdist_carry_leaflet_geoman_and_their_licences(built):
    wheel, sdist = built
    names = set(zipfile.ZipFile(wheel).namelist())
    assert set(ASSETS) <= names, set(ASSETS) - names
    with tarfile.open(sdist) as t:
        members = {m.split("/", 1)[1] for m in t.getnames() if "/" in m}
    assert {f"src/{a}" for a in ASSETS} <= members
    with zipfile.ZipFile(wheel) as z:
        assert "BSD 2-Clause" in z.read("boustro/data/leaflet/LICENSE").decode() or \
            "Redistribution and use" in z.read("boustro/data/leaflet/LICENSE").decode()
        assert "MIT" in z.read("boustro/data/geoman/LICENSE").decode() or \
            "Permission is hereby granted" in z.read("boustro/data/geoman/LICENSE").decode()


@pytest.fixture(scope="module")
def wheel_server(built, tmp_path_factory):
    """``boustro serve`` from the wheel's files alone: ``python -S`` with the wheel first and
    the environment's site-packages (for its dependencies) after it, so the checkout's
    editable install (a .pth file, which -S skips) is not seen."""
    root = tmp_path_factory.mktemp("wheel")
    zipfile.ZipFile(built[0]).extractall(root)
    site = sysconfig.get_paths()["purelib"]
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    env = {"PYTHONPATH": f"{root}:{site}", "PATH": "/usr/bin:/bin", "HOME": str(root)}
    proc = subprocess.Popen([sys.executable, "-S", "-c", "import boustro, sys; "
                             "assert boustro.__file__.startswith(sys.argv[1]), boustro.__file__;"
                             " from boustro.main import main; "
                             "sys.exit(main(['serve', '--port', sys.argv[2]]))",
                             str(root), str(port)], env=env, cwd=root,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}/"
    deadline = time.monotonic() + 30
    while True:
        try:
            urllib.request.urlopen(url, timeout=1).read()
            break
        except OSError:
            if proc.poll() is not None or time.monotonic() > deadline:
                proc.kill()
                pytest.fail(f"the wheel's server did not start: {proc.stderr.read().decode()}")
            time.sleep(0.1)
    yield url
    proc.terminate()
    proc.wait(10)


def test_the_wheels_page_holds_leaflet_and_geoman(wheel_server):
    page = urllib.request.urlopen(wheel_server, timeout=10).read().decode()
    assert "Leaflet 1.9.4" in page  # leaflet.js's banner
    assert "leaflet-geoman" in page.lower() and "pm" in page
    assert "<script src=" not in page  # nothing loaded from the network


@pytest.mark.skipif(chromium() is None, reason="no Chromium installed")
def test_the_wheels_planner_draws_plans_and_downloads_in_chromium(wheel_server, tmp_path):
    # A boundary, a zone and a home point drawn with the mouse; the plan, and its .plan.
    sync_api = pytest.importorskip("playwright.sync_api")
    errors: list[str] = []
    with sync_api.sync_playwright() as pw:
        browser, page = open_page(pw, wheel_server, errors)
        draw_l_with_zone(page, home=True)
        plan = page.evaluate("window.boustro.plan")
        assert plan["properties"]["self_check"] == "passed"
        assert plan["properties"]["launch_point"] == "given"
        assert plan["properties"]["min_zone_clearance_m"] >= 5 - 1e-3
        assert page.locator("path.boustro-leg").count() == plan["properties"]["legs"] > 0
        with page.expect_download() as dl:
            page.click("button[data-format=plan]")
        got = tmp_path / "page.plan"
        dl.value.save_as(got)
        browser.close()
    doc = json.loads(got.read_text())
    cmds = [it["command"] for it in doc["mission"]["items"]]
    assert doc["fileType"] == "Plan" and cmds[0] == 22 and cmds[-1] == 21
    assert errors == []

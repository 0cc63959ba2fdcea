"""The interactive planner's page (``data/planner.html``): one HTML document with Leaflet and
Leaflet-Geoman inlined (shipped in the package under ``data/``, with their licences), so that
it loads nothing from the network but the satellite tiles (and a plain background offline).

The page keeps the drawing (boundaries, zones each with its own margin, the home point) as
Leaflet layers, sends it with the settings to ``POST /api/plan`` after every edit (debounced),
and draws the plan the API returns; downloads go through ``POST /api/export`` with the same
body, so they are the command's files. ``window.boustro`` exposes the current request body,
the last plan and the latency from the last edit to the plan on screen (for the browser
test and for scripts).
"""

from __future__ import annotations

import json
from importlib import resources

from .camera import presets


def _asset(folder: str, name: str) -> str:
    path = resources.files("boustro").joinpath(f"data/{folder}/{name}")
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return ""


def page_html() -> str:
    """The whole page (``data/planner.html``), its scripts and styles inlined."""
    page = resources.files("boustro").joinpath("data/planner.html").read_text(encoding="utf-8")

    def script(folder: str, name: str) -> str:
        return _asset(folder, name).replace("</script", "<\\/script")

    return (page.replace("/*LEAFLET_CSS*/", _asset("leaflet", "leaflet.css"))
            .replace("/*GEOMAN_CSS*/", _asset("geoman", "leaflet-geoman.css"))
            .replace("/*LEAFLET_JS*/", script("leaflet", "leaflet.js"))
            .replace("/*GEOMAN_JS*/", script("geoman", "leaflet-geoman.js"))
            .replace("/*CAMERAS*/[]", json.dumps(sorted(presets()))))


__all__ = ["page_html"]

"""``boustro serve``: the interactive planner, a local web app (the ``web`` extra).

Starlette and uvicorn: an ASGI app of four routes is all it needs, with no model layer to
declare (FastAPI's pydantic would validate a second time what the command's own options
already validate), and Starlette's test client drives it in the tests. Planning is CPU work,
run in a worker thread so the server keeps answering while it plans.

API (JSON), the same options as ``boustro plan`` with underscores for dashes:

- ``POST /api/plan``: ``{"region": <GeoJSON>, "settings": {"spacing": 10, "margin": 5, ...}}``
  gives the plan as the command's GeoJSON (the summary under ``properties``).
- ``POST /api/export?format=plan`` (any ``--format`` name, or ``plan``/``dji``): the same body
  gives the file the command would write, made by the same writer; a survey in several
  flights (sorties) gives a zip of one file per flight.
- ``POST /api/read?name=FILE``: a region file's bytes (GeoJSON, KML/KMZ, WKT) as the page's
  drawing (lon/lat GeoJSON).
- Bad input: HTTP 400 and ``{"error": "<the command's message>"}``; a body over
  :data:`MAX_BODY` bytes: 413. Options that name files on the server (``background``,
  ``airspace``, ``report``, ``output``) are refused; nothing is read from or written to the
  server's disk but the temporary file an export is written to before it is sent.
"""

from __future__ import annotations

import argparse
import io
import json
import tempfile
import zipfile
from pathlib import Path

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Route

from . import cli
from .errors import BoustroError
from .formats import FORMATS, write_output
from .formats.geojson import parse_geojson, plan_to_geojson

#: Largest request body (bytes): a drawn field with a few thousand vertices is far below.
MAX_BODY = 2_000_000
#: Options that name a file on the server's disk: not available through the API.
FILE_OPTIONS = frozenset({"background", "airspace", "report", "output", "input", "layer",
                          "where", "dem", "terrain_profile", "zones", "debug", "quiet"})
#: Export formats by name, with the extension the command would give them.
EXTENSIONS = {"geojson": ".geojson", "qgc-plan": ".plan", "waypoints": ".waypoints",
              "kml": ".kml", "kmz": ".kmz", "csv": ".csv", "dji-wpml": ".dji.kmz",
              "png": ".png", "svg": ".svg", "html": ".html"}
ALIASES = {"plan": "qgc-plan", "dji": "dji-wpml", "wpml": "dji-wpml"}


class ApiError(Exception):
    """Bad input: the message the command would print, and the HTTP status."""

    def __init__(self, message: str, status: int = 400) -> None:
        super().__init__(message)
        self.message, self.status = message, status


class _RaisingParser(argparse.ArgumentParser):
    def error(self, message: str) -> None:
        raise ApiError(message)


def options(settings: object) -> list[str]:
    """``--flag=value`` arguments of ``boustro plan`` from a settings object."""
    if not isinstance(settings, dict):
        raise ApiError("\"settings\" must be an object of the command's options")
    argv: list[str] = []
    for key, value in settings.items():
        if not isinstance(key, str) or key in FILE_OPTIONS:
            raise ApiError(f"{key}: not available here (it names a file or is for the "
                           "command line)")
        flag = "--" + key.replace("_", "-")
        if value is None or value is False:
            continue
        if value is True:
            argv.append(flag)
        elif isinstance(value, list | tuple):
            if key == "home":
                argv.append(f"{flag}={','.join(str(v) for v in value)}")
            else:
                argv += [flag, *(str(v) for v in value)]
        elif isinstance(value, str | int | float):
            argv.append(f"{flag}={value}")
        else:
            raise ApiError(f"{flag}: must be a number, a string or a list")
    return argv


def plan_body(body: object, fmt: str = "geojson") -> cli.Planned:
    """Plan a request body as ``boustro plan`` would, for an output of format ``fmt``."""
    if not isinstance(body, dict) or not isinstance(body.get("region"), dict):
        raise ApiError("the body must be {\"region\": <GeoJSON>, \"settings\": {...}}")
    parser = cli._parser(_RaisingParser)
    ext = EXTENSIONS[fmt]
    args = parser.parse_args(["plan", "drawing.geojson", "-o", f"plan{ext}", "--format", fmt,
                              *options(body.get("settings", {}))])
    try:
        rings = parse_geojson(json.dumps(body["region"]), "drawing")
        _, mission, _ = cli.survey_settings(args)
        if fmt in ("qgc-plan", "waypoints", "csv", "dji-wpml") and mission is None:
            raise ApiError("--altitude: a mission file needs --altitude (or a camera with "
                           "--gsd)")
        return cli.plan_request(args, rings, [Path(f"plan{ext}")])
    except BoustroError as e:
        raise ApiError(cli.error_message(e, parser)) from None


def export(done: cli.Planned, fmt: str) -> tuple[bytes, str]:
    """The file of format ``fmt`` (bytes and name), written by the command's writer."""
    with tempfile.TemporaryDirectory(prefix="boustro-") as tmp:
        target = Path(tmp) / f"plan{EXTENSIONS[fmt]}"
        paths = write_output(target, done.result, done.frame, done.mission, fmt, done.north)
        if len(paths) == 1:
            return paths[0].read_bytes(), paths[0].name
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
            for p in paths:
                z.write(p, p.name)
        return buf.getvalue(), f"plan-{fmt}.zip"


async def _body(request: Request) -> object:
    size = request.headers.get("content-length")
    if size is not None and size.isdigit() and int(size) > MAX_BODY:
        raise ApiError(f"the request is over {MAX_BODY:,} bytes", 413)
    raw = b""
    async for chunk in request.stream():
        raw += chunk
        if len(raw) > MAX_BODY:
            raise ApiError(f"the request is over {MAX_BODY:,} bytes", 413)
    try:
        return json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ApiError(f"the body is not JSON ({e})") from None


def _format(request: Request) -> str:
    fmt = request.query_params.get("format", "geojson")
    fmt = ALIASES.get(fmt, fmt)
    if fmt not in FORMATS:
        raise ApiError(f"--format: must be one of {', '.join(FORMATS)} (or plan, dji), "
                       f"got {fmt!r}")
    return fmt


async def api_plan(request: Request) -> Response:
    try:
        body = await _body(request)
        done = await run_in_threadpool(plan_body, body)
    except ApiError as e:
        return JSONResponse({"error": e.message}, e.status)
    return JSONResponse(plan_to_geojson(done.result, done.frame))


async def api_export(request: Request) -> Response:
    try:
        fmt = _format(request)
        body = await _body(request)
        done = await run_in_threadpool(plan_body, body, fmt)
        data, name = await run_in_threadpool(export, done, fmt)
    except ApiError as e:
        return JSONResponse({"error": e.message}, e.status)
    except BoustroError as e:
        return JSONResponse({"error": str(e)}, 400)
    return Response(data, media_type="application/octet-stream",
                    headers={"Content-Disposition": f'attachment; filename="{name}"'})


def drawing_of(rings) -> dict:
    """Rings read from a file as the page's drawing: a GeoJSON FeatureCollection in lon/lat,
    a polygon per boundary with its holes, ``kind: exclusion`` for zones, the home point."""
    if rings.crs is not None:
        if rings.crs == "local":
            raise ApiError("the file is in local metres with no place on Earth: open a file "
                           "in lon/lat or a declared CRS")
        from .geo import LONLAT, transformer

        to_ll = transformer(rings.crs, LONLAT).transform
    else:
        def to_ll(x, y):
            return x, y

    def ring(r) -> list[list[float]]:
        c = r.coords[:, :2]
        x, y = to_ll(c[:, 0], c[:, 1])
        pts = [[float(a), float(b)] for a, b in zip(x, y, strict=True)]
        return pts + pts[:1] if pts and pts[0] != pts[-1] else pts

    groups: dict[object, list] = {}
    for k, r in enumerate(rings.rings):
        groups.setdefault(r.group if r.group is not None else f"ring {k}", []).append(r)
    features = []
    for members in groups.values():
        outer = [r for r in members if not r.hole]
        for o in outer:
            holes = [ring(r) for r in members if r.hole] if len(outer) == 1 else []
            props: dict = {}
            if o.kind == "exclusion":
                props["kind"] = "exclusion"
                if o.margin is not None:
                    props["margin"] = o.margin
            features.append({"type": "Feature", "properties": props,
                             "geometry": {"type": "Polygon", "coordinates": [ring(o), *holes]}})
    if rings.home is not None:
        x, y = to_ll(*rings.home)
        features.append({"type": "Feature", "properties": {"kind": "home"},
                         "geometry": {"type": "Point", "coordinates": [float(x), float(y)]}})
    return {"type": "FeatureCollection", "features": features}


async def api_read(request: Request) -> Response:
    """A region file (the body, its name in ``?name=``) as the page's drawing."""
    from .formats.kml import parse_kml, read_kmz
    from .formats.wkt import parse_wkt

    name = request.query_params.get("name", "drawing")
    try:
        size = int(request.headers.get("content-length") or 0)
        if size > MAX_BODY:
            raise ApiError(f"the file is over {MAX_BODY:,} bytes", 413)
        data = await request.body()
        if len(data) > MAX_BODY:
            raise ApiError(f"the file is over {MAX_BODY:,} bytes", 413)
        low = name.lower()
        try:
            if low.endswith(".kmz"):
                rings = read_kmz(data, name)
            elif low.endswith(".kml"):
                rings = parse_kml(data, name)
            elif low.endswith(".wkt"):
                rings = parse_wkt(data.decode("utf-8"), name)
            elif low.endswith((".geojson", ".json")):
                rings = parse_geojson(data.decode("utf-8"), name)
            else:
                raise ApiError(f"{name}: open a .geojson, .kml, .kmz or .wkt file")
        except UnicodeDecodeError:
            raise ApiError(f"{name}: not UTF-8 text") from None
        return JSONResponse(drawing_of(rings))
    except ApiError as e:
        return JSONResponse({"error": e.message}, e.status)
    except BoustroError as e:
        return JSONResponse({"error": str(e)}, 400)


async def page(request: Request) -> Response:
    from .web import page_html

    return HTMLResponse(page_html())


async def _fault(request: Request, exc: Exception) -> Response:
    """A fault of ours, as the page shows errors (the server still logs its traceback)."""
    return JSONResponse({"error": "internal error: " + cli.internal_message(
        exc, "the server's log shows where it happened")}, 500)


def create_app() -> Starlette:
    """The web app: the page at ``/``, the API under ``/api``."""
    return Starlette(routes=[Route("/", page), Route("/api/plan", api_plan, methods=["POST"]),
                             Route("/api/export", api_export, methods=["POST"]),
                             Route("/api/read", api_read, methods=["POST"]),
                             Route("/favicon.ico", lambda request: Response(status_code=204))],
                     exception_handlers={Exception: _fault})


def serve(host: str = "127.0.0.1", port: int = 8765, open_browser: bool = False) -> int:
    """Run the app with uvicorn until interrupted."""
    import uvicorn

    if open_browser:
        import threading
        import webbrowser

        threading.Timer(1.0, webbrowser.open, [f"http://{host}:{port}/"]).start()
    print(f"boustro: serving the planner at http://{host}:{port}/ (Ctrl-C to stop)")
    uvicorn.run(create_app(), host=host, port=port, log_level="warning")
    return 0

"""``boustro serve``: the interactive planner, a local web app (the ``web`` extra).

Starlette and uvicorn: an ASGI app of four routes is all it needs, with no model layer to
declare (FastAPI's pydantic would validate a second time what the command's own options
already validate), and Starlette's test client drives it in the tests. Planning is CPU work,
run in a worker thread so the server keeps answering while it plans.

API (JSON), the options of ``boustro plan`` that name no file, with underscores for dashes:

- ``POST /api/plan``: ``{"region": <GeoJSON>, "settings": {"spacing": 10, "margin": 5, ...}}``
  gives the plan as the command's GeoJSON (the summary under ``properties``).
- ``POST /api/export?format=plan`` (any ``--format`` name, or ``plan``/``dji``): the same body
  gives the file the command would write, made by the same writer; a survey in several
  flights (sorties) gives a zip of one file per flight.
- ``POST /api/read?name=FILE``: a region file's bytes (GeoJSON, KML/KMZ, WKT) as the page's
  drawing (lon/lat GeoJSON).
- Bad input: HTTP 400 and ``{"error": "<the command's message>"}``; a body over
  :data:`MAX_BODY` bytes: 413. The settings are an allow-list (:data:`SETTINGS`) of exact
  names, none naming a file: any other name is a 400 naming it. Nothing is read from or
  written to the server's disk but the temporary file an export is written to before it is
  sent.
"""

from __future__ import annotations

import asyncio
import contextlib
import io
import json
import os
import re
import tempfile
import zipfile
from collections import OrderedDict
from dataclasses import fields
from pathlib import Path

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Route

from .app import SurveyOptions, SurveyRequest, SurveyResult, plan_survey, survey_settings
from .errors import BoustroError, InvalidSettings, MissingExtra, internal_message, naming
from .formats import FORMATS, write_output
from .formats.geojson import parse_geojson, plan_to_geojson
from .region import EXCLUSION_KINDS

#: Largest request body (bytes): a drawn field with a few thousand vertices is far below.
MAX_BODY = 2_000_000
#: The settings the API takes: the survey options (:class:`boustro.app.SurveyOptions`) that
#: name no file on the server and print nothing. An allow-list, matched exactly: any other
#: name, an abbreviation or a ``key=value`` key included, is refused with a 400 naming it.
SETTINGS = frozenset({
    "spacing", "margin", "boundary_margin", "fence_margin", "tracking", "angle", "directions",
    "crs",
    "origin",
    "camera", "sensor", "focal", "image", "portrait", "altitude", "gsd", "side_overlap",
    "front_overlap", "speed",
    "wind_speed", "wind_from", "airspeed", "vehicle", "turn_radius", "approach",
    "approach_altitude",
    "home", "finish", "require_all", "pattern", "edge_photos", "min_overlap", "turnaround",
    "entry",
    "endurance", "reserve", "climb_rate", "descent_rate", "land_speed", "accel", "jerk",
    "wp_radius", "sortie_overlap", "autopilot",
    "max_items", "preview",
})
#: Answers the planner keeps for requests that repeat one (see :class:`Planner`).
KEPT = 32
#: PROJ and WKT parameters that name a file (init files, grids): a CRS that holds one could
#: make the server read from its disk, so the API refuses it.
_CRS_FILE = re.compile(r"init\s*=|grids?\s*=|PARAMETERFILE|[/\\]", re.IGNORECASE)
#: OGC's CRS addresses (resolved from PROJ's database, not fetched), left out of that search.
_OGC_URL = re.compile(r"https?://www\.opengis\.net/def/crs/[A-Za-z0-9./:_-]+")


def names_file(crs: object) -> bool:
    """Whether a CRS given to the API (a string, or a GeoJSON ``crs`` member) could name a
    file on the server."""
    return bool(_CRS_FILE.search(_OGC_URL.sub("", json.dumps(crs))))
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


def request_options(settings: object) -> SurveyOptions:
    """The survey options of the API's ``settings``: the defaults, with each allowed setting
    (:data:`SETTINGS`) checked against the option's type (a number, a whole number, true or
    false, a string, a pair). Never argv: nothing is parsed, so nothing is abbreviated."""
    if not isinstance(settings, dict):
        raise ApiError("\"settings\" must be an object of the survey options")
    types = {f.name: str(f.type) for f in fields(SurveyOptions)}
    given: dict[str, object] = {}
    for key, value in settings.items():
        if not isinstance(key, str) or key not in SETTINGS:
            raise ApiError(f"{key!r}: not a setting of the API (its settings are the "
                           "command's options with underscores, exactly, and none that "
                           "names a file)")
        if value is not None:
            given[key] = _setting(types[key], key, value)
    if names_file(given.get("crs", "")):
        raise ApiError("crs: a CRS that names a file (init=, grids) is not available here")
    try:
        return SurveyOptions(**given)
    except InvalidSettings as e:
        raise ApiError(api_message(e)) from None


def _setting(kind: str, key: str, value: object) -> object:
    """``value`` as the option of type ``kind`` (its annotation) holds it; a 400 naming
    ``key``."""
    if kind == "bool":
        if not isinstance(value, bool):
            raise ApiError(f"{key}: must be true or false, got {value!r}")
        return value
    if kind.startswith("tuple["):
        if key == "home" and isinstance(value, str):  # the command's X,Y text
            value = value.split(",")
        item = "int" if kind.startswith("tuple[int") else "float"
        if not isinstance(value, list | tuple) or len(value) != 2:
            raise ApiError(f"{key}: must be a list of 2 numbers, got {value!r}")
        return tuple(_scalar(item, key, v) for v in value)
    if kind == "str | float":  # the angle: degrees, or a mode's name
        return value if isinstance(value, str) else _scalar("float", key, value)
    return _scalar(kind.split(" | ")[0], key, value)


def _scalar(kind: str, key: str, value: object) -> object:
    if isinstance(value, bool) or not isinstance(value, str | int | float):
        raise ApiError(f"{key}: must be a number or a string, got {value!r}")
    convert = {"float": float, "int": int}.get(kind, str)
    try:
        return convert(value) if convert is not int or not isinstance(value, float) else \
            int(str(value))
    except ValueError:
        what = {"float": "a number", "int": "a whole number"}.get(kind, "valid")
        raise ApiError(f"{key}: must be {what}, got {value!r}") from None


def api_message(e: BoustroError) -> str:
    """An error's message as the API says it: options named by their keys."""
    if isinstance(e, InvalidSettings):
        return f"{e.option}: {naming(e.problem, str)}"
    return naming(str(e), str)


def plan_body(body: object, fmt: str = "geojson") -> SurveyResult:
    """Plan a request body as ``boustro plan`` would, for an output of format ``fmt``."""
    if not isinstance(body, dict) or not isinstance(body.get("region"), dict):
        raise ApiError("the body must be {\"region\": <GeoJSON>, \"settings\": {...}}")
    options = request_options(body.get("settings", {}))
    region = body["region"]
    for member in ("crs_proj4", "crs"):
        if names_file(region.get(member, "")):
            raise ApiError(f"region: a {member} that names a file (init=, grids) is not "
                           "available here")
    try:
        rings = parse_geojson(json.dumps(region), "drawing")
        request = SurveyRequest(rings, options, (Path(f"plan{EXTENSIONS[fmt]}"),), fmt)
        if fmt in ("qgc-plan", "waypoints", "csv", "dji-wpml") and survey_settings(
                options)[1] is None:
            raise ApiError("altitude: a mission file needs an altitude (or a camera with a "
                           "GSD)")
        return plan_survey(request)
    except BoustroError as e:
        raise ApiError(api_message(e)) from None


def export(done: SurveyResult, fmt: str) -> tuple[bytes, str]:
    """The file of format ``fmt`` (bytes and name), written by the command's writer."""
    with tempfile.TemporaryDirectory(prefix="boustro-") as tmp:
        target = Path(tmp) / f"plan{EXTENSIONS[fmt]}"
        paths = write_output(target, done.plan, done.frame, done.mission, fmt, done.north)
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


def plan_json(body: object) -> dict:
    """The plan of a request body as the command's GeoJSON (what a worker returns)."""
    done = plan_body(body)
    return plan_to_geojson(done.plan, done.frame)


def export_file(body: object, fmt: str) -> tuple[bytes, str]:
    """The file of a request body in format ``fmt`` (what a worker returns)."""
    try:
        return export(plan_body(body, fmt), fmt)
    except BoustroError as e:
        raise ApiError(api_message(e)) from None


def _ready() -> bool:
    """A worker's first task: load what planning needs."""
    import boustro.app  # noqa: F401

    return True


class Planner:
    """Where the plans are made: ``workers`` processes (default one per core; spawned, not
    forked: a server runs threads, and a forked child can inherit a lock one of them held;
    started when the app starts, so the first edit waits for no import), or with
    ``workers=0`` this process's thread pool. A request whose client goes away before its
    plan starts (the page cancels a stale edit's request) is dropped from the queue.

    With worker processes, requests for the same work (the same body, and format for an
    export) share one plan: a second one while the first is planned waits for its answer,
    and the last :data:`KEPT` answers are kept for a request that repeats one (the planner
    is deterministic: an undo, a download of the plan on screen, a second pilot on the same
    field)."""

    def __init__(self, workers: int | None = None) -> None:
        self.workers = (os.cpu_count() or 1) if workers is None else workers
        self._pool = None
        self._running: dict[str, list] = {}  # key -> [future, clients waiting]
        self._kept: OrderedDict[str, object] = OrderedDict()

    def pool(self):
        if self._pool is None and self.workers > 0:
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            self._pool = ProcessPoolExecutor(self.workers, multiprocessing.get_context("spawn"))
        return self._pool

    def start(self) -> None:
        """Start the workers and have each import the planner."""
        pool = self.pool()
        if pool is not None:
            for f in [pool.submit(_ready) for _ in range(self.workers)]:
                f.result()

    async def run(self, request: Request, fn, *args):
        pool = self.pool()
        if pool is None:
            return await run_in_threadpool(fn, *args)
        key = json.dumps([fn.__name__, *args], sort_keys=True)
        if key in self._kept:
            self._kept.move_to_end(key)
            return self._kept[key]
        shared = self._running.get(key)
        if shared is None:
            shared = self._running[key] = [pool.submit(fn, *args), 0]
            # (dropped when done, even if every client waiting for it went away)
            shared[0].add_done_callback(lambda _, key=key: self._running.pop(key, None))
        shared[1] += 1
        future = shared[0]
        while not future.done():
            if await request.is_disconnected():
                shared[1] -= 1
                if shared[1] == 0:
                    future.cancel()  # nobody else waits for it (a no-op once it runs)
                raise ApiError("the request was cancelled", 499)
            await asyncio.sleep(0.02)
        result = future.result()
        self._kept[key] = result
        while len(self._kept) > KEPT:
            self._kept.popitem(last=False)
        return result

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None


async def api_plan(request: Request) -> Response:
    try:
        body = await _body(request)
        plan = await request.app.state.planner.run(request, plan_json, body)
    except ApiError as e:
        return JSONResponse({"error": e.message}, e.status)
    return JSONResponse(plan)


async def api_export(request: Request) -> Response:
    try:
        fmt = _format(request)
        body = await _body(request)
        data, name = await request.app.state.planner.run(request, export_file, body, fmt)
    except ApiError as e:
        return JSONResponse({"error": e.message}, e.status)
    return Response(data, media_type="application/octet-stream",
                    headers={"Content-Disposition": f'attachment; filename="{name}"'})


def drawing_of(rings) -> dict:
    """Rings read from a file as the page's drawing: a GeoJSON FeatureCollection in lon/lat,
    a polygon per ring, ``kind: exclusion`` for zones (holes included), the home point and
    the airspace the file draws."""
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

    # Zones as features of their own (``kind: exclusion``, with their margin), not as holes
    # of a boundary: the page draws, edits and moves them as zones.
    # A hole is a zone of a boundary, and an island (surveyed again) of a zone.
    def zone(r) -> bool:
        return (r.kind or "").strip().lower() in EXCLUSION_KINDS

    outer_is_zone = {r.group: zone(r) for r in rings.rings if not r.hole and r.group is not None}
    features = []
    for r in rings.rings:
        is_zone = not outer_is_zone.get(r.group, False) if r.hole else zone(r)
        props: dict = {}
        if is_zone:
            props["kind"] = "exclusion"
            if r.margin is not None:
                props["margin"] = r.margin
        elif r.hole or r.kind is not None:
            props["kind"] = "boundary"
        features.append({"type": "Feature", "properties": props,
                         "geometry": {"type": "Polygon", "coordinates": [ring(r)]}})
    if rings.home is not None:
        x, y = to_ll(*rings.home)
        features.append({"type": "Feature", "properties": {"kind": "home"},
                         "geometry": {"type": "Point", "coordinates": [float(x), float(y)]}})
    for c in rings.airspace:
        x, y = to_ll(c[:, 0], c[:, 1])
        pts = [[float(a), float(b)] for a, b in zip(x, y, strict=True)]
        features.append({"type": "Feature", "properties": {"kind": "airspace"},
                         "geometry": {"type": "Polygon", "coordinates": [pts]}})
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
        return JSONResponse({"error": api_message(e)}, 400)


async def page(request: Request) -> Response:
    from .web import page_html

    return HTMLResponse(page_html())


async def _fault(request: Request, exc: Exception) -> Response:
    """A fault of ours, as the page shows errors (the server still logs its traceback)."""
    return JSONResponse({"error": "internal error: " + internal_message(
        exc, "the server's log shows where it happened")}, 500)


def create_app(workers: int | None = None) -> Starlette:
    """The web app: the page at ``/``, the API under ``/api``; plans made by ``workers``
    processes (:class:`Planner`; default one per core, 0: this process's threads)."""
    planner = Planner(workers)
    @contextlib.asynccontextmanager
    async def lifespan(app):
        await run_in_threadpool(planner.start)
        yield
        planner.close()

    routes = [Route("/", page), Route("/api/plan", api_plan, methods=["POST"]),
              Route("/api/export", api_export, methods=["POST"]),
              Route("/api/read", api_read, methods=["POST"]),
              Route("/favicon.ico", lambda request: Response(status_code=204))]
    app = Starlette(routes=routes, lifespan=lifespan, exception_handlers={Exception: _fault})
    app.state.planner = planner
    return app


def serve(host: str = "127.0.0.1", port: int = 8765, open_browser: bool = False) -> int:
    """Run the app with uvicorn until interrupted."""
    try:
        import uvicorn
    except ImportError:
        raise MissingExtra("boustro serve", "web") from None

    if open_browser:
        import threading
        import webbrowser

        threading.Timer(1.0, webbrowser.open, [f"http://{host}:{port}/"]).start()
    print(f"boustro: serving the planner at http://{host}:{port}/ (Ctrl-C to stop)")
    uvicorn.run(create_app(), host=host, port=port, log_level="warning")
    return 0


__all__ = [
    "ALIASES",
    "EXTENSIONS",
    "KEPT",
    "MAX_BODY",
    "SETTINGS",
    "ApiError",
    "Planner",
    "api_export",
    "api_message",
    "api_plan",
    "api_read",
    "create_app",
    "drawing_of",
    "export",
    "export_file",
    "names_file",
    "page",
    "plan_body",
    "plan_json",
    "request_options",
    "serve",
]

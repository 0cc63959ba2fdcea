"""The application layer: one survey request in, one checked survey out, for every front end.

A :class:`SurveyRequest` holds the rings read from the input, the typed
:class:`SurveyOptions` (every option of ``boustro plan`` by its Python name) and the files to
write. :func:`check_request` validates it before anything is read or planned,
:func:`plan_survey` plans it (angle, crosshatch, sorties, terrain, photos, the whole flight,
the missions checked item by item) and :func:`write_survey` writes its files. The command,
the batch and the web API each build a request from their own input (argv, a feature, JSON)
and say its errors in their own terms: an :class:`~boustro.errors.InvalidSettings` names the
option by its Python name, and a message names options as `` `name` `` (see
:func:`boustro.errors.naming`) for the front end to spell as its flag or key.

Local metres inside (the planning frame of :func:`boustro.region.prepare_region`); the
input's CRS at the edges.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np
import shapely

from .angle import MODES as ANGLE_MODES
from .angle import choose_angle, explain
from .camera import DEFAULT_FRONT_OVERLAP, DEFAULT_SIDE_OVERLAP, Camera, preset
from .errors import InfeasiblePlan, InputError, InvalidSettings, SafetyCheckFailed
from .flight import ENTRIES, Launch, launch_for
from .formats import (
    MISSION_FORMATS,
    atomic_write,
    format_of,
    read_rings,
    stale_parts,
    write_output,
)
from .geo import LONLAT, GeoFrame, transformer
from .mission import MissionSettings, checked_items, mission_items
from .model import Plan, Settings
from .photos import camera_runs, overlap, photo_summary, photos_of
from .planner import (
    Spaces,
    check_turnaround,
    crosshatched,
    north_of,
    plan,
    pocket_list,
    spaces_for,
)
from .region import prepare_region
from .report import survey_report
from .sorties import (
    AUTOPILOT_ITEMS,
    NAVIGATION,
    TERRAIN_MODEL_ERROR,
    VERTICAL,
    Battery,
    Budget,
    split_sorties,
)
from .terrain import Following, check_profile, follow, height_above
from .wind import Vehicle, Wind, flight_time, pace, path_time, pieces_time, profile_time

#: The autopilot's navigation parameters an option may override (:data:`boustro.sorties.
#: NAVIGATION`), by their option names.
NAVIGATION_KEYS = ("climb_rate", "descent_rate", "land_speed", "accel", "jerk", "wp_radius")
#: Each option with a fixed set of values, and the values.
CHOICES = {"vehicle": ("multirotor", "fixed-wing", "vtol"), "finish": ("land", "rtl"),
           "pattern": ("single", "crosshatch"), "autopilot": tuple(AUTOPILOT_ITEMS),
           "directions": ("each-cell", "one")}
#: How much less of the free space (a share) a plan with cells in directions of their own may
#: cover than the plan in one direction and still be kept (the self-check asks for 99 %).
COVERAGE_SLACK = 0.005
#: Options that name a file to read (the web API takes none of them).
FILE_OPTIONS = frozenset({"zones", "airspace", "dem"})


@dataclass(frozen=True)
class SurveyOptions:
    """Every option of a survey by its Python name, with ``boustro plan``'s defaults
    (metres, m/s, degrees clockwise from north, minutes for ``endurance``). Coordinates
    (``home``) are in the input's CRS; ``origin`` is lon/lat. ``zones``, ``airspace`` and
    ``dem`` name files (``zones`` as ``FILE`` or ``FILE:LAYER``)."""

    spacing: float | None = None
    margin: float = 5.0
    boundary_margin: float | None = None
    fence_margin: float = 3.0
    tracking: float = 0.5
    angle: str | float = "auto"
    directions: str = "each-cell"
    crs: str = "auto"
    origin: tuple[float, float] | None = None
    # camera and altitude
    camera: str | None = None
    sensor: tuple[float, float] | None = None
    focal: float | None = None
    image: tuple[int, int] | None = None
    portrait: bool = False
    altitude: float | None = None
    gsd: float | None = None
    side_overlap: float = DEFAULT_SIDE_OVERLAP
    front_overlap: float = DEFAULT_FRONT_OVERLAP
    speed: float = 5.0
    # wind and vehicle
    wind_speed: float = 0.0
    wind_from: float = 0.0
    airspeed: float | None = None
    vehicle: str = "multirotor"
    turn_radius: float | None = None
    approach: float = 200.0
    approach_altitude: float = 20.0
    explain: bool = False
    # the whole flight
    home: tuple[float, float] | None = None
    airspace: str | None = None
    finish: str = "land"
    pattern: str = "single"
    require_all: bool = False
    turnaround: float | None = None
    entry: str = "auto"
    zones: str | None = None
    # sorties and mission size
    endurance: float | None = None
    reserve: float = 0.2
    climb_rate: float | None = None
    descent_rate: float | None = None
    land_speed: float | None = None
    accel: float | None = None
    jerk: float | None = None
    wp_radius: float | None = None
    sortie_overlap: int = 0
    autopilot: str = "generic"
    max_items: int | None = None
    # terrain and photos
    dem: str | None = None
    terrain_tolerance: float | None = None
    min_clearance: float | None = None
    max_climb_rate: float = 3.0
    edge_photos: bool = False
    min_overlap: int = 5
    #: A preview (the web planner's quick first plan): the legs and the route, checked, but
    #: no mission items, sorties, terrain or photos; never written as a mission.
    preview: bool = False

    def __post_init__(self) -> None:
        for name, allowed in CHOICES.items():
            if getattr(self, name) not in allowed:
                raise InvalidSettings(name, f"must be one of {', '.join(allowed)}, got "
                                      f"{getattr(self, name)!r}")
        if self.entry != "auto" and self.entry not in ENTRIES:
            raise InvalidSettings("entry", f"must be auto or one of {', '.join(ENTRIES)}, got "
                                  f"{self.entry!r}")


def option_names() -> tuple[str, ...]:
    """The names of :class:`SurveyOptions`' fields, in order."""
    return tuple(f.name for f in fields(SurveyOptions))


@dataclass(frozen=True)
class SurveyRequest:
    """A survey to plan: the ``rings`` read from the input (:func:`boustro.formats.
    read_rings`), its ``options``, and the files to write: ``outputs`` (format by extension,
    or ``fmt``), the JSON ``report``, the ``terrain_profile`` and ``overlap_map`` pictures,
    and a ``background`` GeoTIFF under the pictures."""

    rings: object
    options: SurveyOptions = field(default_factory=SurveyOptions)
    outputs: tuple[Path, ...] = ()
    fmt: str | None = None
    report: Path | None = None
    terrain_profile: Path | None = None
    overlap_map: Path | None = None
    background: Path | None = None


@dataclass(frozen=True, eq=False)
class SurveyResult:
    """A planned survey: the checked ``plan`` (local metres), the ``frame`` back to the input's
    CRS, the ``mission`` settings (``None`` without an altitude), grid ``north``, the
    survey ``report`` (JSON-ready) and, with ``explain``, how the angle compares."""

    plan: Plan
    frame: GeoFrame
    mission: MissionSettings | None
    north: float
    report: dict
    explanation: str | None = None

    @property
    def result(self) -> Plan:  # the name the front ends used before
        return self.plan

    @property
    def warnings(self) -> tuple[str, ...]:
        return self.plan.warnings


Progress = Callable[[int, int], None]


def check_request(request: SurveyRequest) -> MissionSettings | None:
    """Every option and output of ``request`` checked before anything is read, planned or
    written; the mission settings. Raises :class:`~boustro.errors.InvalidSettings` (naming
    the option) or :class:`~boustro.errors.InputError` (naming the file)."""
    o = request.options
    _, mission, _ = survey_settings(o)
    _check_outputs(request, mission)
    sortie_settings(o)
    profile = request.terrain_profile
    if (_following(o, mission) is not None and profile is not None
            and Path(profile).suffix.lower() not in (".png", ".svg")):
        raise InputError(f"{profile}: a terrain profile is .png or .svg")
    if profile is not None and o.dem is None:
        raise InvalidSettings("terrain_profile", "needs `dem`")
    _photo_options_ok(o, mission, request.overlap_map)
    return mission


def plan_survey(request: SurveyRequest, progress: Progress | None = None) -> SurveyResult:
    """Plan ``request`` (checked first, :func:`check_request`): the region from its rings,
    the launch point, the sweep angle, a crosshatch's second grid, sorties, terrain, the
    missions as flown checked before any file is written, the photos and the report.

    Parameters
    ----------
    request : SurveyRequest
        The rings read from the input, the options and the files to write.
    progress : callable, optional
        ``progress(done, total)`` after each candidate angle planned.

    Returns
    -------
    SurveyResult
        The checked plan, the frame back to the input's CRS and the report.

    Raises
    ------
    InvalidSettings
        An option out of range (naming it by its Python name).
    InputError
        A file that cannot be read.
    InfeasiblePlan
        No safe survey exists under these margins.
    SafetyCheckFailed
        A mission as flown would break a margin (nothing is written).

    Examples
    --------
    A 200 x 120 m field in local metres, legs east-west 20 m apart:

    >>> import numpy as np
    >>> from boustro.region import RawRing, Rings
    >>> field = Rings((RawRing(np.array([(0, 0), (200, 0), (200, 120), (0, 120.0)]),
    ...                        "field"),), crs="local")
    >>> done = plan_survey(SurveyRequest(field, SurveyOptions(spacing=20, angle=90,
    ...                                                       crs="local")))
    >>> len(done.plan.legs), done.report["coverage_of_free_space"] > 0.99
    (6, True)
    """
    check_request(request)
    o, rings = request.options, request.rings
    settings, mission, info = survey_settings(o)
    battery, budget = sortie_settings(o)
    if o.preview:
        if request.outputs and any(format_of(p, request.fmt) in MISSION_FORMATS
                                   for p in request.outputs):
            raise InvalidSettings("preview", "a preview writes no mission file")
        mission, battery, budget, o = None, None, None, replace(o, directions="one", dem=None)
    turnaround = _turnaround(o)
    if o.zones:
        rings = with_zones(rings, o.zones)
    region, frame = prepare_region(rings, o.crs, o.origin)
    launch = _launch(o, rings, region, frame, settings)
    if _needs_place(request.outputs, request.fmt) and not frame.placed:
        raise InvalidSettings("crs", "the input is in local metres with no place on Earth, so "
                              "a mission or KML file cannot say where to fly: give its CRS "
                              "(`crs` EPSG:...) or place its (0, 0) with `origin`")
    north = north_of(region, frame)
    wind = Wind(o.wind_speed, o.wind_from)
    vehicle = vehicle_of(o)
    mode = o.angle if o.angle in ANGLE_MODES else str(settings.angle)
    spaces = spaces_for(region, settings)  # (the margins' spaces, for every plan below)
    choice = choose_angle(region, settings, wind, vehicle, north=north, mode=mode,
                          progress=progress, launch=launch, entry=o.entry,
                          turnaround=turnaround,
                          turn_radius=vehicle.radius if winged(o) else None,
                          table=o.explain, rounded=not o.preview, spaces=spaces)
    chosen, ft = each_cell(o, choice.plan, choice.time, settings, north, launch, turnaround,
                            (wind, vehicle), mission, spaces)
    grids = _crosshatch(o, chosen, settings, north, launch, turnaround, vehicle, spaces)
    ft = ft if grids is chosen else flight_time(grids, wind, vehicle, north)
    result = replace(grids, info=(
        *grids.info, ("estimated_time_s", round(ft.total, 1)),
        ("camera_off_s", round(ft.total - ft.legs, 1)),
        ("flight_time", ft.as_dict()),
        ("wind", {"speed_m_s": wind.speed, "from_deg": wind.from_deg}),
        ("vehicle", {"kind": vehicle.kind, "airspeed_m_s": vehicle.airspeed}),
        ("angle_mode", o.angle if o.angle in ANGLE_MODES else f"{settings.angle:g}"),
        *info.items(), *((("preview", True),) if o.preview else ())))
    _require_all(o, result)
    result = _flown(o, result, frame, mission, (battery, budget), wind, vehicle, north)
    if mission is not None:  # the missions as flown, checked before any file is written
        items = checked_items(result, mission)
        result = replace(result, info=(*result.info, ("mission_items", [len(i) for i in items]),
                                       ("item_limit", budget)))
        result = _photos(o, result, mission, frame)
    total = float(dict(result.info)["estimated_time_s"])
    result = _whole_flight(o, result, mission, battery)
    report = survey_report(result, total, mission.trigger_distance if mission else None,
                           o.endurance)
    return SurveyResult(result, frame, mission, north, report,
                        explain(choice, wind, vehicle) if o.explain else None)


def write_survey(done: SurveyResult, request: SurveyRequest) -> tuple[list[Path], list[Path]]:
    """Write every file ``request`` names from ``done`` (each atomically): the paths written,
    and the older mission files of the same name that this plan did not write (``NAME-3.plan``
    from an earlier plan of more sorties), which a pilot must not load."""
    written: list[Path] = []
    stale: list[Path] = []
    for out in request.outputs:
        files = write_output(out, done.plan, done.frame, done.mission, request.fmt,
                             done.north, request.background)
        written += files
        if format_of(out, request.fmt) in MISSION_FORMATS:
            stale += stale_parts(out, files)
    if request.terrain_profile is not None:
        from .render import write_profile

        write_profile(done.plan.terrain, request.terrain_profile)
        written.append(Path(request.terrain_profile))
    if request.overlap_map is not None:
        from .render import write_overlap

        fmt = Path(request.overlap_map).suffix.lower().lstrip(".")
        atomic_write(request.overlap_map, lambda tmp: write_overlap(done.plan, tmp, fmt))
        written.append(Path(request.overlap_map))
    if request.report is not None:
        atomic_write(request.report, lambda tmp: tmp.write_text(
            json.dumps(done.report, indent=1), encoding="utf-8"))
        written.append(Path(request.report))
    return written, stale


def navigation(o: SurveyOptions) -> dict[str, float]:
    """The autopilot's mission navigation: ``autopilot``'s defaults, each overridden by its
    option where given (:data:`boustro.sorties.NAVIGATION`)."""
    nav = dict(NAVIGATION[o.autopilot])
    for key in NAVIGATION_KEYS:
        if getattr(o, key) is not None:
            nav[key] = float(getattr(o, key))
    return nav


def winged(o: SurveyOptions) -> bool:
    """Whether the survey is flown on wings (a fixed-wing, or a VTOL between its vertical
    take-off and landing): straight lines and turns of a radius."""
    return o.vehicle in ("fixed-wing", "vtol")


def vehicle_of(o: SurveyOptions) -> Vehicle:
    """The vehicle the options describe, with the autopilot's navigation limits (a VTOL
    surveys as a fixed-wing)."""
    nav = navigation(o)
    if not (math.isfinite(o.approach) and o.approach >= 0):
        raise InvalidSettings("approach", f"must be a number of metres >= 0, got "
                              f"{o.approach!r}")
    return Vehicle(o.airspeed if o.airspeed is not None else o.speed,
                   "fixed-wing" if winged(o) else "multirotor",
                   turn_radius=o.turn_radius, acceleration=nav["accel"], jerk=nav["jerk"],
                   wp_radius=nav["wp_radius"], jerk_time=nav["jerk_time"],
                   approach=o.approach if winged(o) else 0.0)


def sortie_settings(o: SurveyOptions) -> tuple[Battery | None, int | None]:
    """The battery (with ``endurance``) and the item budget, validated before planning."""
    nav = navigation(o)
    vertical = {k: nav[k] for k in VERTICAL}
    if o.endurance is not None and not (math.isfinite(o.endurance) and o.endurance > 0):
        raise InvalidSettings("endurance", f"must be a positive number of minutes, got "
                              f"{o.endurance!r}")
    battery = None
    if o.endurance is not None:
        battery = Battery(o.endurance, o.reserve, **vertical)
    else:
        Battery(1.0, o.reserve, **vertical)  # validate them all
    if o.sortie_overlap < 0:
        raise InvalidSettings("sortie_overlap", f"must be a whole number of legs >= 0, got "
                              f"{o.sortie_overlap}")
    budget = o.max_items if o.max_items is not None else AUTOPILOT_ITEMS[o.autopilot]
    Budget(budget)
    return battery, budget


def _sorties(o: SurveyOptions, result: Plan, mission: MissionSettings | None,
             battery: Battery | None, budget: int | None, wind: Wind, vehicle: Vehicle,
             north: float) -> Plan:
    """The plan cut into sorties when a battery or an item budget asks for it."""
    def count(p: Plan) -> list[int]:
        return [len(items) for items in mission_items(p, mission)] if mission else []

    over = budget is not None and mission is not None and max(count(result)) > budget
    if battery is None and not over:
        return result
    if vehicle.kind == "fixed-wing" and battery is not None:
        raise InvalidSettings("endurance", "sorties are planned for multirotors only; a "
                              "fixed-wing's sorties would need their turns onto the transits "
                              "planned too")
    if vehicle.kind == "fixed-wing":  # (over the item budget: it would need sorties)
        option = "max_items" if o.max_items is not None else "autopilot"
        raise InvalidSettings(option, f"the fixed-wing mission needs {max(count(result))} "
                              f"items, over the {budget} allowed, and a fixed-wing's mission "
                              "is not cut into sorties: choose an autopilot that holds more "
                              "(ardupilot-sd holds 4000), or a larger `spacing` or "
                              "`turn_radius` (each turn's arc is its waypoints)")
    per_leg = 4 if mission is not None and mission.trigger_distance else 2
    return split_sorties(result, wind, vehicle, battery=battery,
                         budget=Budget(budget if mission else None, per_leg,
                                       count if mission else None),
                         altitude=mission.altitude if mission else 50.0,
                         overlap=o.sortie_overlap, north=north)


def camera_of(o: SurveyOptions) -> Camera | None:
    """The camera: a preset, or one given by sensor, focal length and image; ``None``."""
    if o.camera:
        if o.sensor or o.focal or o.image:
            raise InvalidSettings("camera", "give a preset or `sensor`/`focal`/`image`, not "
                                  "both")
        return preset(o.camera, o.portrait)
    given = [o.sensor is not None, o.focal is not None, o.image is not None]
    if any(given) and not all(given):
        raise InvalidSettings("sensor", "a custom camera needs all of `sensor` (width, "
                              "height), `focal` and `image` (width, height)")
    if all(given):
        return Camera(o.sensor[0], o.sensor[1], o.focal, o.image[0], o.image[1], o.portrait)
    return None


def survey_settings(o: SurveyOptions) -> tuple[Settings, MissionSettings | None, dict]:
    """Settings from the options: the spacing given, or from the camera and the altitude or
    GSD; the mission settings (with an altitude) and the camera's summary entries."""
    cam = camera_of(o)
    altitude = o.altitude
    info: dict[str, object] = {}
    if o.gsd is not None:
        if cam is None:
            raise InvalidSettings("gsd", "needs a camera (`camera`, or `sensor`/`focal`/"
                                  "`image`)")
        if altitude is not None:
            raise InvalidSettings("gsd", "give `altitude` or `gsd`, not both")
        altitude = cam.altitude_for_gsd(o.gsd)
    spacing = o.spacing
    trigger = None
    if cam is not None:
        if altitude is None:
            raise InvalidSettings("altitude", "a camera needs `altitude` or `gsd`")
        trigger = cam.trigger_distance(altitude, o.front_overlap)
        info = {"camera": cam.name, "altitude_m": round(altitude, 3),
                "gsd_cm_px": round(cam.gsd(altitude), 4),
                "footprint_m": [round(v, 3) for v in cam.footprint(altitude)],
                "trigger_distance_m": round(trigger, 3)}
        if spacing is None:
            spacing = cam.spacing(altitude, o.side_overlap)
    if spacing is None:
        raise InvalidSettings("spacing", "give `spacing`, or a camera with `altitude` or `gsd`")
    settings = Settings(spacing=spacing, margin=o.margin, boundary_margin=o.boundary_margin,
                        angle=_angle(o.angle), fence_margin=o.fence_margin,
                        tracking=o.tracking)
    mission = None
    if altitude is not None:
        nav = navigation(o)
        mission = MissionSettings(altitude=altitude, speed=o.speed, trigger_distance=trigger,
                                  vehicle=o.vehicle, accel=nav["accel"], jerk=nav["jerk"],
                                  wp_radius=nav["wp_radius"], edge_photos=o.edge_photos,
                                  approach_altitude=o.approach_altitude)
    return settings, mission, info


def _angle(angle: str | float) -> float | None:
    """A fixed sweep angle in degrees, or ``None`` for a searching mode."""
    if angle in ANGLE_MODES:
        return None
    try:
        return float(angle)
    except (TypeError, ValueError):
        raise InvalidSettings("angle", f"must be degrees, auto, thorough, wind or fewest, got "
                              f"{angle!r}") from None


def _check_outputs(request: SurveyRequest, mission: MissionSettings | None) -> None:
    """Every output's format and folder, before any planning or writing."""
    for out in request.outputs:
        kind = format_of(out, request.fmt)
        if kind in MISSION_FORMATS and mission is None:
            raise InvalidSettings("altitude", f"{out}: a mission file needs `altitude` (or a "
                                  "camera with `gsd`)")
    extra = [p for p in (request.report, request.terrain_profile, request.overlap_map)
             if p is not None]
    for out in [*request.outputs, *map(Path, extra)]:
        if str(out.parent) and not out.parent.is_dir():
            raise InputError(f"{out}: the folder {out.parent} does not exist")
    if request.background is not None and not Path(request.background).is_file():
        raise InputError(f"{request.background}: no such file (`background`)")


def _launch(o: SurveyOptions, rings, region, frame, settings) -> Launch | None:
    """The launch point from ``home`` or the input's home Point, with the airspace."""
    home = o.home if o.home is not None else rings.home
    drawn = rings.airspace
    if o.airspace is not None and drawn:
        raise InvalidSettings("airspace", "the input draws an airspace (a \"kind\": "
                              "\"airspace\" polygon) and `airspace` gives one: give one of them")
    if home is None:
        if o.airspace is not None or drawn:
            raise InvalidSettings("airspace", "needs a launch point (`home`)")
        return None
    local = frame.to_local(np.array([home], float))[0]
    airspace = None
    if o.airspace is not None:
        ar = read_rings(o.airspace)
        if ar.crs != rings.crs:
            raise InputError(f"{o.airspace}: the airspace must be in the input's CRS")
        drawn = tuple(r.coords for r in ar.rings if not r.hole)
    if drawn:
        from shapely.geometry import Polygon

        polys = [Polygon(frame.to_local(np.asarray(c, float)[:, :2])) for c in drawn]
        airspace = shapely.union_all([p.buffer(0) for p in polys])
    return launch_for(region, settings, (float(local[0]), float(local[1])), airspace,
                      o.finish)


def _turnaround(o: SurveyOptions) -> float:
    if o.turnaround is None:
        return 30.0 if winged(o) else 10.0
    return check_turnaround(o.turnaround)


def _needs_place(outputs, fmt: str | None) -> bool:
    """Whether an output must say where on Earth the plan is (missions, KML, the map)."""
    return any(format_of(o, fmt) in (*MISSION_FORMATS, "kml", "kmz") for o in outputs)


def each_cell(o: SurveyOptions, single: Plan, time, settings: Settings, north: float,
               launch, turnaround: float, flying, mission: MissionSettings | None,
               spaces: Spaces | None = None):
    """With ``directions`` each-cell (a multirotor's single grid): the plan at the chosen
    angle with each cell, or run of its rows, swept in a direction of its own where quicker
    (:mod:`boustro.directions`), kept where it flies faster than ``single`` by the flight-time
    model, its legs cover as much of the free space, and, with a camera, its photos see as
    much of the field with ``min_overlap`` (:func:`_seen`); else ``single``. ``flying``: the
    wind and the vehicle; ``spaces``: the margins' spaces, computed before. The plan kept, and
    its flight time."""
    wind, vehicle = flying
    if o.directions != "each-cell" or o.pattern != "single" or vehicle.kind != "multirotor":
        return single, time
    quick = pace(wind, vehicle, north) if wind.speed > 0 else None
    other = plan(single.region, replace(settings, angle=single.angle), north=north,
                 spaces=spaces,
                 launch=launch, entry=o.entry, turnaround=turnaround, pace=quick,
                 vehicle=vehicle, cell_angles=True)
    if dict(other.info).get("cell_angles_deg") is None:
        return single, time
    t = flight_time(other, wind, vehicle, north)
    less = other.check.coverage < single.check.coverage - COVERAGE_SLACK
    if t.total >= time.total - 1e-6 or less:
        return single, time
    if _seen(o, other, mission) < _seen(o, single, mission) - 1e-3:
        return single, time  # quicker, but the photos see less of the field
    return other, t


def _seen(o: SurveyOptions, p: Plan, mission: MissionSettings | None) -> float:
    """The share of the field ``min_overlap`` photos see (flat ground at the altitude); 1
    without a camera."""
    cam = camera_of(o)
    if cam is None or mission is None or not mission.trigger_distance:
        return 1.0
    shot = photos_of(camera_runs(p, mission.edge_photos), mission.trigger_distance,
                     cam.footprint, cam.gsd, mission.altitude)
    return overlap(shot, p.region.survey_area).share(o.min_overlap)


def _crosshatch(o: SurveyOptions, first: Plan, settings: Settings, north: float,
                launch, turnaround: float, vehicle: Vehicle, spaces: Spaces) -> Plan:
    """With the crosshatch pattern, ``first`` and a second grid at its angle plus 90 degrees
    (same launch, settings and turnarounds) as one plan (:func:`boustro.planner.
    crosshatched`); else ``first``."""
    if o.pattern != "crosshatch":
        return first
    radius = vehicle.radius if vehicle.kind == "fixed-wing" else None
    second = plan(first.region, replace(settings, angle=(first.angle + 90.0) % 180.0),
                  north=north, spaces=spaces, launch=launch, entry=o.entry,
                  turnaround=turnaround, turn_radius=radius, vehicle=vehicle,
                  into_wind=o.wind_from if o.wind_speed > 0 else None)
    return crosshatched(first, second, turnaround > 0 or radius is not None, spaces=spaces,
                        vehicle=vehicle, joined=radius is None)


def _flown(o: SurveyOptions, planned: Plan, frame, mission, limits, wind: Wind,
           vehicle: Vehicle, north: float) -> Plan:
    """The plan cut into sorties (``limits``: battery and item budget) and over the terrain.
    With a DEM the times are the terrain profile's (:func:`_terrain_times`); a sortie that
    the climbs take past what the battery allows is cut again, shorter by as much."""
    battery, budget = limits
    if battery is not None and o.dem:
        battery = replace(battery, model_error=max(battery.model_error, TERRAIN_MODEL_ERROR))
    cut, nav = battery, navigation(o)
    for _ in range(8):
        result = _sorties(o, planned, mission, cut, budget, wind, vehicle, north)
        if result.launch is not None:
            result = replace(result, info=(*result.info, ("home_transit_s", round(pieces_time(
                result, "home_transit", wind, vehicle, north), 1))))
        result = _terrain_times(_terrain(o, result, frame, mission), wind, vehicle, north,
                                nav, battery)
        longest = max((s["time_s"] for s in dict(result.info).get("sorties", ())), default=0.0)
        if battery is None or longest <= battery.planned_s + 0.05:
            return result
        # Cut again with the limit lowered by the excess (the climbs of the longest sortie).
        limit = cut.planned_s - (longest - battery.planned_s) - 0.1
        cut = replace(cut, model_error=cut.usable_s / limit - 1)
    raise InfeasiblePlan("could not cut sorties that fit the battery over the terrain's climbs "
                         "(give a larger `endurance`)")


def _terrain_times(result: Plan, wind: Wind, vehicle: Vehicle, north: float, nav: dict,
                   battery: Battery | None) -> Plan:
    """With a terrain profile, each flight part timed as flown over it (:func:`boustro.wind.
    profile_time`: the climbs and descents at most the autopilot's vertical speeds): the
    estimated time, the sorties' times and the terrain entry's ``climbs_s`` (what the
    slopes add) say so."""
    if result.terrain is None or vehicle.kind != "multirotor":
        return result
    extra = [profile_time(p3, wind, vehicle, north, climb_rate=nav["climb_rate"],
                          descent_rate=nav["descent_rate"], climb_accel=nav["climb_accel"])
             - path_time(part, wind, vehicle, north)
             for part, p3 in zip(result.parts, result.terrain.parts, strict=True)]
    info = dict(result.info)
    sorties = info.get("sorties")
    new = {"estimated_time_s": round(float(info["estimated_time_s"]) + sum(extra), 1),
           "terrain": {**info["terrain"], "climbs_s": round(sum(extra), 1)}}
    if sorties:
        new["sorties"] = [{**s, "time_s": round(s["time_s"] + e, 1), **(
            {"battery_use": round((s["time_s"] + e) / battery.usable_s, 4)} if battery else {})}
            for s, e in zip(sorties, extra, strict=True)]
    return replace(result, info=tuple((k, new.get(k, v)) for k, v in result.info))


def _photos(o: SurveyOptions, result: Plan, mission: MissionSettings, frame) -> Plan:
    """The mission's photos on the ground and the field's overlap (:mod:`boustro.photos`);
    without a camera, a warning that the mission takes none."""
    cam = camera_of(o)
    if cam is None or not mission.trigger_distance:
        note = "no camera: the mission takes no photos (`camera`, or `sensor`/`focal`/`image`)"
        return replace(result, info=(*result.info, ("overlap", note)),
                       warnings=(*result.warnings, note))
    height = mission.altitude if result.terrain is None else _heights(o, result, frame)
    shot = photos_of(camera_runs(result, mission.edge_photos), mission.trigger_distance,
                     cam.footprint, cam.gsd, height)
    ov = overlap(shot, result.region.survey_area)
    info = photo_summary(shot, ov, result.free_space, result.region.at, o.min_overlap)
    warnings = result.warnings
    if info["reach_seen_by_min"] < 1.0:
        where = "; ".join(str(p["point"]) for p in info["least_seen"])
        warnings = (*warnings, f"{100 * (1 - info['reach_seen_by_min']):.1f} % of the field "
                    f"the camera reaches is seen by fewer than {o.min_overlap} photos (the "
                    f"least, {info['least_seen'][0]['photos']}, at {where})"
                    + ("" if mission.edge_photos else "; `edge_photos` takes photos along "
                       "the turnarounds and connections too"))
    return replace(result, info=(*result.info, ("overlap", info)), overlap=tuple(ov.classes()),
                   warnings=warnings)


def _heights(o: SurveyOptions, result: Plan, frame):
    """Height above the ground at local points on the flight, over the DEM."""
    from .formats.dem import read_dem

    return height_above(result.terrain, read_dem(o.dem, frame).ground)


def _require_all(o: SurveyOptions, result: Plan) -> None:
    """``require_all``: a plan that skipped pockets no safe path reaches is refused."""
    skipped = dict(result.info).get("skipped_pockets")
    if o.require_all and skipped:
        raise InfeasiblePlan(f"no safe path reaches {len(skipped)} piece(s) of free space from "
                             f"the launch point (zones' margins close them off): "
                             f"{pocket_list(skipped)} (`require_all`)")


def _whole_flight(o: SurveyOptions, result: Plan, mission, battery) -> Plan:
    """The report's whole flight from take-off to touchdown (``whole_flight_s``: each
    sortie's time holds its climb and descent; a single flight's gets them here) and the
    navigation parameters the time model used."""
    nav = navigation(o)
    info = dict(result.info)
    entries = [("navigation", {"autopilot": o.autopilot, "speed_m_s": o.speed, **nav})]
    if mission is not None:
        if info.get("sorties"):
            whole = float(info["estimated_time_s"])
        else:
            b = battery or Battery(1.0, o.reserve, **{k: nav[k] for k in VERTICAL})
            whole = float(info["estimated_time_s"]) + len(result.parts) * b.vertical_s(
                mission.altitude)
        entries.append(("whole_flight_s", round(whole, 1)))
    return replace(result, info=(*result.info, *entries))


def with_zones(rings, spec: str):
    """``rings`` and every polygon of the file ``spec`` (``FILE`` or ``FILE:LAYER``) as an
    exclusion zone, brought into the rings' CRS (its holes are islands surveyed again)."""
    path, _, layer = spec.partition(":") if not Path(spec).exists() else (spec, "", "")
    zones = read_rings(path, layer or None)
    same = zones.crs == rings.crs
    if not same and "local" in (zones.crs, rings.crs):
        raise InputError(f"{path}: the zones are in local metres and the input is not, or the "
                         "other way round (`zones`)")
    convert = None
    if not same:
        convert = transformer(zones.crs or LONLAT, rings.crs or LONLAT).transform
    base = 1 + max((r.group for r in rings.rings if r.group is not None), default=0)
    extra = []
    for r in zones.rings:
        c = np.asarray(r.coords, float)[:, :2]
        if convert is not None:
            x, y = convert(c[:, 0], c[:, 1])
            c = np.column_stack([x, y])
        extra.append(replace(r, coords=c, source=None, label=f"{path}: {r.label}",
                             kind="exclusion",
                             group=None if r.group is None else base + r.group))
    return replace(rings, rings=(*rings.rings, *extra),
                   warnings=(*rings.warnings, *zones.warnings))


def _following(o: SurveyOptions, mission: MissionSettings | None) -> Following | None:
    """The terrain following ``dem`` asks for, checked before anything is planned."""
    if o.dem is None:
        for name in ("terrain_tolerance", "min_clearance"):
            if getattr(o, name) is not None:
                raise InvalidSettings(name, "needs `dem`")
        return None
    if mission is None:
        raise InvalidSettings("dem", "terrain following needs `altitude` (or a camera with "
                              "`gsd`): the height above the ground to keep")
    if not Path(o.dem).is_file():
        raise InputError(f"{o.dem}: no such file (`dem`)")
    return Following(mission.altitude, o.terrain_tolerance, o.min_clearance,
                     o.max_climb_rate, mission.speed)


def _terrain(o: SurveyOptions, result: Plan, frame, mission) -> Plan:
    """The plan with its terrain-following profile (with ``dem``), checked for clearance."""
    how = _following(o, mission)
    if how is None:
        if mission is None:
            return result
        return replace(result, info=(*result.info, ("terrain", "flat ground assumed: "
                                                    "altitudes relative to the launch point "
                                                    "(`dem` follows the terrain)")))
    from .formats.dem import read_dem

    profile = follow(result.parts, read_dem(o.dem, frame), how, result.region.at)
    failures = check_profile(profile)
    if failures:
        raise SafetyCheckFailed("safety check failed: " + "; ".join(failures))
    agl = profile.agl()
    added = sum(int((~v).sum()) for v in profile.vertices)
    info = {"dem": str(o.dem), "agl_min_m": round(float(agl.min()), 2),
            "agl_max_m": round(float(agl.max()), 2), "tolerance_m": round(how.band, 3),
            "min_clearance_m": how.clearance, "waypoints_added": added,
            "steepest_climb_m_s": round(profile.steepest, 2)}
    gsd = dict(result.info).get("gsd_cm_px")
    if gsd is not None:
        scale = float(gsd) / how.altitude
        info["gsd_cm_px_range"] = [round(scale * float(agl.min()), 3),
                                   round(scale * float(agl.max()), 3)]
    warnings = list(result.warnings)
    if profile.steepest > how.max_climb:
        warnings.append(f"terrain following climbs or descends at up to {profile.steepest:.1f} "
                        f"m/s at {how.speed:g} m/s (more than `max_climb_rate` "
                        f"{how.max_climb:g}): fly slower there, or raise the tolerance")
    return replace(result, terrain=profile, info=(*result.info, ("terrain", info)),
                   warnings=tuple(warnings))


def _photo_options_ok(o: SurveyOptions, mission, overlap_map: Path | None) -> None:
    """The photo options: ``min_overlap`` a whole number >= 1; ``edge_photos`` and the
    overlap map need a camera (and so a mission), the map a .png or .svg name."""
    if o.min_overlap < 1:
        raise InvalidSettings("min_overlap", f"must be a whole number of photos >= 1, got "
                              f"{o.min_overlap}")
    if overlap_map is not None and Path(overlap_map).suffix.lower() not in (".png", ".svg"):
        raise InputError(f"{overlap_map}: an overlap map is .png or .svg (`overlap_map`)")
    no_camera = camera_of(o) is None or mission is None
    for name, given in (("edge_photos", o.edge_photos), ("overlap_map", overlap_map is not None)):
        if given and no_camera:
            raise InvalidSettings(name, "needs a camera (`camera`, or `sensor`/`focal`/"
                                  "`image`) and `altitude` or `gsd`")


__all__ = [
    "CHOICES",
    "COVERAGE_SLACK",
    "FILE_OPTIONS",
    "NAVIGATION_KEYS",
    "Progress",
    "SurveyOptions",
    "SurveyRequest",
    "SurveyResult",
    "camera_of",
    "check_request",
    "each_cell",
    "navigation",
    "option_names",
    "plan_survey",
    "sortie_settings",
    "survey_settings",
    "vehicle_of",
    "winged",
    "with_zones",
    "write_survey",
]

"""The ``boustro`` command. The only module that prints; errors become one line on stderr
with exit code 2 (bad input or options) or 3 (a failed safety check)."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import shapely

from . import __version__
from .angle import MODES as ANGLE_MODES
from .angle import choose_angle, explain
from .camera import DEFAULT_FRONT_OVERLAP, DEFAULT_SIDE_OVERLAP, Camera, preset, presets
from .errors import (
    BoustroError,
    InfeasiblePlan,
    InputError,
    InvalidSettings,
    MissingExtra,
    SafetyCheckFailed,
)
from .flight import ENTRIES, Launch, launch_for
from .formats import (
    FORMATS,
    MISSION_FORMATS,
    atomic_write,
    format_of,
    read_rings,
    stale_parts,
    write_output,
)
from .geo import LONLAT, transformer
from .mission import MissionSettings, checked_items, mission_items
from .model import Plan, Settings
from .photos import camera_runs, overlap, photo_summary, photos_of
from .planner import (
    check_turnaround,
    crosshatched,
    north_of,
    plan,
    pocket_list,
    spaces_for,
)
from .region import prepare_region
from .report import summary_table, survey_report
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
from .wind import Vehicle, Wind, flight_time, path_time, pieces_time, profile_time

DESCRIPTION = """\
Plan a back-and-forth (boustrophedon) survey flight over a field or site that may be concave
and may hold exclusion zones (buildings, trees, pylons, ponds, no-fly areas). The path keeps
--margin metres from every zone and --boundary-margin metres inside the boundary, covers the
rest at --spacing metres between legs, and is checked independently before anything is written.
"""

PLAN_EPILOG = """\
input:
  GeoJSON (Polygon, MultiPolygon, Feature, FeatureCollection; lon/lat unless the file declares
  a metric CRS), KML/KMZ, WKT, or a .txt file of 'x y' blocks in metres. A polygon's first
  ring is a boundary and its holes are its exclusion zones (a hole not inside its outer ring
  is an error; a zone touching or crossing the boundary is cut out, with a warning). A feature
  with "kind": "exclusion" is a zone, optionally with its own "margin". Separate polygons and
  rings without a kind are sorted out by nesting: inside an odd number of rings = zone.
  Mission and KML files are always WGS84 lon/lat; input in local metres needs --crs EPSG:...
  or --origin LON,LAT for them.

survey settings:
  Give --spacing directly, or a camera (--camera NAME, or --sensor W H --focal F --image W H)
  with --altitude or --gsd: the spacing then follows from the side overlap and the photo
  interval from the front overlap (both 80 % by default). --spacing still overrides.

outputs (by extension, or --format):
  .geojson  all layers and a summary        .kml / .kmz  layers for Google Earth and GIS
  .plan     QGroundControl (PX4, ArduPilot)  .waypoints   QGC WPL 110 (Mission Planner)
  .csv      waypoints table                 .dji.kmz     DJI WPML waypoint mission
  Mission files (.plan, .waypoints, .csv, .dji.kmz) need --altitude or --gsd; a survey in
  several separate flights writes NAME-1.plan, NAME-2.plan, ...

examples:
  boustro plan field.geojson -o plan.geojson --spacing 20 --margin 5
  boustro plan field.kml -o mission.plan -o map.kml --camera dji-phantom-4-pro --altitude 80
  boustro plan site.geojson -o plan.geojson --spacing 15 --margin 8 --angle 45
  boustro plan local.txt --crs local -o plan.geojson --spacing 10

exit codes: 0 planned; 2 bad input or options; 3 the safety check failed (nothing written).
"""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit code 2
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _parser(parser_class: type[argparse.ArgumentParser] = _Parser) -> argparse.ArgumentParser:
    p = parser_class(prog="boustro", description=DESCRIPTION,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"boustro {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=parser_class)
    pl = sub.add_parser("plan", help="plan a survey of a region", description=DESCRIPTION,
                        epilog=PLAN_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    pl.add_argument("input", metavar="INPUT", help="region file (.geojson, .json, .wkt, .txt)")
    pl.add_argument("-o", "--output", metavar="OUT", action="append", required=True,
                    help="file to write, format by extension (see below); may repeat")
    pl.add_argument("--format", choices=FORMATS, default=None,
                    help="output format when the extension does not say")
    pl.add_argument("--spacing", type=float, default=None, metavar="M",
                    help="distance between neighbouring legs, metres (overrides the camera)")
    _camera_options(pl)
    pl.add_argument("--margin", type=float, default=5.0, metavar="M",
                    help="clearance from every exclusion zone, metres (default 5)")
    pl.add_argument("--boundary-margin", type=float, default=None, metavar="M",
                    help="clearance inside the boundary, metres (default: --margin)")
    pl.add_argument("--fence-margin", type=float, default=3.0, metavar="M",
                    help="room for position error between the flight and the missions' "
                         "inclusion fence, metres (default 3): the fence is drawn that far "
                         "outside the field (or the default airspace); a given --airspace "
                         "is the fence, and the flight keeps that far inside it")
    pl.add_argument("--tracking", type=float, default=0.5, metavar="M",
                    help="room for the autopilot's tracking error, metres (default 0.5, as "
                         "ArduCopter swings off its track past a corner in SITL): the plan "
                         "keeps every zone's margin and this more; 0 plans to the margin")
    pl.add_argument("--angle", default="auto", metavar="DEG|auto|thorough|wind",
                    help="heading of the legs, degrees clockwise from north (0 = north-south "
                         "legs, 90 = east-west); 'wind': legs across the wind; 'auto' "
                         "(default): the angle with the least estimated flight time in the "
                         "given wind (calm air if none); 'thorough': as auto, with more "
                         "candidate angles planned in full (about half as long again, and "
                         "closer to the quickest)")
    _wind_options(pl)
    pl.add_argument("--crs", default="auto",
                    help="CRS of the input: auto (default: the file's metric CRS if it "
                         "declares one, else lon/lat), lonlat, local (already metres), or "
                         "any EPSG code / PROJ string")
    _flight_options(pl)
    pl.add_argument("--layer", default=None, metavar="NAME",
                    help="the layer of a GIS file to plan (default: its first)")
    pl.add_argument("--zones", default=None, metavar="FILE[:LAYER]",
                    help="exclusion zones from another file (or a layer of a GIS file), each "
                         "feature with its own margin if it has a margin attribute")
    pl.add_argument("--where", default=None, metavar="SQL",
                    help="the features of a GIS layer to plan, e.g. \"name = 'north'\"")
    pl.add_argument("--origin", default=None, metavar="LON,LAT",
                    help="with --crs local: the lon/lat of the local (0, 0), so that mission "
                         "files can say where to fly")
    pl.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    pl.add_argument("--debug", action="store_true", help="show a traceback on errors")
    pl.add_argument("--background", metavar="TIF", default=None,
                    help="georeferenced image (GeoTIFF orthophoto) under .png/.svg pictures "
                         "(needs rasterio)")
    pl.add_argument("--report", metavar="FILE", default=None,
                    help="write the survey report (areas, clearances, time, photos, "
                         "batteries) as JSON")
    _sortie_options(pl)
    _terrain_options(pl)
    sub.add_parser("cameras", help="list the camera presets")
    _batch_and_serve(sub)
    sh = sub.add_parser("show", help="draw a plan written earlier (.geojson) as .png/.svg/.html")
    sh.add_argument("plan", metavar="PLAN", help="a plan GeoJSON written by 'boustro plan'")
    sh.add_argument("-o", "--output", metavar="OUT", action="append", required=True)
    sh.add_argument("--background", metavar="TIF", default=None,
                    help="georeferenced image (GeoTIFF orthophoto) under the picture")
    return p


def _batch_and_serve(sub) -> None:
    """The ``batch`` and ``serve`` commands' options."""
    ba = sub.add_parser("batch", help="plan every feature of a file (any option of 'plan' "
                        "applies to each field)")
    ba.add_argument("input", metavar="INPUT", help="GeoJSON FeatureCollection or GIS file")
    ba.add_argument("-o", "--output", metavar="OUTDIR", required=True,
                    help="folder for each field's files and summary.csv")
    ba.add_argument("--formats", default="geojson", metavar="LIST",
                    help="per field, comma-separated: geojson, plan, waypoints, kml, csv, "
                         "dji, png, svg, html (default geojson)")
    ba.add_argument("--id-field", default=None, metavar="NAME",
                    help="attribute that names each field (default: its index)")
    ba.add_argument("--layer", default=None, metavar="NAME")
    ba.add_argument("--where", default=None, metavar="SQL")
    ba.add_argument("--workers", type=int, default=None, metavar="N",
                    help="processes (default: every core)")
    ba.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="run on a Dask cluster, e.g. tcp://host:8786 (needs boustro[dask])")
    ba.add_argument("--resume", action="store_true",
                    help="keep the fields an earlier summary.csv says are planned")
    ba.add_argument("-q", "--quiet", action="store_true")
    sv = sub.add_parser("serve", help="the interactive planner: draw, plan live, download "
                        "(needs boustro[web])")
    sv.add_argument("--port", type=int, default=8765)
    sv.add_argument("--host", default="127.0.0.1",
                    help="address to listen on (default 127.0.0.1: this machine only)")
    sv.add_argument("--open", action="store_true", help="open the page in a browser")


def _camera_options(pl: argparse.ArgumentParser) -> None:
    """The camera, altitude and overlap options of `plan`."""
    cam = pl.add_argument_group("camera and altitude")
    cam.add_argument("--camera", metavar="NAME", help="camera preset (see 'boustro cameras')")
    cam.add_argument("--sensor", type=float, nargs=2, metavar=("W", "H"),
                     help="sensor width and height, mm")
    cam.add_argument("--focal", type=float, metavar="F", help="focal length, mm")
    cam.add_argument("--image", type=int, nargs=2, metavar=("W", "H"),
                     help="image width and height, pixels")
    cam.add_argument("--portrait", action="store_true",
                     help="camera mounted portrait (long side along the track)")
    cam.add_argument("--altitude", type=float, metavar="M",
                     help="flight altitude above the launch point, metres")
    cam.add_argument("--gsd", type=float, metavar="CM",
                     help="wanted ground sampling distance, cm/px (sets the altitude)")
    cam.add_argument("--side-overlap", type=float, default=DEFAULT_SIDE_OVERLAP, metavar="F",
                     help="overlap of neighbouring legs' photos, fraction (default 0.8)")
    cam.add_argument("--front-overlap", type=float, default=DEFAULT_FRONT_OVERLAP,
                     metavar="F", help="overlap of consecutive photos, fraction (default 0.8)")
    cam.add_argument("--speed", type=float, default=5.0, metavar="M/S",
                     help="survey ground speed, m/s (default 5)")


def _wind_options(pl: argparse.ArgumentParser) -> None:
    """The wind and vehicle options of `plan`."""
    wd = pl.add_argument_group("wind and vehicle (flight-time estimate, --angle auto)")
    wd.add_argument("--wind-speed", type=float, default=0.0, metavar="M/S",
                    help="wind speed, m/s (default 0)")
    wd.add_argument("--wind-from", type=float, default=0.0, metavar="DEG",
                    help="direction the wind blows from, degrees clockwise from north")
    wd.add_argument("--airspeed", type=float, default=None, metavar="M/S",
                    help="cruise airspeed, m/s (default: --speed)")
    wd.add_argument("--vehicle", choices=("multirotor", "fixed-wing"), default="multirotor")
    wd.add_argument("--turn-radius", type=float, default=None, metavar="M",
                    help="fixed-wing minimum turn radius, m (default: from a 30 degree bank)")
    wd.add_argument("--explain", action="store_true",
                    help="print how the chosen angle compares with the others")


def _flight_options(pl: argparse.ArgumentParser) -> None:
    """The launch point, airspace, finish, turnaround and entry options."""
    fl = pl.add_argument_group("the whole flight")
    fl.add_argument("--home", default=None, metavar="X,Y",
                    help="launch point, in the input's CRS (lon,lat for lon/lat input, metres "
                         "for local or projected); a \"kind\": \"home\" Point in the input "
                         "file does the same")
    fl.add_argument("--airspace", default=None, metavar="FILE",
                    help="polygon the aircraft may fly in (default: the field, and with a "
                         "launch point outside it the convex hull of field and launch point)")
    fl.add_argument("--finish", choices=("land", "rtl"), default="land",
                    help="with a launch point: land there (default) or return to launch")
    fl.add_argument("--pattern", choices=("single", "crosshatch"), default="single",
                    help="single: one grid (default); crosshatch: a second grid at the "
                         "angle plus 90 degrees, flown after the first (for 3D models)")
    fl.add_argument("--require-all", action="store_true",
                    help="refuse the plan (exit 2) where a piece of free space cannot be "
                         "reached from the launch point, instead of skipping it with a "
                         "warning")
    fl.add_argument("--turnaround", type=float, default=None, metavar="M",
                    help="carry each leg on past its ends by up to M metres, camera off, as "
                         "far as the zones' margins and the field's boundary allow (default "
                         "10 multirotor, 30 fixed-wing, as QGroundControl; 0: none)")
    fl.add_argument("--entry", default="auto", metavar="auto|N|NE|E|SE|S|SW|W|NW",
                    help="where the survey starts: auto (least total length, from and back to "
                         "home), or the side of the field to start from")

def _terrain_options(pl: argparse.ArgumentParser) -> None:
    """Terrain following from a DEM."""
    te = pl.add_argument_group("terrain")
    te.add_argument("--dem", metavar="FILE", default=None,
                    help="elevation model (GeoTIFF or any raster rasterio reads, any CRS): "
                         "--altitude becomes the height above the ground, kept along every "
                         "segment; missions get AMSL altitudes")
    te.add_argument("--terrain-tolerance", type=float, default=None, metavar="M",
                    help="how far the flown line may drift from --altitude above the ground "
                         "(default 10 %% of the altitude)")
    te.add_argument("--min-clearance", type=float, default=None, metavar="M",
                    help="never closer to the ground than this (default half the altitude)")
    te.add_argument("--max-climb-rate", type=float, default=3.0, metavar="M/S",
                    help="steepest climb or descent at the survey speed before a warning "
                         "(default 3)")
    te.add_argument("--terrain-profile", metavar="FILE", default=None,
                    help="write the terrain profile along the path (.png or .svg)")
    cam = pl.add_argument_group("photos")
    cam.add_argument("--edge-photos", action="store_true",
                     help="keep the camera on along each cell's whole zig-zag, turnarounds "
                          "and connections included (the field's edges seen by more photos)")
    cam.add_argument("--min-overlap", type=int, default=5, metavar="N",
                     help="photos each place the camera reaches should be seen by; fewer is "
                          "a warning naming where (default 5)")
    cam.add_argument("--overlap-map", metavar="FILE", default=None,
                     help="with a camera: write the field coloured by how many photos see it "
                          "(.png or .svg)")


def _sortie_options(pl: argparse.ArgumentParser) -> None:
    """Battery-sized sorties and mission-item budgets."""
    so = pl.add_argument_group("sorties and mission size")
    so.add_argument("--endurance", type=float, default=None, metavar="MIN",
                    help="flight time one battery gives, minutes: the survey is cut into "
                         "sorties that each fit it (multirotor), from home and back")
    so.add_argument("--reserve", type=float, default=0.2, metavar="FRACTION",
                    help="share of each battery kept in reserve (default 0.2)")
    for flag, metavar, what, defaults in NAVIGATION_OPTIONS:
        so.add_argument(flag, type=float, default=None, metavar=metavar,
                        help=f"{what} (default by --autopilot: {defaults})")
    so.add_argument("--sortie-overlap", type=int, default=0, metavar="N",
                    help="fly the last N legs of a sortie again at the start of the next")
    so.add_argument("--autopilot", choices=tuple(AUTOPILOT_ITEMS), default="generic",
                    help="mission items each file may hold: px4 500, ardupilot 718, "
                         "ardupilot-sd 4000, dji 65535, generic no limit (default)")
    so.add_argument("--max-items", type=int, default=None, metavar="N",
                    help="mission items per file, overriding --autopilot")


#: The navigation options: flag, metavar, what it is, and its defaults by --autopilot as
#: the autopilots name them (:data:`boustro.sorties.NAVIGATION`).
NAVIGATION_OPTIONS = (
    ("--climb-rate", "M/S", "take-off climb rate to the mission altitude",
     "ArduPilot's WPNAV_SPEED_UP 2.5, PX4's MPC_Z_V_AUTO_UP 3"),
    ("--descent-rate", "M/S", "descent rate to land", "WPNAV_SPEED_DN 1.5, MPC_Z_V_AUTO_DN 1.5"),
    ("--land-speed", "M/S", "descent rate of a landing's last metres",
     "LAND_SPEED 0.5 below LAND_ALT_LOW 10 m, MPC_LAND_SPEED 0.7 below 5 m"),
    ("--accel", "M/S2", "horizontal acceleration on the mission",
     "WPNAV_ACCEL 2.5, MPC_ACC_HOR 3"),
    ("--jerk", "M/S3", "horizontal jerk on the mission", "WPNAV_JERK 1, MPC_JERK_AUTO 4"),
    ("--wp-radius", "M", "how far a corner may be cut from its waypoint",
     "WPNAV_RADIUS 2, NAV_ACC_RAD 2"))


def navigation(args: argparse.Namespace) -> dict[str, float]:
    """The autopilot's mission navigation: ``--autopilot``'s defaults, each overridden by its
    option where given (:data:`boustro.sorties.NAVIGATION`)."""
    nav = dict(NAVIGATION[args.autopilot])
    for key in (flag[2:].replace("-", "_") for flag, *_ in NAVIGATION_OPTIONS):
        if getattr(args, key, None) is not None:
            nav[key] = float(getattr(args, key))
    return nav


def _sortie_settings(args: argparse.Namespace) -> tuple[Battery | None, int | None]:
    """The battery (with --endurance) and the item budget, validated before planning."""
    nav = navigation(args)
    vertical = {k: nav[k] for k in VERTICAL}
    battery = None
    if args.endurance is not None:
        battery = Battery(args.endurance, args.reserve, **vertical)
    else:
        Battery(1.0, args.reserve, **vertical)  # validate them all
    if args.sortie_overlap < 0:
        raise InvalidSettings("overlap", f"must be a whole number of legs >= 0, got "
                              f"{args.sortie_overlap}")
    budget = args.max_items if args.max_items is not None else AUTOPILOT_ITEMS[args.autopilot]
    Budget(budget)
    return battery, budget


def _sorties(args: argparse.Namespace, result: Plan, mission: MissionSettings | None,
             battery: Battery | None, budget: int | None, wind: Wind, vehicle: Vehicle,
             north: float) -> Plan:
    """The plan cut into sorties when a battery or an item budget asks for it."""
    def count(p: Plan) -> list[int]:
        return [len(items) for items in mission_items(p, mission)] if mission else []

    over = budget is not None and mission is not None and max(count(result)) > budget
    if battery is None and not over:
        return result
    if vehicle.kind == "fixed-wing":
        raise InvalidSettings("endurance", "sorties are planned for multirotors only; a "
                              "fixed-wing's sorties would need their turns onto the transits "
                              "planned too")
    per_leg = 4 if mission is not None and mission.trigger_distance else 2
    return split_sorties(result, wind, vehicle, battery=battery,
                         budget=Budget(budget if mission else None, per_leg,
                                       count if mission else None),
                         altitude=mission.altitude if mission else 50.0,
                         overlap=args.sortie_overlap, north=north)


def _run_show(args: argparse.Namespace) -> int:
    import json

    from .render import layers_from_geojson, load_background, write_picture

    path = Path(args.plan)
    if not path.exists():
        raise InputError(f"{path}: no such file")
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{path}: not a plan GeoJSON ({e})") from None
    if not isinstance(doc, dict) or doc.get("type") != "FeatureCollection":
        raise InputError(f"{path}: not a plan GeoJSON (no FeatureCollection)")
    layers = layers_from_geojson(doc)
    bg = load_background(args.background, layers.crs) if args.background else None
    for out in args.output:
        if Path(out).suffix.lower() not in (".png", ".svg", ".html"):
            raise InputError(f"{out}: unknown picture extension (use .png, .svg or .html)")
        write_picture(layers, out, background=bg if not out.endswith(".html") else None)
        print(f"  wrote {out}")
    return 0


def _camera(args: argparse.Namespace) -> Camera | None:
    if args.camera:
        if args.sensor or args.focal or args.image:
            raise InvalidSettings("camera", "give a preset or --sensor/--focal/--image, not both")
        return preset(args.camera, args.portrait)
    given = [args.sensor is not None, args.focal is not None, args.image is not None]
    if any(given) and not all(given):
        raise InvalidSettings("sensor", "a custom camera needs all of --sensor W H, "
                              "--focal F and --image W H")
    if all(given):
        return Camera(args.sensor[0], args.sensor[1], args.focal, args.image[0], args.image[1],
                      args.portrait)
    return None


def survey_settings(args: argparse.Namespace) -> tuple[Settings, MissionSettings | None, dict]:
    """Settings from the options: spacing from --spacing or camera + altitude/GSD."""
    cam = _camera(args)
    altitude = args.altitude
    info: dict[str, object] = {}
    if args.gsd is not None:
        if cam is None:
            raise InvalidSettings("gsd", "needs a camera (--camera, or --sensor/--focal/--image)")
        if altitude is not None:
            raise InvalidSettings("gsd", "give --altitude or --gsd, not both")
        altitude = cam.altitude_for_gsd(args.gsd)
    spacing = args.spacing
    trigger = None
    if cam is not None:
        if altitude is None:
            raise InvalidSettings("altitude", "a camera needs --altitude or --gsd")
        trigger = cam.trigger_distance(altitude, args.front_overlap)
        info = {"camera": cam.name, "altitude_m": round(altitude, 3),
                "gsd_cm_px": round(cam.gsd(altitude), 4),
                "footprint_m": [round(v, 3) for v in cam.footprint(altitude)],
                "trigger_distance_m": round(trigger, 3)}
        if spacing is None:
            spacing = cam.spacing(altitude, args.side_overlap)
    if spacing is None:
        raise InvalidSettings("spacing", "give --spacing, or a camera with --altitude or --gsd")
    angle = None
    if args.angle not in ANGLE_MODES:
        try:
            angle = float(args.angle)
        except ValueError:
            raise InvalidSettings("angle", f"must be degrees, auto, thorough or wind, got "
                                  f"{args.angle!r}") from None
    settings = Settings(spacing=spacing, margin=args.margin,
                        boundary_margin=args.boundary_margin, angle=angle,
                        fence_margin=args.fence_margin, tracking=args.tracking)
    mission = None
    if altitude is not None:
        nav = navigation(args)
        mission = MissionSettings(altitude=altitude, speed=args.speed, trigger_distance=trigger,
                                  vehicle=args.vehicle, accel=nav["accel"], jerk=nav["jerk"],
                                  wp_radius=nav["wp_radius"],
                                  edge_photos=bool(getattr(args, "edge_photos", False)))
    return settings, mission, info


def _run_cameras() -> int:
    for name, (cam, label, source) in presets().items():
        print(f"{name:24s} {label}")
        print(f"{'':24s} sensor {cam.sensor_width:g} x {cam.sensor_height:g} mm, focal "
              f"{cam.focal:g} mm, image {cam.image_width} x {cam.image_height} px")
        print(f"{'':24s} source: {source}")
    return 0


def _check_outputs(args: argparse.Namespace, mission: MissionSettings | None) -> list[Path]:
    """Every output's format and folder, before any planning or writing."""
    outputs = [Path(o) for o in args.output]
    for out in outputs:
        kind = format_of(out, args.format)
        if kind in MISSION_FORMATS and mission is None:
            raise InvalidSettings("altitude", f"{out}: a mission file needs --altitude (or a "
                                  "camera with --gsd)")
    for out in [*outputs, *([Path(args.report)] if args.report else [])]:
        if str(out.parent) and not out.parent.is_dir():
            raise InputError(f"{out}: the folder {out.parent} does not exist")
    if args.endurance is not None and not (math.isfinite(args.endurance) and args.endurance > 0):
        raise InvalidSettings("endurance", f"must be a positive number of minutes, got "
                              f"{args.endurance!r}")
    if args.background is not None and not Path(args.background).is_file():
        raise InputError(f"{args.background}: no such file (--background)")
    return outputs


def _origin(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        lon, lat = (float(v) for v in text.split(","))
    except ValueError:
        raise InvalidSettings("origin", f"must be LON,LAT in degrees, got {text!r}") from None
    return lon, lat


def _launch(args: argparse.Namespace, rings, region, frame, settings) -> Launch | None:
    """The launch point from --home or the input's home Point, with the airspace."""
    home = rings.home
    if args.home is not None:
        try:
            home = tuple(float(v) for v in args.home.split(","))
            if len(home) != 2:
                raise ValueError
        except ValueError:
            raise InvalidSettings("home", f"must be X,Y in the input's CRS, got "
                                  f"{args.home!r}") from None
    if args.entry != "auto" and args.entry not in ENTRIES:
        raise InvalidSettings("entry", f"must be auto or one of {', '.join(ENTRIES)}, got "
                              f"{args.entry!r}")
    if home is None:
        if args.airspace is not None:
            raise InvalidSettings("airspace", "needs a launch point (--home)")
        return None
    local = frame.to_local(np.array([home], float))[0]
    airspace = None
    if args.airspace is not None:
        from shapely.geometry import Polygon

        ar = read_rings(args.airspace)
        if ar.crs != rings.crs:
            raise InputError(f"{args.airspace}: the airspace must be in the input's CRS")
        polys = [Polygon(frame.to_local(r.coords[:, :2])) for r in ar.rings if not r.hole]
        airspace = shapely.union_all([p.buffer(0) for p in polys])
    return launch_for(region, settings, (float(local[0]), float(local[1])), airspace,
                      args.finish)


def _turnaround(args: argparse.Namespace) -> float:
    if args.turnaround is None:
        return 30.0 if args.vehicle == "fixed-wing" else 10.0
    return check_turnaround(args.turnaround)


def _needs_place(outputs: list[Path], fmt: str | None) -> bool:
    """Whether an output must say where on Earth the plan is (missions, KML, the map)."""
    return any(format_of(o, fmt) in (*MISSION_FORMATS, "kml", "kmz") for o in outputs)


@dataclass(frozen=True, eq=False)
class Planned:
    """A plan made from the command's options, with what writing it needs."""

    result: Plan
    frame: object
    mission: MissionSettings | None
    north: float
    report: dict
    explanation: str | None


def plan_request(args: argparse.Namespace, rings, outputs: list[Path],
                 progress=None) -> Planned:
    """Plan ``rings`` (read from the input) as the options say; ``outputs`` (their formats)
    decide whether the input must be placed on Earth. Shared by the command and the web
    app, so both plan, check and refuse alike."""
    settings, mission, info = survey_settings(args)
    battery, budget = _sortie_settings(args)
    turnaround = _turnaround(args)
    if args.zones:
        rings = with_zones(rings, args.zones)
    region, frame = prepare_region(rings, args.crs, _origin(args.origin))
    launch = _launch(args, rings, region, frame, settings)
    if _needs_place(outputs, args.format) and not frame.placed:
        raise InvalidSettings("crs", "the input is in local metres with no place on Earth, so "
                              "a mission or KML file cannot say where to fly: give its CRS "
                              "(--crs EPSG:...) or place its (0, 0) with --origin LON,LAT")
    north = north_of(region, frame)
    wind = Wind(args.wind_speed, args.wind_from)
    nav = navigation(args)
    vehicle = Vehicle(args.airspeed if args.airspeed is not None else args.speed, args.vehicle,
                      turn_radius=args.turn_radius, acceleration=nav["accel"], jerk=nav["jerk"],
                      wp_radius=nav["wp_radius"], jerk_time=nav["jerk_time"])
    mode = args.angle if args.angle in ANGLE_MODES else str(settings.angle)
    choice = choose_angle(region, settings, wind, vehicle, north=north, mode=mode,
                          progress=progress, launch=launch, entry=args.entry,
                          turnaround=turnaround,
                          turn_radius=vehicle.radius if args.vehicle == "fixed-wing" else None,
                          table=args.explain)
    grids = _crosshatch(args, choice.plan, settings, north, launch, turnaround, vehicle)
    ft = choice.time if grids is choice.plan else flight_time(grids, wind, vehicle, north)
    result = replace(grids, info=(
        *grids.info, ("estimated_time_s", round(ft.total, 1)),
        ("camera_off_s", round(ft.total - ft.legs, 1)),
        ("flight_time", ft.as_dict()),
        ("wind", {"speed_m_s": wind.speed, "from_deg": wind.from_deg}),
        ("vehicle", {"kind": vehicle.kind, "airspeed_m_s": vehicle.airspeed}),
        ("angle_mode", args.angle), *info.items()))
    _require_all(args, result)
    result = _flown(args, result, frame, mission, (battery, budget), wind, vehicle, north)
    if mission is not None:  # the missions as flown, checked before any file is written
        checked_items(result, mission)
        result = _photos(args, result, mission, frame)
    total = float(dict(result.info)["estimated_time_s"])
    result = _whole_flight(args, result, mission, battery)
    report = survey_report(result, total, mission.trigger_distance if mission else None,
                           args.endurance)
    return Planned(result, frame, mission, north, report,
                   explain(choice, wind, vehicle) if args.explain else None)


def _crosshatch(args: argparse.Namespace, first: Plan, settings: Settings, north: float,
                launch, turnaround: float, vehicle: Vehicle) -> Plan:
    """With --pattern crosshatch, ``first`` and a second grid at its angle plus 90 degrees
    (same launch, settings and turnarounds) as one plan (:func:`boustro.planner.
    crosshatched`); else ``first``."""
    if getattr(args, "pattern", "single") != "crosshatch":
        return first
    radius = vehicle.radius if vehicle.kind == "fixed-wing" else None
    spaces = spaces_for(first.region, settings)
    second = plan(first.region, replace(settings, angle=(first.angle + 90.0) % 180.0),
                  north=north, spaces=spaces, launch=launch, entry=args.entry,
                  turnaround=turnaround, turn_radius=radius, vehicle=vehicle)
    return crosshatched(first, second, turnaround > 0 or radius is not None, spaces=spaces,
                        vehicle=vehicle, joined=radius is None)


def _flown(args: argparse.Namespace, planned: Plan, frame, mission, limits, wind: Wind,
           vehicle: Vehicle, north: float) -> Plan:
    """The plan cut into sorties (``limits``: battery and item budget) and over the terrain.
    With a DEM the times are the terrain profile's (:func:`_terrain_times`); a sortie that
    the climbs take past what the battery allows is cut again, shorter by as much."""
    battery, budget = limits
    if battery is not None and args.dem:
        battery = replace(battery, model_error=max(battery.model_error, TERRAIN_MODEL_ERROR))
    cut, nav = battery, navigation(args)
    for _ in range(8):
        result = _sorties(args, planned, mission, cut, budget, wind, vehicle, north)
        if result.launch is not None:
            result = replace(result, info=(*result.info, ("home_transit_s", round(pieces_time(
                result, "home_transit", wind, vehicle, north), 1))))
        result = _terrain_times(_terrain(args, result, frame, mission), wind, vehicle, north,
                                nav, battery)
        longest = max((s["time_s"] for s in dict(result.info).get("sorties", ())), default=0.0)
        if battery is None or longest <= battery.planned_s + 0.05:
            return result
        # Cut again with the limit lowered by the excess (the climbs of the longest sortie).
        limit = cut.planned_s - (longest - battery.planned_s) - 0.1
        cut = replace(cut, model_error=cut.usable_s / limit - 1)
    raise InfeasiblePlan("could not cut sorties that fit the battery over the terrain's climbs "
                         "(give a larger --endurance)")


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


def _photos(args: argparse.Namespace, result: Plan, mission: MissionSettings, frame) -> Plan:
    """The mission's photos on the ground and the field's overlap (:mod:`boustro.photos`);
    without a camera, a warning that the mission takes none."""
    cam = _camera(args)
    if cam is None or not mission.trigger_distance:
        note = "no camera: the mission takes no photos (--camera, or --sensor/--focal/--image)"
        return replace(result, info=(*result.info, ("overlap", note)),
                       warnings=(*result.warnings, note))
    height = mission.altitude if result.terrain is None else _heights(args, result, frame)
    shot = photos_of(camera_runs(result, mission.edge_photos), mission.trigger_distance,
                     cam.footprint, cam.gsd, height)
    ov = overlap(shot, result.region.survey_area)
    info = photo_summary(shot, ov, result.free_space, result.region.at, args.min_overlap)
    warnings = result.warnings
    if info["reach_seen_by_min"] < 1.0:
        where = "; ".join(str(p["point"]) for p in info["least_seen"])
        warnings = (*warnings, f"{100 * (1 - info['reach_seen_by_min']):.1f} % of the field "
                    f"the camera reaches is seen by fewer than {args.min_overlap} photos (the "
                    f"least, {info['least_seen'][0]['photos']}, at {where})"
                    + ("" if mission.edge_photos else "; --edge-photos takes photos along "
                       "the turnarounds and connections too"))
    return replace(result, info=(*result.info, ("overlap", info)), overlap=tuple(ov.classes()),
                   warnings=warnings)


def _heights(args: argparse.Namespace, result: Plan, frame):
    """Height above the ground at local points on the flight, over the DEM."""
    from .formats.dem import read_dem

    return height_above(result.terrain, read_dem(args.dem, frame).ground)


def _require_all(args: argparse.Namespace, result: Plan) -> None:
    """--require-all: a plan that skipped pockets no safe path reaches is refused."""
    skipped = dict(result.info).get("skipped_pockets")
    if getattr(args, "require_all", False) and skipped:
        raise InfeasiblePlan(f"no safe path reaches {len(skipped)} piece(s) of free space from "
                             f"the launch point (zones' margins close them off): "
                             f"{pocket_list(skipped)} (--require-all)")


def _whole_flight(args: argparse.Namespace, result: Plan, mission, battery) -> Plan:
    """The report's whole flight from take-off to touchdown (``whole_flight_s``: each
    sortie's time holds its climb and descent; a single flight's gets them here) and the
    navigation parameters the time model used."""
    nav = navigation(args)
    info = dict(result.info)
    entries = [("navigation", {"autopilot": args.autopilot, "speed_m_s": args.speed, **nav})]
    if mission is not None:
        if info.get("sorties"):
            whole = float(info["estimated_time_s"])
        else:
            b = battery or Battery(1.0, args.reserve, **{k: nav[k] for k in VERTICAL})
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
                         "other way round (--zones)")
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


def _following(args: argparse.Namespace, mission: MissionSettings | None) -> Following | None:
    """The terrain following --dem asks for, checked before anything is planned."""
    if args.dem is None:
        for flag in ("terrain_tolerance", "min_clearance", "terrain_profile"):
            if getattr(args, flag) is not None:
                raise InvalidSettings(flag, "needs --dem")
        return None
    if mission is None:
        raise InvalidSettings("dem", "terrain following needs --altitude (or a camera with "
                              "--gsd): the height above the ground to keep")
    if not Path(args.dem).is_file():
        raise InputError(f"{args.dem}: no such file (--dem)")
    return Following(mission.altitude, args.terrain_tolerance, args.min_clearance,
                     args.max_climb_rate, mission.speed)


def _terrain(args: argparse.Namespace, result: Plan, frame, mission) -> Plan:
    """The plan with its terrain-following profile (with --dem), checked for clearance."""
    how = _following(args, mission)
    if how is None:
        if mission is None:
            return result
        return replace(result, info=(*result.info, ("terrain", "flat ground assumed: "
                                                    "altitudes relative to the launch point "
                                                    "(--dem follows the terrain)")))
    from .formats.dem import read_dem

    profile = follow(result.parts, read_dem(args.dem, frame), how, result.region.at)
    failures = check_profile(profile)
    if failures:
        raise SafetyCheckFailed("safety check failed: " + "; ".join(failures))
    agl = profile.agl()
    added = sum(int((~v).sum()) for v in profile.vertices)
    info = {"dem": str(args.dem), "agl_min_m": round(float(agl.min()), 2),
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
                        f"m/s at {how.speed:g} m/s (more than --max-climb-rate "
                        f"{how.max_climb:g}): fly slower there, or raise the tolerance")
    return replace(result, terrain=profile, info=(*result.info, ("terrain", info)),
                   warnings=tuple(warnings))


def _photo_options_ok(args: argparse.Namespace, mission) -> None:
    """The photo options: --min-overlap a whole number >= 1; --edge-photos and
    --overlap-map need a camera (and so a mission), the map a .png or .svg name."""
    if args.min_overlap < 1:
        raise InvalidSettings("min_overlap", f"must be a whole number of photos >= 1, got "
                              f"{args.min_overlap}")
    path = getattr(args, "overlap_map", None)
    if path is not None and Path(path).suffix.lower() not in (".png", ".svg"):
        raise InputError(f"{path}: an overlap map is .png or .svg (--overlap-map)")
    no_camera = _camera(args) is None or mission is None
    for name, given in (("edge_photos", args.edge_photos), ("overlap_map", path is not None)):
        if given and no_camera:
            raise InvalidSettings(name, "needs a camera (--camera, or --sensor/--focal/"
                                  "--image) and --altitude or --gsd")


def _run_plan(args: argparse.Namespace) -> int:
    _, mission, _ = survey_settings(args)
    outputs = _check_outputs(args, mission)
    _sortie_settings(args)
    profile = args.terrain_profile
    if (_following(args, mission) is not None and profile
            and Path(profile).suffix.lower() not in (".png", ".svg")):
        raise InputError(f"{profile}: a terrain profile is .png or .svg")
    _photo_options_ok(args, mission)
    rings = read_rings(args.input, args.layer, args.where, args.crs)
    show = sys.stderr.isatty() and not args.quiet

    def progress(done: int, total: int) -> None:
        if show:
            width = 30
            k = min(width, width * done // max(total, 1))
            print(f"\r  planning angles [{'#' * k}{'.' * (width - k)}] {done}", end="",
                  file=sys.stderr, flush=True)

    done = plan_request(args, rings, outputs, progress)
    if show:
        print("\r" + " " * 60 + "\r", end="", file=sys.stderr, flush=True)
    written: list[Path] = []
    stale: list[Path] = []
    for out in outputs:
        files = write_output(out, done.result, done.frame, done.mission, args.format,
                             done.north, args.background)
        written += files
        if format_of(out, args.format) in MISSION_FORMATS:
            stale += stale_parts(out, files)
    if args.terrain_profile:
        from .render import write_profile

        write_profile(done.result.terrain, args.terrain_profile)
        written.append(Path(args.terrain_profile))
    if getattr(args, "overlap_map", None):
        from .render import write_overlap

        fmt = Path(args.overlap_map).suffix.lower().lstrip(".")
        atomic_write(args.overlap_map, lambda tmp: write_overlap(done.result, tmp, fmt))
        written.append(Path(args.overlap_map))
    if args.report:
        import json

        atomic_write(args.report, lambda tmp: tmp.write_text(json.dumps(done.report, indent=1),
                                                             encoding="utf-8"))
        written.append(Path(args.report))
    if not args.quiet:
        _print_result(args, done.result, done.report, written, done.explanation)
    if stale:
        # Even with -q: a pilot loading every NAME-*.plan from here would fly an old plan.
        one = len(stale) == 1
        print(f"boustro: warning: {', '.join(map(str, stale))} {'is' if one else 'are'} named "
              f"as this plan's missions but not written by it: delete {'it' if one else 'them'} "
              "before loading the missions", file=sys.stderr)
    return 0


def _print_result(args: argparse.Namespace, result: Plan, report: dict, written: list[Path],
                  explanation: str | None) -> None:
    for w in result.warnings:
        print(f"boustro: warning: {w}", file=sys.stderr)
    print(f"boustro: planned {args.input}")
    print(summary_table(result.summary()))
    sorties = report.get("sorties")
    if sorties:
        print(f"  {'sorties':<23s}  {len(sorties)}, one mission file each (time, distance, "
              "legs, items, battery use):")
        for s in sorties:
            use = f", {100 * s['battery_use']:.0f} %" if "battery_use" in s else ""
            items = f", {s['items']} items" if "items" in s else ""
            print(f"  {'':<23s}  {s['sortie']}: {s['time_s'] / 60:.1f} min, "
                  f"{s['distance_m'] / 1000:.2f} km, {s['legs']} legs{items}{use}")
        least = report.get("fewest_possible_sorties")
        if least is not None:
            print(f"  {'fewest possible':<23s}  {least} (no cut of these legs into sorties, "
                  "in any order, needs fewer)")
        fewer = report.get("one_sortie_fewer")
        if fewer:
            print(f"  {'one sortie fewer':<23s}  needs {fewer['endurance_min']:.2f} min "
                  f"batteries at this reserve (its longest sortie "
                  f"{fewer['longest_s'] / 60:.2f} min)")
    elif "batteries" in report:
        print(f"  {'batteries':<23s}  {report['batteries']} ({args.endurance:g} min each)")
    if len(result.parts) > 1 and not sorties:
        print(f"  the survey is {len(result.parts)} separate flights: one mission file each")
    if explanation:
        print(explanation)
    for out in written:
        print(f"  wrote {out}")


def _run_serve(args: argparse.Namespace) -> int:
    try:
        from .server import serve
    except ImportError as e:
        if e.name and e.name.split(".")[0] in ("starlette", "uvicorn"):
            raise MissingExtra("boustro serve", "web") from None
        raise
    return serve(args.host, args.port, args.open)


def _run_batch(parser: argparse.ArgumentParser, argv: list[str]) -> int:
    """``batch``: its own options; the rest are ``plan``'s, checked once before any work."""
    args, rest = parser.parse_known_args(argv)
    parser.parse_args(["plan", "field.geojson", "-o", "field.geojson", *rest])
    try:
        from .batch import batch

        return batch(args, rest)
    except BoustroError as e:
        print(f"boustro: error: {error_message(e, parser)}", file=sys.stderr)
        return e.exit_code


def internal_message(e: Exception, where: str = "--debug shows where it happened") -> str:
    """What to say of an error that is no fault of the input: what it was, and what to do."""
    return (f"{type(e).__name__}: {e} (a fault in boustro, not in the input: please report it "
            f"with the input and the options; {where})")


def error_message(e: BoustroError, parser: argparse.ArgumentParser) -> str:
    """The one-line message of an error, a library parameter named by its flag."""
    if isinstance(e, InvalidSettings):
        return f"{_flag(e.option, parser)}: {e.problem}"
    return str(e)


#: Library parameters whose command-line flag is not ``--`` + the name with dashes.
FLAGS = {"kind": "--vehicle", "trigger_distance": "--front-overlap", "crs": "--crs",
         "overlap": "--sortie-overlap", "sensor_width": "--sensor", "sensor_height": "--sensor",
         "image_width": "--image", "image_height": "--image"}


def _flag(option: str, parser: argparse.ArgumentParser) -> str:
    """The command-line flag of a library parameter, for error messages."""
    if option.startswith("-") or option in FLAGS:
        return FLAGS.get(option, option)
    flag = "--" + option.replace("_", "-")
    known = {s for a in _all_actions(parser) for s in a.option_strings}
    return flag if flag in known else option


def _all_actions(parser: argparse.ArgumentParser):
    for a in parser._actions:
        yield a
        for sub in getattr(a, "choices", None).values() if isinstance(
                getattr(a, "choices", None), dict) else ():
            yield from _all_actions(sub)


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["batch"]:
        return _run_batch(parser, argv)
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    if args.command == "cameras":
        return _run_cameras()
    try:
        if args.command == "show":
            return _run_show(args)
        if args.command == "serve":
            return _run_serve(args)
        return _run_plan(args)
    except BoustroError as e:
        if getattr(args, "debug", False):
            raise
        print(f"boustro: error: {error_message(e, parser)}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("boustro: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # a bug of ours or of a library: said in one line, not a traceback
        if getattr(args, "debug", False):
            raise
        print(f"boustro: internal error: {internal_message(e)}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

"""The survey options as command-line flags, for the front ends that read argv (the command
and the batch): their definitions and help, the :class:`~boustro.app.SurveyOptions` they
give, and each option's flag for messages (:func:`flag_of`, :func:`error_message`)."""

from __future__ import annotations

import argparse
from dataclasses import fields

from .app import SurveyOptions
from .camera import DEFAULT_FRONT_OVERLAP, DEFAULT_SIDE_OVERLAP
from .errors import BoustroError, InvalidSettings, naming
from .errors import internal_message as _internal
from .sorties import AUTOPILOT_ITEMS


def add_plan_options(pl: argparse.ArgumentParser) -> None:
    """Every survey option of ``boustro plan`` (each a field of
    :class:`~boustro.app.SurveyOptions`), in ``--help``'s groups."""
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
    pl.add_argument("--angle", default="auto", metavar="DEG|auto|thorough|wind|fewest",
                    help="heading of the legs, degrees clockwise from north (0 = north-south "
                         "legs, 90 = east-west); 'wind': legs across the wind; 'fewest': the "
                         "fewest legs, no search; 'auto' "
                         "(default): the angle with the least estimated flight time in the "
                         "given wind (calm air if none); 'thorough': as auto, with more "
                         "candidate angles planned in full (about half as long again, and "
                         "closer to the quickest)")
    pl.add_argument("--directions", choices=("each-cell", "one"), default="each-cell",
                    help="each-cell (default): a cell, or an arm of one, swept along its own "
                         "direction where that flies faster (the plan in one direction is "
                         "kept where it is quicker); one: every leg at the one angle (a "
                         "uniform footprint)")
    _wind_options(pl)
    pl.add_argument("--crs", default="auto",
                    help="CRS of the input: auto (default: the file's metric CRS if it "
                         "declares one, else lon/lat), lonlat, local (already metres), or "
                         "any EPSG code / PROJ string")
    _flight_options(pl)
    pl.add_argument("--zones", default=None, metavar="FILE[:LAYER]",
                    help="exclusion zones from another file (or a layer of a GIS file), each "
                         "feature with its own margin if it has a margin attribute")
    pl.add_argument("--origin", default=None, metavar="LON,LAT",
                    help="with --crs local: the lon/lat of the local (0, 0), so that mission "
                         "files can say where to fly")
    _sortie_options(pl)
    _terrain_options(pl)
    _photo_options(pl)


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
    wd.add_argument("--vehicle", choices=("multirotor", "fixed-wing", "vtol"),
                    default="multirotor",
                    help="vtol: takes off and lands vertically, surveys as a fixed-wing")
    wd.add_argument("--turn-radius", type=float, default=None, metavar="M",
                    help="fixed-wing minimum turn radius, m (default: from a 30 degree bank)")
    wd.add_argument("--approach", type=float, default=200.0, metavar="M",
                    help="fixed-wing climb-out and final approach, straight out of and into "
                         "home, into the wind where one is given; a VTOL's transition "
                         "distance (default 200 m)")
    wd.add_argument("--approach-altitude", type=float, default=20.0, metavar="M",
                    help="fixed-wing height at the final approach's start, m above home "
                         "(default 20: a 5.7 degree glide over 200 m)")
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
def _photo_options(pl: argparse.ArgumentParser) -> None:
    """The photo options."""
    cam = pl.add_argument_group("photos")
    cam.add_argument("--edge-photos", action="store_true",
                     help="keep the camera on along each cell's whole zig-zag, turnarounds "
                          "and connections included (the field's edges seen by more photos)")
    cam.add_argument("--min-overlap", type=int, default=5, metavar="N",
                     help="photos each place the camera reaches should be seen by; fewer is "
                          "a warning naming where (default 5)")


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


def options_of(args: argparse.Namespace) -> SurveyOptions:
    """The survey options parsed from argv (``X,Y`` and ``LON,LAT`` text as pairs)."""
    given = {f.name: getattr(args, f.name) for f in fields(SurveyOptions) if hasattr(args, f.name)}
    for key in ("sensor", "image"):
        if given.get(key) is not None:
            given[key] = tuple(given[key])
    given["home"] = _pair("home", given.get("home"), "X,Y in the input's CRS")
    given["origin"] = _pair("origin", given.get("origin"), "LON,LAT in degrees")
    return SurveyOptions(**given)


def _pair(name: str, text: str | None, what: str) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise InvalidSettings(name, f"must be {what}, got {text!r}") from None
    return x, y


def internal_message(e: Exception, where: str = "--debug shows where it happened") -> str:
    """:func:`boustro.errors.internal_message`, by default pointing at ``--debug``."""
    return _internal(e, where)


def error_message(e: BoustroError, parser: argparse.ArgumentParser | None = None) -> str:
    """The one-line message of an error, every option it names spelled as its flag."""
    def spell(name: str) -> str:
        return flag_of(name, parser)

    if isinstance(e, InvalidSettings):
        return f"{spell(e.option)}: {naming(e.problem, spell)}"
    return naming(str(e), spell)


def spelled(text: str, parser: argparse.ArgumentParser | None = None) -> str:
    """A warning or note with every option it names spelled as its flag."""
    return naming(text, lambda name: flag_of(name, parser))


#: Library parameters whose command-line flag is not ``--`` + the name with dashes.
FLAGS = {"kind": "--vehicle", "trigger_distance": "--front-overlap", "crs": "--crs",
         "overlap": "--sortie-overlap", "sensor_width": "--sensor", "sensor_height": "--sensor",
         "image_width": "--image", "image_height": "--image"}


def flag_of(option: str, parser: argparse.ArgumentParser | None = None) -> str:
    """The command-line flag of a library parameter (``boundary_margin``:
    ``--boundary-margin``), for messages; the name itself where no flag has it."""
    if option.startswith("-") or option in FLAGS:
        return FLAGS.get(option, option)
    flag = "--" + option.replace("_", "-")
    return flag if flag in _known(parser) else option


def _known(parser: argparse.ArgumentParser | None) -> set[str]:
    if parser is None:
        parser = argparse.ArgumentParser(add_help=False)
        add_plan_options(parser)
        for flag in ("--report", "--terrain-profile", "--overlap-map", "--background",
                     "--layer", "--where", "--format", "--output"):
            parser.add_argument(flag)
    return {s for a in _all_actions(parser) for s in a.option_strings}


def _all_actions(parser: argparse.ArgumentParser):
    for a in parser._actions:
        yield a
        for sub in getattr(a, "choices", None).values() if isinstance(
                getattr(a, "choices", None), dict) else ():
            yield from _all_actions(sub)


__all__ = ["FLAGS", "NAVIGATION_OPTIONS", "add_plan_options", "error_message", "flag_of",
           "internal_message", "options_of", "spelled"]

"""``boustro plan``, ``show`` and ``cameras``: the command's own front end. It builds a
:class:`~boustro.app.SurveyRequest` from argv, has :mod:`boustro.app` plan and write it, and
prints the summary; errors are one line on stderr (:func:`boustro.argv.error_message`)."""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from .app import SurveyRequest, check_request, plan_survey, write_survey
from .argv import add_plan_options, options_of, spelled
from .camera import presets
from .errors import InputError
from .formats import FORMATS, read_rings
from .model import Plan
from .report import summary_table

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



def add_commands(sub) -> None:
    """The ``plan``, ``cameras`` and ``show`` commands and their options."""
    pl = sub.add_parser("plan", help="plan a survey of a region", description=DESCRIPTION,
                        epilog=PLAN_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    pl.add_argument("input", metavar="INPUT", help="region file (.geojson, .json, .wkt, .txt)")
    pl.add_argument("-o", "--output", metavar="OUT", action="append", required=True,
                    help="file to write, format by extension (see below); may repeat")
    pl.add_argument("--format", choices=FORMATS, default=None,
                    help="output format when the extension does not say")
    add_plan_options(pl)
    pl.add_argument("--layer", default=None, metavar="NAME",
                    help="the layer of a GIS file to plan (default: its first)")
    pl.add_argument("--where", default=None, metavar="SQL",
                    help="the features of a GIS layer to plan, e.g. \"name = 'north'\"")
    pl.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    pl.add_argument("--debug", action="store_true", help="show a traceback on errors")
    pl.add_argument("--background", metavar="TIF", default=None,
                    help="georeferenced image (GeoTIFF orthophoto) under .png/.svg pictures "
                         "(needs rasterio)")
    pl.add_argument("--report", metavar="FILE", default=None,
                    help="write the survey report (areas, clearances, time, photos, "
                         "batteries) as JSON")
    pl.add_argument("--terrain-profile", metavar="FILE", default=None,
                    help="with --dem: write the terrain profile along the path (.png or .svg)")
    pl.add_argument("--overlap-map", metavar="FILE", default=None,
                    help="with a camera: write the field coloured by how many photos see it "
                         "(.png or .svg)")
    sub.add_parser("cameras", help="list the camera presets")
    sh = sub.add_parser("show", help="draw a plan written earlier (.geojson) as .png/.svg/.html")
    sh.add_argument("plan", metavar="PLAN", help="a plan GeoJSON written by 'boustro plan'")
    sh.add_argument("-o", "--output", metavar="OUT", action="append", required=True)
    sh.add_argument("--background", metavar="TIF", default=None,
                    help="georeferenced image (GeoTIFF orthophoto) under the picture")


def run(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    """Run ``plan``, ``show`` or ``cameras``."""
    if args.command == "cameras":
        return _run_cameras()
    if args.command == "show":
        return _run_show(args)
    return _run_plan(args, parser)


def request_of(args: argparse.Namespace, rings=None) -> SurveyRequest:
    """The survey request of ``boustro plan``'s options (``rings``: already read)."""
    def path(value):
        return None if value is None else Path(value)

    return SurveyRequest(rings, options_of(args), tuple(Path(o) for o in args.output),
                         args.format, path(args.report), path(args.terrain_profile),
                         path(args.overlap_map), path(args.background))


def _run_plan(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    request = request_of(args)
    check_request(request)  # every option, before the input is read
    rings = read_rings(args.input, args.layer, args.where, args.crs)
    request = replace(request, rings=rings)
    show = sys.stderr.isatty() and not args.quiet

    def progress(done: int, total: int) -> None:
        if show:
            width = 30
            k = min(width, width * done // max(total, 1))
            print(f"\r  planning angles [{'#' * k}{'.' * (width - k)}] {done}", end="",
                  file=sys.stderr, flush=True)

    done = plan_survey(request, progress)
    if show:
        print("\r" + " " * 60 + "\r", end="", file=sys.stderr, flush=True)
    written, stale = write_survey(done, request)
    if not args.quiet:
        _print_result(args, parser, done.plan, done.report, written, done.explanation)
    if stale:
        # Even with -q: a pilot loading every NAME-*.plan from here would fly an old plan.
        one = len(stale) == 1
        print(f"boustro: warning: {', '.join(map(str, stale))} {'is' if one else 'are'} named "
              f"as this plan's missions but not written by it: delete {'it' if one else 'them'} "
              "before loading the missions", file=sys.stderr)
    return 0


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


def _run_cameras() -> int:
    for name, (cam, label, source) in presets().items():
        print(f"{name:24s} {label}")
        print(f"{'':24s} sensor {cam.sensor_width:g} x {cam.sensor_height:g} mm, focal "
              f"{cam.focal:g} mm, image {cam.image_width} x {cam.image_height} px")
        print(f"{'':24s} source: {source}")
    return 0


def _print_result(args: argparse.Namespace, parser: argparse.ArgumentParser, result: Plan,
                  report: dict, written: list[Path], explanation: str | None) -> None:
    for w in result.warnings:
        print(f"boustro: warning: {spelled(w, parser)}", file=sys.stderr)
    print(f"boustro: planned {args.input}")
    print(spelled(summary_table(result.summary()), parser))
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


__all__ = ["DESCRIPTION", "PLAN_EPILOG", "add_commands", "request_of", "run"]

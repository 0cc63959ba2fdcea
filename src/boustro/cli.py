"""The ``boustro`` command. The only module that prints; errors become one line on stderr
with exit code 2 (bad input or options) or 3 (a failed safety check)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from . import __version__
from .errors import BoustroError, InputError
from .formats import read_rings
from .formats.geojson import write_geojson
from .planner import north_of, plan, prepare_region
from .types import Plan, Settings

WRITERS = {".geojson": "geojson", ".json": "geojson"}

DESCRIPTION = """\
Plan a back-and-forth (boustrophedon) survey flight over a field or site that may be concave
and may hold exclusion zones (buildings, trees, pylons, ponds, no-fly areas). The path keeps
--margin metres from every zone and --boundary-margin metres inside the boundary, covers the
rest at --spacing metres between legs, and is checked independently before anything is written.
"""

PLAN_EPILOG = """\
input:
  GeoJSON (Polygon, MultiPolygon, Feature, FeatureCollection; lon/lat unless the file declares
  a metric CRS), WKT, or a .txt file of 'x y' blocks in metres. Holes of a polygon are
  exclusion zones; a feature with "kind": "exclusion" is a zone, optionally with its own
  "margin". Rings without a kind are sorted out by nesting: inside an odd number of rings =
  exclusion zone.

examples:
  boustro plan field.geojson -o plan.geojson --spacing 20 --margin 5
  boustro plan site.geojson -o plan.geojson --spacing 15 --margin 8 --angle 45
  boustro plan local.txt --crs local -o plan.geojson --spacing 10

exit codes: 0 planned; 2 bad input or options; 3 the safety check failed (nothing written).
"""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit code 2
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="boustro", description=DESCRIPTION,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"boustro {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    pl = sub.add_parser("plan", help="plan a survey of a region", description=DESCRIPTION,
                        epilog=PLAN_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    pl.add_argument("input", metavar="INPUT", help="region file (.geojson, .json, .wkt, .txt)")
    pl.add_argument("-o", "--output", metavar="OUT", action="append", required=True,
                    help="file to write, format by extension (.geojson); may repeat")
    pl.add_argument("--spacing", type=float, required=True, metavar="M",
                    help="distance between neighbouring legs, metres (the swath width)")
    pl.add_argument("--margin", type=float, default=5.0, metavar="M",
                    help="clearance from every exclusion zone, metres (default 5)")
    pl.add_argument("--boundary-margin", type=float, default=None, metavar="M",
                    help="clearance inside the boundary, metres (default: --margin)")
    pl.add_argument("--angle", type=float, default=None, metavar="DEG",
                    help="heading of the legs, degrees clockwise from north (0 = north-south "
                         "legs, 90 = east-west); default: along the long side (fewest legs)")
    pl.add_argument("--crs", default="auto",
                    help="CRS of the input: auto (default: the file's metric CRS if it "
                         "declares one, else lon/lat), lonlat, local (already metres), or "
                         "any EPSG code / PROJ string")
    pl.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    pl.add_argument("--debug", action="store_true", help="show a traceback on errors")
    return p


def _summary_table(p: Plan) -> str:
    s = p.summary()
    rows = [
        ("path length", f"{s['path_length_m']:.1f} m"),
        ("legs / turns", f"{s['legs']} / {s['turns']}"),
        ("cells (before merging)", f"{s['cells']} ({s['cells_before_merge']})"),
        ("flight parts", f"{s['parts']}"),
        ("coverage of free space", f"{100 * float(s['coverage']):.2f} %"),
        ("free / region area", f"{s['free_area_m2']:.0f} / {s['region_area_m2']:.0f} m2"),
        ("min clearance to zones", "-" if s["min_zone_clearance_m"] is None
         else f"{s['min_zone_clearance_m']:.2f} m (margin {s['margin_m']:g} m)"),
        ("min clearance to boundary", "-" if s["min_boundary_clearance_m"] is None
         else f"{s['min_boundary_clearance_m']:.2f} m (margin {s['boundary_margin_m']:g} m)"),
        ("sweep angle", f"{s['angle_deg']:.1f} deg (legs' heading)"),
        ("spacing", f"{s['spacing_m']:g} m"),
        ("safety check", str(s["self_check"])),
    ]
    w = max(len(k) for k, _ in rows)
    return "\n".join(f"  {k:<{w}}  {v}" for k, v in rows)


def _run_plan(args: argparse.Namespace) -> int:
    outputs = [Path(o) for o in args.output]
    for out in outputs:
        if out.suffix.lower() not in WRITERS:
            raise InputError(f"{out}: unknown output extension {out.suffix!r} "
                             f"(use {', '.join(sorted(WRITERS))})")
        if not out.parent.is_dir() and str(out.parent):
            raise InputError(f"{out}: the folder {out.parent} does not exist")
    settings = Settings(spacing=args.spacing, margin=args.margin,
                        boundary_margin=args.boundary_margin, angle=args.angle)
    region, frame = prepare_region(read_rings(args.input), args.crs)
    result = plan(region, settings, north=north_of(region, frame))
    for out in outputs:
        write_geojson(out, result, frame)
    if not args.quiet:
        for w in result.warnings:
            print(f"boustro: warning: {w}", file=sys.stderr)
        print(f"boustro: planned {args.input}")
        print(_summary_table(result))
        for out in outputs:
            print(f"  wrote {out}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return _run_plan(args)
    except BoustroError as e:
        if getattr(args, "debug", False):
            raise
        print(f"boustro: error: {e}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("boustro: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

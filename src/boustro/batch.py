"""``boustro batch``: plan every feature of a file, each field on its own, in a process pool
or on a Dask cluster, with one summary table.

Each feature is a field (its holes are its zones, as in ``plan``), named by ``--id-field`` or
by its index, except the zones: features with ``"kind": "exclusion"``, polygons without a kind
inside an odd number of others (as ``plan`` sorts them out by nesting) and the polygons of
``--zones FILE``. Each zone belongs to every field it lies in or touches, never becomes a field,
and the zones that touch no field are counted in one warning line. A repeated ``--id-field`` value
gets a suffix (``-2``, ``-3``), with a warning, and the rest of the batch goes on. A task
carries the field's features as GeoJSON text in the input's CRS and the command's
options, so it is the same work on a local process pool and on a ``dask.distributed`` cluster
(through the client's ``concurrent.futures`` executor). Results stream back as they finish,
with at most eight tasks per worker submitted and not yet collected, and only a small row kept
per field. One bad field never stops the batch: its message goes in the summary.
``--resume`` keeps the rows of fields already planned (from an earlier ``summary.csv``) and
plans only the others.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import sys
from collections.abc import Iterator
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from dataclasses import replace
from pathlib import Path

import numpy as np

from .app import SurveyOptions, SurveyRequest, check_request
from .argv import add_plan_options, error_message, internal_message, options_of
from .errors import BoustroError, InputError, MissingExtra

COLUMNS = ("id", "status", "error", "area_m2", "path_length_m", "estimated_time_s",
           "coverage", "sorties")
#: Output formats a batch may write per field, by name, with their extensions.
EXTENSIONS = {"geojson": ".geojson", "plan": ".plan", "waypoints": ".waypoints", "kml": ".kml",
              "csv": ".csv", "png": ".png", "svg": ".svg", "html": ".html",
              "dji": ".dji.kmz"}


def features(path: Path, id_field: str | None, layer: str | None = None,
             where: str | None = None, zones: list[dict] | None = None,
             warnings: list[str] | None = None) -> tuple[list[tuple[str, str]], str | None]:
    """The fields of a file as ``(id, GeoJSON text of the field's collection: the field and
    the zones that lie in or touch it)`` and the file's CRS (``None`` for lon/lat): GIS files
    through GDAL, GeoJSON directly. ``zones``: more zones as GeoJSON features in that CRS (see
    :func:`zone_features`); what is worth a warning is appended to ``warnings``."""
    from .formats.gdal import GDAL_EXTENSIONS

    if path.suffix.lower() in GDAL_EXTENSIONS:
        from .formats.gdal import layer_features

        feats, crs = layer_features(path, layer, where)
    elif path.suffix.lower() in (".geojson", ".json"):
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise InputError(f"{path}: cannot be read as GeoJSON ({e})") from None
        feats = doc.get("features") if isinstance(doc, dict) else None
        if not isinstance(feats, list):
            raise InputError(f"{path}: a batch reads a FeatureCollection, one field per feature")
        crs = doc.get("crs_proj4") or ((doc.get("crs") or {}).get("properties") or {}).get("name")
    else:
        raise InputError(f"{path}: a batch reads GeoJSON or, with boustro[gis], GIS files")
    warnings = [] if warnings is None else warnings
    fields, belongs = _roles(feats, zones or [], warnings)
    out, seen, repeated = [], set(), []
    for k in fields:
        props = (feats[k] or {}).get("properties") or {}
        fid = str(props.get(id_field, "")) if id_field else str(k)
        if id_field and id_field not in props:
            raise InputError(f"{path}: feature {k} has no {id_field!r} (--id-field)")
        if fid in seen:
            n = 2
            while f"{fid}-{n}" in seen:
                n += 1
            repeated.append(f"feature {k} ({fid!r} -> {fid}-{n!s})")
            fid = f"{fid}-{n}"
        seen.add(fid)
        doc = {"type": "FeatureCollection", "features": [feats[k], *belongs[k]]}
        if crs:
            doc["crs_proj4"] = crs
        out.append((fid, json.dumps(doc)))
    if repeated:
        warnings.append(f"{path}: --id-field {id_field!r} repeats; renamed "
                        f"{', '.join(repeated)}")
    return out, crs


def _roles(feats: list, extra: list[dict], warnings: list[str]) -> tuple[list[int], dict]:
    """Which features are fields (indices, in order) and, per field, the zone features (and
    islands in them) that belong to it: those it holds or touches. A polygon without a kind
    inside an odd number of others is a zone, inside an even number an island surveyed with
    the field around it, as ``plan`` sorts rings out by nesting."""
    import shapely
    from shapely.geometry import shape

    from .region import EXCLUSION_KINDS

    def geom(f):
        try:
            g = shape((f or {}).get("geometry"))
            return g if g.geom_type in ("Polygon", "MultiPolygon") and g.is_valid else None
        except Exception:  # a field that cannot be read: its own row says why
            return None

    def kind(f) -> str:
        return str(((f or {}).get("properties") or {}).get("kind") or "").strip().lower()

    shapes = [geom(f) for f in feats]
    plain = [k for k, f in enumerate(feats) if not kind(f) and shapes[k] is not None]
    inside: dict[int, list[int]] = {k: [] for k in plain}
    if plain:  # each plain polygon's containers (an R-tree query, not every pair)
        geoms = [shapes[k] for k in plain]
        inner, outer = shapely.STRtree(geoms).query(geoms, predicate="within")
        for i, j in zip(inner.tolist(), outer.tolist(), strict=True):
            if i != j:
                inside[plain[i]].append(plain[j])
    zones = [(f, shapes[k]) for k, f in enumerate(feats)
             if kind(f) in EXCLUSION_KINDS and shapes[k] is not None]
    zones += [(f, geom(f)) for f in extra]
    fields = [k for k, f in enumerate(feats) if kind(f) not in EXCLUSION_KINDS
              and not inside.get(k)]
    belongs: dict[int, list] = {k: [] for k in fields}
    for k in plain:  # a nested polygon goes to the outermost field holding it
        if inside[k]:
            outer = min(inside[k], key=lambda j: len(inside[j]))
            if outer in belongs:
                belongs[outer].append(feats[k])
    tree_geoms = [shapes[k] if shapes[k] is not None else shapely.Point() for k in fields]
    tree = shapely.STRtree(tree_geoms)
    alone = 0
    for f, g in zones:
        hits = [fields[i] for i in tree.query(g, predicate="intersects")] if g is not None else []
        for k in hits:
            belongs[k].append(f)
        alone += not hits
    if alone:
        warnings.append(f"{alone} zone{'s' if alone > 1 else ''} lie in or touch no field "
                        "(left out)")
    return fields, belongs


def zone_features(spec: str, crs: str | None) -> list[dict]:
    """The polygons of ``--zones FILE[:LAYER]`` as ``kind: exclusion`` GeoJSON features in the
    batch file's CRS (``crs``; ``None`` for lon/lat), each with its own margin."""
    from .formats import read_rings
    from .geo import LONLAT, transformer

    path, _, layer = spec.partition(":") if not Path(spec).exists() else (spec, "", "")
    rings = read_rings(path, layer or None)
    if "local" in (rings.crs, crs) and rings.crs != crs:
        raise InputError(f"{path}: the zones are in local metres and the fields are not, or "
                         "the other way round (--zones)")
    convert = None if rings.crs == crs else transformer(rings.crs or LONLAT,
                                                        crs or LONLAT).transform
    groups: dict[object, list] = {}
    for k, r in enumerate(rings.rings):
        groups.setdefault(r.group if r.group is not None else f"ring {k}", []).append(r)
    out = []
    for members in groups.values():
        polys = []
        for r in members:
            c = np.asarray(r.coords, float)[:, :2]
            if convert is not None:
                c = np.column_stack(convert(c[:, 0], c[:, 1]))
            polys.append([*c.tolist(), c[0].tolist()])
        outer = next(r for r in members if not r.hole)
        props = {"kind": "exclusion", "name": outer.label}
        if outer.margin is not None:
            props["margin"] = outer.margin
        holes = [p for r, p in zip(members, polys, strict=True) if r.hole]
        shell = polys[members.index(outer)]
        out.append({"type": "Feature", "properties": props,
                    "geometry": {"type": "Polygon", "coordinates": [shell, *holes]}})
    return out


def safe_name(fid: str) -> str:
    """A field id as a file name."""
    return re.sub(r"[^A-Za-z0-9._-]+", "_", fid).strip("._") or "field"


def plan_one(task: tuple[str, int, str, SurveyOptions, str, list[str]]) -> dict:
    """Plan one field (in a worker): its row of the summary."""
    fid, index, text, options, outdir, formats = task
    from .app import SurveyRequest, plan_survey, write_survey
    from .formats.geojson import parse_geojson

    row: dict = {"id": fid, "status": "error", "error": ""}
    try:
        name = safe_name(fid)
        outs = tuple(Path(outdir) / f"{name}{EXTENSIONS[f]}" for f in formats)
        request = SurveyRequest(parse_geojson(text, f"field {fid}"), options, outs)
        done = plan_survey(request)
        write_survey(done, request)
    except BoustroError as e:
        # The field was read on its own: its messages say "feature 0"; the file's index is k.
        row["error"] = error_message(e).replace("feature 0", f"feature {index}", 1)
        return row
    except Exception as e:  # one field's fault of ours must not stop the others
        row["error"] = "internal error: " + internal_message(
            e, "boustro plan --debug on the field alone shows where it happened")
        return row
    s = done.plan.summary()
    row.update(status="planned", area_m2=s["region_area_m2"], path_length_m=s["path_length_m"],
               estimated_time_s=s.get("estimated_time_s"), coverage=s["coverage"],
               sorties=len(s["sorties"]) if "sorties" in s else 1)
    return row


def run(tasks, executor: Executor, total: int, window: int = 16,
        progress=None) -> Iterator[dict]:
    """Rows as the tasks (an iterable) finish, in any order, with at most ``window`` tasks
    submitted and not yet collected: a batch of any size holds a bounded number of fields in
    flight (on a Dask cluster too)."""
    pending = iter(tasks)
    running = set()
    done = 0
    for task in pending:
        running.add(executor.submit(plan_one, task))
        if len(running) >= window:
            break
    while running:
        finished = next(as_completed(running))
        running.discard(finished)
        nxt = next(pending, None)
        if nxt is not None:
            running.add(executor.submit(plan_one, nxt))
        done += 1
        if progress is not None:
            progress(done, total)
        yield finished.result()


def _done(outdir: Path) -> dict[str, dict]:
    path = outdir / "summary.csv"
    if not path.exists():
        return {}
    with path.open(newline="", encoding="utf-8") as f:
        return {r["id"]: r for r in csv.DictReader(f) if r["status"] == "planned"}


def add_command(sub) -> None:
    """The ``batch`` command's own options (``plan``'s survey options apply to each field)."""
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


def command(args: argparse.Namespace, rest: list[str], parser: argparse.ArgumentParser) -> int:
    """``boustro batch``: its own options ``args``; ``rest`` are the survey options for every
    field, parsed and checked once before any work (an unknown one is an error naming it)."""
    options = argparse.ArgumentParser(prog="boustro batch", add_help=False)
    options.error = parser.error  # type: ignore[method-assign]  # one line, exit code 2
    add_plan_options(options)
    parsed, unknown = options.parse_known_args(rest)
    if unknown:
        parser.error(f"unrecognized arguments: {' '.join(unknown)}")
    survey = options_of(parsed)
    check_request(SurveyRequest(None, replace(survey, zones=None)))
    return batch(args, survey)


def batch(args: argparse.Namespace, options: SurveyOptions) -> int:
    """The ``batch`` command: plan, write per-field files and the summary; exit 0 if any
    field planned, 1 if none did. ``options.zones`` are given to the fields they touch."""
    src, outdir = Path(args.input), Path(args.output)
    if not src.exists():
        raise InputError(f"{src}: no such file")
    formats = [f.strip() for f in args.formats.split(",") if f.strip()]
    unknown = [f for f in formats if f not in EXTENSIONS]
    if unknown or not formats:
        raise InputError(f"--formats: unknown {', '.join(unknown) or '(none)'} (use "
                         f"{', '.join(EXTENSIONS)})")
    zones_spec, options = options.zones, replace(options, zones=None)
    crs_of = None
    warnings: list[str] = []
    if zones_spec is not None:
        _, crs_of = features(src, None, args.layer, args.where, [], [])
    zones = zone_features(zones_spec, crs_of) if zones_spec is not None else []
    outdir.mkdir(parents=True, exist_ok=True)
    fields, crs = features(src, args.id_field, args.layer, args.where, zones, warnings)
    for w in warnings:
        print(f"boustro: warning: {w}", file=sys.stderr)
    kept = _done(outdir) if args.resume else {}
    todo = [k for k, (fid, _) in enumerate(fields) if fid not in kept]
    tasks = ((fields[k][0], k, fields[k][1], options, str(outdir), formats) for k in todo)
    show = sys.stderr.isatty() and not args.quiet

    def progress(done: int, total: int) -> None:
        if show:
            k = 30 * done // max(total, 1)
            print(f"\r  fields [{'#' * k}{'.' * (30 - k)}] {done}/{total}", end="",
                  file=sys.stderr, flush=True)

    rows = dict(kept)
    with _executor(args) as ex:
        for row in run(tasks, ex, len(todo), window=8 * (args.workers or os.cpu_count() or 1),
                       progress=progress):
            rows[row["id"]] = row
    if show:
        print(file=sys.stderr)
    order = [fid for fid, _ in fields]
    _write_summary(outdir, [rows[f] for f in order if f in rows])
    _write_gpkg(outdir, fields, rows, crs)
    planned = sum(1 for r in rows.values() if r["status"] == "planned")
    if not args.quiet:
        print(f"boustro: {planned} of {len(order)} fields planned "
              f"({len(kept)} kept from an earlier run); summary in {outdir / 'summary.csv'}")
    return 0 if planned else 1


class _executor:
    """A process pool on all cores (or ``--workers``), or a Dask cluster's executor."""

    def __init__(self, args: argparse.Namespace) -> None:
        self.args, self.client = args, None

    def __enter__(self) -> Executor:
        if self.args.scheduler:
            try:
                from dask.distributed import Client
            except ImportError:
                raise MissingExtra("boustro batch --scheduler", "dask") from None
            try:
                self.client = Client(self.args.scheduler, timeout=10)
            except OSError as e:
                raise InputError(f"--scheduler: cannot reach {self.args.scheduler} ({e})") \
                    from None
            self.pool = self.client.get_executor()
        else:
            self.pool = ProcessPoolExecutor(max_workers=self.args.workers or os.cpu_count())
        return self.pool

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            self.client.close()
        else:
            self.pool.shutdown()


def _write_summary(outdir: Path, rows: list[dict]) -> None:
    from .formats import atomic_write

    def write(tmp: Path) -> None:
        with tmp.open("w", newline="", encoding="utf-8") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
            w.writeheader()
            for r in rows:
                w.writerow({c: r.get(c, "") for c in COLUMNS})

    atomic_write(outdir / "summary.csv", write)


def _write_gpkg(outdir: Path, fields: list[tuple[str, str]], rows: dict, crs) -> None:
    """``summary.gpkg``: the summary with each field's geometry (with the GIS extra)."""
    try:
        import numpy as np
        import pyogrio.raw
        import shapely
        from shapely.geometry import shape
    except ImportError:
        return
    geoms, cols = [], {c: [] for c in COLUMNS}
    for fid, text in fields:
        if fid not in rows:
            continue
        g = json.loads(text)["features"][0].get("geometry")
        geoms.append(shapely.to_wkb(shape(g)) if g else None)
        for c in COLUMNS:
            v = rows[fid].get(c, "")
            cols[c].append("" if v is None else str(v))
    target = outdir / "summary.gpkg"
    target.unlink(missing_ok=True)
    pyogrio.raw.write(target, np.array(geoms, dtype=object),
                      [np.array(cols[c], dtype=object) for c in COLUMNS], list(COLUMNS),
                      layer="summary", driver="GPKG", geometry_type="Unknown",
                      crs=crs or "EPSG:4326")


__all__ = ["COLUMNS", "EXTENSIONS", "add_command", "batch", "command", "features", "plan_one",
           "run", "safe_name", "zone_features"]

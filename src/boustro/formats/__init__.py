"""File formats: one module per format, reader and writer side by side.

Readers return :class:`Rings`: the rings as written, in the file's CRS, with labels that name
each ring the way a user finds it in the file. Writers take a plan and a
:class:`~boustro.geo.GeoFrame` and write atomically (temporary file, then rename).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from ..files import atomic_write
from ..region import Rings

READERS = {".geojson": "geojson", ".json": "geojson", ".wkt": "wkt", ".txt": "blocks",
           ".kml": "kml", ".kmz": "kmz"}

#: Output formats by name, and the extensions that choose them.
WRITERS = {".geojson": "geojson", ".json": "geojson", ".plan": "qgc-plan",
           ".waypoints": "waypoints", ".kml": "kml", ".kmz": "kmz", ".csv": "csv",
           ".png": "png", ".svg": "svg", ".html": "html"}
FORMATS = ("geojson", "qgc-plan", "waypoints", "kml", "kmz", "csv", "dji-wpml", "png", "svg",
           "html")
#: Formats that hold a mission (one file per flight part, altitude needed).
MISSION_FORMATS = frozenset({"qgc-plan", "waypoints", "csv", "dji-wpml"})


def format_of(path: str | Path, fmt: str | None = None) -> str:
    """The output format for ``path``: ``fmt`` if given, else by extension (``.dji.kmz`` is a
    DJI WPML mission, a plain ``.kmz`` zipped KML)."""
    if fmt:
        if fmt not in FORMATS:
            raise InputError(f"`format`: unknown format {fmt!r} (use {', '.join(FORMATS)})")
        return fmt
    name = Path(path).name.lower()
    if name.endswith(".dji.kmz") or name.endswith(".wpml.kmz"):
        return "dji-wpml"
    kind = WRITERS.get(Path(path).suffix.lower())
    if kind is None:
        raise InputError(f"{path}: unknown output extension {Path(path).suffix!r} (use "
                         f"{', '.join(sorted(WRITERS))}, .dji.kmz, or `format`)")
    return kind


def _stem_suffix(p: Path) -> tuple[str, str]:
    suffix = "".join(p.suffixes[-2:]) if p.name.lower().endswith(".dji.kmz") else p.suffix
    return p.name[: len(p.name) - len(suffix)], suffix


def part_paths(path: str | Path, parts: int) -> list[Path]:
    """``NAME.ext`` for one part; ``NAME-1.ext``, ``NAME-2.ext``, ... for several."""
    p = Path(path)
    if parts <= 1:
        return [p]
    stem, suffix = _stem_suffix(p)
    return [p.with_name(f"{stem}-{i}{suffix}") for i in range(1, parts + 1)]


def stale_parts(path: str | Path, written: list[Path]) -> list[Path]:
    """Files beside ``path`` named as its parts would be (``NAME.ext``, ``NAME-<n>.ext``) that
    are not among ``written``: left by an earlier plan with more (or fewer) flights, so not
    part of this one. In part order, ``NAME.ext`` first."""
    p = Path(path)
    stem, suffix = _stem_suffix(p)
    ours = {w.resolve() for w in written}
    found = []
    if p.parent.is_dir():
        for f in p.parent.iterdir():
            number = f.name[len(stem) + 1: len(f.name) - len(suffix)] if (
                f.name.startswith(f"{stem}-") and f.name.endswith(suffix)) else None
            if (f.name == p.name or (number and number.isdigit())) and f.is_file() \
                    and f.resolve() not in ours:
                found.append((0 if f.name == p.name else int(number), f))
    return [f for _, f in sorted(found)]


def write_output(path: str | Path, plan, frame, mission=None, fmt: str | None = None,
                 north: float = 0.0, background: str | Path | None = None) -> list[Path]:
    """Write the plan to ``path`` in its format; returns the files written (one per flight part
    for mission formats)."""
    kind = format_of(path, fmt)
    if not plan.check.ok:
        from ..errors import SafetyCheckFailed

        raise SafetyCheckFailed("refusing to write a plan that did not pass the safety check: "
                                + "; ".join(plan.check.failures))
    if kind == "geojson":
        from .geojson import write_geojson

        write_geojson(path, plan, frame)
        return [Path(path)]
    if kind in ("png", "svg", "html"):
        from ..render import layers_of, load_background, write_picture

        bg = load_background(background, frame.local) if background and kind != "html" else None
        write_picture(layers_of(plan, north, frame.local), path,
                      frame.to_lonlat if frame.placed else None, bg)
        return [Path(path)]
    if kind in ("kml", "kmz"):
        from .kml import write_kml

        write_kml(path, plan, frame)
        return [Path(path)]
    from ..mission import checked_items

    parts = checked_items(plan, mission)
    paths = part_paths(path, len(parts))
    for items, target in zip(parts, paths, strict=True):
        if kind == "qgc-plan":
            from .qgc_plan import write_plan

            write_plan(target, plan, items, frame, mission)
        elif kind == "waypoints":
            from .waypoints import write_waypoints

            write_waypoints(target, items, frame)
        elif kind == "csv":
            from .waypoint_csv import write_csv

            write_csv(target, items, frame)
        else:
            from .wpml import write_wpml

            write_wpml(target, items, frame, mission)
    return paths


def read_rings(path: str | Path, layer: str | None = None, where: str | None = None,
               crs: str | None = None) -> Rings:
    """Read the rings of a region file, chosen by extension (.geojson/.json, .wkt, .kml,
    .kmz, .txt; with the ``gis`` extra, GIS files through GDAL: .shp, .gpkg, .gml, .fgb,
    ..., and GeoJSON and KML through GDAL too, boustro's own readers saying what is wrong
    where GDAL cannot read them). ``layer`` and ``where`` pick a GIS file's layer and
    features; ``crs`` is what the caller will assume for a GIS layer that declares none."""
    from .gdal import GDAL_EXTENSIONS, read_gdal

    p = Path(path)
    if not p.exists():
        raise InputError(f"{p}: no such file")
    if p.suffix.lower() in GDAL_EXTENSIONS or (p.is_dir() and p.suffix.lower() == ".gdb"):
        return read_gdal(p, layer, where, crs)
    if layer is not None or where is not None:
        raise InputError(f"{p}: `layer` and `where` are for GIS files (.shp, .gpkg, ...)")
    if p.is_dir():
        raise InputError(f"{p}: is a folder, not a region file")
    kind = READERS.get(p.suffix.lower())
    if kind is None:
        raise InputError(
            f"{p}: unknown input extension {p.suffix!r} (use .geojson, .json, .wkt, .kml, "
            ".kmz, .txt, or with boustro[gis] .shp, .gpkg, .gml, .fgb, .geojsonl)"
        )
    from .gdal import available

    if kind in ("kml", "kmz"):
        from .gdal import read_kml
        from .kml import parse_kml, read_kmz

        found = read_kml(p) if available() else None
        if found is not None:
            return found
        try:
            data = p.read_bytes()
        except OSError as e:
            raise InputError(f"{p}: cannot be read ({e})") from None
        return read_kmz(data, str(p)) if kind == "kmz" else parse_kml(data, str(p))
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{p}: cannot be read ({e})") from None
    if kind == "geojson":
        from .gdal import read_geojson
        from .geojson import parse_geojson

        found = read_geojson(p, text) if available() else None
        return found if found is not None else parse_geojson(text, str(p))
    if kind == "wkt":
        from .wkt import parse_wkt

        return parse_wkt(text, str(p))
    from .blocks import parse_blocks

    return parse_blocks(text, str(p))


__all__ = ["FORMATS", "MISSION_FORMATS", "READERS", "WRITERS", "Rings", "atomic_write",
           "format_of", "part_paths", "read_rings", "stale_parts", "write_output"]

"""GeoJSON: region input (Polygon, MultiPolygon, LineString rings; Feature, FeatureCollection)
and plan output (a FeatureCollection in the input's CRS with a summary under ``properties``).

Input rules: holes of a polygon are exclusion zones; a feature with ``"kind": "exclusion"`` is
a zone (with its own ``"margin"`` in metres if given) and ``"kind": "boundary"`` an area to
survey; a Point with ``"kind": "home"`` is the launch point; a polygon with ``"kind":
"airspace"`` is where the whole flight must stay (as ``--airspace`` gives it); rings of
features without a kind are classified by nesting parity.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InputError, InvalidRegion
from ..files import atomic_write
from ..geo import GeoFrame
from ..model import Plan
from ..photos import LEVELS
from ..region import RawRing, Rings


def _coords(value: Any, where: str) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidRegion("coordinates are not a list of [x, y] numbers", ring=where) from None
    if a.ndim != 2 or a.shape[1] < 2:
        raise InvalidRegion("coordinates are not a list of [x, y] positions", ring=where)
    return a[:, :2]


def _crs_of(doc: dict) -> str | None:
    if isinstance(doc.get("crs_proj4"), str):
        return doc["crs_proj4"]
    crs = doc.get("crs")
    if isinstance(crs, dict):
        name = (crs.get("properties") or {}).get("name")
        if isinstance(name, str) and not any(k in name.upper() for k in ("CRS84", "4326")):
            return name
    return None


def parse_geojson(text: str, name: str) -> Rings:
    """Rings of a GeoJSON document (see the module docstring for the rules)."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise InputError(f"{name}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") \
            from None
    if not isinstance(doc, dict) or "type" not in doc:
        raise InputError(f"{name}: not a GeoJSON object (no \"type\")")
    t = doc["type"]
    if t == "FeatureCollection":
        features = doc.get("features")
        if not isinstance(features, list):
            raise InputError(f"{name}: FeatureCollection without a \"features\" list")
    elif t == "Feature":
        features = [doc]
    else:
        features = [{"type": "Feature", "properties": {}, "geometry": doc}]
    rings: list[RawRing] = []
    warnings: list[str] = []
    homes: list[tuple[float, float]] = []
    airspace: list[np.ndarray] = []
    group = 0
    for fi, feat in enumerate(features):
        if not isinstance(feat, dict):
            raise InputError(f"{name}: feature {fi} is not an object")
        props = feat.get("properties") or {}
        label = f"feature {fi}"
        if isinstance(props.get("name"), str):
            label += f" ({props['name']})"
        kind = props.get("kind")
        if kind is not None and not isinstance(kind, str):
            raise InvalidRegion(f"\"kind\" must be a string, got {kind!r}", ring=label)
        margin = props.get("margin")
        if margin is not None:
            ok = isinstance(margin, int | float) and not isinstance(margin, bool)
            if not ok or not math.isfinite(margin) or margin < 0:
                raise InvalidRegion(f"\"margin\" must be a number of metres >= 0, got {margin!r}",
                                    ring=label)
            margin = float(margin)
        geom = feat.get("geometry")
        if geom is None:
            warnings.append(f"{name}: {label} has no geometry; ignored")
            continue
        if isinstance(kind, str) and kind.strip().lower() == "home":
            homes.append(_home_point(geom, f"{name}: {label}"))
            continue
        if isinstance(kind, str) and kind.strip().lower() == "airspace":
            airspace += _outer_rings(geom, f"{name}: {label}")
            continue
        before = len(rings)
        group = _add_geometry(geom, label, kind, margin, rings, group)
        if len(rings) == before:
            warnings.append(f"{name}: {label} ({geom.get('type')}) holds no ring; ignored")
    if not rings:
        raise InputError(f"{name}: no Polygon, MultiPolygon or LineString ring in the file")
    if len(homes) > 1:
        raise InputError(f"{name}: {len(homes)} features of kind \"home\"; a flight has one "
                         "launch point")
    return Rings(tuple(rings), _crs_of(doc), tuple(warnings), homes[0] if homes else None,
                 tuple(airspace))


def _outer_rings(geom: Any, where: str) -> list[np.ndarray]:
    """The outer rings of a ``"kind": "airspace"`` feature, which must be a Polygon or a
    MultiPolygon (its holes are not kept: an airspace is where the aircraft may fly)."""
    t = geom.get("type") if isinstance(geom, dict) else None
    if t not in ("Polygon", "MultiPolygon"):
        raise InputError(f"{where}: a feature of kind \"airspace\" must be a Polygon or a "
                         "MultiPolygon")
    polys = [geom.get("coordinates")] if t == "Polygon" else list(geom.get("coordinates") or [])
    out = []
    for k, poly in enumerate(polys):
        if not poly:
            raise InputError(f"{where}: airspace polygon {k} has no ring")
        ring = _coords(poly[0], f"{where}, polygon {k}")
        if len(ring) < 4 or not np.all(np.isfinite(ring)):
            raise InputError(f"{where}: airspace polygon {k} needs at least 3 finite vertices")
        out.append(ring)
    return out


def _home_point(geom: Any, where: str) -> tuple[float, float]:
    """The position of a ``"kind": "home"`` feature, which must be a Point."""
    if not isinstance(geom, dict) or geom.get("type") != "Point":
        raise InputError(f"{where}: a feature of kind \"home\" must be a Point")
    c = geom.get("coordinates")
    try:
        x, y = float(c[0]), float(c[1])
    except (TypeError, ValueError, IndexError):
        raise InputError(f"{where}: the home Point has no [x, y] coordinates") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InputError(f"{where}: the home Point's coordinates are not finite")
    return x, y


def _add_geometry(geom: Any, label: str, kind: str | None, margin: float | None,
                  rings: list[RawRing], group: int) -> int:
    if not isinstance(geom, dict):
        raise InvalidRegion("geometry is not an object", ring=label)
    t = geom.get("type")
    coords = geom.get("coordinates")
    if t == "GeometryCollection":
        for k, g in enumerate(geom.get("geometries") or []):
            group = _add_geometry(g, f"{label}, geometry {k}", kind, margin, rings, group)
        return group
    if t in ("Polygon", "MultiPolygon"):
        polys = [coords] if t == "Polygon" else coords
        if not isinstance(polys, list):
            raise InvalidRegion(f"{t} without coordinates", ring=label)
        for k, poly in enumerate(polys):
            where = label if t == "Polygon" else f"{label}, polygon {k}"
            if not isinstance(poly, list) or not poly:
                raise InvalidRegion("polygon without rings", ring=where)
            for j, ring in enumerate(poly):
                what = "outer" if j == 0 else f"hole {j}"
                rings.append(RawRing(_coords(ring, f"{where}, ring {j}"),
                                     f"{where}, ring {j} ({what})", kind=kind, group=group,
                                     hole=j > 0, margin=margin))
            group += 1
        return group
    if t in ("LineString", "MultiLineString"):
        # Mirrors the Polygon branch on purpose (one ring per line, no holes): folding the two
        # would hide which labels and roles each geometry type gives its rings.
        lines = [coords] if t == "LineString" else coords
        if not isinstance(lines, list):
            raise InvalidRegion(f"{t} without coordinates", ring=label)
        for k, line in enumerate(lines):
            where = label if t == "LineString" else f"{label}, line {k}"
            rings.append(RawRing(_coords(line, where), where, kind=kind, group=group,
                                 margin=margin))
            group += 1
        return group
    return group


def _ring_coords(frame: GeoFrame, pts: np.ndarray) -> list[list[float]]:
    a = frame.to_source(np.asarray(pts)[:, :2])
    if len(a) and not np.array_equal(a[0], a[-1]):
        a = np.vstack([a, a[:1]])
    return np.round(a, 9).tolist()


def _line_coords(frame: GeoFrame, pts: np.ndarray) -> list[list[float]]:
    return np.round(frame.to_source(np.asarray(pts)[:, :2]), 9).tolist()


def _linestring(frame: GeoFrame, pts: np.ndarray) -> dict:
    return {"type": "LineString", "coordinates": _line_coords(frame, pts)}


def _polygon(frame: GeoFrame, poly) -> dict:
    """A Polygon, or a MultiPolygon (a fixed-wing's cell: the ground its lines see)."""
    if poly.geom_type != "Polygon":
        return {"type": "MultiPolygon", "coordinates": [
            _polygon(frame, p)["coordinates"] for p in getattr(poly, "geoms", [])
            if p.geom_type == "Polygon"]}
    rings = [poly.exterior, *poly.interiors]
    return {"type": "Polygon",
            "coordinates": [_ring_coords(frame, np.asarray(r.coords)) for r in rings]}


def _feature(geometry: dict, **props: Any) -> dict:
    return {"type": "Feature", "properties": props, "geometry": geometry}


def plan_to_geojson(plan: Plan, frame: GeoFrame) -> dict:
    """The plan as a GeoJSON FeatureCollection in the frame's source CRS.

    Features carry ``properties.kind``: ``path`` (one LineString per flight part, in flight
    order: from home and back to it when a launch point is given), ``leg``, ``connection``,
    ``transition``/``transit``, ``home_transit``, ``home`` (the launch point), ``rtl_unsafe``
    (where a straight return to launch crosses a zone's margin), ``overlap`` (with a camera:
    the field by how many ``photos`` see it, ``at_least`` on the top class), ``cell``,
    ``free_space``,
    ``boundary`` and ``exclusion``; the summary sits under the collection's ``properties``.
    When the survey is cut into sorties, each flight part is one and its features carry
    ``sortie`` (from 1) too.
    """
    feats: list[dict] = []
    # With sorties (battery-sized flights) every flight part is one: it says so as well.
    sortie = (lambda k: {"sortie": k + 1}) if any(
        k == "sorties" for k, _ in plan.info) else (lambda k: {})
    for i, part in enumerate(plan.parts):
        feats.append(_feature(_linestring(frame, part), kind="path", part=i + 1, **sortie(i)))
    for leg in plan.legs:
        feats.append(_feature(
            _linestring(frame, leg.points),
            kind="leg", cell=leg.cell, index=leg.index, part=leg.part + 1,
            length_m=round(leg.length, 3), **sortie(leg.part)))
    for piece in plan.pieces:
        feats.append(_feature(_linestring(frame, piece.coords), kind=piece.kind,
                              part=piece.part + 1, length_m=round(piece.length, 3),
                              **sortie(piece.part)))
    for cell in plan.cells:
        if cell.polygon.is_empty:
            continue
        feats.append(_feature(_polygon(frame, cell.polygon), kind="cell", index=cell.index,
                              legs=cell.leg_count, **({} if cell.angle is None else {
                                  "angle_deg": cell.angle})))
    for stretch in plan.rtl_unsafe:
        if len(stretch) >= 2:
            feats.append(_feature(_linestring(frame, stretch), kind="rtl_unsafe"))
    for photos, area in plan.overlap:
        for poly in area.geoms:
            feats.append(_feature(_polygon(frame, poly), kind="overlap", photos=photos,
                                  at_least=photos == max(LEVELS)))
    if plan.launch is not None:
        (x, y), = frame.to_source(np.array([plan.launch.home]))
        feats.append(_feature({"type": "Point", "coordinates": [round(float(x), 9),
                                                                round(float(y), 9)]},
                              kind="home", finish=plan.launch.finish))
    for poly in plan.free_space.geoms:
        feats.append(_feature(_polygon(frame, poly), kind="free_space"))
    for b in plan.region.boundaries:
        feats.append(_feature({"type": "Polygon", "coordinates": [_ring_coords(frame, b.coords)]},
                              kind="boundary", source=b.label))
    for z in plan.region.zones:
        m = plan.settings.margin if z.margin is None else z.margin
        feats.append(_feature(_polygon(frame, z.polygon), kind="exclusion", source=z.ring.label,
                              margin=m))
    doc: dict[str, Any] = {"type": "FeatureCollection", "properties": plan.summary(),
                           "features": feats}
    if frame.source != "EPSG:4326":
        doc["crs_proj4"] = frame.source
        # The 2008 GeoJSON CRS member as well: GDAL (QGIS, ogr2ogr) reads it and not ours.
        doc["crs"] = {"type": "name", "properties": {"name": frame.source}}
    return doc


def write_geojson(path: str | Path, plan: Plan, frame: GeoFrame) -> None:
    doc = plan_to_geojson(plan, frame)
    atomic_write(path, lambda tmp: tmp.write_text(json.dumps(doc, indent=1), encoding="utf-8"))


__all__ = ["parse_geojson", "plan_to_geojson", "write_geojson"]

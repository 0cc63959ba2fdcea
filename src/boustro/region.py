"""Rings to region: classify, orient, clean and validate the rings of the input.

Input is a list of :class:`RawRing` in planning metres (any orientation, closed or not). Rings
whose role the input states (``kind`` = ``"boundary"`` or ``"exclusion"``) keep it; every other
ring is classified by nesting parity: a ring inside an even number of other rings (0, 2, ...)
bounds area to survey (a field, or an island inside a zone), a ring inside an odd number is an
exclusion zone. Boundaries come out counter-clockwise, zones clockwise.

Every problem is an :class:`~boustro.errors.InvalidRegion` naming the ring (as the reader
labelled it) and the vertex (0-based index as written in the input).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon
from shapely.ops import unary_union

from .errors import InvalidRegion
from .geo import GeoFrame, frame_for
from .geometry import (
    REL_EPS,
    as_ring,
    drop_degenerate,
    oriented,
    points_in_ring,
    polygons_of,
    signed_area,
)
from .model import Region, Ring, Zone

BOUNDARY_KINDS = frozenset({"boundary", "survey", "field", "area", "include", "inclusion"})
EXCLUSION_KINDS = frozenset({"exclusion", "zone", "exclude", "no-fly", "nofly", "obstacle", "hole"})

#: Largest input the planner accepts: vertices over all rings, and rings. Above these the
#: straight skeleton's split-candidate search and the routing make planning take minutes
#: (see bench/scaling.py); the refusal says so instead.
MAX_VERTICES = 50_000
MAX_RINGS = 2_000

#: Maps a planning-frame point back to the input's CRS, for error messages.
PointMap = Callable[[float, float], tuple[float, float]]


@dataclass(frozen=True, eq=False)
class RawRing:
    """A ring as read: ``coords`` in planning metres, as written (closing point optional).

    kind: ``None`` (classify by nesting), ``"boundary"`` or ``"exclusion"``.
    group: rings of one labelled polygon share a group; ``hole`` marks its inner rings.
    margin: a zone's own margin (metres), if the input gave one.
    """

    coords: np.ndarray
    label: str
    kind: str | None = None
    group: int | None = None
    hole: bool = False
    margin: float | None = None
    source: np.ndarray | None = field(default=None)  # same ring in the input's CRS


@dataclass(frozen=True, eq=False)
class Rings:
    """Rings read from a file, in the file's CRS.

    crs: ``None`` for lon/lat (RFC 7946), else a pyproj CRS string of a metric CRS the file
    declares (a ``crs_proj4`` member, a legacy ``crs`` member) or ``"local"`` for a file
    format that is always in local metres.
    """

    rings: tuple[RawRing, ...]
    crs: str | None = None
    warnings: tuple[str, ...] = ()
    #: The launch point the file marks (a ``"kind": "home"`` Point), in the file's CRS.
    home: tuple[float, float] | None = None
    #: The outer rings of the airspace the file draws (``"kind": "airspace"`` polygons), in
    #: the file's CRS: where the whole flight must stay.
    airspace: tuple[np.ndarray, ...] = ()


def _where(raw: RawRing, index: int, to_input: PointMap | None) -> tuple[float, float]:
    if raw.source is not None and 0 <= index < len(raw.source):
        return (float(raw.source[index, 0]), float(raw.source[index, 1]))
    x, y = raw.coords[index, :2]
    return to_input(float(x), float(y)) if to_input else (float(x), float(y))


def clean_ring(raw: RawRing, eps: float, to_input: PointMap | None = None) -> Ring:
    """Drop repeated and collinear vertices (zero-width spikes included), reject rings with
    fewer than 3 distinct points, zero area or a self-crossing.

    ``eps`` is the length below which two points are the same (metres).
    """
    def fail(problem: str, vertex: int | None = None) -> InvalidRegion:
        point = _where(raw, vertex, to_input) if vertex is not None else None
        return InvalidRegion(problem, ring=raw.label, vertex=vertex, point=point)

    coords = np.asarray(raw.coords, dtype=float)
    if coords.ndim != 2 or coords.shape[1] < 2:
        raise InvalidRegion("has no coordinate pairs", ring=raw.label)
    bad = ~np.isfinite(coords[:, :2]).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        raise InvalidRegion("coordinate is NaN or infinite", ring=raw.label, vertex=i)
    ring = as_ring(coords)
    index = np.arange(len(ring))
    # Repeated points (consecutive, including the wrap-around) go first.
    keep = np.hypot(*(ring - np.roll(ring, 1, axis=0)).T) > eps
    if len(ring) and not keep.any():
        keep[0] = True
    ring, index = ring[keep], index[keep]
    distinct = len(np.unique(np.round(ring / eps), axis=0)) if len(ring) else 0
    if distinct < 3:
        raise fail(f"has fewer than 3 distinct points ({distinct})",
                   int(index[0]) if len(index) else None)
    # Collinear vertices and zero-width spikes: a vertex whose turn spans no area.
    ring, kept = drop_degenerate(ring, eps)
    index = index[kept]
    if len(ring) < 3:
        raise fail("has zero area (all its points lie on one line)", int(index[0]))
    closed = LineString(np.vstack([ring, ring[:1]]))
    if not closed.is_simple:
        i, j, pt = _first_self_crossing(ring)
        x, y = to_input(*pt) if to_input else pt
        raise InvalidRegion(
            f"crosses itself at ({x:.9g}, {y:.9g}): the edge from vertex {int(index[i])} meets "
            f"the edge from vertex {int(index[j])}",
            ring=raw.label, vertex=int(index[i]),
        )
    perimeter = float(np.hypot(*(ring - np.roll(ring, 1, axis=0)).T).sum())
    size = float(np.ptp(ring, axis=0).max())
    if abs(signed_area(ring)) <= 1e-6 * size * perimeter:
        # On average narrower than a millionth of its size: a line drawn there and back
        # (projection bends a straight lon/lat line by less than that).
        raise fail("has zero area", int(index[0]))
    return Ring(ring, raw.label)


def _first_self_crossing(ring: np.ndarray) -> tuple[int, int, tuple[float, float]]:
    """Indices of two non-adjacent edges that meet, and a point where they do."""
    n = len(ring)
    nxt = np.roll(ring, -1, axis=0)
    segs = shapely.linestrings(np.stack([ring, nxt], axis=1))
    tree = shapely.STRtree(segs)
    a, b = tree.query(segs, predicate="intersects")
    for i, j in zip(a.tolist(), b.tolist(), strict=True):
        if i >= j or j == i + 1 or (i == 0 and j == n - 1):
            continue
        inter = segs[i].intersection(segs[j])
        p = inter.representative_point() if not inter.is_empty else segs[i].centroid
        return i, j, (p.x, p.y)
    # Adjacent edges folding back onto each other (overlap) are the remaining case.
    for i, j in zip(a.tolist(), b.tolist(), strict=True):
        if i < j:
            inter = segs[i].intersection(segs[j])
            if inter.length > 0:
                p = inter.representative_point()
                return i, j, (p.x, p.y)
    return 0, 0, (float(ring[0, 0]), float(ring[0, 1]))


def _check_crossings(rings: Sequence[Ring], eps: float,
                     to_input: PointMap | None = None) -> None:
    """Rings of the nesting pool may touch at points but must not cross or overlap."""
    if len(rings) < 2:
        return
    lines = [LineString(np.vstack([r.coords, r.coords[:1]])) for r in rings]
    polys = [Polygon(r.coords) for r in rings]
    tree = shapely.STRtree(lines)
    a, b = tree.query(lines, predicate="intersects")
    for i, j in zip(a.tolist(), b.tolist(), strict=True):
        if i >= j:
            continue
        inter = lines[i].intersection(lines[j])
        # Rings that touch where the input has them touch can overlap by a rounding sliver
        # after projection; only a real overlap is a crossing.
        small, big = sorted((polys[i], polys[j]), key=lambda q: q.area)
        overlap = small.overlaps(big) and (
            small.difference(big).area > 1e-6 * small.area
            and small.intersection(big).area > 1e-6 * small.area)
        size = max(np.ptp(rings[i].coords, axis=0).max(), np.ptp(rings[j].coords, axis=0).max())
        crossing = inter.length > 1e-6 * size or overlap
        if crossing:
            p = inter.representative_point()
            x, y = to_input(p.x, p.y) if to_input else (p.x, p.y)
            raise InvalidRegion(
                f"crosses {rings[j].label} at ({x:.9g}, {y:.9g}); rings without a stated "
                "kind must nest without crossing",
                ring=rings[i].label,
            )


def _containers(rings: Sequence[Ring], eps: float) -> list[list[int]]:
    """For each ring, the indices of the rings that contain it (crossing-number test)."""
    if not rings:
        return []
    lo = np.array([r.coords.min(axis=0) for r in rings])
    hi = np.array([r.coords.max(axis=0) for r in rings])
    boxes = shapely.box(lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1])
    tree = shapely.STRtree(boxes)
    inner, outer = tree.query(boxes, predicate="within")
    result: list[list[int]] = [[] for _ in rings]
    for i, j in zip(inner.tolist(), outer.tolist(), strict=True):
        if i == j:
            continue
        r, s = rings[i].coords, rings[j].coords
        if abs(signed_area(r)) >= abs(signed_area(s)):
            continue  # a ring can only lie inside a larger one
        sample = r[np.linspace(0, len(r) - 1, min(len(r), 16)).astype(int)]
        off = shapely.distance(shapely.points(sample), LineString(np.vstack([s, s[:1]]))) > eps
        if not off.any():
            continue
        inside = points_in_ring(sample[off], s)
        if inside.sum() * 2 > len(inside):
            result[i].append(j)
    return result


def build_region(
    raws: Sequence[RawRing],
    *,
    to_input: PointMap | None = None,
) -> Region:
    """Classify, orient and clean rings into a :class:`~boustro.model.Region`.

    ``to_input`` maps planning metres back to the input's CRS so that errors speak in the
    user's coordinates. Raises :class:`InvalidRegion` on any ring that cannot be used, or when
    nothing is left to survey.
    """
    eps = _limits(raws)
    cleaned = [clean_ring(r, eps, to_input) for r in raws]
    groups, pool, holes_of = _roles(raws)
    boundaries, zones = _declared(raws, cleaned, groups)
    more_b, more_z = _by_nesting(raws, cleaned, pool, holes_of, eps, to_input)
    boundaries += more_b
    zones += more_z
    if not boundaries:
        raise InvalidRegion("no survey boundary: every ring is an exclusion zone")
    warnings: list[str] = []
    zones = _merge_overlapping(_against_boundary(zones, boundaries, eps, warnings), warnings)
    region = Region(tuple(boundaries), tuple(zones), tuple(warnings))
    if region.survey_area.is_empty or region.survey_area.area <= eps * eps:
        raise InvalidRegion("nothing left to survey: the exclusion zones cover every boundary")
    return region


def _limits(raws: Sequence[RawRing]) -> float:
    """Refuse inputs too large to plan; the length below which two points are the same."""
    if not raws:
        raise InvalidRegion("the input holds no polygon or ring")
    total = sum(len(r.coords) for r in raws)
    if total > MAX_VERTICES:
        raise InvalidRegion(
            f"the input has {total:,} vertices, more than boustro plans ({MAX_VERTICES:,}); "
            "simplify the rings first (e.g. to 0.1 m), which keeps the survey the same")
    if len(raws) > MAX_RINGS:
        raise InvalidRegion(f"the input has {len(raws):,} rings, more than boustro plans "
                            f"({MAX_RINGS:,}); merge nearby zones first")
    all_pts = np.vstack([np.asarray(r.coords, float)[:, :2] for r in raws if len(r.coords)])
    finite = all_pts[np.isfinite(all_pts).all(axis=1)]
    size = float(np.ptp(finite, axis=0).max()) if len(finite) else 1.0
    return max(size, 1.0) * REL_EPS * 10


def _roles(raws: Sequence[RawRing]):
    """Rings by role: stated (by group), to sort out by nesting, and polygons' holes."""
    groups: dict[int, list[int]] = {}
    pool: list[int] = []
    holes_of: dict[int, list[int]] = {}  # a polygon's holes: zones of its outer ring, as declared
    for i, raw in enumerate(raws):
        kind = (raw.kind or "").strip().lower() or None
        if kind is None and raw.hole and raw.group is not None:
            holes_of.setdefault(raw.group, []).append(i)
        elif kind is None:
            pool.append(i)
        elif kind in BOUNDARY_KINDS or kind in EXCLUSION_KINDS:
            groups.setdefault(raw.group if raw.group is not None else -1 - i, []).append(i)
        else:
            raise InvalidRegion(
                f'unknown kind "{raw.kind}" (use "boundary" or "exclusion", or leave it out)',
                ring=raw.label,
            )
    return groups, pool, holes_of


def _declared(raws, cleaned, groups) -> tuple[list[Ring], list[Zone]]:
    """Boundaries and zones of the rings whose kind is stated."""
    boundaries: list[Ring] = []
    zones: list[Zone] = []
    for members in groups.values():
        outer = [i for i in members if not raws[i].hole]
        holes = [i for i in members if raws[i].hole]
        for o in outer:
            for h in holes:
                _check_hole(cleaned[h], cleaned[o])
            is_zone = raws[o].kind.strip().lower() in EXCLUSION_KINDS  # type: ignore[union-attr]
            ring = Ring(oriented(cleaned[o].coords, ccw=not is_zone), cleaned[o].label)
            inner = tuple(
                Ring(oriented(cleaned[h].coords, ccw=is_zone), cleaned[h].label) for h in holes
            )
            if is_zone:
                zones.append(Zone(ring, inner, raws[o].margin))
            else:
                boundaries.append(ring)
                zones.extend(
                    Zone(Ring(oriented(h.coords, ccw=False), h.label), (), raws[o].margin)
                    for h in inner
                )
    return boundaries, zones


def _by_nesting(raws, cleaned, pool, holes_of, eps, to_input) -> tuple[list[Ring], list[Zone]]:
    """Boundaries and zones of the rings without a stated kind, by nesting parity (a
    polygon's holes stay its zones, or islands of it when the polygon is itself a zone)."""
    boundaries: list[Ring] = []
    zones: list[Zone] = []
    rings = [cleaned[i] for i in pool]
    _check_crossings(rings, eps, to_input)
    containers = _containers(rings, eps)
    depth = [len(c) for c in containers]
    for i, ring in enumerate(rings):
        raw = raws[pool[i]]
        holes = [cleaned[h] for h in holes_of.get(raw.group, [])] if raw.group is not None else []
        for h in holes:
            _check_hole(h, ring)
        if depth[i] % 2 == 0:
            if depth[i] == 0:
                boundaries.append(Ring(oriented(ring.coords, ccw=True), ring.label))
            zones.extend(Zone(Ring(oriented(h.coords, ccw=False), h.label), (), raw.margin)
                         for h in holes)
            continue
        islands = tuple(
            Ring(oriented(rings[k].coords, ccw=True), rings[k].label)
            for k in range(len(rings))
            if depth[k] == depth[i] + 1 and i in containers[k]
        ) + tuple(Ring(oriented(h.coords, ccw=True), h.label) for h in holes)
        zones.append(Zone(Ring(oriented(ring.coords, ccw=False), ring.label), islands,
                      raw.margin))
    return boundaries, zones


def _against_boundary(zones: list[Zone], boundaries: list[Ring], eps: float,
                      warnings: list[str]) -> list[Zone]:
    """Every zone, with a warning for one outside every boundary (kept clear of all the
    same), or touching or crossing one (it cuts a notch in the field)."""
    outline = unary_union([Polygon(b.coords) for b in boundaries])
    walls = outline.boundary
    shapely.prepare(walls)  # (GEOS uses a prepared geometry only as the first argument)
    for z in zones:
        if not z.polygon.intersects(outline) or z.polygon.intersection(outline).area <= eps * eps:
            warnings.append(f"{z.ring.label}: exclusion zone lies outside every boundary; the "
                            "survey keeps its margin from it, and so do the home transits")
        elif not outline.contains(z.polygon):
            warnings.append(f"{z.ring.label}: exclusion zone crosses the boundary; it cuts a "
                            "notch in the field")
        elif shapely.dwithin(walls, z.polygon.exterior, eps):
            # (dwithin on the prepared walls: an indexed query, where a distance between two
            # digitised rings measures every pair)
            warnings.append(f"{z.ring.label}: exclusion zone touches the boundary; it cuts a "
                            "notch in the field")
    return zones


def _check_hole(hole: Ring, outer: Ring) -> None:
    """A polygon's hole must lie (at least partly) inside its outer ring: a hole around the
    outer ring, or beside it, says the input is not what its author meant. A hole that only
    touches or crosses the outer ring is a zone on the boundary (cut out with a warning)."""
    h, o = Polygon(hole.coords), Polygon(outer.coords)
    if h.covers(o) or h.intersection(o).area <= 1e-9 * h.area:
        where = "around" if h.covers(o) else "outside"
        raise InvalidRegion(f"is not inside {outer.label} (it lies {where} it); a polygon's "
                            "holes are its exclusion zones", ring=hole.label)


def _merge_overlapping(zones: list[Zone], warnings: list[str]) -> list[Zone]:
    """Overlapping zones with the same margin become one zone (its rings re-labelled)."""
    by_margin: dict[float | None, list[Zone]] = {}
    for z in zones:
        by_margin.setdefault(z.margin, []).append(z)
    out: list[Zone] = []
    for margin, group in by_margin.items():
        if len(group) < 2:
            out.extend(group)
            continue
        polys = [z.polygon for z in group]
        tree = shapely.STRtree(polys)
        a, _b = tree.query(polys, predicate="overlaps")
        if not len(a):
            out.extend(group)
            continue
        merged = unary_union(polys)
        for poly in polygons_of(merged):
            members = [z for z in group if poly.intersects(z.polygon.representative_point())]
            if len(members) == 1:
                out.append(members[0])
                continue
            label = " + ".join(m.ring.label for m in members)
            warnings.append(f"{label}: overlapping exclusion zones merged into one")
            ring = Ring(oriented(as_ring(poly.exterior.coords), ccw=False), label)
            islands = tuple(
                Ring(oriented(as_ring(h.coords), ccw=True), f"{label}, island")
                for h in poly.interiors
            )
            out.append(Zone(ring, islands, margin))
    return out


def prepare_region(rings: Rings, crs: str = "auto",
                   origin: tuple[float, float] | None = None) -> tuple[Region, GeoFrame]:
    """Project the rings to planning metres and build the region; errors name input rings and
    vertices in the input's coordinates. ``crs`` and ``origin`` as in
    :func:`boustro.geo.frame_for`."""
    frame = frame_for([(r.label, r.coords) for r in rings.rings], rings.crs, crs, origin)
    raws = [
        replace(r, coords=frame.to_local(r.coords[:, :2]) if len(r.coords) else r.coords,
                source=r.coords[:, :2])
        for r in rings.rings
    ]
    region = replace(build_region(raws, to_input=frame.point_to_source), place=frame.place)
    if rings.warnings:
        region = replace(region, warnings=tuple(rings.warnings) + region.warnings)
    return region, frame


__all__ = ["BOUNDARY_KINDS", "EXCLUSION_KINDS", "MAX_RINGS", "MAX_VERTICES", "PointMap",
           "RawRing", "Rings", "build_region", "clean_ring", "prepare_region"]

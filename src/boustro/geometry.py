"""Small geometric primitives shared by the stages: rings as ``(n, 2)`` float arrays.

Conventions (the whole library): a ring has no repeated closing point; an area's outer ring is
counter-clockwise (positive signed area) and a hole's ring clockwise, so the interior is always
on the left of each directed edge. Coordinates are metres in a planar frame.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
import shapely.errors
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

#: Relative tolerance for "same coordinate" decisions, scaled by the region's extent.
REL_EPS = 1e-9
#: Input noise (metres) the planner absorbs: vertex heights in the sweep frame closer than this
#: are made equal. The free space is first shrunk by more than this, so it stays safe.
NOISE = 2e-4
#: Absolute slack (metres) of the self-check: a path may touch a margin line within this.
CHECK_TOL = 1e-3


def as_ring(coords: object) -> np.ndarray:
    """Coordinates as an ``(n, 2)`` float array without the repeated closing point."""
    a = np.asarray(coords, dtype=float)
    if a.ndim != 2 or a.shape[0] == 0:
        return a.reshape(0, 2)
    a = a[:, :2]
    if len(a) > 1 and np.array_equal(a[0], a[-1]):
        a = a[:-1]
    return a


def drop_degenerate(ring: np.ndarray, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """The ring without repeated vertices (closer than ``eps``), collinear vertices and
    zero-width spikes, and the indices of the vertices kept.

    One vertex is dropped per pass where several qualify, so a straight run keeps its ends.
    """
    index = np.arange(len(ring))
    while len(ring) >= 3:
        prev = np.roll(ring, 1, axis=0)
        nxt = np.roll(ring, -1, axis=0)
        a = ring - prev
        b = nxt - ring
        cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
        scale = np.hypot(*a.T) * np.hypot(*b.T)
        drop = (np.abs(cross) <= REL_EPS * np.maximum(scale, eps * eps)) | (np.hypot(*b.T) <= eps)
        if not drop.any():
            break
        first = np.flatnonzero(drop)
        # Drop every other flagged vertex at once (never two neighbours): fast on long runs.
        take = first[np.concatenate([[True], np.diff(first) > 1])]
        if len(take) > 1 and take[-1] == len(ring) - 1 and take[0] == 0:
            take = take[:-1]
        mask = np.ones(len(ring), bool)
        mask[take] = False
        ring, index = ring[mask], index[mask]
    return ring, index


def polyline_length(pts: np.ndarray) -> float:
    """Length of the polyline through ``pts`` (``(n, 2)``, metres)."""
    return float(np.hypot(*np.diff(pts, axis=0).T).sum())


def unrepeated(pts: np.ndarray, tol: float = 0.0) -> np.ndarray:
    """``pts`` (``(n, 2)``) without each vertex within ``tol`` metres of the one before it
    (a repeated vertex reads as a zero-length segment, or as a kink)."""
    pts = np.asarray(pts, float)
    keep = np.ones(len(pts), bool)
    keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > tol
    return pts[keep]


def signed_area(ring: np.ndarray) -> float:
    """Shoelace area: positive for a counter-clockwise ring."""
    if len(ring) < 3:
        return 0.0
    x = ring[:, 0] - ring[:, 0].mean()
    y = ring[:, 1] - ring[:, 1].mean()
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def oriented(ring: np.ndarray, ccw: bool) -> np.ndarray:
    """The ring turned counter-clockwise (``ccw=True``) or clockwise."""
    return ring if (signed_area(ring) > 0) == ccw else ring[::-1].copy()


def simplified_ring(ring: np.ndarray, tolerance: float) -> tuple[np.ndarray, float]:
    """``ring`` (``(n, 2)``, not closed) simplified by GEOS within about ``tolerance`` metres
    (Douglas-Peucker, kept simple), and the simplified ring's deviation, measured: the
    largest distance from a dropped vertex to the edge that replaced it. The ring itself and
    0.0 when nothing is dropped, or when what GEOS returns is not a subset of the ring's
    vertices.

    Each edge of the simplified ring replaces a chain whose vertices lie within the
    deviation ``d`` of it, so the whole chain does (a segment's neighbourhood is convex), and
    moving each chain point straight to its nearest point of that edge turns the one ring
    into the other without any point going further than ``d``. A point farther than ``d``
    from the simplified ring is therefore inside both rings or outside both: the simplified
    ring's area eroded by ``d`` lies inside the ring's area, and grown by ``d`` holds it."""
    if tolerance <= 0 or len(ring) < 4:
        return ring, 0.0
    simple = shapely.simplify(Polygon(ring), tolerance, preserve_topology=True)
    if not isinstance(simple, Polygon) or simple.is_empty:
        return ring, 0.0
    kept_xy = as_ring(simple.exterior.coords)
    if len(kept_xy) >= len(ring):
        return ring, 0.0
    index = {p: i for i, p in enumerate(map(tuple, ring.tolist()))}
    found = [index.get(p) for p in map(tuple, kept_xy.tolist())]
    if None in found or len(set(found)) < 3:
        return ring, 0.0
    kept = np.unique(np.asarray(found))
    ends = np.searchsorted(kept, np.arange(len(ring)), side="right") - 1  # the edge's start
    a = ring[kept[ends]]  # (ends = -1 before the first kept vertex: the closing edge's)
    b = ring[kept[(ends + 1) % len(kept)]]
    e = b - a
    s = np.clip(((ring - a) * e).sum(axis=1) / np.maximum((e * e).sum(axis=1), 1e-300), 0, 1)
    deviation = float(np.max(np.hypot(*(a + s[:, None] * e - ring).T)))
    return ring[kept], deviation


def turn(o, p, q) -> float:
    """``(p - o) x (q - o)`` for three points as pairs of floats: > 0 where ``q`` is left of
    the line from ``o`` through ``p``, < 0 right, 0 on it. (Plain floats, for the loops that
    pull a string point by point, where an array call costs more than the arithmetic.)"""
    return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])


def turn_cross(ring: np.ndarray) -> np.ndarray:
    """Cross product (v - prev) x (next - v) at each vertex: > 0 left turn, < 0 right turn."""
    prev = np.roll(ring, 1, axis=0)
    nxt = np.roll(ring, -1, axis=0)
    a = ring - prev
    b = nxt - ring
    return a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]


def points_in_ring(points: np.ndarray, ring: np.ndarray) -> np.ndarray:
    """Crossing-number test of each point against one ring (boolean array).

    A point exactly on the ring may come out either way; callers test points known to be off it.
    """
    px = points[:, 0][:, None]
    py = points[:, 1][:, None]
    x0 = ring[:, 0][None, :]
    y0 = ring[:, 1][None, :]
    x1 = np.roll(ring[:, 0], -1)[None, :]
    y1 = np.roll(ring[:, 1], -1)[None, :]
    straddle = (y0 > py) != (y1 > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        xcross = x0 + (py - y0) * (x1 - x0) / (y1 - y0)
    hits = straddle & (px < xcross)
    return (np.count_nonzero(hits, axis=1) % 2) == 1


def rotation(theta: float) -> np.ndarray:
    """2x2 matrix rotating counter-clockwise by ``theta`` radians."""
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def segments_of(geom: BaseGeometry) -> np.ndarray:
    """The straight segments of a geometry's linework (a polygon's rings, a line's pieces) as
    an array of two-point LineStrings (a Point where a segment has no length)."""
    parts = shapely.get_parts(shapely.boundary(geom) if shapely.get_dimensions(geom) == 2
                              else geom)
    lines = shapely.get_type_id(parts) <= 2  # LineString (1) or LinearRing (2); else nested
    if not lines.all():
        parts = np.concatenate([shapely.get_parts(g) if not is_line else [g]
                                for g, is_line in zip(parts, lines, strict=True)])
    coords, part = shapely.get_coordinates(parts, return_index=True)
    same = part[1:] == part[:-1]  # consecutive vertices of one part
    if not same.any():
        return np.empty(0, dtype=object)
    seg = np.stack([coords[:-1][same], coords[1:][same]], axis=1)
    out = shapely.linestrings(seg)
    flat = np.all(seg[:, 0] == seg[:, 1], axis=1)  # a zero-length segment is its point
    out[flat] = shapely.points(seg[flat, 0])
    return out


def lines_of(paths: list[np.ndarray]) -> np.ndarray:
    """Polylines (``(k, 2)`` arrays, ``k >= 2``) as an array of LineStrings, made in one call."""
    if not paths:
        return np.empty(0, dtype=object)
    sizes = [len(p) for p in paths]
    return shapely.linestrings(np.vstack(paths), indices=np.repeat(np.arange(len(paths)), sizes))


def linework_distance(a: BaseGeometry, b: BaseGeometry, within: float = math.inf) -> float:
    """The least distance between two geometries' linework (for polygons, their boundaries):
    the same number as ``shapely.distance`` of the two, in O((n + m) log n) through an R-tree
    of the larger side's segments, where GEOS compares every pair of segments.

    With a finite ``within``: that distance where it is below ``within``, else ``within``
    itself (only the pairs of segments that close are measured: several times quicker than
    the nearest of every segment, for a caller that compares the distance with a bound)."""
    sa, sb = segments_of(a), segments_of(b)
    if not len(sa) or not len(sb):
        return math.inf
    if len(sa) < len(sb):
        sa, sb = sb, sa
    if _measurable(sa) and _measurable(sb):
        tree = shapely.STRtree(sa)
        if math.isfinite(within):
            near_b, near_a = tree.query(sb, predicate="dwithin", distance=within)
            if not len(near_b):
                return within
            return min(float(np.min(shapely.distance(sa[near_a], sb[near_b]))), within)
        _, dist = tree.query_nearest(sb, return_distance=True, all_matches=False)
        if len(dist) == len(sb):
            return float(np.min(dist))
    # An envelope the tree cannot measure (denormal coordinates): every pair, by GEOS.
    return min(float(shapely.distance(shapely.geometrycollections(list(sa)),
                                      shapely.geometrycollections(list(sb)))), within)


def _measurable(segments: np.ndarray) -> bool:
    """Whether no coordinate of ``segments`` (line geometries) is subnormal, which the R-tree's
    envelopes cannot hold (a query then leaves the segment out)."""
    xy = np.abs(shapely.get_coordinates(segments))
    return not bool(np.any((xy > 0) & (xy < np.finfo(float).tiny)))


def polygons_of(geom: BaseGeometry) -> list[Polygon]:
    """The non-empty polygons of a Polygon, MultiPolygon or GeometryCollection."""
    if geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    if isinstance(geom, MultiPolygon):
        return [g for g in geom.geoms if not g.is_empty]
    out: list[Polygon] = []
    for g in getattr(geom, "geoms", []):
        out.extend(polygons_of(g))
    return out


def as_multipolygon(geom: BaseGeometry) -> MultiPolygon:
    """Any areal geometry as a MultiPolygon (lines and points dropped)."""
    return MultiPolygon(polygons_of(geom))


def extent(geom: BaseGeometry) -> float:
    """Largest side of the bounding box (metres); 1.0 for an empty geometry."""
    if geom.is_empty:
        return 1.0
    x0, y0, x1, y1 = geom.bounds
    return max(x1 - x0, y1 - y0, 1e-12)


#: Swaths are grown by this share of their half-width (nanometres): legs one spacing apart
#: have offset curves that coincide exactly, which GEOS nodes three times slower than
#: curves that overlap (d_5holes' zig-zag at 10 m: 5.6 ms against 1.7 ms, the same area to
#: a thousandth of a square metre).
SWATH_NUDGE = 1e-9


def swath(paths: list[np.ndarray], half_width: float) -> BaseGeometry:
    """The area within ``half_width`` (grown by :data:`SWATH_NUDGE`) of any of the polylines
    ``paths``.

    GEOS's buffer of a long zig-zag line is fast but now and then comes out self-intersecting
    (a few percent of plans); then the union of each segment's buffer (convex pieces, always
    valid) is used instead.
    """
    lines = [p for p in paths if len(p) >= 2]
    if not lines:
        return Polygon()
    half_width = half_width * (1.0 + SWATH_NUDGE)
    quick = shapely.buffer(shapely.linestrings(lines[0]) if len(lines) == 1
                           else shapely.multilinestrings(
                               [shapely.linestrings(p) for p in lines]), half_width, quad_segs=4)
    if shapely.is_valid(quick):
        return quick
    s = np.vstack([np.stack([p[:-1], p[1:]], axis=1) for p in lines])
    s = s[np.hypot(*(s[:, 1] - s[:, 0]).T) > 0]
    caps = shapely.buffer(shapely.linestrings(s), half_width, quad_segs=4)
    return shapely.union_all(caps)


#: Above this many path segments coverage is sampled on a grid instead of measured exactly.
EXACT_COVERAGE_SEGMENTS = 3000
#: Most sample points for sampled coverage (the grid coarsens to stay below).
MAX_SAMPLES = 400_000


def coverage(
    area: BaseGeometry, paths: list[np.ndarray], half_width: float, step: float = 0.5
) -> tuple[float, list[Polygon]]:
    """The part of ``area`` within ``half_width`` of the polylines: its size (m^2) and the
    uncovered pieces.

    Exact (GEOS buffer and overlay) for plans up to ``EXACT_COVERAGE_SEGMENTS`` segments. A
    long zig-zag's buffer is slow in GEOS (the offset curves of neighbouring legs coincide),
    and its overlay can fail on them, so larger plans, and any plan whose overlay fails, are
    measured on a grid of sample points (at most ``step * half_width`` apart): the
    covered share of the points in ``area`` within ``half_width`` of a segment, times the
    area; gaps are the union of the uncovered points' grid squares.
    """
    lines = [p for p in paths if len(p) >= 2]
    if not lines or area.is_empty:
        return 0.0, polygons_of(area)
    segs = np.vstack([np.stack([p[:-1], p[1:]], axis=1) for p in lines])
    segs = segs[np.hypot(*(segs[:, 1] - segs[:, 0]).T) > 0]
    if len(segs) <= EXACT_COVERAGE_SEGMENTS:
        try:
            # One overlay: what is not in the gaps is covered.
            gaps = shapely.difference(area, swath(lines, half_width))
            return max(float(area.area) - float(gaps.area), 0.0), polygons_of(gaps)
        except shapely.errors.GEOSException:
            pass
    return _sampled_coverage(area, segs, half_width, step)


def _sampled_coverage(
    area: BaseGeometry, segs: np.ndarray, half_width: float, step: float
) -> tuple[float, list[Polygon]]:
    x0, y0, x1, y1 = area.bounds
    h = half_width * step
    while ((x1 - x0) / h) * ((y1 - y0) / h) > MAX_SAMPLES:
        h *= 1.5
    xs = np.arange(x0 + h / 2, x1, h)
    ys = np.arange(y0 + h / 2, y1, h)
    gx, gy = np.meshgrid(xs, ys)
    gx, gy = gx.ravel(), gy.ravel()
    shapely.prepare(area)
    inside = shapely.contains_xy(area, gx, gy)
    gx, gy = gx[inside], gy[inside]
    if not len(gx):
        return 0.0, []
    tree = shapely.STRtree(shapely.linestrings(segs))
    hit, _ = tree.query(shapely.points(gx, gy), predicate="dwithin", distance=half_width)
    covered = np.zeros(len(gx), bool)
    covered[hit] = True
    share = float(covered.mean())
    miss = ~covered
    if not miss.any():
        return share * area.area, []
    squares = shapely.box(gx[miss] - h / 2, gy[miss] - h / 2, gx[miss] + h / 2, gy[miss] + h / 2)
    gaps = shapely.intersection(shapely.union_all(squares), area)
    return share * area.area, polygons_of(gaps)


__all__ = ["CHECK_TOL", "EXACT_COVERAGE_SEGMENTS", "MAX_SAMPLES", "NOISE", "REL_EPS",
           "SWATH_NUDGE", "as_multipolygon", "as_ring", "coverage", "drop_degenerate", "extent",
           "lines_of", "linework_distance", "oriented", "points_in_ring", "polygons_of",
           "polyline_length", "rotation", "segments_of", "signed_area", "simplified_ring",
           "swath", "turn", "turn_cross", "unrepeated"]

"""Independent self-check of a plan, with shapely only, in the local metric frame.

It re-derives nothing from the planner: it takes the input region's rings and the flight
geometry and measures, before anything is written,

- that every part of the path stays inside the boundary,
- that every point of it keeps at least each zone's margin from that zone,
- that every leg and every connection between legs keeps the boundary margin and lies in the
  free space,
- that every point of it lies at least the fence margin inside the inclusion fence,
- the coverage: the share of the free space within spacing/2 of the legs (where the camera
  is on; connections, transitions and turnarounds fly with it off), and where the largest
  gaps are.

:func:`check_track` holds the flown track of a mission (its items in order, and where its last
item takes the aircraft) to the same margins and fence.

Tolerance: :data:`boustro.geometry.CHECK_TOL` (1 mm).
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import LineString, MultiLineString, MultiPolygon

from .geometry import CHECK_TOL, lines_of, linework_distance
from .geometry import coverage as measure_coverage
from .model import CheckReport, Leg, Piece, PieceKind, Region, Settings

#: Gaps smaller than this share of spacing^2 are not listed.
_GAP_MIN = 0.5


def _near(a, b) -> tuple[float, float]:
    line = shapely.shortest_line(a, b)
    x, y = np.asarray(line.coords)[0]
    return float(x), float(y)


def check_plan(
    region: Region,
    settings: Settings,
    free: MultiPolygon,
    legs: tuple[Leg, ...],
    pieces: tuple[Piece, ...],
    parts: tuple[np.ndarray, ...],
    airspace: MultiPolygon | None = None,
    turnarounds: bool = False,
    fence: MultiPolygon | None = None,
    turn_radius: float | None = None,
) -> CheckReport:
    """Measure the plan against the safety invariants; ``ok`` is False with the reasons in
    ``failures`` when any is broken. ``airspace`` (when a launch point is given) is where the
    whole path must stay; the survey itself (legs, and connections and transitions unless
    ``turnarounds`` carry the flight past the legs' ends, into the boundary margin, or a
    fixed-wing turns there) stays in the free space. ``fence``: the inclusion fence, which
    every point keeps ``settings.fence_margin`` from. ``turn_radius`` (a fixed-wing): every
    stretch of each part turns by no more than its length over the radius and one
    discretisation step (:func:`sharpest_stretch`)."""
    failures: list[str] = []
    if turn_radius is not None:
        failures += _curvature(region, parts, turn_radius)
    lines = [LineString(p) for p in parts if len(p) >= 2]
    path = MultiLineString(lines)
    if lines:
        failures += _inside(region, path, region.outline if airspace is None else airspace,
                            "boundary" if airspace is None else "airspace")
    min_zone, zone_failures = _zone_clearance(region, settings, path) if lines else (None, [])
    failures += zone_failures
    sweep_lines = lines_of([leg.points for leg in legs] + [
        p.coords for p in pieces if p.kind == PieceKind.CONNECTION and not turnarounds])
    transitions = lines_of([] if turnarounds else [p.coords for p in pieces
                                                   if p.kind == PieceKind.TRANSITION])
    min_boundary, sweep_failures = _sweep(region, settings, free, sweep_lines, transitions)
    failures += sweep_failures
    min_fence = None
    if fence is not None and lines:
        min_fence, fence_failures = _fence(region, path, fence, settings.fence_margin)
        failures += fence_failures
    free_area = float(free.area)
    camera_on = [leg.points for leg in legs]
    covered_area, gaps = _coverage(free, camera_on, settings) if legs and free_area > 0 else (
        0.0, [])
    return CheckReport(
        ok=not failures,
        failures=tuple(failures),
        min_zone_clearance=min_zone,
        min_boundary_clearance=min_boundary,
        coverage=covered_area / free_area if free_area > 0 else 0.0,
        free_area=free_area,
        covered_area=covered_area,
        gaps=tuple(gaps),
        min_fence_clearance=min_fence,
    )


#: The turning a polyline of arcs cut into :data:`boustro.turns.STEP` pieces may show beyond
#: length / radius over a stretch (radians): one vertex's turn.
CURVATURE_ALLOWANCE = math.radians(10.0) + 1e-6
#: A chord of such an arc is shorter than the arc by this factor: the radius the check
#: judges a polyline of arcs of radius R by is R times it.
CHORD = math.sin(math.radians(5.0)) / math.radians(5.0)


def sharpest_stretch(pts: np.ndarray, radius: float) -> tuple[float, int, int]:
    """The most a stretch of the polyline ``pts`` (metres) turns beyond what an aircraft
    turning at ``radius`` can over its length: ``max over i <= j`` of the turning at
    vertices ``i..j`` less the length from ``i`` to ``j`` over ``radius`` (radians), and
    that ``(i, j)``. Vertices on arcs of radius ``radius / CHORD`` (or more) cut into pieces
    turning at most ``STEP`` each score at most one ``STEP``. Linear in the vertices (a
    running minimum)."""
    pts = np.asarray(pts, float)
    if len(pts) < 3:
        return 0.0, 0, 0
    d = np.diff(pts, axis=0)
    seg = np.hypot(d[:, 0], d[:, 1])
    keep = seg > 1e-9
    d, seg = d[keep], seg[keep]
    if len(d) < 2:
        return 0.0, 0, 0
    h = np.arctan2(d[:, 1], d[:, 0])
    turn = np.abs((np.diff(h) + math.pi) % (2 * math.pi) - math.pi)  # at vertices 1..n-2
    s = np.concatenate([[0.0], np.cumsum(seg)])[1:-1]  # arc length at those vertices
    total = np.concatenate([[0.0], np.cumsum(turn)])  # total[k]: turning before vertex k
    f = total[1:] - s / radius  # through vertex j
    g = total[:-1] - s / radius  # before vertex i
    low = np.minimum.accumulate(g)
    j = int(np.argmax(f - low))
    return float(f[j] - low[j]), int(np.argmin(g[:j + 1])), j


def _curvature(region: Region, parts, radius: float) -> list[str]:
    out = []
    for k, p in enumerate(parts):
        excess, i, _ = sharpest_stretch(p, radius * CHORD)
        if excess > CURVATURE_ALLOWANCE:
            x, y = np.asarray(p, float)[i + 1]
            out.append(f"flight {k + 1} turns tighter than a {radius:g} m radius allows near "
                       f"{region.at(x, y)} ({math.degrees(excess):.0f} degrees too much)")
    return out


#: Slack for a track whose corners are rounded as the autopilot flies them (metres): the
#: rounded corners are sampled, and a chord between samples sags by a few millimetres.
ROUNDED_TOL = 0.02


def check_track(region: Region, settings: Settings, tracks, allowed: MultiPolygon,
                fence: MultiPolygon | None, rounding=None) -> tuple[list[str], float | None]:
    """The flown track of each mission file (``tracks``: ``(n, 2)`` local metres, home and
    every positioned item in order, and where the last item takes the aircraft) held to the
    zones' margins, inside ``allowed`` (the airspace, or the field's outline) and the fence
    margin inside ``fence``: the failures, and the least distance to the fence's edge.
    ``rounding`` (``(n, 2) -> (m, 2)``, e.g. :func:`boustro.wind.rounded`) turns each track
    into what the autopilot flies round its corners, which is held to the same (within
    :data:`ROUNDED_TOL`)."""
    failures, least = _track(region, settings, tracks, allowed, fence, CHECK_TOL)
    if rounding is not None:
        more, least_r = _rounded(region, settings, np.vstack([rounding(t) for t in tracks]),
                                 allowed, fence)
        failures += more
        if least is not None and least_r is not None:
            least = min(least, least_r)
    return failures, least


def _rounded(region: Region, settings: Settings, pts: np.ndarray, allowed, fence):
    """The points of a track rounded as the autopilot flies it (dense samples of each
    corner's curve: a chord between two of them is no part of the flight, and one across a
    reflex corner would leave a space the curve stays in), held to the margins, ``allowed``
    and the fence within :data:`ROUNDED_TOL`."""
    what = "the flown track, its corners rounded as the autopilot flies them,"
    points = shapely.points(pts)
    failures = []
    # (dwithin on prepared geometries: indexed, where a buffer of a digitised airspace and
    # distances from every sample to every edge of a digitised zone cost seconds)
    shapely.prepare(allowed)
    out = ~shapely.dwithin(allowed, points, ROUNDED_TOL)
    if out.any():
        p = pts[np.argmax(out)]
        failures.append(f"{what} leaves the airspace near {region.at(*p)}")
    for z in region.zones:
        m = settings.zone_margin(z)
        shapely.prepare(z.polygon)
        near = shapely.dwithin(z.polygon, points, m - ROUNDED_TOL)
        if near.any():
            d = shapely.distance(z.polygon, points[near])
            p = pts[near][np.argmin(d)]
            failures.append(f"{what} comes {d.min():.3f} m from exclusion zone {z.ring.label} "
                            f"(margin {m:g} m) near {region.at(*p)}")
    least = None
    if fence is not None:
        inside = shapely.covers(fence.buffer(ROUNDED_TOL, join_style="mitre"), points)
        d = shapely.distance(fence.boundary, points)
        least = float(d.min())
        if not inside.all() or least < settings.fence_margin - ROUNDED_TOL:
            p = pts[np.argmin(np.where(inside, d, -1.0))]
            failures.append(f"{what} comes {least:.3f} m from the inclusion fence (fence "
                            f"margin {settings.fence_margin:g} m) near {region.at(*p)}")
    return failures, least


def _track(region, settings, tracks, allowed, fence, tol):
    lines = [LineString(t) for t in tracks if len(t) >= 2]
    if not lines:
        return [], None
    track = MultiLineString(lines)
    failures = [f.replace("the path", "the flown track") for f in _inside(
        region, track, allowed, "airspace", tol)]
    failures += [f.replace("the path", "the flown track")
                 for f in _zone_clearance(region, settings, track, tol)[1]]
    least = None
    if fence is not None:
        least, more = _fence(region, track, fence, settings.fence_margin, tol)
        failures += [f.replace("the path", "the flown track") for f in more]
    return failures, least


def _fence(region: Region, path: MultiLineString, fence: MultiPolygon, margin: float,
           tol: float = CHECK_TOL):
    """The least distance from ``path`` to ``fence``'s edge, and the failures: outside it, or
    closer to its edge than ``margin`` (points named by ``region``)."""
    failures = _inside(region, path, fence, "inclusion fence", tol)
    d = linework_distance(fence.boundary, path)
    if not failures and d < margin - tol:
        x, y = _near(path, fence.boundary)
        failures.append(f"the path comes {d:.3f} m from the inclusion fence (fence margin "
                        f"{margin:g} m) near {region.at(x, y)}")
    return d, failures


def _inside(region: Region, path: MultiLineString, allowed, what: str,
            tol: float = CHECK_TOL) -> list[str]:
    grown = allowed.buffer(tol, join_style="mitre")
    shapely.prepare(grown)
    if grown.covers(path):
        return []
    out = path.difference(grown)
    p = out.representative_point()
    return [f"the path leaves the {what} for {out.length:.3f} m near {region.at(p.x, p.y)}"]


def _zone_clearance(region: Region, settings: Settings, path: MultiLineString,
                    tol: float = CHECK_TOL) -> tuple[float | None, list[str]]:
    min_zone, failures = None, []
    for z in region.zones:
        m = settings.zone_margin(z)
        d = float(shapely.distance(z.polygon, path))
        min_zone = d if min_zone is None else min(min_zone, d)
        if d < m - tol:
            x, y = _near(path, z.polygon)
            failures.append(f"the path comes {d:.3f} m from exclusion zone {z.ring.label} "
                            f"(margin {m:g} m) near {region.at(x, y)}")
    return min_zone, failures


def _sweep(region: Region, settings: Settings, free: MultiPolygon, sweep_lines: np.ndarray,
           transitions: np.ndarray) -> tuple[float | None, list[str]]:
    """Legs (and connections) off the boundary margin and in the free space; transitions in
    the free space."""
    if not len(sweep_lines):
        return None, []
    failures = []
    sweep = shapely.multilinestrings(sweep_lines)
    edge = region.outline.boundary
    min_boundary = linework_distance(edge, sweep)
    if min_boundary < settings.inner_margin - CHECK_TOL:
        x, y = _near(sweep, edge)
        failures.append(f"a leg or connection comes {min_boundary:.3f} m from the boundary "
                        f"(margin {settings.inner_margin:g} m) near {region.at(x, y)}")
    grown_free = free.buffer(CHECK_TOL, join_style="mitre")
    shapely.prepare(grown_free)
    inside = shapely.covers(grown_free, sweep_lines)
    if not inside.all():
        bad = sweep_lines[int(np.argmin(inside))]
        p = bad.difference(grown_free).representative_point()
        failures.append(f"{np.count_nonzero(~inside)} legs or connections leave the free "
                        f"space, e.g. near {region.at(p.x, p.y)}")
    if len(transitions):
        ok = shapely.covers(grown_free, transitions)
        if not ok.all():
            failures.append(f"{np.count_nonzero(~ok)} transitions leave the free space")
    return min_boundary, failures


def _coverage(free: MultiPolygon, parts, settings: Settings):
    covered, holes = measure_coverage(free, list(parts), settings.spacing / 2)
    holes = sorted((g for g in holes if g.area > _GAP_MIN * settings.spacing**2),
                   key=lambda g: -g.area)
    gaps = []
    for g in holes[:5]:
        c = g.representative_point()
        gaps.append((c.x, c.y, float(g.area)))
    return covered, gaps


__all__ = [
    "CHORD",
    "CURVATURE_ALLOWANCE",
    "ROUNDED_TOL",
    "check_plan",
    "check_track",
    "sharpest_stretch",
]

"""Independent self-check of a plan, with shapely only, in the local metric frame.

It re-derives nothing from the planner: it takes the input region's rings and the flight
geometry and measures, before anything is written,

- that every part of the path stays inside the boundary,
- that every point of it keeps at least each zone's margin from that zone,
- that every leg and every connection between legs keeps the boundary margin and lies in the
  free space,
- the coverage: the share of the free space within spacing/2 of the path, and where the
  largest gaps are.

Tolerance: :data:`boustro.geometry.CHECK_TOL` (1 mm).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, MultiLineString, MultiPolygon

from .geometry import CHECK_TOL
from .geometry import coverage as measure_coverage
from .types import CheckReport, Leg, Piece, Region, Settings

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
) -> CheckReport:
    """Measure the plan against the safety invariants; ``ok`` is False with the reasons in
    ``failures`` when any is broken. ``airspace`` (when a launch point is given) is where the
    whole path must stay; the survey itself (legs, and connections unless ``turnarounds``
    carry the legs past their ends, into the boundary margin) stays in the free space."""
    failures: list[str] = []
    lines = [LineString(p) for p in parts if len(p) >= 2]
    path = MultiLineString(lines)
    outline = region.outline
    allowed = outline if airspace is None else airspace
    grown_outline = allowed.buffer(CHECK_TOL, join_style="mitre")
    shapely.prepare(grown_outline)
    if lines and not grown_outline.covers(path):
        out = path.difference(grown_outline)
        failures.append(
            f"the path leaves the {'boundary' if airspace is None else 'airspace'} for "
            f"{out.length:.3f} m near "
            f"({out.representative_point().x:.2f}, {out.representative_point().y:.2f})"
        )
    min_zone = None
    for z in region.zones:
        m = settings.margin if z.margin is None else z.margin
        if not lines:
            break
        d = float(shapely.distance(z.polygon, path))
        min_zone = d if min_zone is None else min(min_zone, d)
        if d < m - CHECK_TOL:
            x, y = _near(path, z.polygon)
            failures.append(
                f"the path comes {d:.3f} m from exclusion zone {z.ring.label} (margin {m:g} m) "
                f"near ({x:.2f}, {y:.2f})"
            )
    sweep_lines = [leg.line for leg in legs] + [
        p.line for p in pieces if p.kind == "connection" and not turnarounds]
    min_boundary = None
    if sweep_lines:
        sweep = MultiLineString(sweep_lines)
        edge = outline.boundary
        min_boundary = float(shapely.distance(edge, sweep))
        if min_boundary < settings.inner_margin - CHECK_TOL:
            x, y = _near(sweep, edge)
            failures.append(
                f"a leg or connection comes {min_boundary:.3f} m from the boundary (margin "
                f"{settings.inner_margin:g} m) near ({x:.2f}, {y:.2f})"
            )
        grown_free = free.buffer(CHECK_TOL, join_style="mitre")
        shapely.prepare(grown_free)
        inside = shapely.covers(grown_free, np.array(sweep_lines, dtype=object))
        if not inside.all():
            bad = sweep_lines[int(np.argmin(inside))]
            p = bad.difference(grown_free).representative_point()
            failures.append(
                f"{np.count_nonzero(~inside)} legs or connections leave the free space, e.g. "
                f"near ({p.x:.2f}, {p.y:.2f})"
            )
        trans = [p.line for p in pieces if p.kind == "transition"]
        if trans:
            ok = shapely.covers(grown_free, np.array(trans, dtype=object))
            if not ok.all():
                failures.append(f"{np.count_nonzero(~ok)} transitions leave the free space")
    free_area = float(free.area)
    covered_area = 0.0
    gaps: list[tuple[float, float, float]] = []
    if lines and free_area > 0:
        covered_area, holes = measure_coverage(free, list(parts), settings.spacing / 2)
        holes = [g for g in holes if g.area > _GAP_MIN * settings.spacing**2]
        holes.sort(key=lambda g: -g.area)
        for g in holes[:5]:
            c = g.representative_point()
            gaps.append((c.x, c.y, float(g.area)))
    coverage = covered_area / free_area if free_area > 0 else 0.0
    return CheckReport(
        ok=not failures,
        failures=tuple(failures),
        min_zone_clearance=min_zone,
        min_boundary_clearance=min_boundary,
        coverage=coverage,
        free_area=free_area,
        covered_area=covered_area,
        gaps=tuple(gaps),
    )

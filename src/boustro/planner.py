"""The pipeline: region -> free space -> sweep frame -> cells -> legs -> route -> checked plan.

``plan`` works in local metres; :mod:`boustro.geo` takes lon/lat to such a frame and back.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, box

from .check import check_plan
from .decompose import decompose, interval_at, lattice, snap_heights
from .errors import InfeasiblePlan, SafetyCheckFailed
from .frame import SweepFrame, fewest_legs_angle
from .freespace import free_space, transit_space
from .geo import GeoFrame
from .geometry import NOISE, as_multipolygon, coverage
from .paths import Router
from .route import route
from .sweep import connect
from .types import Cell, CheckReport, Leg, Piece, Plan, Region, Settings

#: Longest survey planned (metres of legs, bounded below by free area / spacing).
MAX_SURVEY_LENGTH = 2_000_000.0
#: Rows this close (fraction of the spacing) to a vertex's height snap onto it.
SNAP = 1e-3
#: Rounds of gap-closing legs, and the least gap (in spacing^2) worth one.
GAP_ROUNDS = 3
GAP_AREA = 0.05
COVERAGE_GOAL = 0.992


@dataclass(frozen=True, eq=False)
class Spaces:
    """Where the plan may fly, in local metres: ``free`` (legs, connections, transitions) and
    ``transit`` (between pieces of free space, made only when a plan needs it). They depend on
    the margins, not the angle, so an angle search computes them once."""

    free: MultiPolygon
    region: Region
    settings: Settings

    @cached_property
    def transit(self) -> MultiPolygon:
        return transit_space(self.region, self.settings)


def spaces_for(region: Region, settings: Settings) -> Spaces:
    """The free and transit spaces of ``region`` under ``settings``' margins."""
    free = free_space(region, settings)
    if free.is_empty:
        raise InfeasiblePlan(
            f"no free space is left: the boundary margin ({settings.inner_margin:g} m) and zone "
            f"margins ({settings.margin:g} m) cover the whole region"
        )
    return Spaces(free, region, settings)


def plan(region: Region, settings: Settings, *, north: float = 0.0, verify: bool = True,
         spaces: Spaces | None = None, check: bool = True) -> Plan:
    """Plan a boustrophedon survey of ``region`` (local metres) with ``settings``.

    ``north`` is the bearing of true north in the planning grid (degrees, see
    :meth:`boustro.geo.GeoFrame.grid_north`); sweep angles in ``settings`` and in the plan are
    true headings.

    Returns a :class:`~boustro.types.Plan` whose path keeps out of every zone's margin and
    inside the boundary margin, checked independently (``verify``). Raises
    :class:`~boustro.errors.InfeasiblePlan` when the margins leave no free space, and
    :class:`~boustro.errors.SafetyCheckFailed` if the check finds a broken invariant.

    ``spaces`` reuses free and transit spaces computed earlier (:func:`spaces_for`);
    ``check=False`` skips the self-check (for comparing candidate angles only: such a plan
    says it is unchecked, and no writer accepts it).
    """
    spaces = spaces if spaces is not None else spaces_for(region, settings)
    free = spaces.free
    # Free area / spacing is a lower bound of the legs' length: refuse before an hour of work.
    bound = free.area / settings.spacing
    if bound > MAX_SURVEY_LENGTH:
        raise InfeasiblePlan(
            f"the survey would be over {bound / 1000:,.0f} km of legs (free area "
            f"{free.area / 1e6:,.1f} km2 at {settings.spacing:g} m spacing; boustro plans up to "
            f"{MAX_SURVEY_LENGTH / 1000:,.0f} km): check --spacing and the input's CRS (metres "
            "read as degrees?)")
    if settings.angle is not None:
        grid_angle = float(settings.angle) + north
    else:
        grid_angle = fewest_legs_angle(free)
    grid_angle = float(grid_angle)
    # No modulo on the grid angle: a true 0 with north at -0.002 must stay -0.002, not become
    # 179.998, which would sweep the other way up and give another (valid) decomposition.
    angle = round((grid_angle - north) % 180.0, 9) % 180.0
    frame = SweepFrame(grid_angle)
    free_s = as_multipolygon(snap_heights(frame.geom_to_sweep(free), NOISE))
    d = settings.spacing
    ys = lattice(free_s, d, SNAP * d)
    free_router = Router(free_s)

    def transit_router() -> Router | None:
        transit = spaces.transit
        return Router(frame.geom_to_sweep(transit)) if not transit.is_empty else None

    extra: dict[int, list[np.ndarray]] = {}
    for _ in range(GAP_ROUNDS + 1):
        dec = decompose(free_s, ys, d, extra)
        cell_legs = connect(list(dec.cells), free_router)
        rt = route(cell_legs, free_router, transit_router)
        more = _gap_legs(rt, dec, free_s, d, extra)
        if not more:
            break
        for s_i, rows in more.items():
            extra.setdefault(s_i, []).extend(rows)

    # Back to the local frame, in flight order.
    to_local = frame.from_sweep
    legs: list[Leg] = []
    pieces: list[Piece] = []
    parts: list[list[np.ndarray]] = [[]]
    flight: list[tuple[str, int]] = []
    cells: list[Cell] = []
    visit = {ci: k for k, ci in enumerate(rt.cells)}
    for k, (ci, z) in enumerate(zip(rt.cells, rt.zigzags, strict=True)):
        if k:
            hop = rt.hops[k - 1]
            if hop.kind == "break":
                parts.append([])
            else:
                coords = to_local(hop.coords)
                flight.append(("piece", len(pieces)))
                pieces.append(Piece(hop.kind, coords, len(parts) - 1))
                parts[-1].append(coords)
        part = len(parts) - 1
        leg_pts = to_local(np.array([[a, b] for a, b in z.legs]).reshape(-1, 2)).reshape(-1, 2, 2)
        conns = [to_local(c) for c in z.connections]
        for i, (a, b) in enumerate(leg_pts):
            if i:
                flight.append(("piece", len(pieces)))
                pieces.append(Piece("connection", conns[i - 1], part))
                parts[-1].append(conns[i - 1])
            flight.append(("leg", len(legs)))
            legs.append(Leg((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), visit[ci],
                            len(legs), part))
            parts[-1].append(np.array([a, b]))
    for ci, cl in enumerate(cell_legs):
        poly = frame.geom_from_sweep(cl.cell.polygon)
        cells.append(Cell(visit.get(ci, -1), poly, len(cl.rows)))
    cells.sort(key=lambda c: (c.index < 0, c.index))
    paths = tuple(_join(p) for p in parts if p)
    if not legs:
        raise InfeasiblePlan("the free space is too small for a single leg")
    if check:
        report = check_plan(region, settings, free, tuple(legs), tuple(pieces), paths)
    else:
        report = CheckReport(False, ("not checked",), None, None, 0.0, free.area, 0.0,
                             checked=False)
    if check and verify and not report.ok:
        raise SafetyCheckFailed("safety check failed: " + "; ".join(report.failures))
    warnings = list(region.warnings)
    if check and report.coverage < 0.99:
        where = ", ".join(f"{a:.0f} m2 near ({x:.1f}, {y:.1f})" for x, y, a in report.gaps[:3])
        warnings.append(f"coverage of the free space is {100 * report.coverage:.2f} % (< 99 %)"
                        + (f"; largest gaps: {where}" if where else ""))
    if len(paths) > 1:
        warnings.append(f"the free space falls apart into pieces no safe path joins: the survey "
                        f"is {len(paths)} separate flights")
    return Plan(
        region=region,
        settings=settings,
        angle=angle,
        free_space=free,
        cells=tuple(cells),
        cells_before_merge=len(dec.raw),
        legs=tuple(legs),
        pieces=tuple(pieces),
        parts=paths,
        check=report,
        warnings=tuple(warnings),
        flight=tuple(flight),
    )


def _gap_legs(rt, dec, free_s, spacing: float,
              extra: dict[int, list[np.ndarray]]) -> dict[int, list[np.ndarray]]:
    """Rows that would close the largest coverage gaps of a route, by strip.

    A gap is free space farther than spacing/2 from the path. While the coverage is below
    ``COVERAGE_GOAL``, the largest gaps (each above ``GAP_AREA * spacing^2``) get a row in the
    strip that holds most of the gap, at the height that covers most of it (clear of the
    strip's rows and of rows added earlier by a tenth of the spacing), until the gaps taken add
    up to the shortfall.
    """
    lines = [z.points for z in rt.zigzags] + [h.coords for h in rt.hops if h.coords is not None]
    # A coarser grid is enough to find gaps worth a leg (the check measures finer).
    _, gaps = coverage(free_s, lines, spacing / 2, step=1.0)
    shortfall = sum(g.area for g in gaps) - (1.0 - COVERAGE_GOAL) * free_s.area
    gaps = sorted((g for g in gaps if g.area > GAP_AREA * spacing**2), key=lambda g: -g.area)
    if shortfall <= 0 or not gaps or not dec.strips:
        return {}
    polys = [st.polygon for st in dec.strips]
    tree = shapely.STRtree(polys)
    more: dict[int, list[np.ndarray]] = {}
    clear = spacing / 10
    for g in gaps:
        if shortfall <= 0:
            break
        hits = tree.query(g, predicate="intersects")
        if not len(hits):
            continue
        si = max(hits.tolist(), key=lambda i: polys[i].intersection(g).area)
        _, sy0, _, sy1 = polys[si].bounds
        _, gy0, _, gy1 = g.bounds
        taken = [r[0] for r in extra.get(si, []) + more.get(si, [])]
        lo, hi = max(gy0, sy0 + clear), min(gy1, sy1 - clear)
        best, row = -1.0, None
        for y in np.linspace(lo, hi, 9).tolist() if hi > lo else []:
            if any(abs(y - t) < clear for t in taken):
                continue
            cand = interval_at(polys[si], y, g, spacing)
            if cand is None:
                continue
            got = g.intersection(box(cand[1], y - spacing / 2, cand[2], y + spacing / 2)).area
            if got > best:
                best, row = got, cand
        if row is None:
            continue
        more.setdefault(si, []).append(row)
        shortfall -= g.area
    return more


def _join(chunks: list[np.ndarray]) -> np.ndarray:
    """Concatenate path pieces that meet end to start into one vertex array."""
    out = [chunks[0]]
    for c in chunks[1:]:
        d = c[0] - out[-1][-1]
        out.append(c[1:] if abs(d[0]) <= 1e-9 and abs(d[1]) <= 1e-9 else c)
    pts = np.vstack(out)
    keep = np.ones(len(pts), bool)
    keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 1e-9
    return pts[keep]


def north_of(region: Region, frame: GeoFrame) -> float:
    """Bearing of true north in the planning grid at the region's centre (degrees)."""
    c = region.outline.centroid
    return frame.grid_north(c.x, c.y)

"""The pipeline: region -> free space -> sweep frame -> cells -> legs -> route -> checked plan.

``plan`` works in local metres; :mod:`boustro.geo` takes lon/lat to such a frame and back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon

from .check import check_plan
from .corners import clear_corners
from .decompose import (
    decompose,
    intervals_at,
    lattice,
    row_graphs,
    snap_heights,
    swath_cover,
)
from .directions import units
from .errors import InfeasiblePlan, InvalidSettings, SafetyCheckFailed
from .fixedwing import candidate_lines, chosen_lines, fixed_lines, ordered_lines, raster
from .flight import (
    Launch,
    entry_target,
    fence_for,
    home_space,
    no_route_home,
    rtl_share,
    rtl_warnings,
)
from .frame import SweepFrame, fewest_legs_angle
from .freespace import (
    SIMPLIFY_TRANSIT,
    TRANSIT_GAIN,
    dilated_zones,
    free_space,
    transit_space,
    within_area,
    within_region,
)
from .geo import GeoFrame
from .geometry import NOISE, as_multipolygon, coverage, swath, unrepeated
from .model import Cell, CheckReport, Leg, Piece, PieceKind, Plan, Region, Settings
from .paths import Router
from .route import HopKind, cost_bound, route
from .sweep import connect
from .turns import fly_turns
from .wind import Vehicle

#: Longest survey planned (metres of legs, bounded below by free area / spacing).
MAX_SURVEY_LENGTH = 2_000_000.0
#: Rows this close (fraction of the spacing) to a vertex's height snap onto it.
SNAP = 1e-3
#: Rounds of gap-closing legs, and the least gap (in spacing^2) worth one.
GAP_ROUNDS = 3
GAP_AREA = 0.05
#: Coverage below which gaps get legs: 99 % of the free space, and a twentieth of a percent
#: for the sampled measure's error on large plans (small ones are measured exactly). Higher,
#: a digitised edge's bumps (the noise, not the field) would each get a leg.
COVERAGE_GOAL = 0.9905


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
        # The free space is offset from one skeleton, the transit space zone by zone: their
        # edges may differ by a rounding, so the free space is added to be sure it is inside.
        # Simplified (SIMPLIFY_TRANSIT): a digitised wall's wiggles cost every turnaround's
        # connection and every transit a search round them.
        return as_multipolygon(within_area(transit_space(self.region, self.settings,
                                                         self.dilated),
                                           SIMPLIFY_TRANSIT, TRANSIT_GAIN).union(self.free))

    @cached_property
    def dilated(self):
        """Every zone grown by its margin."""
        return dilated_zones(self.region, self.settings)

    @cached_property
    def closing(self) -> Router:
        """The router of the transits that bring a flight without a launch point back to
        where it started: the field less every zone grown by its margin (local metres)."""
        return Router(self.clear(self.region.outline))

    def turn_space(self, launch: Launch | None) -> MultiPolygon:
        """Where legs carried on past their ends fly: the transit space, inside a given
        airspace shrunk by the fence margin (the field may reach the fence there)."""
        if launch is None or launch.fence is None:
            return self.transit
        cache = self.__dict__.setdefault("_turn", {})
        key = id(launch)
        if key not in cache:
            cache[key] = (launch, as_multipolygon(self.transit.intersection(launch.airspace)))
        return cache[key][1]

    def clear(self, airspace: MultiPolygon) -> MultiPolygon:
        """``airspace`` less every zone grown by its margin: where home transits (and a
        fixed-wing's turns) fly. Computed once per airspace."""
        cache = self.__dict__.setdefault("_clear", {})
        # Keyed by identity, with the airspace held so that its id cannot be reused.
        hit = cache.get(id(airspace))
        if hit is None:
            space = home_space(airspace, self.dilated, self.free, self.settings.inner_margin)
            hit = cache[id(airspace)] = (airspace, space)
        return hit[1]

    def reachable(self, launch: Launch | None) -> tuple[Spaces, tuple[Polygon, ...]]:
        """The spaces a flight from ``launch`` can survey, and the pockets of free space it
        cannot: pieces that lie in no part of :meth:`clear` (the airspace less the zones'
        margins) that holds home, so that every way to them crosses a margin or leaves the
        airspace (enclosed by zones, say). Without a launch point, or with none cut off,
        these spaces and no pocket. Once per launch."""
        if launch is None:
            return self, ()
        cache = self.__dict__.setdefault("_reach", {})
        if id(launch) not in cache:
            cache[id(launch)] = (launch, *self._reachable(launch))
        return cache[id(launch)][1:]

    def _reachable(self, launch: Launch) -> tuple[Spaces, tuple[Polygon, ...]]:
        parts = list(self.clear(launch.airspace).geoms)
        home = Point(launch.home)
        near = np.array([p.distance(home) for p in parts])
        space = parts[int(np.argmin(near))]  # home keeps the margins: in (or on) one part
        grown = space.buffer(NOISE)
        shapely.prepare(grown)
        pieces = list(self.free.geoms)
        inside = [grown.covers(p.representative_point()) for p in pieces]
        if all(inside):
            return self, ()
        kept = [p for p, ok in zip(pieces, inside, strict=True) if ok]
        if not kept:
            raise InfeasiblePlan(no_way_in(self.region, launch, pieces))
        out = Spaces(as_multipolygon(shapely.union_all(kept)), self.region, self.settings)
        for key in ("dilated", "transit"):  # they do not depend on which pieces are flown
            if key in self.__dict__:
                out.__dict__[key] = self.__dict__[key]
        return out, tuple(p for p, ok in zip(pieces, inside, strict=True) if not ok)

    def fixed_wing_airspace(self, launch: Launch | None, turnaround: float,
                            radius: float) -> MultiPolygon:
        """:func:`_fixed_wing_airspace`, once per launch, turnaround and radius."""
        cache = self.__dict__.setdefault("_fixed_wing", {})
        key = (launch, turnaround, radius)  # a Launch hashes by identity
        if key not in cache:
            cache[key] = _fixed_wing_airspace(self.region, launch, turnaround, radius)
        return cache[key]


def spaces_for(region: Region, settings: Settings) -> Spaces:
    """The free and transit spaces of ``region`` under ``settings``' margins, built from
    its simplified copy (:func:`~boustro.freespace.within_region`), which lies inside it."""
    region = within_region(region, settings)
    dilated = dilated_zones(region, settings)  # (the free space, transit space and check's)
    free = free_space(region, settings, dilated)
    if free.is_empty:
        raise InfeasiblePlan(
            f"no free space is left: the boundary margin ({settings.inner_margin:g} m) and zone "
            f"margins ({settings.margin:g} m) cover the whole region"
        )
    spaces = Spaces(free, region, settings)
    spaces.__dict__["dilated"] = dilated
    return spaces


def plan(region: Region, settings: Settings, *, north: float = 0.0,
         spaces: Spaces | None = None, check: bool = True, launch: Launch | None = None,
         entry: str = "auto", turnaround: float = 0.0,
         turn_radius: float | None = None, pace=None, vehicle: Vehicle | None = None,
         cell_angles: bool = False, rounded: bool = True,
         into_wind: float | None = None) -> Plan:
    """Plan a boustrophedon survey of ``region`` (local metres) with ``settings``.

    ``north`` is the bearing of true north in the planning grid (degrees, see
    :meth:`boustro.geo.GeoFrame.grid_north`); sweep angles in ``settings`` and in the plan are
    true headings. ``pace`` (seconds per metre along unit directions of the planning grid,
    ``(n, 2) -> (n,)``; see :func:`boustro.wind.pace`) makes entry corners and the order the
    quickest in that wind rather than the shortest. ``launch``
    (:func:`boustro.flight.launch_for`) makes the flight take off
    from home and come back to it by safe transits; ``entry`` (``"auto"`` or a compass point,
    ``"NE"``) picks where the survey starts, else the least total length does.

    Returns a :class:`~boustro.model.Plan` whose path keeps out of every zone's margin and
    inside the boundary margin (the airspace, for home transits), checked independently.
    Raises :class:`~boustro.errors.InfeasiblePlan` when the margins leave no free space or no
    safe way joins home and the survey, and :class:`~boustro.errors.SafetyCheckFailed` if the
    check finds a broken invariant.

    ``vehicle`` (a multirotor; default 5 m/s with ArduCopter's limits) is how the corners
    are flown: vertices whose rounding would enter a margin are moved out of their bends
    (:mod:`boustro.corners`). ``cell_angles`` (a multirotor): each cell, or run of its rows,
    swept in a direction of its own where its zig-zag flies quicker that way
    (:mod:`boustro.directions`); the caller keeps whichever plan flies faster.
    ``rounded=False`` leaves the corners as planned, not cleared of the autopilot's rounding
    (a preview that is drawn, never flown). A fixed-wing (``turn_radius``) takes off and
    lands ``vehicle.approach`` metres straight, toward ``into_wind`` (the true bearing the
    wind blows from, degrees) where that fits.

    ``spaces`` reuses free and transit spaces computed earlier (:func:`spaces_for`);
    ``check=False`` skips the self-check (for comparing candidate angles only: such a plan
    says it is unchecked, no writer accepts it, and its straight-RTL share is ``None`` until
    :func:`checked`).

    Parameters
    ----------
    region : Region
        The field and its zones, local metres (:func:`boustro.region.build_region`).
    settings : Settings
        Spacing, margins (metres) and the sweep angle (degrees from north; ``None``: the
        fewest legs).
    north, spaces, check, launch, entry, turnaround, turn_radius, pace, vehicle
        As above.

    Returns
    -------
    Plan
        Legs, pieces and flight parts in local metres, with the self-check's report.

    Raises
    ------
    InfeasiblePlan
        The margins leave no free space, or no safe way joins home and the survey.
    SafetyCheckFailed
        The independent check found a broken invariant (never expected).

    Examples
    --------
    A 200 x 120 m field with a 40 m shed in it, legs east-west 20 m apart:

    >>> import boustro
    >>> field = [(0, 0), (200, 0), (200, 120), (0, 120)]
    >>> shed = [(80, 40), (120, 40), (120, 80), (80, 80)]
    >>> p = plan(boustro.region_from_polygon(field, [shed]),
    ...          boustro.Settings(spacing=20, margin=5, angle=90))
    >>> len(p.legs), len(p.cells), p.check.ok, round(p.check.min_zone_clearance, 2)
    (8, 2, True, 5.0)
    """
    spaces = spaces if spaces is not None else spaces_for(region, settings)
    free = spaces.free  # the whole free space: the coverage counts what a skip cost
    spaces, pockets = spaces.reachable(launch)
    refuse_huge(spaces.free, settings)
    grid_angle = float(settings.angle) + north if settings.angle is not None else float(
        fewest_legs_angle(spaces.free))
    # No modulo on the grid angle: a true 0 with north at -0.002 must stay -0.002, not become
    # 179.998, which would sweep the other way up and give another (valid) decomposition.
    angle = round((grid_angle - north) % 180.0, 9) % 180.0
    frame = SweepFrame(grid_angle)
    start = entry_target(spaces.free, entry)
    if start is None and launch is not None:
        start = np.asarray(launch.home, float)
    # Without a launch point the flight comes back to where it began (and lands there): the
    # route's corners are chosen for that (closed), unless an entry side fixes the start.
    ends = (None if start is None else frame.to_sweep(start[None, :])[0],
            None if launch is None else frame.to_sweep(np.array([launch.home]))[0])
    check_turnaround(turnaround)
    airspace, turn = _turn_spaces(spaces, launch, turnaround, turn_radius)
    sweep_pace = None if pace is None else (lambda u: pace(frame.from_sweep(u)))
    per_cell = (vehicle or Vehicle(5.0)) if cell_angles and turn_radius is None else None
    unit_list = None
    if turn_radius is not None:  # straight lines and turns outside them (a fixed-wing)
        flown, cells = _fixed_wing_lines(spaces, settings, (grid_angle, angle), launch,
                                         turnaround, turn_radius, turn)
        raw_cells = len(cells)
        if check:  # (an angle search compares unchecked plans)
            toward = None if into_wind is None else math.radians(90.0 - (into_wind + north))
            flown = _flyable(flown, turn_radius, turn,
                             vehicle.approach if vehicle is not None else 0.0, toward)
    else:
        cell_legs, rt, raw_cells, unit_list = _survey(frame, spaces, settings, ends,
                                                  (turn, turnaround), sweep_pace, per_cell)
        flown = _assemble(rt, frame, spaces, _home_router(spaces, launch, frame))
        if launch is None:
            flown = _closed(flown, spaces)
        if check and rounded:
            flown = _corners_cleared(flown, spaces, airspace, vehicle)
        cells = _cells(cell_legs, rt, frame, unit_list, angle)
    if not flown.legs:
        raise InfeasiblePlan("the free space is too small for a single leg")
    fence = fence_for(region.outline, launch, airspace, settings.fence_margin)
    report = verified(region, settings, free, flown.legs, flown.pieces, flown.paths,
                      airspace, turnaround > 0 or turn_radius is not None, fence,
                      turn_radius) if check else \
        CheckReport(
        False, ("not checked",), None, None, 0.0, free.area, 0.0, checked=False)
    info, warnings, unsafe = _plan_info(spaces, launch, flown, pockets, turnaround,
                                        turn_radius, check)
    if unit_list is not None:
        info += (("cell_angles_deg", [c.angle for c in cells if c.index >= 0]),)
    if turn_radius is not None and check and vehicle is not None and vehicle.approach > 0:
        warnings = [*warnings, *_approach_warnings(flown, vehicle.approach, into_wind, north,
                                                   launch is not None)]
    return Plan(region=region, settings=settings, angle=angle, free_space=free,
                cells=tuple(cells), cells_before_merge=raw_cells, legs=flown.legs,
                pieces=flown.pieces, parts=flown.paths, check=report,
                warnings=tuple(_warnings(region, report, flown.paths, check) + warnings),
                flight=flown.flight, info=info, launch=launch, rtl_unsafe=unsafe,
                airspace=airspace, fence=fence, dilated=spaces.dilated)


def _turn_spaces(spaces: Spaces, launch: Launch | None, turnaround: float,
                 turn_radius: float | None):
    """The airspace (``None``: the field) and where legs carried on past their ends (or a
    fixed-wing's turns) fly. Turnarounds stay over the field (its boundary, clear of every
    zone's margin): the airspace a launch point opens is for getting there, not for turning.
    A fixed-wing turns in its airspace (see :func:`_fixed_wing_airspace`)."""
    airspace = None if launch is None else launch.airspace
    if turn_radius is not None:
        airspace = spaces.fixed_wing_airspace(launch, turnaround, turn_radius)
        return airspace, spaces.clear(airspace)
    # (the transit space is made only for legs carried on past their ends)
    return airspace, spaces.turn_space(launch) if turnaround > 0 else None


def checked(p: Plan, turnaround: float = 0.0, spaces: Spaces | None = None,
            vehicle: Vehicle | None = None) -> Plan:
    """A plan made with ``check=False`` (multirotor) checked as :func:`plan` would have: its
    corners cleared for ``vehicle``, the same self-check, coverage warning and straight-RTL
    share (from ``spaces``' zones grown by their margins, else computed), without planning
    it again."""
    spaces = spaces if spaces is not None else Spaces(p.free_space, p.region, p.settings)
    flown = _corners_cleared(_Flown(p.legs, p.pieces, p.parts, p.flight), spaces, p.airspace,
                             vehicle)
    transit = round(sum(pc.length for pc in flown.pieces
                        if pc.kind == PieceKind.HOME_TRANSIT), 2)
    p = replace(p, pieces=flown.pieces, parts=flown.paths, info=tuple(
        (k, transit if k == "home_transit_m" else v) for k, v in p.info))
    report = verified(p.region, p.settings, p.free_space, p.legs, p.pieces, p.parts,
                      p.airspace, turnaround > 0, p.fence)
    extra = [w for w in _warnings(p.region, report, p.parts, True) if w not in p.warnings]
    p = replace(p, check=report, warnings=(*p.warnings, *extra))
    if p.launch is None or dict(p.info).get("straight_rtl_unsafe_share", 0.0) is not None:
        return p
    share, stretches = rtl_share(p.parts, p.launch.home, spaces.dilated)
    info = tuple((k, round(share, 4) if k == "straight_rtl_unsafe_share" else v)
                 for k, v in p.info)
    return replace(p, info=info, warnings=(*p.warnings, *rtl_warnings(share)),
                   rtl_unsafe=tuple(stretches))


def crosshatched(a: Plan, b: Plan, past_ends: bool = False, *, spaces: Spaces | None = None,
                 vehicle: Vehicle | None = None, joined: bool = True) -> Plan:
    """Two grids of one field as one plan (a crosshatch for 3D models): ``a``'s flights,
    then ``b``'s (``b`` planned at ``a``'s angle plus 90 degrees, with the same launch and
    settings). With ``joined`` (a multirotor's grids) ``a``'s last flight part flies on into
    ``b``'s first by a transit through the field clear of every zone's margin
    (:func:`_join_grids`): one flight where each grid alone was one, its corners cleared for
    ``vehicle`` again; else (a fixed-wing) each part stays as it was planned and checked.
    The union is checked again, its coverage that of both grids' legs. The mission files and
    sorties take the flights in this order."""
    spaces = spaces if spaces is not None else spaces_for(a.region, a.settings)
    cells = (*a.cells, *(replace(c, index=c.index + len(a.cells) if c.index >= 0 else -1)
                         for c in b.cells))
    flown = _join_grids(a, b, spaces, vehicle) if joined else _side_by_side(a, b)
    report = verified(a.region, a.settings, a.free_space, flown.legs, flown.pieces,
                      flown.paths, a.airspace, past_ends, a.fence)
    parts, pieces = flown.paths, flown.pieces
    new: dict[str, object] = {}
    unsafe, rtl = (*a.rtl_unsafe, *b.rtl_unsafe), []
    if a.launch is not None:
        share, stretches = rtl_share(parts, a.launch.home, spaces.dilated)
        unsafe, rtl = tuple(stretches), rtl_warnings(share)
        new = {"straight_rtl_unsafe_share": round(share, 4), "home_transit_m": round(sum(
            pc.length for pc in pieces if pc.kind == PieceKind.HOME_TRANSIT), 2)}
    info = (*((k, new.get(k, v)) for k, v in a.info),
            ("pattern", {"name": "crosshatch", "angles_deg": [round(a.angle, 4),
                                                               round(b.angle, 4)],
                         "joined": joined}))
    # The grids' own coverage and straight-RTL warnings are said again of the union; that
    # the free space falls apart is said once (the first grid's).
    stale = ("the legs (camera on) cover", "straight return to")
    kept = [w for w in dict.fromkeys((*a.warnings, *(w for w in b.warnings if "falls apart"
                                                      not in w))) if not any(t in w for t in stale)]
    fresh = [w for w in _warnings(a.region, report, parts, True)[len(a.region.warnings):]
             if "falls apart" not in w]
    warnings = (*kept, *fresh, *rtl)
    return replace(a, cells=cells, cells_before_merge=a.cells_before_merge
                   + b.cells_before_merge, legs=flown.legs, pieces=pieces, parts=parts,
                   check=report, warnings=warnings, flight=flown.flight, info=info,
                   rtl_unsafe=unsafe)


def _entries(p: Plan, cells: int = 0, parts: int = 0) -> list[tuple[str, Leg | Piece]]:
    """``p``'s flight in order as its legs and pieces, their cells and parts shifted by
    ``cells`` and ``parts``."""
    out: list[tuple[str, Leg | Piece]] = []
    for what, i in p.flight:
        if what == "leg":
            leg = p.legs[i]
            out.append((what, replace(leg, part=leg.part + parts, cell=leg.cell + cells)))
        else:
            out.append((what, replace(p.pieces[i], part=p.pieces[i].part + parts)))
    return out


def _flown_of(entries: list[tuple[str, Leg | Piece]]) -> _Flown:
    """Legs, pieces, flight order and one path per part from legs and pieces in flight
    order (the legs numbered again in that order)."""
    legs: list[Leg] = []
    pieces: list[Piece] = []
    flight: list[tuple[str, int]] = []
    for what, item in entries:
        if what == "leg":
            flight.append(("leg", len(legs)))
            legs.append(replace(item, index=len(legs)))
        else:
            flight.append(("piece", len(pieces)))
            pieces.append(item)
    legs_t, pieces_t, flight_t = tuple(legs), tuple(pieces), tuple(flight)
    return _Flown(legs_t, pieces_t, paths_of(legs_t, pieces_t, flight_t), flight_t)


def _side_by_side(a: Plan, b: Plan) -> _Flown:
    """``a``'s flight parts, then ``b``'s, each as it was."""
    return _flown_of([*_entries(a), *_entries(b, len(a.cells), len(a.parts))])


def _join_grids(a: Plan, b: Plan, spaces: Spaces, vehicle: Vehicle | None) -> _Flown:
    """``a``'s flight parts and ``b``'s with ``a``'s last part flown on into ``b``'s first:
    ``a``'s way home (to the launch point, or back to where it took off) and ``b``'s way out
    from the launch point give way to one transit between the grids, in the field clear of
    every zone's margin (:attr:`Spaces.closing`); without a launch point the joined part is
    closed again (:func:`_closed`). Corners are cleared again for ``vehicle``."""
    last = len(a.parts) - 1
    first = _entries(a)
    second = _entries(b, len(a.cells), last)
    home = PieceKind.HOME_TRANSIT
    if first and first[-1][0] == "piece" and first[-1][1].kind == home:
        first.pop()  # a's last way home (or back to where it took off)
    head = [e for e in second if e[1].part == last]
    tail = [e for e in second if e[1].part != last]
    if head and head[0][0] == "piece" and head[0][1].kind == home:
        head.pop(0)  # b's way out from the launch point
    if a.launch is None and head and head[-1][0] == "piece" and head[-1][1].kind == home:
        head.pop()  # b's way back to where its first part took off: closed again below
    end = _end_of(first[-1][1])
    start = _start_of(head[0][1])
    if math.dist(end, start) > 1e-6:
        way = spaces.closing.path(end, start)
        if way is None:
            raise no_route_home("from the first grid to the second", end, start,
                                spaces.region, spaces.dilated)
        first.append(("piece", Piece(PieceKind.TRANSIT, np.asarray(way, float), last)))
    flown = _flown_of([*first, *head, *tail])
    if a.launch is None:
        flown = _closed(flown, spaces)
    return _corners_cleared(flown, spaces, a.airspace, vehicle)


def _end_of(item: Leg | Piece) -> np.ndarray:
    return np.asarray(item.end if isinstance(item, Leg) else item.coords[-1], float)


def _start_of(item: Leg | Piece) -> np.ndarray:
    return np.asarray(item.start if isinstance(item, Leg) else item.coords[0], float)


def verified(region: Region, settings: Settings, free, legs, pieces, parts, airspace,
             past_ends: bool, fence=None, turn_radius: float | None = None) -> CheckReport:
    """The self-check's report (:func:`boustro.check.check_plan`); raises
    :class:`~boustro.errors.SafetyCheckFailed` with its failures if it did not pass."""
    report = check_plan(region, settings, free, legs, pieces, parts, airspace, past_ends,
                        fence, turn_radius)
    if not report.ok:
        raise SafetyCheckFailed("safety check failed: " + "; ".join(report.failures))
    return report


def check_turnaround(turnaround: float) -> float:
    """``turnaround`` (metres past each leg's end), refused unless a finite number >= 0."""
    if not (math.isfinite(turnaround) and turnaround >= 0):
        raise InvalidSettings("turnaround", f"must be a number of metres >= 0, got "
                              f"{turnaround!r}")
    return turnaround


def refuse_huge(free: MultiPolygon, settings: Settings) -> None:
    """Refuse a survey whose legs would exceed ``MAX_SURVEY_LENGTH`` (metres read as degrees,
    a spacing in the wrong unit) before any work is spent on it."""
    # Free area / spacing is a lower bound of the legs' length: refuse before an hour of work.
    bound = free.area / settings.spacing
    if bound > MAX_SURVEY_LENGTH:
        raise InfeasiblePlan(
            f"the survey would be over {bound / 1000:,.0f} km of legs (free area "
            f"{free.area / 1e6:,.1f} km2 at {settings.spacing:g} m spacing; boustro plans up to "
            f"{MAX_SURVEY_LENGTH / 1000:,.0f} km): check `spacing` and the input's CRS (metres "
            "read as degrees?)")


def _survey(frame: SweepFrame, spaces: Spaces, settings: Settings, ends, turnaround,
            pace=None, per_cell: Vehicle | None = None):
    """Decompose, place legs, route; then add legs where coverage shows gaps, and route again
    (in the sweep frame). ``ends``: where the flight starts and ends, if known;
    ``turnaround``: ``(space, metres)`` legs may be carried on in past their ends.
    ``per_cell`` (the vehicle): then the cells' groups swept in directions of their own where
    quicker, and routed again (:func:`boustro.directions.units`); the units, else ``None``."""
    free_s = as_multipolygon(snap_heights(frame.geom_to_sweep(spaces.free), NOISE))
    d = settings.spacing
    ys = lattice(free_s, d, SNAP * d)
    free_router = Router(free_s)
    turn_space, run = turnaround
    # The free space's heights were snapped (by up to NOISE): the legs' ends are on its
    # edge, so the space they run on into holds it as snapped.
    turn = Router(as_multipolygon(shapely.union(frame.geom_to_sweep(turn_space), free_s))) \
        if run > 0 else None

    def transit_router() -> Router | None:
        if turn is not None:  # legs end past the free space: hops start and end in this one
            return turn
        transit = spaces.transit
        return Router(frame.geom_to_sweep(transit)) if not transit.is_empty else None

    memo: dict = {}  # connections found, for every round and bridge limit (same routers)

    def rounds(graph, bound: float = math.inf):
        """The plan on ``graph``'s rows with gap legs added; ``None`` when its first route
        already costs more than ``bound`` (gap legs only add legs to fly)."""
        extra: dict[int, list[np.ndarray]] = {}
        for k in range(GAP_ROUNDS + 1):
            dec = decompose(free_s, ys, d, extra, graph)
            if k == 0 and bound < math.inf and cost_bound(connect(
                    list(dec.cells), free_router, turn, run, dec.bridges, straight=True),
                    ends[0], pace) > bound:
                return None  # its chords alone cost more than the plan to beat
            cell_legs = connect(list(dec.cells), free_router, turn, run, dec.bridges,
                                where=lambda p: spaces.region.at(*frame.from_sweep(
                                    np.asarray(p, float)[None, :])[0]), memo=memo)
            rt = route(cell_legs, free_router, transit_router, start=ends[0], end=ends[1],
                       closed=True,
                       pace=pace, bound=bound if k == 0 else math.inf)
            if k == 0 and rt.cost > bound:
                return None
            more = _gap_legs(rt, dec, free_s, d, extra)
            if not more:
                break
            for s_i, rows in more.items():
                extra.setdefault(s_i, []).extend(rows)
        return cell_legs, rt, len(dec.raw)

    # A bridge saves a leg, but the cells it joins may fly worse than the pieces did (a row
    # near a zone's straight margin edge, stepped under it): where bridges step farther than
    # a shallower limit, that limit is planned too, down to none, and the quickest is flown.
    graphs = row_graphs(free_s, ys, d)  # the same rows and strips in every round
    best = None
    for graph in reversed(graphs):  # fewest bridges first; a deeper one flown on a tie
        other = rounds(graph, math.inf if best is None else best[1].cost + 1e-9)
        if other is not None and (best is None or other[1].cost <= best[1].cost + 1e-9):
            best = other
    cell_legs, rt, raw = best
    if per_cell is None:
        return cell_legs, rt, raw, None
    order = [i for i, cl in enumerate(cell_legs) if len(cl.rows)]
    found = units(cell_legs, order, free_s, d, per_cell, pace,
                  frame.geom_to_sweep(turn_space) if run > 0 else None, run)
    if found is None:
        return cell_legs, rt, raw, None
    rt = route(None, free_router, transit_router, start=ends[0], end=ends[1], closed=True,
               pace=pace, options=(list(range(len(found))),
                                   {k: list(u.options) for k, u in enumerate(found)}))
    return cell_legs, rt, raw, found


@dataclass(frozen=True, eq=False)
class _Flown:
    legs: tuple[Leg, ...]
    pieces: tuple[Piece, ...]
    paths: tuple[np.ndarray, ...]
    flight: tuple[tuple[str, int], ...]


def _assemble(rt, frame: SweepFrame, spaces: Spaces, home) -> _Flown:
    """The route back in the local frame, in flight order: legs, pieces (connections, hops,
    home transits when ``home`` = ``(router, home in the sweep frame)``) and one path per
    flight part."""
    to_local = frame.from_sweep
    legs: list[Leg] = []
    pieces: list[Piece] = []
    parts: list[list[np.ndarray]] = [[]]
    flight: list[tuple[str, int]] = []

    def add(kind: str, coords: np.ndarray) -> None:
        flight.append(("piece", len(pieces)))
        pieces.append(Piece(kind, coords, len(parts) - 1))
        parts[-1].append(coords)

    def home_leg(a: np.ndarray, b: np.ndarray, what: str) -> None:
        path = home[0].path(a, b)
        if path is None:
            raise no_route_home(what, to_local(a[None, :])[0], to_local(b[None, :])[0],
                                spaces.region, spaces.dilated)
        add(PieceKind.HOME_TRANSIT, to_local(path))

    visit = {ci: k for k, ci in enumerate(rt.cells)}
    for k, (ci, z) in enumerate(zip(rt.cells, rt.zigzags, strict=True)):
        hop = rt.hops[k - 1] if k else None
        if hop is not None and hop.kind == HopKind.BREAK:
            if home is not None:
                home_leg(rt.zigzags[k - 1].exit, home[1], "back to the launch point")
            parts.append([])
        elif hop is not None:
            add(PieceKind(hop.kind), to_local(hop.coords))
        if home is not None and (k == 0 or hop.kind == HopKind.BREAK):
            home_leg(home[1], z.entry, "from the launch point to the survey")
        part = len(parts) - 1
        leg_pts = to_local(np.array([[a, b] for a, b in z.legs]).reshape(-1, 2)).reshape(-1, 2, 2)
        runs = z.turnarounds or [(None, None)] * len(leg_pts)
        vias = z.vias or [np.zeros((0, 2))] * len(leg_pts)
        for i, ((a, b), (run_in, run_out), via) in enumerate(zip(leg_pts, runs, vias,
                                                                  strict=True)):
            if i:
                add(PieceKind.CONNECTION, to_local(z.connections[i - 1]))
            if run_in is not None:
                add(PieceKind.TURNAROUND, to_local(run_in))
            flight.append(("leg", len(legs)))
            via = to_local(via) if len(via) else via
            legs.append(Leg((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), visit[ci],
                            len(legs), part, tuple(map(tuple, via.tolist()))))
            parts[-1].append(np.vstack([a, via, b]))
            if run_out is not None:
                add(PieceKind.TURNAROUND, to_local(run_out))
    if home is not None and rt.zigzags:
        home_leg(rt.zigzags[-1].exit, home[1], "back to the launch point")
    paths = tuple(_join(p) for p in parts if p)
    return _Flown(tuple(legs), tuple(pieces), paths, tuple(flight))


def _closed(flown: _Flown, spaces: Spaces) -> _Flown:
    """Without a launch point: each flight part flown back to where it took off (its first
    point) by a planned transit in ``spaces.closing``, so that the mission ends where it
    started and no straight return to launch crosses what the self-check has not seen."""
    router = spaces.closing
    pieces, flight, paths = list(flown.pieces), [], []

    def part_of(entry: tuple[str, int]) -> int:
        return flown.legs[entry[1]].part if entry[0] == "leg" else flown.pieces[entry[1]].part

    entries = list(flown.flight)
    for k, entry in enumerate(entries):
        flight.append(entry)
        if k + 1 < len(entries) and part_of(entries[k + 1]) == part_of(entry):
            continue
        part = part_of(entry)
        path = flown.paths[part]
        a, b = path[-1], path[0]
        if math.dist(a, b) > 1e-6:
            back = router.path(a, b)
            if back is None:
                raise no_route_home("back to where the flight started", a, b, spaces.region,
                                    spaces.dilated)
            back = np.asarray(back, float)
            flight.append(("piece", len(pieces)))
            pieces.append(Piece(PieceKind.HOME_TRANSIT, back, part))
            path = _join([path, back])
        paths.append(path)
    return _Flown(flown.legs, tuple(pieces), tuple(paths), tuple(flight))


def _corners_cleared(flown: _Flown, spaces: Spaces, airspace, vehicle) -> _Flown:
    """The flight with the vertices whose rounding by the autopilot would enter a zone's
    margin or leave the airspace moved out of their bends (:func:`boustro.corners.
    clear_corners`)."""
    allowed = airspace if airspace is not None else spaces.region.outline
    def rebuild(pieces):
        return paths_of(flown.legs, pieces, flown.flight)

    pieces, moved = clear_corners(flown.pieces, rebuild, spaces.dilated, allowed,
                                  vehicle if vehicle is not None else Vehicle(5.0),
                                  spaces.free)
    if not moved:
        return flown
    return _Flown(flown.legs, pieces, rebuild(pieces), flown.flight)


def paths_of(legs, pieces, flight) -> tuple[np.ndarray, ...]:
    """One joined path per flight part, in flight order."""
    parts: dict[int, list[np.ndarray]] = {}
    for what, i in flight:
        item = legs[i] if what == "leg" else pieces[i]
        coords = item.points if what == "leg" else item.coords
        parts.setdefault(item.part, []).append(coords)
    return tuple(_join(parts[k]) for k in sorted(parts))


def _fixed_wing_airspace(region: Region, launch: Launch | None, turnaround: float,
                         radius: float) -> MultiPolygon:
    """Where a fixed-wing may fly: the airspace given with the launch point, else the field
    grown by the turnaround and two turn radii (room to turn outside it, as QGroundControl's
    fixed-wing surveys do), and what a launch point adds to it."""
    if launch is not None and launch.given:
        return launch.airspace
    room = region.outline.buffer(turnaround + 2 * radius, join_style="mitre")
    return as_multipolygon(room if launch is None else room.union(launch.airspace))


def _flyable(flown: _Flown, radius: float, space, approach: float = 0.0,
             toward: float | None = None) -> _Flown:
    """The flight with its turns flown as arcs of ``radius`` inside ``space`` (local metres),
    the take-off and landing ``approach`` metres straight (heading ``toward``, radians in
    the planning frame, where it fits: see :func:`boustro.turns.fly_turns`)."""
    grown = space.buffer(1e-5, join_style="mitre")
    shapely.prepare(grown)
    wide = as_multipolygon(space.buffer(-radius))
    router = Router(wide) if not wide.is_empty else None

    def detour(a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        """A path a turn radius clear of every obstacle, between the points of that
        space nearest ``a`` and ``b``."""
        if router is None:
            return None
        ends = [np.asarray(shapely.get_coordinates(shapely.shortest_line(Point(p), wide))[-1])
                for p in (a, b)]
        return router.path(*ends)

    legs_out, pieces, flight = fly_turns(flown.legs, flown.pieces, flown.flight, radius, grown,
                                         detour, approach, toward)
    return _Flown(tuple(legs_out), tuple(pieces), paths_of(legs_out, pieces, flight),
                  tuple(flight))


@dataclass(frozen=True, eq=False)
class _Swaths:
    """The ground a family of fixed-wing lines sees (local metres), a cell's source: made
    when first asked for (the candidates of an angle search never ask)."""

    lines: tuple[np.ndarray, ...]
    half_width: float
    free: MultiPolygon

    @cached_property
    def polygon(self):
        return swath(list(self.lines), self.half_width).intersection(self.free)


@dataclass(frozen=True, eq=False)
class _WingSpace:
    """What a fixed-wing's plans at every angle share (local metres): where it may fly
    (prepared, grown by a slack), the router of its home transits, the lines along the
    zones' sides and the raster its lines' coverage is counted on."""

    grown: MultiPolygon
    router: Router
    zone_sides: tuple
    raster: np.ndarray


def _wing_space(spaces: Spaces, settings: Settings, launch: Launch | None,
                turnaround: float, radius: float, space: MultiPolygon) -> _WingSpace:
    """:class:`_WingSpace` of ``space`` (the airspace less the zones' margins), once per
    launch, turnaround and radius."""
    cache = spaces.__dict__.setdefault("_wing", {})
    key = (launch, turnaround, radius)  # (the space depends on the launch's airspace)
    if key not in cache:
        grown = space.buffer(1e-5, join_style="mitre")
        shapely.prepare(grown)
        cache[key] = _WingSpace(grown, Router(as_multipolygon(space)), tuple(fixed_lines(
            spaces.free, grown, spaces.dilated, settings.spacing, radius, turnaround,
            settings.tracking)), raster(spaces.free, settings.spacing))
    return cache[key]


def _approach_warnings(flown: _Flown, asked: float, into_wind: float | None,
                       north: float, climbs: bool = False) -> list[str]:
    """What a pilot must know of a fixed-wing's final approach (the last segment of each
    flight part, local metres) and, with ``climbs`` (from a launch point), its climb-out
    (the first): shorter than ``asked`` where the airspace had no room, or not into the wind
    (``into_wind``: the bearing it blows from) where that did not fit."""
    out = []
    for k, path in enumerate(flown.paths):
        if len(path) < 2:
            continue
        ends = [("final approach", "landing", path[-2], path[-1])]
        if climbs:
            ends.append(("climb-out", "take-off", path[0], path[1]))
        for what, act, a, b in ends:
            d = np.asarray(b, float) - np.asarray(a, float)
            length = float(np.hypot(*d))
            if length < asked - 0.5:
                out.append(f"flight {k + 1}: the {what} is {length:.0f} m straight, not the "
                           f"{asked:g} m asked (`approach`): no room for it in the airspace "
                           "clear of the zones' margins")
            if into_wind is None:
                continue
            bearing = (math.degrees(math.atan2(d[0], d[1])) - north) % 360.0
            off = abs((bearing - into_wind + 180.0) % 360.0 - 180.0)
            if off > 1.0:
                out.append(f"flight {k + 1}: the {act} heads {bearing:.0f} degrees, "
                           f"{off:.0f} degrees off the wind (from {into_wind % 360:.0f}): "
                           f"no straight {what} into the wind fits the airspace")
    return out


def _same(g):
    """The cell's geometry as it is (a fixed-wing cell is in local metres already)."""
    return g


def _fixed_wing_lines(spaces: Spaces, settings: Settings, angles: tuple[float, float],
                      launch: Launch | None, turnaround: float, radius: float,
                      space: MultiPolygon) -> tuple[_Flown, list[Cell]]:
    """A fixed-wing's straight lines (:mod:`boustro.fixedwing`: along and across the sweep,
    ``angles`` its heading in the planning grid and from true north; chosen and ordered) as
    a flight in local metres: the run past each open
    end as a turnaround, a straight connection between consecutive lines (where the turn
    will be fitted, :func:`_flyable`), home transits from and back to the launch point in
    ``space`` (the airspace less the zones' margins); without a launch point the flight
    comes back to where it took off (the first line's run-in). One cell per family of
    lines: the ground its lines see."""
    grid_angle, angle = angles
    wing = _wing_space(spaces, settings, launch, turnaround, radius, space)
    found = candidate_lines(spaces.free, wing.grown, spaces.dilated, grid_angle,
                            settings.spacing, radius, turnaround, list(wing.zone_sides))
    chosen = chosen_lines(found, spaces.free, settings.spacing, radius, turnaround,
                          wing.raster)
    if not chosen:
        raise InfeasiblePlan(f"no straight line of the free space leaves a fixed-wing of "
                             f"turn radius {radius:g} m room to turn: use a smaller "
                             "`turn_radius` or `spacing`")
    home = None if launch is None else np.asarray(launch.home, float)
    order = ordered_lines(chosen, radius, turnaround, home, wing.grown)
    legs: list[Leg] = []
    pieces: list[Piece] = []
    flight: list[tuple[str, int]] = []
    router = wing.router

    def add(kind: str, coords) -> None:
        flight.append(("piece", len(pieces)))
        pieces.append(Piece(kind, np.asarray(coords, float), 0))

    def transit(a, b, what: str) -> None:
        path = router.path(np.asarray(a, float), np.asarray(b, float))
        if path is None:
            raise no_route_home(what, a, b, spaces.region, spaces.dilated)
        add(PieceKind.HOME_TRANSIT, path)

    runs = [line.runs(turnaround) for line in order]
    for k, (line, (a, b)) in enumerate(zip(order, runs, strict=True)):
        if k == 0 and home is not None:
            transit(home, a, "from the launch point to the survey")
        elif k:
            add(PieceKind.CONNECTION, [runs[k - 1][1], a])
        if line.open_start:
            add(PieceKind.TURNAROUND, [a, line.start])
        flight.append(("leg", len(legs)))
        legs.append(Leg(line.start, line.end, line.family, len(legs), 0))
        if line.open_end:
            add(PieceKind.TURNAROUND, [line.end, b])
    transit(runs[-1][1], home if home is not None else runs[0][0], "back to the launch point")
    legs, cells = _wing_cells(legs, settings.spacing, spaces.free, angle)
    return _Flown(tuple(legs), tuple(pieces), paths_of(legs, pieces, flight),
                  tuple(flight)), cells


def _wing_cells(legs: list[Leg], spacing: float, free, angle: float):
    """One cell per family of a fixed-wing's lines (``leg.cell``: 0 along the sweep at
    ``angle``, 1 across it, 2 along the zones' sides), in that order: the ground its lines
    see; and the legs with their cells' indices."""
    cells: list[Cell] = []
    index: dict[int, int] = {}
    for family in (0, 1, 2):
        mine = tuple(np.array([leg.start, leg.end]) for leg in legs if leg.cell == family)
        if mine:
            index[family] = len(cells)
            cells.append(Cell(len(cells), len(mine), _Swaths(mine, spacing / 2, free), _same,
                              round((angle + 90.0 * family) % 180.0, 4) if family < 2
                              else None))
    return [replace(leg, cell=index[leg.cell]) for leg in legs], cells


def _cells(cell_legs, rt, frame: SweepFrame, units=None, angle: float = 0.0) -> list[Cell]:
    """The plan's cells in visiting order (those without legs last); with ``units`` (cells
    and groups in directions of their own) one per unit, each with its legs' heading."""
    visit = {ci: k for k, ci in enumerate(rt.cells)}
    if units is None:
        cells = [Cell(visit.get(ci, -1), len(cl.rows), cl.cell, frame.geom_from_sweep)
                 for ci, cl in enumerate(cell_legs)]
    else:
        cells = [Cell(visit.get(k, -1), u.legs, u, frame.geom_from_sweep,
                      round((angle - u.phi) % 180.0, 4) % 180.0) for k, u in enumerate(units)]
        cells += [Cell(-1, 0, cl.cell, frame.geom_from_sweep) for cl in cell_legs
                  if not len(cl.rows)]
    cells.sort(key=lambda c: (c.index < 0, c.index))
    return cells


def _home_router(spaces: Spaces, launch: Launch | None, frame: SweepFrame):
    """The router of the home transits (in the launch's home space, :meth:`Spaces.clear`)
    and home in the sweep frame."""
    if launch is None:
        return None
    space = frame.geom_to_sweep(spaces.clear(launch.airspace))
    return Router(as_multipolygon(space)), frame.to_sweep(np.array([launch.home]))[0]


def _plan_info(spaces: Spaces, launch: Launch | None, flown: _Flown, pockets, turnaround,
               turn_radius, check: bool):
    """The plan's summary entries, its launch warnings and straight-RTL stretches: the
    launch's (:func:`_launch_info`), the pockets skipped, the turnaround and turn radius."""
    info, warnings, unsafe = _launch_info(spaces, launch, flown, rtl=check)
    if pockets:
        info += (("skipped_pockets", tuple(_pocket(spaces.region, p) for p in pockets)),)
        warnings = [pockets_warning(spaces.region, pockets), *warnings]
    if turnaround > 0:
        info += (("turnaround_m", turnaround),)
    if turn_radius is not None and check:
        info += (("turn_radius_m", turn_radius),)
    return info, warnings, unsafe


def _launch_info(spaces: Spaces, launch: Launch | None, flown: _Flown, rtl: bool = True):
    """Summary entries of the launch (transit length, straight-RTL share) and its warnings;
    without ``rtl`` (an unchecked candidate) the share is left ``None`` for :func:`checked`."""
    if launch is None:
        return (("launch_point", "not given: take off at the start of the first leg; the "
                 "mission flies back there by a planned path and lands"),), [], ()
    transit = sum(p.length for p in flown.pieces if p.kind == PieceKind.HOME_TRANSIT)
    share, stretches = rtl_share(flown.paths, launch.home, spaces.dilated) if rtl else (None, [])
    info = (("launch_point", "given"), ("home_transit_m", round(transit, 2)),
            ("straight_rtl_unsafe_share", None if share is None else round(share, 4)),
            ("finish", launch.finish))
    return info, rtl_warnings(share) if rtl else [], tuple(stretches)


def _pocket(region: Region, pocket: Polygon) -> dict[str, object]:
    """A skipped pocket as the report gives it: its area and a point inside it (the input's
    CRS where the region knows it)."""
    p = pocket.representative_point()
    return {"area_m2": round(float(pocket.area), 1), "point": region.at(p.x, p.y)}


def pocket_list(skipped) -> str:
    """The skipped pockets (as in the plan's ``skipped_pockets``) in one line."""
    return "; ".join(f"{d['area_m2']:.0f} m2 at {d['point']}" for d in skipped)


def pockets_warning(region: Region, pockets) -> str:
    """One line naming every pocket no safe path reaches from the launch point."""
    where = pocket_list(_pocket(region, p) for p in pockets)
    many = len(pockets) > 1
    return (f"skipped {len(pockets)} piece{'s' if many else ''} of free space that no safe "
            f"path reaches from the launch point (zones' margins close {'them' if many else 'it'}"
            f" off; the coverage counts {'them' if many else 'it'}): {where}")


def no_way_in(region: Region, launch: Launch, pieces) -> str:
    """The refusal when no piece of free space can be reached from the launch point."""
    x, y = launch.home
    return (f"no piece of the free space can be reached from the launch point {region.at(x, y)}"
            f": every way crosses a zone's margin or leaves the airspace; take off elsewhere")


def _warnings(region: Region, report: CheckReport, paths, check: bool) -> list[str]:
    warnings = list(region.warnings)
    if check and report.coverage < 0.99:
        where = ", ".join(f"{a:.0f} m2 near {region.at(x, y)}" for x, y, a in report.gaps[:3])
        warnings.append(f"the legs (camera on) cover {100 * report.coverage:.2f} % of the free "
                        "space (< 99 %)"
                        + (f"; largest gaps: {where}" if where else ""))
    if len(paths) > 1:
        warnings.append(f"the free space falls apart into pieces no safe path joins: the survey "
                        f"is {len(paths)} separate flights")
    return warnings


def _gap_legs(rt, dec, free_s, spacing: float,
              extra: dict[int, list[np.ndarray]]) -> dict[int, list[np.ndarray]]:
    """Rows that would close the largest coverage gaps of a route, by strip.

    A gap is free space farther than spacing/2 from the route. While the coverage is below
    ``COVERAGE_GOAL``, the largest gaps (each above ``GAP_AREA * spacing^2``) get a row in the
    strip that holds most of the gap, at the height that covers most of it (clear of the
    strip's rows and of rows added earlier by a tenth of the spacing), until the gaps taken add
    up to the shortfall.
    """
    # The whole route, connections and hops too: gap legs found from the camera-on legs
    # alone were tried (docs/experiments.md) and placed rows that depend on the CRS.
    lines = [z.points for z in rt.zigzags] + [h.coords for h in rt.hops if h.coords is not None]
    # A coarser grid is enough to find gaps worth a leg (the check measures finer).
    _, gaps = coverage(free_s, lines, spacing / 2, step=1.0)
    shortfall = sum(g.area for g in gaps) - (1.0 - COVERAGE_GOAL) * free_s.area
    gaps = sorted((g for g in gaps if g.area > GAP_AREA * spacing**2), key=lambda g: -g.area)
    if shortfall <= 0 or not gaps or not dec.strips:
        return {}
    polys = [st.polygon for st in dec.strips]
    strips = np.array(polys, dtype=object)
    tree = shapely.STRtree(polys)
    more: dict[int, list[np.ndarray]] = {}
    clear = spacing / 10
    for g in gaps:
        if shortfall <= 0:
            break
        hits = tree.query(g, predicate="intersects")
        if not len(hits):
            continue
        si = int(hits[np.argmax(shapely.area(shapely.intersection(strips[hits], g)))])
        _, sy0, _, sy1 = polys[si].bounds
        _, gy0, _, gy1 = g.bounds
        taken = [r[0] for r in extra.get(si, []) + more.get(si, [])]
        lo, hi = max(gy0, sy0 + clear), min(gy1, sy1 - clear)
        heights = [y for y in (np.linspace(lo, hi, 9).tolist() if hi > lo else [])
                   if all(abs(y - t) >= clear for t in taken)]
        cands = [c for c in (intervals_at(polys[si], heights, g, spacing) if heights else [])
                 if c is not None]
        if not cands:
            continue
        # The row whose swath covers most of the gap (the first of equals).
        row = cands[int(np.argmax(swath_cover(g, np.array(cands, float), spacing)))]
        more.setdefault(si, []).append(row)
        shortfall -= g.area
    return more


def _join(chunks: list[np.ndarray]) -> np.ndarray:
    """Concatenate path pieces that meet end to start into one vertex array."""
    out = [chunks[0]]
    for c in chunks[1:]:
        d = c[0] - out[-1][-1]
        out.append(c[1:] if abs(d[0]) <= 1e-9 and abs(d[1]) <= 1e-9 else c)
    return unrepeated(np.vstack(out), 1e-9)


def north_of(region: Region, frame: GeoFrame) -> float:
    """Bearing of true north in the planning grid at the region's centre (degrees)."""
    c = region.outline.centroid
    return frame.grid_north(c.x, c.y)


__all__ = ["COVERAGE_GOAL", "GAP_AREA", "GAP_ROUNDS", "MAX_SURVEY_LENGTH", "SNAP", "Spaces",
           "check_turnaround", "checked", "crosshatched", "no_way_in", "north_of", "paths_of",
           "plan", "pocket_list", "pockets_warning", "refuse_huge", "spaces_for", "verified"]

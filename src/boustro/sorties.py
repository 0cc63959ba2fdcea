"""Sorties: the survey cut into flights that each fit one battery and one mission upload.

Each sortie takes off at home, climbs, flies a safe transit to where it resumes, a run of
legs (split at leg ends, never mid-leg; the connections and turnarounds between them as
planned), a safe transit home, and descends to land (or returns to launch from above home).
Its time is the flight-time model's (:mod:`boustro.wind`: ground speed from the wind triangle,
a multirotor's corners) plus climb and descent at the given rates, and it must fit
``endurance * (1 - reserve)``. Its mission items (counted by the caller's writer) must fit the
autopilot's budget.

Split points are chosen by dynamic programming over the leg ends along the planned order:
fewest sorties first, then the least total time, exactly for that order (a greedy cut, which
fills each battery in turn, is :func:`greedy_cuts` for comparison). The times the program uses
are the flight-time model's, summed over the path's segments and corners (the corners where a
sortie's transits meet its legs included), so they are the sorties' times; every sortie is
still measured whole, and if one exceeds its battery or its budget the limit is lowered by
the excess and the cut made again.

Geometry in local metres (the planning frame); times in seconds; transits are shortest paths
in the airspace less every zone grown by its margin, and the whole result is checked again
(:func:`boustro.check.check_plan`) before it is returned.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from .corners import breaches, clear_corners
from .errors import InfeasiblePlan, InvalidSettings
from .flight import Launch, home_space, launch_for, no_route_home, rtl_share, rtl_warnings
from .frame import SweepFrame
from .freespace import dilated_zones
from .geometry import polyline_length, unrepeated
from .model import Leg, Piece, PieceKind, Plan, Region
from .paths import Router
from .planner import paths_of, verified
from .wind import Vehicle, Wind, bend_times, corner_times, path_time, segment_times

#: Mission items per file each autopilot stores (``--autopilot``): PX4's dataman default,
#: ArduPilot on Pixhawk-class flash and with SD-card storage, DJI WPML's waypoint limit.
AUTOPILOT_ITEMS: dict[str, int | None] = {"px4": 500, "ardupilot": 718, "ardupilot-sd": 4000,
                                          "dji": 65535, "generic": None}
#: Each autopilot's mission navigation (``--autopilot``), as its parameters' defaults:
#: ArduCopter's WPNAV_ACCEL, WPNAV_JERK, WPNAV_RADIUS, WPNAV_SPEED_UP, WPNAV_SPEED_DN,
#: LAND_SPEED, LAND_ALT_LOW and WPNAV_ACCEL_Z; PX4's MPC_ACC_HOR, MPC_JERK_AUTO, NAV_ACC_RAD,
#: MPC_Z_V_AUTO_UP, MPC_Z_V_AUTO_DN, MPC_LAND_SPEED, MPC_LAND_ALT2 and MPC_ACC_UP_MAX. DJI and
#: "generic" take ArduCopter's (no DJI autopilot flew here). ``jerk_time``: ArduCopter's
#: jerk ramps last 2 ATC_INPUT_TC (:attr:`boustro.wind.Vehicle.jerk_time`); PX4's are
#: instant.
ARDUCOPTER = {"accel": 2.5, "jerk": 1.0, "wp_radius": 2.0, "jerk_time": 0.3, "climb_rate": 2.5,
              "descent_rate": 1.5, "land_speed": 0.5, "slow_alt": 10.0, "climb_accel": 1.0,
              "hold": 2.2}
NAVIGATION: dict[str, dict[str, float]] = {
    "ardupilot": ARDUCOPTER, "ardupilot-sd": ARDUCOPTER, "dji": ARDUCOPTER,
    "generic": ARDUCOPTER,
    "px4": {"accel": 3.0, "jerk": 4.0, "wp_radius": 2.0, "jerk_time": 0.0, "climb_rate": 3.0,
            "descent_rate": 1.5, "land_speed": 0.7, "slow_alt": 5.0, "climb_accel": 4.0,
            "hold": 0.0}}
#: The time model's error allowed for over a DEM (:attr:`Battery.model_error`): its climbs
#: and descents are timed less closely than level flight (docs/benchmarks.md).
TERRAIN_MODEL_ERROR = 0.04
#: The navigation parameters that are the :class:`Battery`'s vertical motion.
VERTICAL = ("climb_rate", "descent_rate", "land_speed", "slow_alt", "climb_accel", "hold")
#: Lowering the limits and cutting again stops after this many rounds.
_ROUNDS = 6


@dataclass(frozen=True)
class Battery:
    """``endurance`` (minutes of flight one battery gives), the ``reserve`` kept (a fraction),
    and the vertical motion: take-off climbs at ``climb_rate`` (m/s, reached at
    ``climb_accel`` m/s^2), landing descends at ``descent_rate`` to ``slow_alt`` metres and
    at ``land_speed`` below, with ``hold`` seconds of hovering between (:func:`vertical_s`).
    The defaults are ArduCopter's WPNAV_SPEED_UP, WPNAV_SPEED_DN, LAND_ALT_LOW, LAND_SPEED
    and WPNAV_ACCEL_Z, and its hold as flown in SITL.

    ``model_error``: the share by which a sortie's flight may outlast the time model (its
    largest error against ArduCopter in SITL, docs/benchmarks.md); sorties are cut to
    :attr:`planned_s`, the usable time less that."""

    endurance: float
    reserve: float = 0.2
    climb_rate: float = 2.5
    descent_rate: float = 1.5
    land_speed: float = 0.5
    slow_alt: float = 10.0
    climb_accel: float = 1.0
    hold: float = 2.2
    model_error: float = 0.02

    def __post_init__(self) -> None:
        if not (math.isfinite(self.endurance) and self.endurance > 0):
            raise InvalidSettings("endurance", f"must be a positive number of minutes, got "
                                  f"{self.endurance!r}")
        if not (math.isfinite(self.reserve) and 0 <= self.reserve < 1):
            raise InvalidSettings("reserve", f"must be a fraction from 0 to below 1, got "
                                  f"{self.reserve!r}")
        for name, v in (("climb_rate", self.climb_rate), ("descent_rate", self.descent_rate),
                        ("land_speed", self.land_speed), ("climb_accel", self.climb_accel)):
            if not (math.isfinite(v) and v > 0):
                raise InvalidSettings(name, f"must be a positive number of m/s, got {v!r}")
        for name, v in (("hold", self.hold), ("model_error", self.model_error)):
            if not (math.isfinite(v) and v >= 0):
                raise InvalidSettings(name, f"must be a number >= 0, got {v!r}")

    @property
    def usable_s(self) -> float:
        return self.endurance * 60.0 * (1.0 - self.reserve)

    @property
    def planned_s(self) -> float:
        """The longest sortie the time model may plan: :attr:`usable_s` less the model's
        error, so that the flight as the autopilot flies it fits the usable time."""
        return self.usable_s / (1.0 + self.model_error)

    def vertical_s(self, altitude: float) -> float:
        """Seconds of take-off to ``altitude`` metres and of landing from it: the climb at
        its rate after speeding up to it and slowing down, the hold (hovering at the top of
        the climb before flying off, and over the landing point before descending), the
        descent after speeding up to its rate, down to ``slow_alt`` and at ``land_speed``
        below (ArduCopter's LAND slows down for the last ``slow_alt`` metres). In SITL from
        40 m: 18.0 s up, 0.8 s and 1.4 s of hold, 40.6 s down; 18.5, 2.2 and 40.75 here."""
        if altitude <= 0:
            return 0.0
        up = altitude / self.climb_rate + self.climb_rate / self.climb_accel
        high = max(altitude - self.slow_alt, 0.0)
        down = high / self.descent_rate + self.descent_rate / (2 * self.climb_accel)
        return up + self.hold + down + (altitude - high) / self.land_speed


@dataclass(frozen=True)
class Budget:
    """The mission-item limit per file (``None``: none), the items a leg costs in the count
    the cut uses (waypoints at its ends, and the camera on and off), and ``count``, the exact
    count of a plan's items per flight part (the mission writer's)."""

    max_items: int | None = None
    per_leg: int = 2
    count: Callable[[Plan], list[int]] | None = None

    def __post_init__(self) -> None:
        if self.max_items is not None and self.max_items < 8:
            raise InvalidSettings("max_items", f"must be at least 8 (take-off, speed, a leg "
                                  f"and landing), got {self.max_items!r}")


@dataclass(frozen=True)
class Sortie:
    """One flight of the survey: legs ``first`` to ``last`` (indices into the plan's legs
    before the cut), its time (s) and distance (m), and its mission items."""

    first: int
    last: int
    time_s: float
    distance_m: float
    items: int | None

    def as_dict(self, usable_s: float | None, number: int) -> dict[str, object]:
        out: dict[str, object] = {"sortie": number, "legs": self.last - self.first + 1,
                                  "first_leg": self.first, "last_leg": self.last,
                                  "time_s": round(self.time_s, 1),
                                  "distance_m": round(self.distance_m, 1)}
        if self.items is not None:
            out["items"] = self.items
        if usable_s:
            out["battery_use"] = round(self.time_s / usable_s, 4)
        return out


@dataclass(frozen=True, eq=False)
class _Flight:
    """The survey as units (a leg with its turnarounds) and the gaps between them, on one
    polyline per original flight part, with the times the cut sums."""

    units: list[list[tuple[str, int]]]  # per leg: its flight items (turnaround, leg, ...)
    gaps: list[list[tuple[str, int]]]  # between unit k and k + 1 (empty at a part's end)
    span: np.ndarray  # per unit: first and last vertex in ``path``
    path: np.ndarray  # every unit and gap, joined
    seg: np.ndarray  # prefix sums of segment times along ``path``
    corner: np.ndarray  # prefix sums of corner times at its vertices
    part: np.ndarray  # original flight part of each unit
    items: np.ndarray  # prefix sums of the items of units and gaps (gap k after unit k)


def split_sorties(plan: Plan, wind: Wind, vehicle: Vehicle, *, battery: Battery | None,
                  budget: Budget = Budget(), altitude: float = 50.0, overlap: int = 0,
                  north: float = 0.0) -> Plan:
    """``plan`` cut into sorties from its launch point (or, without one, from the start of
    its first leg, which the plan's warnings then say), each fitting ``battery`` and
    ``budget``; ``overlap`` legs at the end of a sortie are flown again at the start of the
    next. The result's flight parts are the sorties, its info carries the ``sorties`` table.

    Parameters
    ----------
    plan : Plan
        A checked plan, best with a launch point (local metres).
    wind, vehicle
        The time model's wind and aircraft (:func:`boustro.wind.flight_time`).
    battery : Battery or None
        Endurance (minutes), reserve and vertical speeds; ``None``: cut by ``budget`` only.
    budget : Budget
        Mission items per file.
    altitude : float
        Metres above home, for the climbs and descents.

    Returns
    -------
    Plan
        One flight part per sortie, each from home and back; ``info["sorties"]`` their
        times (s), lengths and legs.

    Raises
    ------
    InfeasiblePlan
        A single leg with its transits does not fit one battery.
    SafetyCheckFailed
        The check of the result fails.

    Examples
    --------
    A 200 x 120 m field from a launch point west of it, on 5-minute batteries:

    >>> import boustro
    >>> from boustro.flight import launch_for
    >>> from boustro.wind import Vehicle, Wind
    >>> field = boustro.region_from_polygon([(0, 0), (200, 0), (200, 120), (0, 120)],
    ...                                     [[(80, 40), (120, 40), (120, 80), (80, 80)]])
    >>> s = boustro.Settings(spacing=20, margin=5, angle=90)
    >>> p = boustro.plan(field, s, launch=launch_for(field, s, (-20.0, 0.0)))
    >>> cut = split_sorties(p, Wind(0, 0), Vehicle(5.0), battery=Battery(5.0, 0.2))
    >>> [s["legs"] for s in dict(cut.info)["sorties"]]
    [2, 4, 2]
    >>> all(s["time_s"] <= Battery(5.0, 0.2).planned_s for s in dict(cut.info)["sorties"])
    True
    """
    if overlap < 0:
        raise InvalidSettings("overlap", f"must be a whole number of legs >= 0, got {overlap}")
    launch, warnings = _launch(plan)
    dilated = plan.dilated if plan.dilated is not None else dilated_zones(plan.region,
                                                                          plan.settings)
    space = home_space(launch.airspace, dilated, plan.free_space, plan.settings.inner_margin)
    fl = _flight(plan, wind, vehicle, north, budget.per_leg)
    # (The airspace as it is: the corners' clearing grows it by the check's slack itself; a
    # grown one let a transit along its edge leave it by twice the slack.)
    transits = _Transits(Router(space), np.asarray(launch.home, float), fl, wind, vehicle, north,
                         (dilated, launch.airspace), plan.region)
    transits.fill()
    vertical = battery.vertical_s(altitude) if battery else 0.0
    usable = battery.planned_s if battery else math.inf
    limit, items_limit = usable, budget.max_items
    for _ in range(_ROUNDS):
        cuts = best_cuts(fl, transits, vertical, limit, items_limit, overlap)
        out = _cleared(_assemble(plan, fl, cuts, transits, launch), dilated, launch, vehicle)
        times = [path_time(p, wind, vehicle, north) + vertical for p in out.parts]
        counts = budget.count(out) if budget.count else [None] * len(times)
        over_t = max(t - usable for t in times)
        over_i = max((c - budget.max_items for c in counts if c is not None),
                     default=0) if budget.max_items else 0
        if over_t <= 1e-6 and over_i <= 0:
            break
        limit -= max(over_t, 0.0) + (1.0 if over_t > 1e-6 else 0.0)
        if items_limit is not None and over_i > 0:
            items_limit -= over_i
    else:
        raise InfeasiblePlan("could not cut the survey into sorties that fit: the flight-time "
                             "model and the cut disagree (report this)")
    report = verified(plan.region, plan.settings, plan.free_space, out.legs, out.pieces,
                      out.parts, launch.airspace, any(k == "turnaround_m" for k, _ in plan.info),
                      plan.fence)
    sorties = [Sortie(a, b, t, polyline_length(p), c) for (a, b), t, p, c in
               zip(cuts, times, out.parts, counts, strict=True)]
    share, stretches = rtl_share(out.parts, launch.home, dilated)
    stale = ("estimated_time_s", "flight_time", "home_transit_m", "home_transit_s",
             "straight_rtl_unsafe_share", "launch_point")
    transit = sum(p.length for p in out.pieces if p.kind == PieceKind.HOME_TRANSIT)
    info = tuple((k, v) for k, v in plan.info if k not in stale)
    if battery and len(cuts) > 1 and not overlap:
        # What one battery fewer would take: its longest sortie, and the endurance that
        # leaves that much usable at this reserve (within the same item budget).
        # (Plus what the cut had to keep back when the sorties as assembled came out longer
        # than the model's cut said: ``usable - limit``.)
        need = longest_of(fl, transits, vertical, len(cuts) - 1, items_limit) + usable - limit
        if math.isfinite(need):
            info += (("one_sortie_fewer", {"longest_s": round(need, 1), "endurance_min": round(
                need * (1.0 + battery.model_error) / 60.0 / (1.0 - battery.reserve), 2)}),)
    if battery:
        # However the legs were cut and ordered, no fewer sorties could fly them.
        least = fewest_sorties(plan.legs, np.asarray(launch.home, float), plan.angle + north,
                               usable, vertical, vehicle, wind)
        if least is not None:
            info += (("fewest_possible_sorties", least),)
    info += (("sorties", [s.as_dict(battery.usable_s if battery else None, k + 1)
                          for k, s in enumerate(sorties)]),
             ("estimated_time_s", round(sum(times), 1)), ("launch_point", "given"),
             ("home_transit_m", round(transit, 2)),
             ("straight_rtl_unsafe_share", round(share, 4)), ("finish", launch.finish))
    kept = tuple(w for w in plan.warnings
                 if "separate flights" not in w and "straight return to launch" not in w)
    return replace(out, check=report, info=info, launch=launch, rtl_unsafe=tuple(stretches),
                   warnings=kept + tuple(warnings) + tuple(rtl_warnings(share)),
                   airspace=launch.airspace if plan.airspace is None else plan.airspace)


def _cleared(out: Plan, dilated, launch: Launch, vehicle: Vehicle) -> Plan:
    """The sorties with their new transits' corners cleared as the planner clears its own
    (:func:`boustro.corners.clear_corners`), before they are measured against the battery."""
    pieces, moved = clear_corners(out.pieces, lambda ps: paths_of(out.legs, ps, out.flight),
                                  dilated, launch.airspace, vehicle, out.free_space)
    if not moved:
        return out
    return replace(out, pieces=pieces, parts=paths_of(out.legs, pieces, out.flight))


def _launch(plan: Plan) -> tuple[Launch, list[str]]:
    if plan.launch is not None:
        return plan.launch, []  # type: ignore[return-value]
    first = plan.legs[0].start
    launch = launch_for(plan.region, plan.settings, first)
    return launch, [f"no launch point given: each sortie takes off and lands at the start of "
                    f"the first leg {plan.region.at(*first)}; give a launch point"]


def _flight(plan: Plan, wind: Wind, vehicle: Vehicle, north: float, per_leg: int) -> _Flight:
    """The plan's flight as units and gaps, its home transits left out."""
    units: list[list[tuple[str, int]]] = []
    gaps: list[list[tuple[str, int]]] = []
    pending: list[tuple[str, int]] = []  # turnarounds into the next leg
    for what, i in plan.flight:
        kind = plan.pieces[i].kind if what == "piece" else "leg"
        if kind == PieceKind.HOME_TRANSIT:
            continue
        if what == "leg":
            units.append([*pending, (what, i)])
            gaps.append([])
            pending = []
        elif kind == PieceKind.TURNAROUND and units and not gaps[-1] and not _leads_in(
                plan, what, i):
            units[-1].append((what, i))
        elif kind == PieceKind.TURNAROUND:
            pending.append((what, i))
        else:
            gaps[-1].append((what, i))
    chunks, span, items = [], [], [0]
    n = 0
    for k, unit in enumerate(units):
        coords = _coords(plan, unit)
        span.append((n, n + len(coords) - 1))
        chunks.append(coords)
        n += len(coords)
        items.append(items[-1] + per_leg + sum(max(len(plan.pieces[i].coords) - 1, 0)
                                               for w, i in unit if w == "piece"))
        gap = _coords(plan, gaps[k]) if gaps[k] else np.zeros((0, 2))
        chunks.append(gap)
        n += len(gap)
        items.append(items[-1] + max(len(gap) - 2, 0))
    path = np.vstack(chunks)
    seg = np.concatenate([[0.0], np.cumsum(np.nan_to_num(segment_times(path, wind, vehicle,
                                                                        north), nan=1e9))])
    corner = np.concatenate([[0.0], np.cumsum(corner_times(path, wind, vehicle, north))])
    part = np.array([plan.legs[u[[w for w, _ in u].index("leg")][1]].part for u in units])
    return _Flight(units, gaps, np.array(span), path, seg, corner, part, np.array(items))


def _leads_in(plan: Plan, what: str, i: int) -> bool:
    """Whether the turnaround piece ``i`` leads into the leg after it (it ends at a leg's
    start) rather than out of the one before."""
    end = plan.pieces[i].coords[-1]
    k = plan.flight.index((what, i))
    nxt = plan.flight[k + 1] if k + 1 < len(plan.flight) else None
    return nxt is not None and nxt[0] == "leg" and math.dist(end, plan.legs[nxt[1]].start) < 1e-6


def _coords(plan: Plan, items: list[tuple[str, int]]) -> np.ndarray:
    pts = [plan.legs[i].points if w == "leg"
           else plan.pieces[i].coords for w, i in items]
    return unrepeated(np.vstack(pts), 1e-9)


class _Transits:
    """Home transits to and from every unit, computed when first asked for."""

    def __init__(self, router: Router, home: np.ndarray, fl: _Flight, wind: Wind,
                 vehicle: Vehicle, north: float, clear: tuple, region: Region) -> None:
        self.router, self.home, self.fl, self.region = router, home, fl, region
        self.wind, self.vehicle, self.north = wind, vehicle, north
        #: ``(obstacles, allowed)``: each transit's corners cleared for the autopilot's
        #: rounding (:mod:`boustro.corners`), the one where it meets its unit too.
        self.clear = clear
        self._paths: dict[tuple[int, int], np.ndarray] = {}
        self._times: dict[tuple[int, int], float] = {}
        # Every transit starts or ends at home: one search from there serves them all (a
        # shortest path flown back is the shortest way back).
        self._tree = router.paths_from(home)

    def path(self, unit: int, out: bool) -> np.ndarray:
        """Home to the unit's first point (``out``), or its last point home."""
        key = (unit, int(out))
        if key not in self._paths:
            p = self.fl.path[self.fl.span[unit][0 if out else 1]]
            a, b = (self.home, p) if out else (p, self.home)
            if self._tree is None:
                found = self.router.path(a, b)
            else:
                found = self._tree.path(p)
                found = found if out or found is None else found[::-1].copy()
            if found is None:
                raise no_route_home("from the launch point to the survey" if out else
                                    "back to the launch point", a, b, self.region, self.clear[0])
            self._paths[key] = self._cleared(np.asarray(found, float), unit, out)
        return self._paths[key]

    def _beside(self, unit: int, out: bool) -> np.ndarray:
        """The unit's point next to where its transit meets it."""
        a, b = self.fl.span[unit]
        return self.fl.path[a + 1] if out else self.fl.path[b - 1]

    def _cleared(self, path: np.ndarray, unit: int, out: bool) -> np.ndarray:
        nb = self._beside(unit, out)[None, :]

        def rebuild(ps):
            c = ps[0].coords
            return (np.vstack([c, nb]) if out else np.vstack([nb, c]),)

        pieces, _ = clear_corners((Piece(PieceKind.HOME_TRANSIT, path, 0),), rebuild,
                                  *self.clear, self.vehicle)
        return pieces[0].coords

    def _junction_clear(self, p: np.ndarray, unit: int, out: bool) -> bool:
        """Whether a straight transit meets its unit at ``p`` with a corner the autopilot's
        rounding keeps clear."""
        nb = self._beside(unit, out)
        tri = np.array([self.home, p, nb]) if out else np.array([nb, p, self.home])
        return bool((breaches(tri, self.clear[0], self.clear[1], self.vehicle) <= 0).all())

    def fill(self) -> None:
        """The transits home sees straight (most of them), all at once: their paths, and
        their times with the corners where they meet the units."""
        fl, home = self.fl, self.home
        ends = [(fl.span[:, 0], True), (fl.span[:, 1], False)]
        for idx, out in ends:
            pts = fl.path[idx]
            seen = np.flatnonzero(self.router.visible(home, pts))
            p = pts[seen]
            legs_side = fl.path[idx[seen] + (1 if out else -1)]
            homes = np.broadcast_to(home, p.shape)
            a, b = (homes, p) if out else (p, homes)
            # Each transit one segment, priced whole (path_time: from rest and back to rest).
            seg = np.array([path_time(np.array([x, y]), self.wind, self.vehicle, self.north)
                            for x, y in zip(a, b, strict=True)])
            bend = (bend_times(homes, p, legs_side, self.wind, self.vehicle, self.north,
                               "before") if out
                    else bend_times(legs_side, p, homes, self.wind, self.vehicle, self.north,
                                    "after"))
            for k, u in enumerate(seen.tolist()):
                if not np.isfinite(seg[k]) or not self._junction_clear(p[k], u, out):
                    continue  # the wind forbids it (path_time says which), or it needs
                    # its corner cleared (path and time do it)
                key = (u, int(out))
                self._paths[key] = np.array([home, p[k]]) if out else np.array([p[k], home])
                self._times[key] = float(seg[k] + bend[k])

    def time(self, unit: int, out: bool) -> float:
        """Seconds of the transit to the unit (``out``) or from it, with the corner where
        it meets the unit's first or last segment."""
        key = (unit, int(out))
        if key not in self._times:
            path = self.path(unit, out)
            fl, (a, b) = self.fl, self.fl.span[unit]
            bend = (path[-2], path[-1], fl.path[a + 1]) if out else (
                fl.path[b - 1], path[0], path[1])
            self._times[key] = path_time(path, self.wind, self.vehicle, self.north) + float(
                bend_times(*(np.atleast_2d(q) for q in bend), self.wind, self.vehicle,
                           self.north, "before" if out else "after")[0])
        return self._times[key]


def _run_time(fl: _Flight, i: int, e: int) -> float:
    """Seconds from unit ``i``'s first point to unit ``e``'s last along the planned flight,
    without the corners at those two points (the transits' times hold them)."""
    a, b = fl.span[i][0], fl.span[e][1]
    return float(fl.seg[b] - fl.seg[a] + fl.corner[b] - fl.corner[a + 1])


def _sortie_time(fl: _Flight, transits: _Transits, i: int, e: int, vertical: float) -> float:
    """Seconds a sortie of units ``i`` to ``e`` takes by the flight-time model (what
    :func:`boustro.wind.path_time` gives for its polyline), with its climb and descent."""
    return vertical + transits.time(i, True) + _run_time(fl, i, e) + transits.time(e, False)


def _items(fl: _Flight, i: int, e: int, transits: _Transits) -> int:
    """Items of a sortie over units ``i`` to ``e``: take-off, speed, landing (and the
    waypoint over home), the transits' vertices, the units and the gaps between them."""
    inner = fl.items[2 * e + 1] - fl.items[2 * i]
    return int(4 + inner + len(transits.path(i, True)) + len(transits.path(e, False)) - 2)


def best_cuts(fl: _Flight, transits: _Transits, vertical: float, limit: float,
              max_items: int | None, overlap: int) -> list[tuple[int, int]]:
    """The sorties (first and last unit of each) that cover every unit in order with the
    fewest sorties and then the least total time, each within ``limit`` seconds and
    ``max_items``; the start of each sortie after the first repeats ``overlap`` units of the
    one before (not across flight parts)."""
    n = len(fl.units)
    best: list[tuple[int, float, int] | None] = [None] * n  # (sorties, time, previous end)
    for e in range(n):
        for prev in range(e - 1, -2, -1):
            if prev >= 0 and best[prev] is None:
                continue
            start = _start(fl, prev, overlap)
            if fl.part[start] != fl.part[e]:
                break
            if _run_time(fl, start, e) + vertical > limit:
                break  # more units only take longer
            t = _sortie_time(fl, transits, start, e, vertical)
            if t > limit or (max_items is not None and _items(fl, start, e, transits) >
                             max_items):
                continue
            count, total = (0, 0.0) if prev < 0 else best[prev][:2]  # type: ignore[index]
            cand = (count + 1, total + t, prev)
            if best[e] is None or cand[:2] < best[e][:2]:  # type: ignore[index]
                best[e] = cand
        if best[e] is None and (need := _sortie_time(fl, transits, e, e, vertical)) > limit:
            raise InfeasiblePlan(f"leg {e} with its transits needs {need / 60:.1f} min, more "
                                 f"than one battery gives ({limit / 60:.1f} min usable): "
                                 "raise `endurance` or lower `reserve`")
    if best[n - 1] is None:
        why = ["the mission-item budget (raise `max_items`)"] if max_items else []
        if overlap:
            why.append(f"the battery once each sortie flies {overlap} "
                       f"leg{'s' if overlap > 1 else ''} of the one before again (lower "
                       "`sortie_overlap`)")
        raise InfeasiblePlan("no cut of the survey into sorties fits " + (
            " or ".join(why) if why else "the battery"))
    cuts, e = [], n - 1
    while e >= 0:
        prev = best[e][2]  # type: ignore[index]
        cuts.append((_start(fl, prev, overlap), e))
        e = prev
    return cuts[::-1]


def _start(fl: _Flight, prev: int, overlap: int) -> int:
    """The first unit of the sortie after the one ending at ``prev``: ``overlap`` units
    back, but not into another flight part."""
    first = prev + 1
    while first > max(prev + 1 - overlap, 0) and fl.part[first - 1] == fl.part[prev + 1]:
        first -= 1
    return first if prev >= 0 else 0


def greedy_cuts(fl: _Flight, transits: _Transits, vertical: float,
                limit: float) -> list[tuple[int, int]]:
    """The baseline: fill each battery in turn along the planned order."""
    cuts, start = [], 0
    for e in range(len(fl.units)):
        if e > start and (fl.part[e] != fl.part[start] or _sortie_time(
                fl, transits, start, e, vertical) > limit):
            cuts.append((start, e - 1))
            start = e
    cuts.append((start, len(fl.units) - 1))
    return cuts


def longest_of(fl: _Flight, transits: _Transits, vertical: float, k: int,
               max_items: int | None = None) -> float:
    """The least, over every cut of the planned order into ``k`` sorties within
    ``max_items``, of its longest sortie's time (s): the usable battery that one sortie
    fewer than the cut would need (``inf`` if no such cut). A dynamic program over the leg
    ends, as :func:`best_cuts`, minimising the longest sortie instead of the count."""
    n = len(fl.units)

    def price(i: int, e: int) -> float:
        if fl.part[i] != fl.part[e] or (max_items is not None
                                        and _items(fl, i, e, transits) > max_items):
            return math.inf
        return _sortie_time(fl, transits, i, e, vertical)

    best = [price(0, e) for e in range(n)]
    for _ in range(k - 1):
        nxt = [math.inf] * n
        for e in range(n):
            for i in range(e, 0, -1):
                if _run_time(fl, i, e) + vertical >= nxt[e]:
                    break  # longer sorties only take longer
                if best[i - 1] < nxt[e]:
                    nxt[e] = min(nxt[e], max(best[i - 1], price(i, e)))
        best = nxt
    return best[n - 1]


def fewest_sorties(legs: Sequence[Leg], home: np.ndarray, grid_angle: float,
                   usable_s: float, vertical: float, vehicle: Vehicle,
                   wind: Wind) -> int | None:
    """A lower bound on the sorties any cut of ``legs`` into battery-sized flights from
    ``home`` needs, in any order and by any transits: ``None`` if a leg lies too far for
    any sortie to reach it and come back.

    Each sortie takes ``vertical`` seconds to climb and descend, flies each of its legs, and
    reaches the farthest of them: a closed path from home that reaches the line at distance
    ``r`` across the legs (sweep frame at ``grid_angle``, the legs' heading in the planning
    grid) flies at least ``2 r`` across them, and legs along their row fly none of it. No
    ground speed exceeds ``airspeed + wind speed``, so a sortie whose farthest leg is at
    ``r`` takes at least ``vertical + (2 r + sum of (leg length - the leg's own travel
    across)) / that speed``. Letting legs be split between sorties (a relaxation), filling
    the sorties farthest first is optimal: the count it needs is the bound. Turns and
    connections are free here, so real cuts need more where legs are short.

    Local metres, seconds; ``usable_s`` is the usable time of one battery."""
    if not legs:
        return 0
    g = vehicle.airspeed + wind.speed
    frame = SweepFrame(grid_angle)
    h0 = frame.to_sweep(np.asarray(home, float)[None, :])[0, 1]
    reach, cost = [], []
    for leg in legs:
        pts = np.asarray(leg.points, float)
        h = frame.to_sweep(pts)[:, 1] - h0
        reach.append(0.0 if h.min() <= 0.0 <= h.max() else float(np.abs(h).min()))
        cost.append((polyline_length(pts) - float(np.abs(np.diff(h)).sum())) / g)
    order = np.argsort(reach)[::-1]
    count, room = 0, 0.0
    for i in order.tolist():
        left = cost[i]
        while left > room + 1e-9:
            left -= room
            # A new sortie, its farthest leg this one (the legs left are no farther).
            room = usable_s - vertical - 2.0 * reach[i] / g
            if room <= 0.0:
                return None
            count += 1
        room -= left
    return max(count, 1)


def _assemble(plan: Plan, fl: _Flight, cuts: list[tuple[int, int]], transits: _Transits,
              launch: Launch) -> Plan:
    """The plan flown as ``cuts``: one flight part per sortie, home transits at both ends."""
    legs: list[Leg] = []
    pieces: list[Piece] = []
    flight: list[tuple[str, int]] = []
    parts: list[np.ndarray] = []
    for s, (a, b) in enumerate(cuts):
        chunks: list[np.ndarray] = []

        def add_piece(kind: str, coords: np.ndarray, s: int = s,
                      chunks: list[np.ndarray] = chunks) -> None:
            flight.append(("piece", len(pieces)))
            pieces.append(Piece(kind, coords, s))
            chunks.append(coords)

        add_piece(PieceKind.HOME_TRANSIT, transits.path(a, True))
        for k in range(a, b + 1):
            for what, i in fl.units[k] + (fl.gaps[k] if k < b else []):
                if what == "piece":
                    add_piece(plan.pieces[i].kind, plan.pieces[i].coords)
                    continue
                leg = plan.legs[i]
                flight.append(("leg", len(legs)))
                legs.append(replace(leg, index=len(legs), part=s))
                chunks.append(leg.points)
        add_piece(PieceKind.HOME_TRANSIT, transits.path(b, False))
        parts.append(unrepeated(np.vstack(chunks), 1e-9))
    return replace(plan, legs=tuple(legs), pieces=tuple(pieces), flight=tuple(flight),
                   parts=tuple(parts), launch=launch)


__all__ = [
    "ARDUCOPTER",
    "AUTOPILOT_ITEMS",
    "NAVIGATION",
    "TERRAIN_MODEL_ERROR",
    "VERTICAL",
    "Battery",
    "Budget",
    "Sortie",
    "best_cuts",
    "fewest_sorties",
    "greedy_cuts",
    "longest_of",
    "split_sorties",
]

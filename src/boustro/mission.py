"""Mission: the plan as a list of autopilot items per flight part (MAVLink command numbers).

Each part is flown as: takeoff (22) at the start of its path (the launch point, when given),
speed (178), then for each leg a waypoint (16) at its start, camera trigger by distance on
(206), a waypoint at its end and the trigger off (206 with distance 0); the vertices of
connections, transitions, turnarounds and home transits are waypoints. The last transit
ends over home (the launch point; without one, where the part took off, the start of its
first leg), where the aircraft lands (21) or returns to launch (20) from directly above, so
that nothing the autopilot flies is a straight line the self-check has not seen. Positions stay
in local metres here; the format writers turn them into WGS84 lon/lat.

:func:`flown_track` is what the autopilot flies from a part's items, and
:func:`checked_items` the items of every part with their flown tracks held to the margins and
the fence (:func:`boustro.check.check_track`): every writer of a mission file writes those.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import InvalidSettings, SafetyCheckFailed
from .model import PieceKind, Plan

TAKEOFF, WAYPOINT, RTL, LAND, SPEED, TRIGGER = 22, 16, 20, 21, 178, 206
#: A landing sequence's start (ArduPilot and PX4 jump there on RTL), and a VTOL's vertical
#: take-off and landing.
LAND_START, VTOL_TAKEOFF, VTOL_LAND = 189, 84, 85
#: A fixed-wing's climb angle on take-off (degrees; NAV_TAKEOFF's param 1).
TAKEOFF_PITCH = 15.0
#: MAVLink frames: 3 = global, altitude relative to home; 0 = global, altitude AMSL (terrain
#: following from a DEM); 2 = mission (no position).
FRAME_RELATIVE, FRAME_GLOBAL, FRAME_MISSION = 3, 0, 2


@dataclass(frozen=True)
class MissionSettings:
    """altitude: metres above the launch point; speed: ground speed on the survey (m/s);
    trigger_distance: metres between photos (``None``: no camera commands)."""

    altitude: float = 50.0
    speed: float = 5.0
    trigger_distance: float | None = None
    hover_speed: float = 5.0
    vehicle: str = "multirotor"
    #: The autopilot's waypoint navigation (m/s^2, m/s^3, m), for how it rounds corners.
    accel: float = 2.5
    jerk: float = 1.0
    wp_radius: float = 2.0
    #: Photos on the turnarounds and connections too (the camera on along each cell's
    #: zig-zag, from its first run in to its last run out): the field's edges, which the
    #: legs stop a margin short of, seen by more photos.
    edge_photos: bool = False
    #: A fixed-wing's height at the start of its final approach (m above home): the glide
    #: from there to the landing point.
    approach_altitude: float = 20.0

    def __post_init__(self) -> None:
        for opt, v in (("altitude", self.altitude), ("speed", self.speed),
                       ("hover_speed", self.hover_speed),
                       ("approach_altitude", self.approach_altitude)):
            if not (math.isfinite(v) and v > 0):
                raise InvalidSettings(opt, f"must be a positive number, got {v!r}")
        if self.trigger_distance is not None and not (
                math.isfinite(self.trigger_distance) and self.trigger_distance > 0):
            raise InvalidSettings("trigger_distance",
                                  f"must be a positive number, got {self.trigger_distance!r}")
        if self.vehicle not in ("multirotor", "fixed-wing", "vtol"):
            raise InvalidSettings("vehicle", f"must be multirotor, fixed-wing or vtol, "
                                  f"got {self.vehicle!r}")


@dataclass(frozen=True)
class Item:
    """One mission item. ``x``, ``y`` in local metres (``None`` for a command without a
    position); ``params`` are MAVLink param1..param4; ``leg`` the plan's leg index, if any."""

    command: int
    frame: int
    params: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    x: float | None = None
    y: float | None = None
    altitude: float | None = None
    leg: int | None = None
    kind: str = "waypoint"
    #: With terrain following: the height above the ground the altitude (AMSL) was computed
    #: for (QGroundControl's "calculated above terrain" items carry both).
    agl: float | None = None


def mission_items(plan: Plan, ms: MissionSettings) -> list[list[Item]]:
    """The items of each flight part, in order."""
    parts: list[list[Item]] = []
    alt = ms.altitude
    heights = _Heights(plan.terrain, alt, ms.approach_altitude)

    def wp(x: float, y: float, leg: int | None = None, kind: str = "waypoint") -> Item:
        return heights.item(WAYPOINT, float(x), float(y), leg, kind)

    current: list[Item] | None = None
    part_of_leg = {i: leg.part for i, leg in enumerate(plan.legs)}
    part_of_piece = {j: pc.part for j, pc in enumerate(plan.pieces)}
    part_no = -1
    starts, ends = camera_stretches(plan, ms.edge_photos)
    for k, (what, i) in enumerate(plan.flight):
        part = part_of_leg[i] if what == "leg" else part_of_piece[i]
        if part != part_no:
            if current is not None:
                current.extend(_finish(plan, heights, current, ms.vehicle))
            part_no = part
            current = []
            parts.append(current)
            start = plan.legs[i].start if what == "leg" else tuple(plan.pieces[i].coords[0])
            current.append(_takeoff(heights, float(start[0]), float(start[1]), ms.vehicle))
            current.append(Item(SPEED, FRAME_MISSION, (1.0, ms.speed, -1.0, 0.0), kind="speed"))
        assert current is not None
        if what == "leg":
            leg = plan.legs[i]
            heights.between(current, *leg.start)
            current.append(wp(*leg.start, leg=i, kind="leg_start"))
            if ms.trigger_distance and starts[k]:
                current.append(Item(TRIGGER, FRAME_MISSION, (ms.trigger_distance, 0.0, 1.0, 0.0),
                                    leg=i, kind="trigger_on"))
            for x, y in leg.via:  # a step off the line past a wiggle, camera on
                heights.between(current, x, y)
                current.append(wp(x, y, leg=i, kind="leg_via"))
            heights.between(current, *leg.end)
            current.append(wp(*leg.end, leg=i, kind="leg_end"))
            if ms.trigger_distance and ends[k]:
                current.append(Item(TRIGGER, FRAME_MISSION, (0.0, 0.0, 0.0, 0.0), leg=i,
                                    kind="trigger_off"))
        else:
            # Its vertices after the first (where the aircraft already is), but the last when
            # a leg starts there (the leg's own waypoint): a turnaround or a home transit
            # ends at a point no leg marks.
            before_leg = k + 1 < len(plan.flight) and plan.flight[k + 1][0] == "leg"
            if ms.trigger_distance and starts[k]:  # photos from where the piece starts
                current.append(Item(TRIGGER, FRAME_MISSION, (ms.trigger_distance, 0.0, 1.0, 0.0),
                                    kind="trigger_on"))
            coords = plan.pieces[i].coords[1:-1] if before_leg else plan.pieces[i].coords[1:]
            for x, y in coords.tolist():
                if not _at(current, x, y):
                    heights.between(current, x, y)
                    current.append(wp(x, y, kind=plan.pieces[i].kind))
            if ms.trigger_distance and ends[k]:  # to where it ends
                current.append(Item(TRIGGER, FRAME_MISSION, (0.0, 0.0, 0.0, 0.0),
                                    kind="trigger_off"))
    if current is not None:
        current.extend(_finish(plan, heights, current, ms.vehicle))
    return parts


def camera_on(plan: Plan, edge_photos: bool = False) -> list[bool]:
    """Per entry of ``plan.flight``, whether the camera takes photos along it: the legs;
    with ``edge_photos`` the turnarounds and connections too (each cell's zig-zag)."""
    kinds = (PieceKind.TURNAROUND, PieceKind.CONNECTION) if edge_photos else ()
    return [what == "leg" or plan.pieces[i].kind in kinds for what, i in plan.flight]


def camera_stretches(plan: Plan, edge_photos: bool = False) -> tuple[list[bool], list[bool]]:
    """Per flight entry, whether photos start at its start and whether they stop at its end
    (:func:`camera_on`; a stretch never runs on from one flight part into the next)."""
    on = camera_on(plan, edge_photos)
    part = [plan.legs[i].part if what == "leg" else plan.pieces[i].part
            for what, i in plan.flight]
    n = len(on)
    starts = [on[k] and (k == 0 or not on[k - 1] or part[k - 1] != part[k]) for k in range(n)]
    ends = [on[k] and (k == n - 1 or not on[k + 1] or part[k + 1] != part[k])
            for k in range(n)]
    return starts, ends


def flown_track(items: list[Item]) -> np.ndarray:
    """What the autopilot flies from one part's ``items``, ``(n, 2)`` local metres: from home
    (the take-off item's position, where it climbs) through every positioned item in order,
    and where the last item takes it (a return to launch: straight back to home; a landing:
    down where it is)."""
    pts = [(it.x, it.y) for it in items if it.x is not None]
    if items and items[-1].command == RTL and pts:
        pts.append(pts[0])
    return np.asarray(pts, float).reshape(-1, 2)


def checked_items(plan: Plan, ms: MissionSettings) -> list[list[Item]]:
    """:func:`mission_items`, every part's :func:`flown_track` checked against the zones'
    margins, the airspace and the fence; raises :class:`~boustro.errors.SafetyCheckFailed`
    naming what fails."""
    from .check import check_track
    from .wind import Vehicle, Wind, rounded

    parts = mission_items(plan, ms)
    allowed = plan.airspace if plan.airspace is not None else plan.region.outline
    kind = "multirotor" if ms.vehicle == "multirotor" else "fixed-wing"  # (a VTOL's wings)
    vehicle = Vehicle(ms.speed, kind, acceleration=ms.accel, jerk=ms.jerk,
                      wp_radius=ms.wp_radius)
    failures, _ = check_track(plan.region, plan.settings, [flown_track(p) for p in parts],
                              allowed, plan.fence, lambda t: rounded(t, Wind(), vehicle))
    if failures:
        raise SafetyCheckFailed("safety check of the mission as flown failed: "
                                + "; ".join(failures))
    return parts


def _at(items: list[Item], x: float, y: float) -> bool:
    """Whether the last positioned item is at ``(x, y)`` (to a micrometre)."""
    last = next((it for it in reversed(items) if it.x is not None), None)
    return last is not None and abs(last.x - x) <= 1e-6 and abs(last.y - y) <= 1e-6


def _finish(plan: Plan, heights: _Heights, items: list[Item],
            vehicle: str = "multirotor") -> list[Item]:
    """How a flight part ends: the planned transit has brought the aircraft over home (the
    launch point; without one, where the part took off), where it lands (21), or with
    ``finish="rtl"`` returns to launch (20) from directly above. A fixed-wing or VTOL lands
    after the final approach its way home ends with (:func:`_wing_landing`)."""
    launch = plan.launch
    if launch is None:
        x, y = float(items[0].x), float(items[0].y)  # type: ignore[arg-type]
        finish = "land"
    else:
        x, y = (float(v) for v in launch.home)  # type: ignore[attr-defined]
        finish = launch.finish  # type: ignore[attr-defined]
    over: list[Item] = []
    if not _at(items, x, y):
        heights.between(items, x, y)
        over = [heights.item(WAYPOINT, x, y, kind="home_transit")]
    if finish == "land" and vehicle != "multirotor":
        return _wing_landing(items, over, x, y, vehicle, heights.altitude_at)
    if finish == "land":
        return [*over, Item(LAND, FRAME_RELATIVE, (0.0, 0.0, 0.0, 0.0), x, y, 0.0,
                            kind="land")]
    return [*over, Item(RTL, FRAME_MISSION, kind="rtl")]


def _takeoff(heights: _Heights, x: float, y: float, vehicle: str) -> Item:
    """The take-off item at (x, y): a multirotor's (22), a fixed-wing's (22, climbing at
    :data:`TAKEOFF_PITCH`) or a VTOL's vertical one (84)."""
    it = heights.item(VTOL_TAKEOFF if vehicle == "vtol" else TAKEOFF, x, y, kind="takeoff")
    if vehicle == "fixed-wing":
        it = Item(it.command, it.frame, (TAKEOFF_PITCH, 0.0, 0.0, 0.0), it.x, it.y,
                  it.altitude, it.leg, it.kind, it.agl)
    return it


def _wing_landing(items: list[Item], over: list[Item], x: float, y: float,
                  vehicle: str, lowered=None) -> list[Item]:
    """A fixed-wing's (or VTOL's) landing at home (x, y): the landing sequence's start
    (189) before the last waypoint, the final approach's start (the plan's way home ends
    with that straight), then NAV_LAND (21) or NAV_VTOL_LAND (85) at home. The waypoint at
    home itself is dropped: the aircraft lands there."""
    def last_waypoint() -> int | None:
        return next((k for k in range(len(items) - 1, -1, -1) if items[k].x is not None
                     and items[k].kind != "takeoff"), None)

    at = last_waypoint()
    if not over and at is not None:
        del items[at]  # the way home's last point: home, where the landing item goes
        at = last_waypoint()
    if at is not None:
        if lowered is not None and vehicle == "fixed-wing":
            items[at] = lowered(items[at])
        items.insert(at, Item(LAND_START, FRAME_MISSION, kind="land_start"))
    land = VTOL_LAND if vehicle == "vtol" else LAND
    return [*over, Item(land, FRAME_RELATIVE, (0.0, 0.0, 0.0, 0.0), x, y, 0.0, kind="land")]


class _Heights:
    """Altitudes of positioned items: ``altitude`` above the launch point (frame 3), or with a
    terrain profile the profile's AMSL altitude at each vertex (frame 0), with the points the
    profile inserted between two vertices as waypoints of their own."""

    def __init__(self, profile, altitude: float, approach: float | None = None) -> None:
        self.altitude = altitude
        self.approach = approach
        self.alt, self.inserts = profile.lookup() if profile is not None else ({}, {})
        self.terrain = profile is not None

    def item(self, command: int, x: float, y: float, leg: int | None = None,
             kind: str = "waypoint") -> Item:
        if not self.terrain:
            return Item(command, FRAME_RELATIVE, (0.0, 0.0, 0.0, 0.0), x, y, self.altitude, leg,
                        kind)
        z = self.alt.get((round(x, 6), round(y, 6)))
        if z is None:  # a vertex the joined path merged with a neighbour within a nanometre
            keys = np.array(list(self.alt))
            k = int(np.argmin(np.hypot(keys[:, 0] - x, keys[:, 1] - y)))
            z = self.alt[tuple(keys[k])]
        return Item(command, FRAME_GLOBAL, (0.0, 0.0, 0.0, 0.0), x, y, z, leg, kind,
                    self.altitude)

    def altitude_at(self, it: Item) -> Item:
        """``it`` at the final approach's height above home (relative altitudes only: over
        a DEM the item keeps its height above the ground)."""
        if self.terrain or self.approach is None or it.frame != FRAME_RELATIVE:
            return it
        return Item(it.command, it.frame, it.params, it.x, it.y, min(self.approach,
                    it.altitude if it.altitude is not None else self.approach), it.leg,
                    "approach")

    def between(self, items: list[Item], x: float, y: float) -> None:
        """Append the points inserted between the last positioned item and ``(x, y)``."""
        if not self.terrain:
            return
        last = next((it for it in reversed(items) if it.x is not None), None)
        if last is None:
            return
        key = ((round(last.x, 6), round(last.y, 6)), (round(x, 6), round(y, 6)))
        for px, py, pz in self.inserts.get(key, ()):
            items.append(Item(WAYPOINT, FRAME_GLOBAL, (0.0, 0.0, 0.0, 0.0), px, py, pz,
                              kind="terrain", agl=self.altitude))


__all__ = [
    "FRAME_GLOBAL",
    "FRAME_MISSION",
    "FRAME_RELATIVE",
    "LAND",
    "LAND_START",
    "RTL",
    "SPEED",
    "TAKEOFF",
    "TAKEOFF_PITCH",
    "TRIGGER",
    "VTOL_LAND",
    "VTOL_TAKEOFF",
    "WAYPOINT",
    "Item",
    "MissionSettings",
    "camera_on",
    "camera_stretches",
    "checked_items",
    "flown_track",
    "mission_items",
]

"""Wind: ground speed from the wind triangle and a flight-time model of a plan (the sweep angle
that flies the survey fastest is chosen in :mod:`boustro.angle`).

Conventions: the wind is given by its speed (m/s) and the direction it blows *from* (degrees
clockwise from true north, as in weather reports). Tracks and headings are degrees clockwise
from true north. The local frame has x east and y north; a plan's grid may be turned from
true north by ``north`` degrees (see :meth:`boustro.geo.GeoFrame.grid_north`).

Time model (documented approximations):

- Straight segments are flown at the ground speed the wind triangle gives for their track at
  the vehicle's airspeed: ``Vg = u.W + sqrt(V^2 - (u x W)^2)``.
- A *multirotor* flies its mission as the autopilot's waypoint navigation does (ArduCopter's
  S-curves, AC_WPNav): every segment between two waypoints is a rest-to-rest profile limited
  by speed ``Vg``, acceleration ``a`` (WPNAV_ACCEL) and jerk ``j`` (WPNAV_JERK), and the
  next segment starts while this one slows down, its speeding up laid over this one's
  slowing down for as long as the shorter of the two lasts (the corner is the sum of the two
  motions, so it is rounded inside and slowed by its angle). A path of segments ``k`` takes
  ``sum T_k - sum o_k``: ``T_k`` each segment's rest-to-rest time, ``o_k`` the overlap at
  each waypoint (:func:`rest_to_rest`). Judged against ArduCopter in SITL (``bench/sitl.py``,
  docs/benchmarks.md): PX4's limits (MPC_ACC_HOR, MPC_JERK_AUTO) are taken in the same
  model, not flown here.
- A *fixed-wing* flies the turn from one leg to the next (through the connection) as arcs of
  its minimum radius ``R``: a U-turn to a leg ``s`` away is ``pi R + (s - 2R)`` when
  ``s >= 2R``, else an omega turn of ``R (pi + 4 phi)`` with ``phi = atan2(h, s/2 + R)``,
  ``h = sqrt(4R^2 - (s/2 + R)^2)``. The turn is flown at airspeed; the wind drifts it by
  ``W t`` and flying that drift back costs ``|W| t / V`` more (air-mass turn, drift cancelled
  on the next leg). Other corners (onto and along transitions) cost ``R theta^2 / (pi V)``:
  nothing for a slight bend, a half circle's time for a reversal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import InvalidSettings

G = 9.80665


@dataclass(frozen=True)
class Wind:
    """``speed`` m/s, blowing from ``from_deg`` degrees clockwise from true north."""

    speed: float = 0.0
    from_deg: float = 0.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.speed) and self.speed >= 0):
            raise InvalidSettings("wind_speed", f"must be a number >= 0 (m/s), got "
                                  f"{self.speed!r}")
        if not math.isfinite(self.from_deg):
            raise InvalidSettings("wind_from", f"must be a number of degrees, got "
                                  f"{self.from_deg!r}")

    def vector(self, north: float = 0.0) -> np.ndarray:
        """The air's velocity (where it blows to) in the planning grid, m/s."""
        to = math.radians(self.from_deg + 180.0 + north)
        return self.speed * np.array([math.sin(to), math.cos(to)])


@dataclass(frozen=True)
class Vehicle:
    """Cruise ``airspeed`` (m/s); a ``multirotor`` with ``acceleration`` (m/s^2), or a
    ``fixed-wing`` with minimum ``turn_radius`` (m) or, if that is not given, ``bank`` (deg)."""

    airspeed: float = 12.0
    kind: str = "multirotor"
    acceleration: float = 2.5
    turn_radius: float | None = None
    bank: float = 30.0
    #: A multirotor's jerk limit on its mission (m/s^3; ArduCopter's WPNAV_JERK).
    jerk: float = 1.0
    #: How far from a waypoint the next segment's start may pull the corner (m;
    #: ArduCopter's WPNAV_RADIUS, PX4's NAV_ACC_RAD).
    wp_radius: float = 2.0
    #: A fixed-wing's straight flight out of home after take-off and into it before the
    #: landing (m): the climb-out and the final approach (a VTOL's transitions).
    approach: float = 0.0
    #: How long the jerk takes to build up and to die away (s): ArduCopter limits the snap
    #: to ``jerk pi / (4 ATC_INPUT_TC)``, so its raised-cosine jerk ramps last ``2
    #: ATC_INPUT_TC`` (0.3 s by default); PX4's constant-jerk profile has none (0).
    jerk_time: float = 0.3

    def __post_init__(self) -> None:
        if not (math.isfinite(self.airspeed) and self.airspeed > 0):
            raise InvalidSettings("airspeed", f"must be a positive number (m/s), got "
                                  f"{self.airspeed!r}")
        if self.kind not in ("multirotor", "fixed-wing"):
            raise InvalidSettings("kind", f"must be multirotor or fixed-wing, got "
                                  f"{self.kind!r}")
        if not (math.isfinite(self.acceleration) and self.acceleration > 0):
            raise InvalidSettings("acceleration", "must be a positive number (m/s^2)")
        if not (math.isfinite(self.jerk) and self.jerk > 0):
            raise InvalidSettings("jerk", "must be a positive number (m/s^3)")
        if not (math.isfinite(self.jerk_time) and self.jerk_time >= 0):
            raise InvalidSettings("jerk_time", "must be a number of seconds >= 0")
        if self.turn_radius is not None and not (math.isfinite(self.turn_radius)
                                                 and self.turn_radius > 0):
            raise InvalidSettings("turn_radius", f"must be a positive number (m), got "
                                  f"{self.turn_radius!r}")
        if not 0 < self.bank < 80:
            raise InvalidSettings("bank", "must be between 0 and 80 degrees")

    @property
    def radius(self) -> float:
        """Minimum turn radius (m): given, or from the bank angle ``V^2 / (g tan(bank))``."""
        if self.turn_radius is not None:
            return self.turn_radius
        return self.airspeed**2 / (G * math.tan(math.radians(self.bank)))


def ground_speed(track: np.ndarray, wind: np.ndarray, airspeed: float) -> np.ndarray:
    """Ground speed (m/s) along unit track directions ``track`` ``(n, 2)`` in wind ``wind``
    (air velocity, m/s); ``nan`` where the track cannot be held (cross wind above the
    airspeed, or a head wind at least the airspeed)."""
    track = np.atleast_2d(track)
    along = track @ wind
    cross = track[:, 0] * wind[1] - track[:, 1] * wind[0]
    disc = airspeed**2 - cross**2
    with np.errstate(invalid="ignore"):
        vg = along + np.sqrt(disc)
    return np.where((disc >= 0) & (vg > 1e-9), vg, np.nan)


@dataclass(frozen=True)
class FlightTime:
    """Estimated flight time (s) by part of the flight, and per flight part."""

    total: float
    legs: float
    connections: float
    transitions: float
    corners: float
    parts: tuple[float, ...]

    def as_dict(self) -> dict[str, object]:
        return {"total_s": round(self.total, 1), "legs_s": round(self.legs, 1),
                "connections_s": round(self.connections, 1),
                "transitions_s": round(self.transitions, 1), "corners_s": round(self.corners, 1),
                "parts_s": [round(p, 1) for p in self.parts]}


def _segments(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = np.diff(pts, axis=0)
    length = np.hypot(*d.T)
    keep = length > 1e-9
    return d[keep] / length[keep, None], length[keep]


def _straight_time(pts: np.ndarray, wind: np.ndarray, v: float, what: str) -> float:
    """Seconds to fly the polyline ``pts`` straight, segment by segment, at the ground speed
    each track gets in ``wind``; a track that cannot be held is refused naming ``what``."""
    return float(_straight_times([pts], wind, v, [what])[0])


def _straight_times(paths: list[np.ndarray], wind: np.ndarray, v: float,
                    what: list[str]) -> np.ndarray:
    """:func:`_straight_time` of each of ``paths`` (``what`` names each in a refusal), all
    their segments through one ground-speed call."""
    if not paths:
        return np.zeros(0)
    pts = np.vstack(paths)
    owner = np.repeat(np.arange(len(paths)), [len(p) for p in paths])
    d = np.diff(pts, axis=0)
    length = np.hypot(*d.T)
    keep = (owner[1:] == owner[:-1]) & (length > 1e-9)
    u, length, seg_owner = d[keep] / length[keep, None], length[keep], owner[1:][keep]
    vg = ground_speed(u, wind, v)
    if np.isnan(vg).any():
        k = int(np.argmax(np.isnan(vg)))
        heading = math.degrees(math.atan2(u[k, 0], u[k, 1])) % 360
        raise InvalidSettings(
            "wind_speed",
            f"a wind of {np.hypot(*wind):.1f} m/s is too strong for an airspeed of {v:g} m/s: "
            f"the {what[int(seg_owner[k])]} on track {heading:.0f} deg cannot be held")
    return np.bincount(seg_owner, weights=length / vg, minlength=len(paths))


def _turn_angles(pts: np.ndarray) -> np.ndarray:
    u, _ = _segments(pts)
    if len(u) < 2:
        return np.zeros(0)
    dot = np.clip(np.sum(u[:-1] * u[1:], axis=1), -1, 1)
    return np.arccos(dot)


def rest_to_rest(length: np.ndarray, speed: np.ndarray, accel: float, jerk: float,
                 jerk_time: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Seconds to fly segments of ``length`` metres from rest to rest, at most ``speed``
    (m/s), ``accel`` (m/s^2) and ``jerk`` (m/s^3), and how long each speeds up (= slows
    down).

    With constant jerk, speeding up to ``v`` takes ``2 sqrt(v / j)`` while ``v <= a^2 / j``
    (the jerk alone), else ``v / a + a / j``, over ``v t / 2`` metres; a segment too short to
    reach ``speed`` peaks where speeding up and slowing down meet. ``jerk_time`` ``tj``:
    every change of jerk takes that long (the snap limit), so a pulse of acceleration of
    ``D`` seconds peaks at ``j (D - tj)``, and speeding up takes ``2 D`` with ``D^2 - tj D =
    v / j`` (the jerk alone), else ``v / a + a / j + tj``; still over ``v t / 2`` metres (the
    profile is symmetric)."""
    length, speed = np.broadcast_arrays(np.asarray(length, float), np.asarray(speed, float))
    a, j, tj = accel, jerk, jerk_time
    t_full = _speed_up(speed, a, j, tj)
    full = speed * t_full <= length  # 2 * (v t / 2) metres to change it
    t_short = _speed_up(_short_peak(length, a, j, tj), a, j, tj)
    with np.errstate(divide="ignore", invalid="ignore"):
        cruise = np.where(full, (length - speed * t_full) / speed, 0.0)
    total = np.where(full, 2 * t_full + cruise, 2 * t_short)
    ramp = np.where(full, t_full, t_short)
    zero = length <= 1e-9
    return np.where(zero, 0.0, total), np.where(zero, 0.0, ramp)


def _speed_up(v: np.ndarray, a: float, j: float, tj: float) -> np.ndarray:
    """Seconds from rest to ``v`` (see :func:`rest_to_rest`)."""
    v = np.maximum(v, 0.0)
    pulse = 0.5 * (tj + np.sqrt(tj * tj + 4.0 * v / j))  # D of the jerk alone
    return np.where(j * (pulse - tj) <= a, 2 * pulse, v / a + a / j + tj)


def _short_peak(length: np.ndarray, a: float, j: float, tj: float) -> np.ndarray:
    """The peak speed of a rest-to-rest segment of ``length`` metres that never reaches
    its speed: ``v * speed_up(v) = length``. The jerk alone: ``2 j D^2 (D - tj) = L``
    (Newton's method on ``D``, from above); else ``v^2 / a + v (a / j + tj) = L``."""
    length = np.maximum(length, 0.0)
    d = np.cbrt(length / (2 * j)) + tj
    for _ in range(8):
        f = 2 * j * d * d * (d - tj) - length
        d = d - f / np.maximum(2 * j * d * (3 * d - 2 * tj), 1e-12)
    v_jerk = j * (d - tj) * d
    c = a / j + tj
    v_acc = 0.5 * a * (-c + np.sqrt(c * c + 4.0 * length / a))
    return np.where(j * (d - tj) <= a, v_jerk, v_acc)


def _waypoint_times(pts: np.ndarray, wind: np.ndarray, veh: Vehicle, vertical=None):
    """Per segment of ``pts`` (waypoint to waypoint, micrometre steps dropped): its length,
    its speed, its rest-to-rest time and its constant-jerk ramp (the shape the corners are
    drawn with); per interior waypoint the overlap of the segments on either side in that
    shape, and the same overlap in time. ``veh.jerk_time`` stretches each ramp in time
    (:func:`rest_to_rest`) over the same distance, so the corner keeps its shape and its
    overlap lasts longer by the ramps' stretch.

    ``pts`` ``(n, 3)`` with ``vertical`` = ``(climb_rate, descent_rate, vertical accel)``:
    segments in space, the speed and acceleration along each the most that keeps its
    horizontal part within the wind triangle's ground speed and the acceleration, and its
    vertical part within those limits (ArduCopter's kinematic limit along a sloping
    segment); the corners are corners in space."""
    d = np.diff(pts, axis=0)
    length = np.linalg.norm(d, axis=1)
    keep = length > 1e-9
    d, length = d[keep], length[keep]
    if not len(length):
        return length, length, length, length, length, length
    u = d / length[:, None]
    run = np.hypot(u[:, 0], u[:, 1])  # the horizontal share of each metre along it
    with np.errstate(divide="ignore", invalid="ignore"):
        vg = ground_speed(u[:, :2] / run[:, None], wind, veh.airspeed)
        speed = np.where(np.isfinite(vg), vg, np.nan) / run
        accel = veh.acceleration / run
        if vertical is not None and u.shape[1] == 3:
            climb, descent, accel_z = vertical
            rise = np.abs(u[:, 2])
            speed = np.minimum(speed, np.where(u[:, 2] > 0, climb, descent) / rise)
            accel = np.minimum(accel, accel_z / rise)
    t, slow = rest_to_rest(length, speed, accel, veh.jerk, veh.jerk_time)
    _, ramp = rest_to_rest(length, speed, accel, veh.jerk)
    overlap = _overlaps(u, ramp, veh, accel)
    with np.errstate(divide="ignore", invalid="ignore"):
        stretch = (slow[:-1] + slow[1:]) / (ramp[:-1] + ramp[1:])
    return length, speed, t, ramp, overlap, overlap * np.where(np.isfinite(stretch), stretch, 1)


#: Bisection steps for an overlap (to 2^-24 of the ramp, well below a microsecond; 30 steps
#: took a sixth of a web plan's time, and the hand-worked tests hold it to 1e-6).
OVERLAP_STEPS = 24


def _overlaps(u: np.ndarray, ramp: np.ndarray, veh: Vehicle, accel=None) -> np.ndarray:
    """How long each segment's speeding up overlaps the last one's slowing down: the shorter
    of the two, or less where the corner midway through the overlap would lie farther than
    ``wp_radius`` from the waypoint (found by bisection). ``accel``: each segment's
    acceleration limit (default the vehicle's)."""
    hi = np.minimum(ramp[:-1], ramp[1:])
    if not len(hi):
        return hi
    a = np.broadcast_to(veh.acceleration if accel is None else accel, ramp.shape)

    def corner(o):
        half = o / 2
        back = ramp_distance(half, ramp[:-1], a[:-1], veh.jerk)
        ahead = ramp_distance(half, ramp[1:], a[1:], veh.jerk)
        return np.linalg.norm(u[1:] * ahead[:, None] - u[:-1] * back[:, None], axis=1)

    ok = corner(hi) <= veh.wp_radius
    if ok.all():
        return hi
    lo, top = np.zeros_like(hi), hi.copy()
    for _ in range(OVERLAP_STEPS):
        mid = (lo + top) / 2
        fits = corner(mid) <= veh.wp_radius
        lo, top = np.where(fits, mid, lo), np.where(fits, top, mid)
    return np.where(ok, hi, lo)


def ramp_distance(x: np.ndarray, ramp: np.ndarray, accel: float, jerk: float) -> np.ndarray:
    """Metres a rest-to-rest profile (:func:`rest_to_rest`) covers in its first ``x`` seconds
    (= its last ``x``), for ``x`` up to its ramp time ``ramp``: jerk ``j`` for ``t1 =
    min(a / j, ramp / 2)``, the acceleration ``j t1`` held, then jerk ``-j`` for ``t1``."""
    x, ramp = np.broadcast_arrays(np.asarray(x, float), np.asarray(ramp, float))
    j = jerk
    t1 = np.minimum(accel / j, ramp / 2)
    am, tc = j * t1, ramp - 2 * t1
    v1, s1 = j * t1**2 / 2, j * t1**3 / 6
    v2, s2 = v1 + am * tc, s1 + v1 * tc + am * tc**2 / 2
    p1 = np.minimum(x, t1)
    p2 = np.clip(x - t1, 0, tc)
    p3 = np.clip(x - t1 - tc, 0, t1)
    return np.where(x <= t1, j * p1**3 / 6, np.where(
        x <= t1 + tc, s1 + v1 * p2 + am * p2**2 / 2,
        s2 + v2 * p3 + am * p3**2 / 2 - j * p3**3 / 6))


def rounded(pts: np.ndarray, wind: Wind, vehicle: Vehicle, north: float = 0.0,
            samples: int = 33) -> np.ndarray:
    """The path ``pts`` as the waypoint navigation flies it (see the module docstring): at
    each waypoint between two segments, the overlap of one's slowing down with the next's
    speeding up, ``p(t) = w - u_in S(o - t) + u_out S(t)`` for ``t`` in ``[0, o]`` (``S``:
    :func:`ramp_distance`), which passes inside the corner; straight elsewhere. A fixed-wing's
    path is returned as it is (its turns are in it)."""
    pts = np.asarray(pts, float)
    if vehicle.kind != "multirotor" or len(pts) < 3:
        return pts
    d = np.diff(pts, axis=0)
    keep = np.flatnonzero(np.hypot(*d.T) > 1e-9)
    if len(keep) < 2:
        return pts
    length, _, _, ramp, overlap, _ = _waypoint_times(pts, wind.vector(north), vehicle)
    u = d[keep] / length[:, None]
    verts = pts[keep[1:]]
    t = np.linspace(0.0, 1.0, samples)[None, :] * overlap[:, None]
    back = ramp_distance(overlap[:, None] - t, ramp[:-1, None], vehicle.acceleration,
                         vehicle.jerk)
    ahead = ramp_distance(t, ramp[1:, None], vehicle.acceleration, vehicle.jerk)
    curve = verts[:, None, :] - u[:-1, None, :] * back[..., None] + \
        u[1:, None, :] * ahead[..., None]
    return np.vstack([pts[:1], curve.reshape(-1, 2), pts[-1:]])


def _multirotor_corners(pts: np.ndarray, wind: np.ndarray, veh: Vehicle) -> float:
    """Seconds the waypoint navigation adds to flying ``pts`` at speed: every segment's
    rest-to-rest time over its length at speed, less the overlaps at the waypoints."""
    length, vg, t, _, _, overlap = _waypoint_times(pts, wind, veh)
    if not len(length):
        return 0.0
    return float(np.sum(t - length / vg) - np.sum(overlap))


def _vertex_costs(pts: np.ndarray, wind: np.ndarray, veh: Vehicle) -> np.ndarray:
    """:func:`_multirotor_corners` per vertex of ``pts`` (they add up to it): half of each
    adjacent segment's extra time over its length at speed, less the overlap there."""
    out = np.zeros(len(pts))
    d = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.flatnonzero(d > 1e-9)
    if not len(keep):
        return out
    length, vg, t, _, _, overlap = _waypoint_times(pts, wind, veh)
    extra = 0.5 * (t - length / vg)
    starts, ends = keep, keep + 1  # the vertices at each kept segment's ends
    np.add.at(out, starts, extra)
    np.add.at(out, ends, extra)
    np.add.at(out, ends[:-1], -overlap)
    return out


def bend_times(before: np.ndarray, at: np.ndarray, after: np.ndarray, wind: Wind,
               vehicle: Vehicle, north: float = 0.0, counted: str = "") -> np.ndarray:
    """Seconds a multirotor's waypoint costs at each point of ``at`` between ``before`` and
    ``after`` (``(n, 2)`` each, planning grid): the middle vertex's share of
    :func:`corner_times` for many three-point polylines at once (0 where a side is shorter
    than a micrometre, or for a fixed-wing). ``counted`` (``"before"`` or ``"after"``): that
    side's segment is priced by a :func:`path_time` of its own, which holds its half of the
    segment's speeding up or slowing down at ``at``: left out here, so the two add up."""
    out = np.zeros(len(at))
    if vehicle.kind != "multirotor":
        return out
    w = wind.vector(north)
    for k, tri in enumerate(np.stack([before, at, after], axis=1)):
        if np.hypot(*(tri[1] - tri[0])) > 1e-9 and np.hypot(*(tri[2] - tri[1])) > 1e-9:
            out[k] = _vertex_costs(tri, w, vehicle)[1]
            if counted:
                side = tri[:2] if counted == "before" else tri[1:]
                out[k] -= _vertex_costs(side, w, vehicle)[1 if counted == "before" else 0]
    return out


def profile_time(pts: np.ndarray, wind: Wind, vehicle: Vehicle, north: float = 0.0, *,
                 climb_rate: float, descent_rate: float, climb_accel: float) -> float:
    """Seconds to fly the ``(n, 3)`` polyline ``pts`` (x, y planning grid metres, z metres)
    as the waypoint navigation flies it in space (:func:`_waypoint_times`): along each
    sloping segment at the most that keeps the climb within ``climb_rate``, the descent
    within ``descent_rate`` (m/s) and the vertical acceleration within ``climb_accel``
    (m/s^2), as ArduCopter holds WPNAV_SPEED_UP, WPNAV_SPEED_DN and WPNAV_ACCEL_Z, with the
    corners where the slope changes. A fixed-wing's time is its path's
    (:func:`path_time`)."""
    pts = np.asarray(pts, float)
    if vehicle.kind != "multirotor" or len(pts) < 2:
        return path_time(pts[:, :2], wind, vehicle, north)
    length, _, t, _, _, overlap = _waypoint_times(pts, wind.vector(north), vehicle,
                                                  (climb_rate, descent_rate, climb_accel))
    return float(np.sum(t) - np.sum(overlap)) if len(length) else 0.0


def path_time(pts: np.ndarray, wind: Wind, vehicle: Vehicle, north: float = 0.0) -> float:
    """Seconds to fly the polyline ``pts`` (planning grid, metres) as one piece: straight at
    the wind triangle's ground speed, and a multirotor's corners (see the module
    docstring)."""
    w = wind.vector(north)
    t = _straight_time(pts, w, vehicle.airspeed, "flight")
    return t + (_multirotor_corners(pts, w, vehicle) if vehicle.kind == "multirotor" else 0.0)


def corner_times(pts: np.ndarray, wind: Wind, vehicle: Vehicle,
                 north: float = 0.0) -> np.ndarray:
    """Per vertex of ``pts``, the seconds a multirotor's waypoint there costs over flying
    through it at speed (:func:`_vertex_costs`: the ends carry their segment's speeding up
    or slowing down); 0 for a fixed-wing."""
    if vehicle.kind != "multirotor":
        return np.zeros(len(pts))
    return _vertex_costs(np.asarray(pts, float), wind.vector(north), vehicle)


def segment_times(pts: np.ndarray, wind: Wind, vehicle: Vehicle,
                  north: float = 0.0) -> np.ndarray:
    """Seconds along each segment of ``pts`` at the wind triangle's ground speed."""
    d = np.diff(pts, axis=0)
    length = np.hypot(*d.T)
    out = np.zeros(len(length))
    keep = length > 1e-9
    if keep.any():
        vg = ground_speed(d[keep] / length[keep, None], wind.vector(north), vehicle.airspeed)
        out[keep] = length[keep] / np.where(np.isfinite(vg), vg, np.nan)
    return out


def u_turn_length(spacing: float, radius: float) -> float:
    """Length (m) of a fixed-wing's turn onto a parallel leg ``spacing`` away, turning at
    ``radius``: two quarter circles and a straight, or an omega turn when too close."""
    s, r = spacing, radius
    if s >= 2 * r:
        return math.pi * r + (s - 2 * r)
    h = math.sqrt(max(4 * r * r - (s / 2 + r) ** 2, 0.0))
    return r * (math.pi + 4 * math.atan2(h, s / 2 + r))


def pace(wind: Wind, vehicle: Vehicle, north: float = 0.0):
    """Seconds per metre along unit directions of the planning grid (``(n, 2) -> (n,)``), in
    ``wind`` at the vehicle's airspeed; a track the wind makes impossible costs 1e6 s/m."""
    w = wind.vector(north)

    def seconds_per_metre(u: np.ndarray) -> np.ndarray:
        vg = ground_speed(np.asarray(u, float), w, vehicle.airspeed)
        return np.where(np.isfinite(vg) & (vg > 0), 1.0 / np.where(vg > 0, vg, 1.0), 1e6)

    return seconds_per_metre


def pieces_time(plan, kind: str, wind: Wind, vehicle: Vehicle, north: float = 0.0) -> float:
    """Seconds flying the plan's pieces of ``kind`` (straight at the wind triangle's ground
    speed; e.g. the home transits)."""
    w = wind.vector(north)
    return sum(_straight_time(p.coords, w, vehicle.airspeed, kind) for p in plan.pieces
               if p.kind == kind)


def flight_time(plan, wind: Wind, vehicle: Vehicle, north: float = 0.0) -> FlightTime:
    """Estimated flight time of a :class:`~boustro.model.Plan` (see the module docstring).

    Parameters
    ----------
    plan : Plan
        The plan (local metres).
    wind : Wind
        Wind speed (m/s) and the direction it blows from (degrees clockwise from north).
    vehicle : Vehicle
        Airspeed (m/s) and the autopilot's limits.
    north : float
        The bearing of true north in the planning grid (degrees).

    Returns
    -------
    FlightTime
        Seconds in all and by kind (legs, connections, transitions, corners).

    Raises
    ------
    InvalidSettings
        A wind too strong for the airspeed to hold a track (``wind_speed``).

    Examples
    --------
    Eight legs of a 200 x 120 m field, in calm air and in a 3 m/s northerly:

    >>> import boustro
    >>> p = boustro.plan(boustro.region_from_polygon([(0, 0), (200, 0), (200, 120), (0, 120)],
    ...                  [[(80, 40), (120, 40), (120, 80), (80, 80)]]),
    ...                  boustro.Settings(spacing=20, margin=5, angle=90))
    >>> calm = flight_time(p, Wind(0, 0), Vehicle(5.0))
    >>> windy = flight_time(p, Wind(3, 0), Vehicle(5.0))
    >>> round(calm.total), round(windy.total) > round(calm.total)
    (304, True)
    """
    w = wind.vector(north)
    v = vehicle.airspeed
    parts = [0.0] * max(1, len(plan.parts))
    arcs = any(k == "turn_radius_m" for k, _ in plan.info)  # turns drawn as flown (arcs)
    # Every leg and piece flown straight (a fixed-wing's connections without arcs are its
    # U-turns, timed on their own), in flight order: one ground-speed call for them all.
    kinds, owners, straight = [], [], []
    t_u_turns = 0.0
    for what, i in plan.flight:
        item = plan.legs[i] if what == "leg" else plan.pieces[i]
        kind = "leg" if what == "leg" else ("connection" if item.kind == "connection"
                                             else "transition")
        pts = item.points if what == "leg" else item.coords
        if vehicle.kind == "fixed-wing" and kind == "connection" and not arcs:
            spacing = float(np.hypot(*(pts[-1] - pts[0])))
            t_air = u_turn_length(spacing, vehicle.radius) / v
            t = t_air + np.hypot(*w) * t_air / v
            t_u_turns += t
            parts[item.part] += t
            continue
        kinds.append(kind)
        owners.append(item.part)
        straight.append(pts)
    each = _straight_times(straight, w, v, kinds)
    by_kind = {"leg": 0.0, "connection": t_u_turns, "transition": 0.0}
    for kind, part, t in zip(kinds, owners, each.tolist(), strict=True):
        by_kind[kind] += t
        parts[part] += t
    t_legs, t_conn, t_trans = by_kind["leg"], by_kind["connection"], by_kind["transition"]
    t_corner = 0.0
    for k, path in enumerate(plan.parts):
        if vehicle.kind == "multirotor":
            c = _multirotor_corners(path, w, vehicle)
        elif arcs:
            c = 0.0  # the arcs are in the path, flown at speed
        else:
            c = _fixed_wing_corners(plan, k, vehicle)
        t_corner += c
        parts[k] += c
    total = t_legs + t_conn + t_trans + t_corner
    return FlightTime(total, t_legs, t_conn, t_trans, t_corner, tuple(parts))


def _fixed_wing_corners(plan, part: int, veh: Vehicle) -> float:
    """Corners off the leg-to-leg turns: at the ends of transitions and along them."""
    r = veh.radius
    cost = 0.0
    pts = plan.parts[part] if part < len(plan.parts) else np.zeros((0, 2))
    theta = _turn_angles(pts)
    if not len(theta):
        return 0.0
    # Leg-to-leg turns are whole U-turns already: count only corners not on a connection.
    on_conn = np.zeros(len(pts), bool)
    index = {tuple(np.round(p, 6)) for pc in plan.pieces if pc.part == part
             and pc.kind == "connection" for p in pc.coords}
    for k, p in enumerate(pts):
        on_conn[k] = tuple(np.round(p, 6)) in index
    corners = theta[~on_conn[1:-1]] if len(on_conn) > 2 else theta
    cost = float(np.sum(r * corners**2 / math.pi))
    return cost / veh.airspeed


__all__ = [
    "OVERLAP_STEPS",
    "FlightTime",
    "G",
    "Vehicle",
    "Wind",
    "bend_times",
    "corner_times",
    "flight_time",
    "ground_speed",
    "pace",
    "path_time",
    "pieces_time",
    "profile_time",
    "ramp_distance",
    "rest_to_rest",
    "rounded",
    "segment_times",
    "u_turn_length",
]

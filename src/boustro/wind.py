"""Wind: ground speed from the wind triangle and a flight-time model of a plan (the sweep angle
that flies the survey fastest is chosen in :mod:`boustro.angle`).

Conventions: the wind is given by its speed (m/s) and the direction it blows *from* (degrees
clockwise from true north, as in weather reports). Tracks and headings are degrees clockwise
from true north. The local frame has x east and y north; a plan's grid may be turned from
true north by ``north`` degrees (see :meth:`boustro.geo.GeoFrame.grid_north`).

Time model (documented approximations):

- Straight segments are flown at the ground speed the wind triangle gives for their track at
  the vehicle's airspeed: ``Vg = u.W + sqrt(V^2 - (u x W)^2)``.
- A *multirotor* slows down for each corner to ``v_c = Vg (1 + cos theta) / 2`` (a full stop
  to reverse, none to go straight) with acceleration ``a``; braking and speeding up again cost
  ``(Vg - v_c)^2 / (2 a Vg)`` each over flying the same distance at ``Vg``.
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

    def __post_init__(self) -> None:
        if not (math.isfinite(self.airspeed) and self.airspeed > 0):
            raise InvalidSettings("airspeed", f"must be a positive number (m/s), got "
                                  f"{self.airspeed!r}")
        if self.kind not in ("multirotor", "fixed-wing"):
            raise InvalidSettings("kind", f"must be multirotor or fixed-wing, got "
                                  f"{self.kind!r}")
        if not (math.isfinite(self.acceleration) and self.acceleration > 0):
            raise InvalidSettings("acceleration", "must be a positive number (m/s^2)")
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
    u, length = _segments(pts)
    if not len(length):
        return 0.0
    vg = ground_speed(u, wind, v)
    if np.isnan(vg).any():
        k = int(np.argmax(np.isnan(vg)))
        heading = math.degrees(math.atan2(u[k, 0], u[k, 1])) % 360
        raise InvalidSettings(
            "wind_speed",
            f"a wind of {np.hypot(*wind):.1f} m/s is too strong for an airspeed of {v:g} m/s: "
            f"the {what} on track {heading:.0f} deg cannot be held")
    return float(np.sum(length / vg))


def _turn_angles(pts: np.ndarray) -> np.ndarray:
    u, _ = _segments(pts)
    if len(u) < 2:
        return np.zeros(0)
    dot = np.clip(np.sum(u[:-1] * u[1:], axis=1), -1, 1)
    return np.arccos(dot)


def _multirotor_corners(pts: np.ndarray, wind: np.ndarray, veh: Vehicle) -> float:
    u, _ = _segments(pts)
    if len(u) < 2:
        return 0.0
    return float(np.sum(_corner_cost(u[:-1], u[1:], wind, veh)))


def _corner_cost(u_in: np.ndarray, u_out: np.ndarray, wind: np.ndarray,
                 veh: Vehicle) -> np.ndarray:
    """Seconds a multirotor loses turning from unit direction ``u_in`` to ``u_out`` (rows):
    it slows to ``v (1 + cos theta) / 2`` at the corner and speeds up again at
    ``acceleration``."""
    vin, vout = ground_speed(u_in, wind, veh.airspeed), ground_speed(u_out, wind, veh.airspeed)
    theta = np.arccos(np.clip(np.sum(u_in * u_out, axis=1), -1, 1))
    vc = np.minimum(vin, vout) * (1 + np.cos(theta)) / 2
    a = veh.acceleration
    return (vin - vc) ** 2 / (2 * a * vin) + (vout - vc) ** 2 / (2 * a * vout)


def bend_times(before: np.ndarray, at: np.ndarray, after: np.ndarray, wind: Wind,
               vehicle: Vehicle, north: float = 0.0) -> np.ndarray:
    """Seconds a multirotor's corner costs at each point of ``at`` between ``before`` and
    ``after`` (``(n, 2)`` each, planning grid): :func:`corner_times` of many three-point
    polylines at once (0 where a side is shorter than a micrometre, or for a fixed-wing)."""
    d_in, d_out = at - before, after - at
    l_in, l_out = np.hypot(*d_in.T), np.hypot(*d_out.T)
    ok = (l_in > 1e-9) & (l_out > 1e-9)
    out = np.zeros(len(at))
    if vehicle.kind == "multirotor" and ok.any():
        out[ok] = _corner_cost(d_in[ok] / l_in[ok, None], d_out[ok] / l_out[ok, None],
                               wind.vector(north), vehicle)
    return out


def path_time(pts: np.ndarray, wind: Wind, vehicle: Vehicle, north: float = 0.0) -> float:
    """Seconds to fly the polyline ``pts`` (planning grid, metres) as one piece: straight at
    the wind triangle's ground speed, and a multirotor's corners (see the module
    docstring)."""
    w = wind.vector(north)
    t = _straight_time(pts, w, vehicle.airspeed, "flight")
    return t + (_multirotor_corners(pts, w, vehicle) if vehicle.kind == "multirotor" else 0.0)


def corner_times(pts: np.ndarray, wind: Wind, vehicle: Vehicle,
                 north: float = 0.0) -> np.ndarray:
    """Per vertex of ``pts``, the seconds a multirotor's corner there costs (0 at the ends,
    and at vertices closer than a micrometre to the next)."""
    out = np.zeros(len(pts))
    d = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.flatnonzero(d > 1e-9)
    if len(keep) < 2 or vehicle.kind != "multirotor":
        return out
    u = np.diff(pts, axis=0)[keep] / d[keep, None]
    out[keep[1:]] = _corner_cost(u[:-1], u[1:], wind.vector(north), vehicle)
    return out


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
    """Estimated flight time of a :class:`~boustro.model.Plan` (see the module docstring)."""
    w = wind.vector(north)
    v = vehicle.airspeed
    t_legs = t_conn = t_trans = t_corner = 0.0
    parts = [0.0] * max(1, len(plan.parts))
    arcs = any(k == "turn_radius_m" for k, _ in plan.info)  # turns drawn as flown (arcs)
    for what, i in plan.flight:
        if what == "leg":
            leg = plan.legs[i]
            pts = leg.points
            t = _straight_time(pts, w, v, "leg")
            t_legs += t
            parts[leg.part] += t
            continue
        piece = plan.pieces[i]
        pts = piece.coords
        if vehicle.kind == "fixed-wing" and piece.kind == "connection" and not arcs:
            spacing = float(np.hypot(*(pts[-1] - pts[0])))
            t_air = u_turn_length(spacing, vehicle.radius) / v
            t = t_air + np.hypot(*w) * t_air / v
            t_conn += t
            parts[piece.part] += t
            continue
        t = _straight_time(pts, w, v, "connection" if piece.kind == "connection" else
                           "transition")
        if piece.kind == "connection":
            t_conn += t
        else:
            t_trans += t
        parts[piece.part] += t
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

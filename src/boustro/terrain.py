"""Terrain following: a constant height above the ground from a digital elevation model.

The flight path (local metres, from the planner) gets an altitude above mean sea level at
every vertex, ground + ``altitude``, and more vertices where the straight line between two of
them would drift from that by more than the tolerance: each straight piece is sampled at the
DEM's resolution, and the profile ground + altitude along it is simplified like a polyline
(Douglas-Peucker, in the vertical only) so that the flown line stays within the tolerance of
it, and so never below ``min_clearance``. The path's own vertices (leg ends, turns) are kept;
camera triggering stays by distance along the legs.

``Terrain`` is plain data: ``ground`` maps ``(n, 2)`` local metres to metres AMSL (NaN where
the DEM has no value or does not reach), ``resolution`` is its cell size in metres. The DEM
file is read by :mod:`boustro.formats.dem`.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely

from .errors import InfeasiblePlan, InvalidSettings


@dataclass(frozen=True, eq=False)
class Terrain:
    """Ground elevation (m AMSL) at local points, and the sampling step (m)."""

    ground: Callable[[np.ndarray], np.ndarray]
    resolution: float
    name: str = "the DEM"


@dataclass(frozen=True)
class Following:
    """How to follow the terrain: ``altitude`` above the ground (m), ``tolerance`` (m) the
    flown line may drift from it, never below ``min_clearance`` (m); ``max_climb`` (m/s) at
    the survey ``speed`` (m/s) is what the climbs are checked against (a warning names the
    steepest)."""

    altitude: float
    tolerance: float | None = None
    min_clearance: float | None = None
    max_climb: float = 3.0
    speed: float = 5.0

    def __post_init__(self) -> None:
        for name in ("altitude", "max_climb", "speed"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InvalidSettings(name, f"must be a positive number, got {v!r}")
        for name in ("tolerance", "min_clearance"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v >= 0):
                raise InvalidSettings(name, f"must be a number of metres >= 0, got {v!r}")
        if self.clearance >= self.altitude:
            raise InvalidSettings("min_clearance", f"must be below the altitude "
                                  f"({self.altitude:g} m), got {self.clearance:g}")

    @property
    def band(self) -> float:
        """The drift allowed: the tolerance (default 10 % of the altitude), no more than keeps
        the minimum clearance."""
        tol = 0.1 * self.altitude if self.tolerance is None else self.tolerance
        return min(tol, self.altitude - self.clearance)

    @property
    def clearance(self) -> float:
        return 0.5 * self.altitude if self.min_clearance is None else self.min_clearance


@dataclass(frozen=True, eq=False)
class Profile:
    """The followed path: per flight part an ``(n, 3)`` array (x, y local metres; z m AMSL)
    and which of its points are the path's own vertices (the others are inserted where the
    ground changes); and the samples (distance along the part, ground, flown AMSL) the check
    and the picture use."""

    parts: tuple[np.ndarray, ...]
    vertices: tuple[np.ndarray, ...]  # per part, bool: a vertex of the planned path
    samples: tuple[np.ndarray, ...]  # per part, (m, 3): distance, ground, flown AMSL
    following: Following
    steepest: float  # the steepest climb or descent flown (m/s at the survey speed)

    def agl(self) -> np.ndarray:
        """Height above the ground at every sample of every part (m)."""
        return np.concatenate([s[:, 2] - s[:, 1] for s in self.samples])

    def lookup(self) -> tuple[dict, dict]:
        """Altitude (m AMSL) by vertex, and the points inserted between consecutive vertices,
        keyed by their coordinates rounded to a micrometre (for the mission writer)."""
        alt: dict[tuple[float, float], float] = {}
        between: dict[tuple, list[tuple[float, float, float]]] = {}
        for part, flags in zip(self.parts, self.vertices, strict=True):
            idx = np.flatnonzero(flags)
            for k in idx:
                alt[_key(part[k])] = float(part[k, 2])
            for a, b in itertools.pairwise(idx):
                if b > a + 1:
                    between[(_key(part[a]), _key(part[b]))] = [
                        (float(p[0]), float(p[1]), float(p[2])) for p in part[a + 1:b]]
        return alt, between


def _key(p) -> tuple[float, float]:
    return (round(float(p[0]), 6), round(float(p[1]), 6))


def follow(parts: tuple[np.ndarray, ...], terrain: Terrain, how: Following,
           where: Callable[[float, float], str] | None = None) -> Profile:
    """The flight ``parts`` (local metres) at ``how.altitude`` above ``terrain``; raises
    :class:`~boustro.errors.InfeasiblePlan` naming where the DEM has no value (``where``
    writes a local point as the caller's user reads it, e.g. in the input's CRS)."""
    out, flags, samples = [], [], []
    steepest = 0.0
    for k, part in enumerate(parts):
        pts, is_vertex, dist = _densify(part, terrain.resolution)
        ground = terrain.ground(pts)
        bad = ~np.isfinite(ground)
        if bad.any():
            x, y = pts[int(np.argmax(bad))]
            at = where(float(x), float(y)) if where else f"({x:.1f}, {y:.1f})"
            raise InfeasiblePlan(f"{terrain.name} has no elevation at {at} on flight {k + 1} "
                                 "(outside it, or nodata): it must cover the field and the "
                                 "home transits")
        target = ground + how.altitude
        keep = _simplify(dist, target, is_vertex, how.band)
        out.append(np.column_stack([pts[keep], target[keep]]))
        flags.append(is_vertex[keep])
        samples.append(np.column_stack([dist, ground, np.interp(dist, dist[keep],
                                                                target[keep])]))
        d, z = dist[keep], target[keep]
        run = np.diff(d)
        if len(run) and (run > 0).any():
            steepest = max(steepest, float(np.max(np.abs(np.diff(z))[run > 0] / run[run > 0]))
                           * how.speed)
    return Profile(tuple(out), tuple(flags), tuple(samples), how, steepest)


def _densify(part: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The part's vertices with points every ``step`` metres between them (at most), which
    of them are vertices, and the distance of each along the part."""
    pts, flags = [part[:1]], [np.array([True])]
    for a, b in itertools.pairwise(part):
        n = max(1, math.ceil(math.dist(a, b) / step))
        t = (np.arange(1, n + 1) / n)[:, None]
        pts.append(a + t * (b - a))
        flags.append(np.r_[np.zeros(n - 1, bool), True])
    p = np.vstack(pts)
    dist = np.r_[0.0, np.cumsum(np.hypot(*np.diff(p, axis=0).T))]
    return p, np.concatenate(flags), dist


def _simplify(dist: np.ndarray, target: np.ndarray, fixed: np.ndarray, tol: float) -> np.ndarray:
    """Which samples to keep so that the line through the kept ones stays within ``tol`` of
    ``target`` at every sample (vertical Douglas-Peucker); ``fixed`` ones are always kept."""
    keep = fixed.copy()
    keep[0] = keep[-1] = True
    idx = np.flatnonzero(keep)
    stack = [(int(a), int(b)) for a, b in itertools.pairwise(idx)]
    while stack:
        a, b = stack.pop()
        if b <= a + 1:
            continue
        inner = np.arange(a + 1, b)
        line = target[a] + (target[b] - target[a]) * (dist[inner] - dist[a]) / max(
            dist[b] - dist[a], 1e-12)
        dev = np.abs(target[inner] - line)
        worst = int(np.argmax(dev))
        if dev[worst] > tol:
            m = int(inner[worst])
            keep[m] = True
            stack += [(a, m), (m, b)]
    return keep


def height_above(profile: Profile, ground: Callable[[np.ndarray], np.ndarray]):
    """``(n, 2)`` local points on the flight -> their height above ``ground`` (m): the
    profile's flown altitude (AMSL) at the nearest point of its parts, interpolated along
    the part, less the ground there."""
    lines = [shapely.LineString(p[:, :2]) for p in profile.parts]
    along_parts = [np.r_[0.0, np.cumsum(np.hypot(*np.diff(p[:, :2], axis=0).T))]
                   for p in profile.parts]

    def height(pts: np.ndarray) -> np.ndarray:
        pts = np.asarray(pts, float)
        points = shapely.points(pts)
        flown, best = np.full(len(pts), np.nan), np.full(len(pts), np.inf)
        for line, p3, cum in zip(lines, profile.parts, along_parts, strict=True):
            d = shapely.distance(line, points)
            closer = d < best
            if closer.any():
                at = shapely.line_locate_point(line, points[closer])
                flown[closer] = np.interp(at, cum, p3[:, 2])
                best[closer] = d[closer]
        return flown - ground(pts)

    return height


def check_profile(profile: Profile) -> list[str]:
    """The ground clearance along every sample: failures where it is below the minimum."""
    agl = profile.agl()
    low = float(agl.min()) if len(agl) else math.inf
    need = profile.following.clearance
    if low < need - 1e-6:
        return [f"the path comes {low:.1f} m above the ground (minimum clearance {need:g} m)"]
    return []


__all__ = ["Following", "Profile", "Terrain", "check_profile", "follow", "height_above"]

"""The sweep frame: the plane rotated so the legs run along +x.

A sweep angle is the heading of the legs in degrees clockwise from north (ground-station
habit): 0 = legs north-south, 90 = legs east-west. In the local metric frame (x east, y north)
the legs then point along ``(sin a, cos a)``; the sweep frame rotates that direction onto +x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from .geometry import rotation


@dataclass(frozen=True)
class SweepFrame:
    """Rotation between the local frame and the sweep frame for legs at ``angle`` degrees."""

    angle: float

    @property
    def _theta(self) -> float:
        # The legs' direction measured counter-clockwise from east.
        return math.radians(90.0 - self.angle)

    def to_sweep(self, pts: np.ndarray) -> np.ndarray:
        return np.asarray(pts, float) @ rotation(-self._theta).T

    def from_sweep(self, pts: np.ndarray) -> np.ndarray:
        return np.asarray(pts, float) @ rotation(self._theta).T

    def geom_to_sweep(self, g: BaseGeometry) -> BaseGeometry:
        return shapely.transform(g, self.to_sweep)

    def geom_from_sweep(self, g: BaseGeometry) -> BaseGeometry:
        return shapely.transform(g, self.from_sweep)


def heading_of(direction: np.ndarray) -> float:
    """Heading in [0, 180) degrees of a line along ``direction`` (x east, y north)."""
    return math.degrees(math.atan2(direction[0], direction[1])) % 180.0


def fewest_legs_angle(geom: BaseGeometry) -> float:
    """The sweep angle whose sweep advances across the convex hull's minimum width: legs run
    parallel to the hull edge of least width (rotating calipers over the hull's edges)."""
    u = min_width_direction(geom)
    return 0.0 if u is None else heading_of(u)


def min_width_direction(geom: BaseGeometry) -> np.ndarray | None:
    """The unit direction of the convex hull's edge across which the hull is narrowest
    (legs along it are the fewest), in ``geom``'s frame; ``None`` for a hull of no area."""
    hull = geom.convex_hull
    if hull.geom_type != "Polygon":
        return None
    pts = np.asarray(hull.exterior.coords)[:-1]
    best, best_dir = math.inf, np.array([0.0, 1.0])
    for i in range(len(pts)):
        e = pts[(i + 1) % len(pts)] - pts[i]
        n = math.hypot(*e)
        if n == 0:
            continue
        u = e / n
        rel = pts - pts[i]
        width = float(np.max(np.abs(rel[:, 0] * u[1] - rel[:, 1] * u[0])))
        if best == math.inf or width < best - 1e-9 * max(best, 1.0):
            best, best_dir = width, u
    return best_dir


__all__ = ["SweepFrame", "fewest_legs_angle", "heading_of", "min_width_direction"]

"""Photos on the ground: where each photo is taken, what it sees, and how many photos see each
point of the field (the overlap a photogrammetry program will find).

Geometry in local metres (the planning frame). The mission triggers the camera by distance
on each leg (MAV_CMD_DO_SET_CAM_TRIGG_DIST, once at the leg's start and then every
``trigger`` metres along the flown leg, until its end), so the photos of a leg of length
``L`` lie at ``0, d, 2 d, ... <= L`` along its polyline (start, steps off the line, end). A
photo's footprint is the camera's (:meth:`boustro.camera.Camera.footprint`) at its height
above the ground: ``across`` metres across the leg's heading there by ``along`` metres along
it, centred under the aircraft (a nadir camera, no tilt).

The overlap is counted on a square raster of cells (:func:`overlap`): a cell is seen by a
photo whose footprint holds its centre. At a cell of ``res`` metres a footprint's edge is
placed to within ``res / 2``, so a share of the field is off by at most its perimeter times
``res / 2`` over its area in each overlap class; :func:`resolution` picks 1 m, or coarser so
that no raster has more than :data:`MAX_CELLS` cells.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, box
from shapely.geometry.base import BaseGeometry

from .geometry import as_multipolygon

#: The most raster cells an overlap count uses (the cell grows for larger fields).
MAX_CELLS = 4_000_000
#: The overlap classes reported and drawn: seen by at least 1, 3 and 5 photos (Pix4D's
#: quality report counts 5 or more as good).
LEVELS = (1, 3, 5)


@dataclass(frozen=True, eq=False)
class Photos:
    """Photos on the ground: ``centres`` ``(n, 2)`` (local metres), ``headings`` ``(n, 2)``
    unit vectors of the legs there, ``size`` ``(n, 2)`` footprints (across, along; metres),
    ``gsd`` ``(n,)`` cm/px, and the ``leg`` each was taken on."""

    centres: np.ndarray
    headings: np.ndarray
    size: np.ndarray
    gsd: np.ndarray
    leg: np.ndarray

    def __len__(self) -> int:
        return len(self.centres)

    def corners(self) -> np.ndarray:
        """``(n, 4, 2)`` footprint corners, counter-clockwise."""
        u = self.headings
        n = np.column_stack([-u[:, 1], u[:, 0]])  # across the heading, to its left
        a, b = self.size[:, :1] / 2, self.size[:, 1:] / 2
        c = self.centres
        return np.stack([c - n * a - u * b, c - n * a + u * b, c + n * a + u * b,
                         c + n * a - u * b], axis=1)


def positions(legs, trigger: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Where the photos are taken along ``legs`` (each an ``(k, 2)`` polyline, flown from
    its first point), one every ``trigger`` metres from each leg's start: their points,
    the unit headings of the segments they lie on, and each one's leg index."""
    pts, heads, which = [], [], []
    for i, leg in enumerate(legs):
        leg = np.asarray(leg, float)
        d = np.diff(leg, axis=0)
        seg = np.hypot(*d.T)
        keep = seg > 1e-9
        if not keep.any():
            continue
        d, seg, start = d[keep], seg[keep], leg[:-1][keep]
        ends = np.cumsum(seg)
        s = np.arange(0.0, ends[-1] + 1e-9, trigger)
        k = np.minimum(np.searchsorted(ends, s, side="right"), len(seg) - 1)
        t = (s - (ends[k] - seg[k]))[:, None]
        u = d[k] / seg[k, None]
        pts.append(start[k] + u * t)
        heads.append(u)
        which.append(np.full(len(s), i))
    if not pts:
        z = np.zeros((0, 2))
        return z, z, np.zeros(0, int)
    return np.vstack(pts), np.vstack(heads), np.concatenate(which)


def camera_runs(plan, edge_photos: bool = False) -> list[np.ndarray]:
    """The stretches a mission flies with the camera on, in flight order, as its trigger
    items start and stop them (:func:`boustro.mission.camera_stretches`): each leg, and with
    ``edge_photos`` each cell's zig-zag from its first run in to its last run out."""
    from .mission import camera_stretches

    starts, ends = camera_stretches(plan, edge_photos)
    runs, current = [], []
    for (what, i), first, last in zip(plan.flight, starts, ends, strict=True):
        if first:
            current = []
        if first or current:
            current.append(plan.legs[i].points if what == "leg" else plan.pieces[i].coords)
        if last and current:
            runs.append(np.vstack(current))
            current = []
    return runs


def photos_of(legs, trigger: float, footprint, gsd, height=None) -> Photos:
    """The photos of ``legs`` (see :func:`positions`): ``footprint(h)`` gives ``(across,
    along)`` metres and ``gsd(h)`` cm/px at ``h`` metres above the ground; ``height(points)``
    is the height above the ground at each photo (a number: everywhere)."""
    centres, heads, which = positions(legs, trigger)
    h = np.broadcast_to(np.asarray(height(centres) if callable(height) else height, float),
                        (len(centres),))
    across, along = (np.asarray(v, float) for v in footprint(h))
    size = np.column_stack([np.broadcast_to(across, h.shape), np.broadcast_to(along, h.shape)])
    return Photos(centres, heads, size, np.broadcast_to(np.asarray(gsd(h), float), h.shape),
                  which)


def resolution(area: BaseGeometry, finest: float = 1.0) -> float:
    """The raster cell (m): ``finest``, or coarser where ``area``'s bounds would need more
    than :data:`MAX_CELLS` cells."""
    x0, y0, x1, y1 = area.bounds
    return max(finest, math.sqrt((x1 - x0) * (y1 - y0) / MAX_CELLS))


@dataclass(frozen=True, eq=False)
class Overlap:
    """How many photos see each cell of a raster over ``area``: ``count`` ``(rows, cols)``
    (row 0 at ``y0``), ``inside`` the cells whose centres lie in ``area``, cells ``res``
    metres square from ``(x0, y0)``."""

    count: np.ndarray
    inside: np.ndarray
    x0: float
    y0: float
    res: float

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        rows, cols = self.count.shape
        return (self.x0 + (np.arange(cols) + 0.5) * self.res,
                self.y0 + (np.arange(rows) + 0.5) * self.res)

    def share(self, level: int, within: np.ndarray | None = None) -> float:
        """The share of the area's cells (or of the cells ``within``) seen by at least
        ``level`` photos."""
        cells = self.inside if within is None else self.inside & within
        n = int(cells.sum())
        return float((self.count[cells] >= level).sum() / n) if n else 0.0

    def mask(self, geom: BaseGeometry) -> np.ndarray:
        """The cells whose centres lie in ``geom``."""
        return _inside(geom, *self.centres())

    def least_seen(self, k: int = 3) -> list[tuple[float, float, int]]:
        """Up to ``k`` places of the area seen by the fewest photos, as ``(x, y, count)``:
        the cells of the least count, picked apart from each other (each the farthest from
        those picked before)."""
        if not self.inside.any():
            return []
        least = int(self.count[self.inside].min())
        r, c = np.nonzero(self.inside & (self.count == least))
        xs, ys = self.centres()
        pts = np.column_stack([xs[c], ys[r]])
        picked = [0]
        far = np.hypot(*(pts - pts[0]).T)
        while len(picked) < min(k, len(pts)) and far.max() > 5 * self.res:
            j = int(np.argmax(far))
            picked.append(j)
            far = np.minimum(far, np.hypot(*(pts - pts[j]).T))
        return [(float(pts[j, 0]), float(pts[j, 1]), least) for j in picked]

    def classes(self) -> list[tuple[int, MultiPolygon]]:
        """The area's cells as polygons by overlap class: seen by 0, 1, 2, 3, 4 and 5 or
        more photos (each class the union of its cells, row runs merged first)."""
        out = []
        top = max(LEVELS)
        for level in range(top + 1):
            hit = self.inside & ((self.count >= level) if level == top else
                                 (self.count == level))
            boxes = []
            for r in np.flatnonzero(hit.any(axis=1)).tolist():
                row = np.concatenate([[False], hit[r], [False]])
                edge = np.flatnonzero(row[1:] != row[:-1])
                y = self.y0 + r * self.res
                boxes += [box(self.x0 + a * self.res, y, self.x0 + b * self.res, y + self.res)
                          for a, b in edge.reshape(-1, 2).tolist()]
            if boxes:
                out.append((level, as_multipolygon(shapely.union_all(boxes))))
        return out


def overlap(photos: Photos, area: BaseGeometry, res: float | None = None) -> Overlap:
    """The number of ``photos`` whose footprint holds each cell centre of a raster over
    ``area`` (``res`` metres, default :func:`resolution`)."""
    res = resolution(area) if res is None else res
    x0, y0, x1, y1 = area.bounds
    cols, rows = max(1, math.ceil((x1 - x0) / res)), max(1, math.ceil((y1 - y0) / res))
    count = np.zeros((rows, cols), np.int32)
    xs, ys = x0 + (np.arange(cols) + 0.5) * res, y0 + (np.arange(rows) + 0.5) * res
    corners = photos.corners() if len(photos) else np.zeros((0, 4, 2))
    for k in range(len(photos)):
        lo, hi = corners[k].min(axis=0), corners[k].max(axis=0)
        c0, c1 = np.searchsorted(xs, [lo[0], hi[0]])
        r0, r1 = np.searchsorted(ys, [lo[1], hi[1]])
        if c0 >= c1 or r0 >= r1:
            continue
        # The cell centres in the footprint's frame: within half its size both ways.
        dx = xs[c0:c1][None, :] - photos.centres[k, 0]
        dy = ys[r0:r1][:, None] - photos.centres[k, 1]
        u = photos.headings[k]
        along = dx * u[0] + dy * u[1]
        across = -dx * u[1] + dy * u[0]
        half = photos.size[k] / 2
        count[r0:r1, c0:c1] += (np.abs(across) <= half[0]) & (np.abs(along) <= half[1])
    return Overlap(count, _inside(area, xs, ys), x0, y0, res)


def _inside(geom: BaseGeometry, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """``(len(ys), len(xs))``: which points of the grid ``xs`` by ``ys`` lie in ``geom``."""
    gx, gy = np.meshgrid(xs, ys)
    return shapely.contains_xy(geom, gx, gy)


def photo_summary(photos: Photos, ov: Overlap, free: BaseGeometry, place,
                  min_overlap: int = 5) -> dict:
    """The report's ``overlap`` entry: the photo count, the shares of the field (the
    raster's area) and of the free space seen by at least each of :data:`LEVELS` photos,
    the share of the field within the camera's reach (seen by one photo at least) that
    ``min_overlap`` photos see, the least-seen places (``place(x, y)`` names a point for
    the user) and the GSD range."""
    within = ov.mask(free)
    reach = ov.count >= 1
    return {
        "min_overlap": min_overlap,
        "reach_seen_by_min": round(ov.share(min_overlap, reach), 4),
        "count": len(photos),
        "cell_m": round(ov.res, 3),
        "field_seen_by": {str(k): round(ov.share(k), 4) for k in LEVELS},
        "free_space_seen_by": {str(k): round(ov.share(k, within), 4) for k in LEVELS},
        "least_seen": [{"point": place(x, y), "photos": n} for x, y, n in ov.least_seen()],
        "gsd_cm_px": [round(float(photos.gsd.min()), 3), round(float(photos.gsd.max()), 3)]
        if len(photos) else None,
    }


__all__ = ["LEVELS", "MAX_CELLS", "Overlap", "Photos", "camera_runs", "overlap", "photo_summary",
           "photos_of", "positions", "resolution"]

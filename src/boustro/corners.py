"""Corners as the autopilot flies them: a multirotor's waypoint navigation passes inside
every bend (:func:`boustro.wind.rounded`), so a path vertex placed exactly on a margin (a
transit or connection bending round a zone's margin corner, or round the boundary's inner
corner) is flown inside that margin. This stage moves each such vertex out of the bend, along
its outer bisector, by as much as the rounded corner cuts into the margin (and a slack), where
the two segments from it keep every margin and stay in the allowed space; legs and the ends of
pieces (where legs start and end) never move. Where a vertex cannot move, a waypoint is added
on a piece's side of it, close enough that the autopilot all but stops at the corner (the
overlap of two segments lasts no longer than the shorter one speeds up): the corner is then
flown as drawn, and the time model counts the stop.

Geometry in local metres (the planning frame). :func:`breaches` is the measure the
self-check's flown track uses too.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString
from shapely.geometry.base import BaseGeometry

from .geometry import CHECK_TOL
from .model import Piece, PieceKind
from .wind import Vehicle, Wind, rounded

#: Extra room a moved vertex keeps beyond what the rounded corner needs (metres).
SLACK = 0.05
#: Rounds of moving vertices (a moved vertex changes its neighbours' corners).
ROUNDS = 8
#: Pieces whose inner vertices may move: every kind but the legs' own runs.
MOVABLE = (PieceKind.CONNECTION, PieceKind.TRANSITION, PieceKind.TRANSIT,
           PieceKind.HOME_TRANSIT)


def breaches(path: np.ndarray, obstacles: BaseGeometry, allowed: BaseGeometry,
             vehicle: Vehicle, wind: Wind | None = None) -> np.ndarray:
    """Per vertex of ``path`` (``(n, 2)``), how far its rounded corner comes inside
    ``obstacles`` (the zones grown by their margins) or outside ``allowed`` (metres; 0 where
    it keeps clear, and at the two ends)."""
    out = np.zeros(len(path))
    keep = np.r_[True, np.hypot(*np.diff(path, axis=0).T) > 1e-9]
    idx = np.flatnonzero(keep)
    pts = path[idx]
    if len(pts) < 3:
        return out
    curve = rounded(pts, wind if wind is not None else Wind(), vehicle)[1:-1]
    curve = curve.reshape(len(pts) - 2, -1, 2)
    flat = shapely.points(curve.reshape(-1, 2))
    # Distances only for the points that enter (or leave): most do neither.
    inside = np.zeros(len(flat))
    if not obstacles.is_empty:
        hit = np.flatnonzero(shapely.intersects(obstacles, flat))
        if len(hit):
            inside[hit] = shapely.distance(obstacles.boundary, flat[hit])
    outside = np.zeros(len(flat))
    miss = np.flatnonzero(~shapely.intersects(allowed, flat))
    if len(miss):
        outside[miss] = shapely.distance(allowed, flat[miss])
    depth = np.maximum(inside, outside).reshape(curve.shape[:2]).max(axis=1)
    out[idx[1:-1]] = depth
    return out


def clear_corners(pieces: tuple[Piece, ...], rebuild, obstacles: BaseGeometry,
                  allowed: BaseGeometry, vehicle: Vehicle,
                  free: BaseGeometry | None = None) -> tuple[tuple[Piece, ...], bool]:
    """``pieces`` with the inner vertices that the rounding carries into ``obstacles`` or out
    of ``allowed`` moved out of their bends, or braked at (see the module docstring); and
    whether any changed. ``rebuild(pieces)`` gives the flight parts' joined paths (each
    vertex's neighbours); a moved vertex keeps its own piece's segments clear of
    ``obstacles``, inside ``allowed``, and a connection's or transition's inside ``free``
    (the free space) where given."""
    if vehicle.kind != "multirotor" or not pieces:
        return pieces, False
    shapely.prepare(obstacles)
    grown = allowed.buffer(CHECK_TOL, join_style="mitre")
    shapely.prepare(grown)
    inner = obstacles.buffer(-CHECK_TOL)  # touching a margin's edge is not entering it
    shapely.prepare(inner)
    room = {"free": None if free is None else free.buffer(CHECK_TOL, join_style="mitre"),
            "allowed": grown, "obstacles": inner}
    if room["free"] is not None:
        shapely.prepare(room["free"])
    coords = [np.array(p.coords, float) for p in pieces]
    current = pieces
    moved = False
    for _ in range(ROUNDS):
        changed = False
        where = _Where(coords, pieces)
        for part, path in enumerate(rebuild(current)):
            depth = breaches(path, obstacles, grown, vehicle)
            for k in np.flatnonzero(depth > 0):
                near = where.pieces(part, path[k])
                pushed = _push(coords, pieces, near, path[k], path[k - 1], path[k + 1],
                               depth[k] + SLACK, room)
                if pushed is not None:
                    where.moved(path[k], pushed)
                elif _brake(coords, near, path[k - 1], path[k], path[k + 1], obstacles,
                            grown, vehicle):
                    where = _Where(coords, pieces)
                else:
                    continue
                changed = True
        if not changed:
            break
        moved = True
        current = tuple(Piece(p.kind, c.copy(), p.part)
                        for p, c in zip(pieces, coords, strict=True))
    return current, moved


class _Where:
    """Which pieces have a vertex at a point: every vertex in one array (a flight has
    thousands of pieces, and few pass any one point)."""

    def __init__(self, coords, pieces) -> None:
        self.pts = np.vstack(coords) if coords else np.zeros((0, 2))
        self.owner = np.repeat(np.arange(len(coords)), [len(c) for c in coords])
        self.part = np.array([p.part for p in pieces])

    def moved(self, at: np.ndarray, to: tuple[list[int], np.ndarray]) -> None:
        """The vertices at ``at`` of the pieces ``to[0]`` now at ``to[1]``."""
        hit = np.flatnonzero(np.hypot(*(self.pts - at).T) <= 1e-9)
        self.pts[hit[np.isin(self.owner[hit], to[0])]] = to[1]

    def pieces(self, part: int, at: np.ndarray) -> list[int]:
        """The pieces of ``part`` with a vertex at ``at`` (to a nanometre), by index."""
        hit = np.flatnonzero(np.hypot(*(self.pts - at).T) <= 1e-9)
        owners = np.unique(self.owner[hit])
        return [int(k) for k in owners if self.part[k] == part]


def _push(coords, pieces, near: list[int], at: np.ndarray, before: np.ndarray,
          after: np.ndarray, by: float, room: dict) -> tuple[list[int], np.ndarray] | None:
    """Move the inner vertices at ``at`` of the movable pieces ``near`` (indices) by ``by``
    metres out of the bend ``before``-``at``-``after``, each where its own piece's segments
    to its neighbours stay clear (two pieces may pass the same corner): the pieces moved and
    where to, or ``None``."""
    u_in, u_out = at - before, after - at
    n_in, n_out = np.hypot(*u_in), np.hypot(*u_out)
    if n_in <= 1e-9 or n_out <= 1e-9:
        return None
    out = u_in / n_in - u_out / n_out  # away from the inside of the bend
    if np.hypot(*out) <= 1e-9:
        return None
    new = at + by * out / np.hypot(*out)
    moved: list[int] = []
    for k in near:
        c, p = coords[k], pieces[k]
        if p.kind not in MOVABLE or len(c) < 3:
            continue
        hits = np.flatnonzero(np.hypot(*(c[1:-1] - at).T) <= 1e-9) + 1
        if not len(hits):
            continue
        inside = room["free"] is not None and room["free"].covers(LineString(c))
        for i in hits:
            if _clear(LineString([c[i - 1], new, c[i + 1]]), p.kind if inside else "", room):
                c[i] = new
                moved.append(k)
    return (moved, new) if moved else None


#: How close to a corner the braking waypoint goes, tried in turn (metres).
BRAKE_AT = (4.0, 2.0, 1.0, 0.5, 0.25, 0.12, 0.06, 0.03)


def _brake(coords, near: list[int], before: np.ndarray, at: np.ndarray, after: np.ndarray,
           obstacles, allowed, vehicle: Vehicle) -> bool:
    """Add a waypoint to one of the pieces ``near`` (indices) through ``at``, on its segment
    after ``at`` (or, at its end, before it), as far from ``at`` as keeps the corner's
    rounding out of ``obstacles`` and inside ``allowed`` (:data:`BRAKE_AT`); whether one was
    added."""
    for k in near:
        c = coords[k]
        if len(c) < 2:
            continue
        for i in np.flatnonzero(np.hypot(*(c - at).T) <= 1e-9).tolist():
            ahead = i + 1 < len(c)
            nxt = c[i + 1] if ahead else c[i - 1]
            u = nxt - at
            n = float(np.hypot(*u))
            if n <= 1e-9:
                continue
            for eps in BRAKE_AT:
                if eps >= 0.5 * n:
                    continue
                new = at + eps * u / n
                # The corner between the way in and the short step after it (or the short
                # step before it and the way out): the step's own ramp bounds the overlap.
                trial = np.array([before, at, new, nxt]) if ahead else np.array(
                    [nxt, new, at, after])
                if (breaches(trial, obstacles, allowed, vehicle) <= 0).all():
                    coords[k] = np.insert(c, i + 1 if ahead else i, new, axis=0)
                    return True
    return False


def _clear(line: LineString, kind: str, room: dict) -> bool:
    """Whether ``line`` keeps out of the margins, inside the allowed space and, for a
    connection or transition, inside the free space."""
    obstacles = room["obstacles"]
    if not obstacles.is_empty and obstacles.intersects(line):
        return False
    if not room["allowed"].covers(line):
        return False
    free = room["free"]
    return free is None or kind not in (PieceKind.CONNECTION, PieceKind.TRANSITION) or \
        free.covers(line)


__all__ = ["BRAKE_AT", "MOVABLE", "ROUNDS", "SLACK", "breaches", "clear_corners"]

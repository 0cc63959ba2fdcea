"""Fixed-wing lines: straight camera-on lines from edge to edge, chosen to cover the free space
and ordered so that the turns between them are short.

A multirotor's zig-zag bends round a zone and steps sideways where a margin dips; a fixed-wing
flies straight lines and turns outside them on arcs of at least its turn radius ``R``. This
stage works in local metres:

1. :func:`candidate_lines` lays two lattices of lines ``spacing`` apart, one at the sweep angle
   and one across it, adds lines along each side of every zone's margin
   (:func:`fixed_lines`, the same at every angle), and cuts each line by the free space. A
   piece's end is *open* where it meets the field's edge (the aircraft flies on past it by
   the turnaround and turns outside the field) and *closed* where it meets a zone's margin:
   there the line is shortened until the aircraft can turn away (a quarter circle of radius
   ``R`` and :data:`AWAY` ``R`` straight, to either side, clear of every margin), since it
   cannot fly into the margin to turn.
2. :func:`chosen_lines` picks lines greedily by the new ground each adds per metre flown
   (line, run-ins and an estimated turn), on a raster of the free space, until each further
   line would add less than :data:`LEAST_YIELD` of its swath: lines across the sweep fill the
   gaps between zones that lines along it cannot turn in.
3. :func:`ordered_lines` orders them, each flown either way, to make the sum of the shortest
   turns (Dubins lengths from one line's run-out to the next's run-in) small: nearest
   neighbour, then moves of one line and reversals of a stretch while either shortens the
   total. Where neighbours are closer than two radii this flies alternate lines (racetrack)
   because those turns are shorter, not by a rule.

The turns themselves are fitted in the airspace afterwards (:func:`boustro.turns.fly_turns`).
"""

from __future__ import annotations

import heapq
import itertools
import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point

from .frame import SweepFrame
from .turns import dubins_lengths, turn, turn_away

#: A line whose new ground is less than this share of its swath times the metres flown for it
#: (run-ins and turn included) is not flown.
LEAST_YIELD = 0.01
#: How far (in turn radii) a line's aircraft must be able to fly on straight after the
#: quarter circle that turns it away from a zone's margin ahead.
AWAY = 0.5
#: Rounds of ordering with the turns found to leave the airspace priced out.
ORDER_ROUNDS = 6
#: What such a turn costs in the ordering (metres): more than any detour.
BLOCKED = 1e5
#: Raster cells per spacing (each side) on which the chosen lines' coverage is counted.
RASTER = 4
#: Most raster points; a coarser raster beyond.
RASTER_POINTS = 250_000


@dataclass(frozen=True, eq=False)
class Line:
    """A straight camera-on line in local metres, flown ``start`` to ``end`` (or reversed).
    ``open_start``/``open_end``: that end meets the field's edge (the aircraft flies on past
    it by the turnaround); else it stops short of a zone's margin. ``family``: 0 along the
    sweep angle, 1 across it, 2 along a zone's side."""

    start: tuple[float, float]
    end: tuple[float, float]
    open_start: bool
    open_end: bool
    family: int

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    def unit(self) -> np.ndarray:
        d = np.subtract(self.end, self.start)
        return d / max(float(np.hypot(*d)), 1e-12)

    def reversed(self) -> Line:
        return Line(self.end, self.start, self.open_end, self.open_start, self.family)

    def runs(self, turnaround: float) -> tuple[np.ndarray, np.ndarray]:
        """Where the aircraft is on the line's heading before and after it: the turnaround
        past each open end, the end itself at a closed one."""
        u = self.unit()
        a = np.asarray(self.start, float) - (turnaround * u if self.open_start else 0.0)
        b = np.asarray(self.end, float) + (turnaround * u if self.open_end else 0.0)
        return a, b


def candidate_lines(free, space, dilated, angle: float, spacing: float, radius: float,
                    turnaround: float, fixed: list[Line] | None = None) -> list[Line]:
    """The lines of two lattices (``angle`` and ``angle + 90`` degrees, headings in the
    planning grid) cut by ``free`` (local metres), and ``fixed`` (the lines that do not
    depend on the angle, :func:`fixed_lines`, computed here when ``None``); ``space``: where
    the aircraft may fly (prepared, grown by a slack), ``dilated``: the zones grown by their
    margins. Each piece's closed ends are moved back until a turn away fits
    (:func:`_turned_back`); a piece left shorter than ``spacing`` is dropped."""
    if fixed is None:
        fixed = fixed_lines(free, space, dilated, spacing, radius, turnaround)
    laid = [(angle + 90.0 * family, family, None) for family in (0, 1)]
    return _laid(laid, free, space, dilated, spacing, radius, turnaround) + list(fixed)


def fixed_lines(free, space, dilated, spacing: float, radius: float,
                turnaround: float, tracking: float = 0.0) -> list[Line]:
    """The candidate lines that do not depend on the sweep angle (family 2): along each side
    of every zone's margin (:func:`_walls`; ``tracking``: how much farther out than the
    margin ``dilated`` reaches). (Lattices slanting every 10 degrees through
    the ground these and the two sweep lattices leave were tried: on the shared cases none
    kept a line, see docs/experiments.md.)"""
    return _laid([(h, 2, o) for h, o in _walls(dilated, spacing, radius, tracking)], free, space,
                 dilated, spacing, radius, turnaround)


def _laid(laid, free, space, dilated, spacing, radius, turnaround) -> list[Line]:
    """The lines of each ``(heading, family, offsets)`` in ``laid`` (offsets ``None``: the
    lattice), cut by ``free`` and their closed ends moved back (:func:`_line`)."""
    out: list[Line] = []
    for heading, family, offset in laid:
        frame = SweepFrame(heading)
        for a, b in _pieces(frame.geom_to_sweep(free), spacing, offset):
            pts = frame.from_sweep(np.array([a, b]))
            line = _line(pts[0], pts[1], family, space, dilated, radius, turnaround, spacing)
            if line is not None:
                out.append(line)
    return out


def _walls(dilated, spacing: float, radius: float,
           tracking: float = 0.0) -> list[tuple[float, np.ndarray]]:
    """Lines along each side of every zone's margin at least ``spacing`` long, as ``(heading
    in degrees, offsets across it in its sweep frame)``: ``spacing / 2``, ``3 spacing / 2``,
    ... out from the margin, as far as ``radius`` (the sides of ``dilated`` lie ``tracking``
    beyond the margin: the first line's swath reaches the margin itself). A line across the
    sweep stops a turn short of a margin; these see the strip it leaves."""
    out = []
    if dilated is None or dilated.is_empty:
        return out
    for poly in getattr(dilated, "geoms", [dilated]):
        ring = np.asarray(shapely.simplify(poly, spacing / 4).exterior.coords)
        for p, q in itertools.pairwise(ring):
            d = q - p
            if float(np.hypot(*d)) < spacing:
                continue
            heading = math.degrees(math.atan2(d[0], d[1])) % 180.0
            y = float(SweepFrame(heading).to_sweep(p[None, :])[0, 1])
            inside = float(SweepFrame(heading).to_sweep(poly.centroid.coords[0:1])[0, 1])
            side = -1.0 if inside > y else 1.0
            steps = np.arange(max(spacing / 2 - tracking, 0.0), radius + spacing, spacing)
            out.append((heading, y + side * steps))
    return out


def _pieces(free_sweep, spacing: float, ys=None) -> list[tuple[tuple[float, float], ...]]:
    """The pieces of the lines ``y = ys`` inside ``free_sweep`` (sweep frame); by default
    the lattice centred on the free space's extent across the lines."""
    x0, y0, x1, y1 = free_sweep.bounds
    if ys is None:
        n = max(1, math.ceil((y1 - y0) / spacing))
        ys = (y0 + y1) / 2 + (np.arange(n) - (n - 1) / 2) * spacing
    rows = shapely.linestrings([[[x0 - 1, y], [x1 + 1, y]] for y in ys])
    out = []
    for cut in shapely.intersection(rows, free_sweep):
        for part in shapely.get_parts(cut):
            if part.geom_type != "LineString" or part.length < 1e-6:
                continue
            c = np.asarray(part.coords)
            xs = c[:, 0]
            out.append(((float(xs.min()), float(c[0, 1])), (float(xs.max()), float(c[0, 1]))))
    return out


def _line(a, b, family, space, dilated, radius, turnaround, spacing) -> Line | None:
    """The line from ``a`` to ``b`` (a piece of a lattice row, local metres) with its ends
    judged: closed within 5 cm of a zone's margin (``dilated``) or where the turnaround past
    it would leave ``space``, open elsewhere; each closed end moved back until a turn away
    fits (:func:`_turned_back`). ``None`` if that leaves less than ``spacing``."""
    u = (b - a) / max(float(np.hypot(*(b - a))), 1e-12)
    ends = []
    for p, d in ((a, -u), (b, u)):
        closed = dilated is not None and not dilated.is_empty and \
            dilated.distance(Point(p)) < 0.05
        if not closed:  # the run past the edge must lie where the aircraft may fly
            closed = not space.covers(LineString([p, p + turnaround * d]))
        ends.append(closed)
    room = float(np.hypot(*(b - a))) - spacing
    cut = [0.0, 0.0]
    for k, (p, d) in enumerate(((b, u), (a, -u))):  # (b first: either end's cut, both fit)
        if ends[1 - k]:
            t = _turned_back(p, d, space, radius, room - cut[0] - cut[1])
            if t is None:
                return None
            cut[1 - k] = t
    a2, b2 = a + cut[0] * u, b - cut[1] * u
    return Line(tuple(a2.tolist()), tuple(b2.tolist()), not ends[0], not ends[1], family)


def _turned_back(p, u, space, radius: float, room: float) -> float | None:
    """The least distance (to a quarter metre) to move back from ``p`` against ``u`` for a
    turn away to either side (:func:`boustro.turns.turn_away`) to lie in ``space``, within
    ``room``; ``None`` if none does."""
    h = math.atan2(u[1], u[0])

    def fits(t: float) -> bool:
        q = p - t * u
        return any(space.covers(shapely.linestrings(turn_away(q, h, radius, side,
                                                              AWAY * radius)))
                   for side in (1, -1))

    if fits(0.0):
        return 0.0
    if room <= 0 or not fits(room):
        return None
    lo, hi = 0.0, room
    while hi - lo > 0.25:
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if fits(mid) else (mid, hi)
    return hi


def chosen_lines(lines: list[Line], free, spacing: float, radius: float,
                 turnaround: float, pts: np.ndarray | None = None) -> list[Line]:
    """The lines to fly: greedily the one whose new ground (raster points of ``free`` within
    ``spacing / 2`` of it, not yet seen) per metre flown for it is largest, while that is at
    least :data:`LEAST_YIELD` of a full swath's. ``pts``: that raster (:func:`raster`),
    made here when ``None`` (it does not depend on the angle)."""
    if not lines:
        return []
    pts = raster(free, spacing) if pts is None else pts
    seen = np.zeros(len(pts), bool)
    cells = [_swath_points(pts, line, spacing) for line in lines]
    cost = np.array([line.length + math.pi * radius
                     + turnaround * (line.open_start + line.open_end) for line in lines])
    cell_area = _cell_area(free, len(pts))
    full = spacing / cell_area  # raster points a full swath holds per metre
    heap = [(-len(c) / cost[i], i) for i, c in enumerate(cells)]
    heapq.heapify(heap)
    out: list[int] = []
    while heap:
        _, i = heapq.heappop(heap)
        gain = int(np.count_nonzero(~seen[cells[i]])) / cost[i]
        if heap and gain < -heap[0][0] - 1e-12:
            heapq.heappush(heap, (-gain, i))  # (stale: its ground was seen since)
            continue
        if gain < LEAST_YIELD * full:
            break
        out.append(i)
        seen[cells[i]] = True
    return [lines[i] for i in sorted(out)]


def raster(free, spacing: float) -> np.ndarray:
    """Points of ``free`` on a square grid of ``spacing / RASTER`` (coarser past
    :data:`RASTER_POINTS`)."""
    x0, y0, x1, y1 = free.bounds
    step = max(spacing / RASTER, math.sqrt(free.area / RASTER_POINTS))
    xs, ys = np.meshgrid(np.arange(x0 + step / 2, x1, step), np.arange(y0 + step / 2, y1, step))
    xs, ys = xs.ravel(), ys.ravel()
    inside = shapely.contains_xy(free, xs, ys)
    return np.column_stack([xs[inside], ys[inside]])


def _cell_area(free, n: int) -> float:
    return free.area / max(n, 1)


def _swath_points(pts: np.ndarray, line: Line, spacing: float) -> np.ndarray:
    """Indices of ``pts`` within ``spacing / 2`` across ``line`` and between its ends."""
    u = line.unit()
    rel = pts - np.asarray(line.start)
    along = rel @ u
    across = np.abs(rel[:, 0] * u[1] - rel[:, 1] * u[0])
    return np.flatnonzero((along >= 0) & (along <= line.length) & (across <= spacing / 2))


def ordered_lines(lines: list[Line], radius: float, turnaround: float,
                  home: np.ndarray | None = None, space=None) -> list[Line]:
    """``lines`` in flying order, each as flown (maybe reversed), making the sum of the
    shortest turns between consecutive lines small (:func:`_tour`). With ``home`` (local
    metres) the flight begins and ends there (straight-line distances to and from it); else
    it is a closed round from the first line's run-in. With ``space`` (prepared: where the
    aircraft may fly) a turn whose shortest path leaves it is priced out (:data:`BLOCKED`):
    such turns are found after each ordering and the order searched again, up to
    :data:`ORDER_ROUNDS` times (the turns are fitted afterwards, detours included). (Pricing
    them as the turn through one pose they would fly planned d_5holes in 26 s instead of 8
    and flew no quicker.)"""
    if not lines:
        return []
    both = [*lines, *(line.reversed() for line in lines)]
    runs = [line.runs(turnaround) for line in both]
    a = np.array([r[0] for r in runs])
    b = np.array([r[1] for r in runs])
    h = np.array([math.atan2(*line.unit()[::-1]) for line in both])
    cost = dubins_lengths(b[:, None, :], h[:, None], a[None, :, :], h[None, :], radius)
    n = len(lines)
    if home is not None:
        depot = np.zeros((2 * n + 1, 2 * n + 1))
        depot[:-1, :-1] = cost
        depot[-1, :-1] = np.hypot(*(a - home).T)
        depot[:-1, -1] = np.hypot(*(b - home).T)
        cost = depot
    tour = _tour(cost, n, home is not None)
    checked: set[tuple[int, int]] = set()
    for _ in range(ORDER_ROUNDS if space is not None else 0):
        steps = [(i, j) for i, j in itertools.pairwise(tour) if (i, j) not in checked]
        if not steps:
            break
        blocked = False
        for i, j in steps:
            checked.add((i, j))
            if turn(b[i], h[i], a[j], h[j], radius, space) is None:
                cost[i, j] += BLOCKED
                blocked = True
        if not blocked:
            break
        tour = _tour(cost, n, home is not None, tour)
    return [both[k] for k in tour]


def _tour(cost: np.ndarray, n: int, depot: bool, start: list[int] | None = None) -> list[int]:
    """A closed round through ``n`` lines, each once in one of its two directions (node ``k``
    and ``k + n``), with ``cost[i, j]`` from node ``i`` to ``j``; with ``depot`` the last
    node (``2 n``) starts and ends it. Nearest neighbour, then one-line moves and stretch
    reversals while either shortens it (from ``start``, a round of line nodes, where
    given). Returns the line nodes in order (depot dropped)."""
    flip = np.concatenate([np.arange(n, 2 * n), np.arange(n)])
    if depot:
        flip = np.append(flip, 2 * n)
    if start is not None:
        tour = [2 * n, *start] if depot else list(start)
    else:
        tour = _nearest(cost, n, depot)
    for _ in range(50):
        better = _reversals(tour, cost, flip) | _moves(tour, cost, flip)
        if not better:
            break
    return [k for k in tour if k < 2 * n]


def _nearest(cost: np.ndarray, n: int, depot: bool) -> list[int]:
    """A round by nearest neighbour from the depot (else from line 0 as laid)."""
    tour, used = [2 * n if depot else 0], np.zeros(n, bool)
    if not depot:
        used[0] = True
    for _ in range(n - (0 if depot else 1)):
        row = cost[tour[-1], :2 * n].copy()
        row[np.concatenate([used, used])] = np.inf
        j = int(np.argmin(row))
        tour.append(j)
        used[j % n] = True
    return tour


def _reversals(tour: list[int], cost, flip) -> bool:
    """Reverse a stretch of the round (each of its lines flown the other way) where that
    shortens it (first improvement, in place). The first node stays first."""
    improved = False
    m = len(tour)
    k = 1
    while k < m - 1:
        t = np.asarray(tour)
        nxt = np.roll(t, -1)
        fwd = cost[t, nxt]  # fwd[i]: tour[i] -> tour[i+1]
        back = cost[flip[nxt], flip[t]]  # the same step flown reversed
        cf, cb = np.concatenate([[0], np.cumsum(fwd)]), np.concatenate([[0], np.cumsum(back)])
        js = np.arange(k, m)  # reverse tour[k..j]
        old = fwd[k - 1] + (cf[js] - cf[k]) + fwd[js]
        new = cost[t[k - 1], flip[t[js]]] + (cb[js] - cb[k]) + cost[flip[t[k]], nxt[js]]
        gain = old - new
        j = int(np.argmax(gain))
        if gain[j] > 1e-6:
            j = int(js[j])
            tour[k:j + 1] = [int(flip[x]) for x in reversed(tour[k:j + 1])]
            improved = True
        k += 1
    return improved


def _moves(tour: list[int], cost, flip) -> bool:
    """Move one line elsewhere in the round (either way) where that shortens it."""
    improved = False
    k = 1
    while k < len(tour):
        x = tour[k]
        prev, nxt = tour[k - 1], tour[(k + 1) % len(tour)]
        saved = cost[prev, x] + cost[x, nxt] - cost[prev, nxt]
        rest = tour[:k] + tour[k + 1:]
        t = np.asarray(rest)
        after = np.roll(t, -1)
        best_gain, best = 1e-6, None
        for y in (x, int(flip[x])):
            add = cost[t, y] + cost[y, after] - cost[t, after]
            i = int(np.argmin(add))
            if saved - add[i] > best_gain:
                best_gain, best = saved - add[i], (i, y)
        if best is not None:
            i, y = best
            rest.insert(i + 1, y)
            tour[:] = rest
            improved = True
        k += 1
    return improved


__all__ = [
    "AWAY",
    "BLOCKED",
    "LEAST_YIELD",
    "ORDER_ROUNDS",
    "RASTER",
    "RASTER_POINTS",
    "Line",
    "candidate_lines",
    "chosen_lines",
    "fixed_lines",
    "ordered_lines",
    "raster",
]

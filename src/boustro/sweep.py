"""Legs and zig-zags: the legs of each cell and the connections between consecutive legs.

All geometry is in the sweep frame (legs horizontal), metres. A cell's legs are its rows (see
:mod:`boustro.decompose`). Consecutive legs are joined at the same end (left or right) by the
shortest path inside the strip that links them: the straight chord when it lies in the free
space, else a path that bends only where the wall makes it (at the wall's reflex vertices).
Vertices that move the path by less than :data:`COLLINEAR` are dropped, so a noisy wall does
not give a mission hundreds of useless waypoints.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial

import numpy as np
import shapely

from .decompose import SweepCell, band, row_intervals
from .errors import InfeasiblePlan
from .geometry import polygons_of, polyline_length, unrepeated
from .paths import Router, along_wall, wall_of

#: Path vertices closer than this to the line through their neighbours are dropped (metres),
#: when the straighter path still lies in the free space.
COLLINEAR = 0.01


@dataclass(frozen=True, eq=False)
class CellLegs:
    """A cell with its legs (``rows``, ``(y, x_left, x_right)`` sorted by ``y``) and the
    connections from each row to the next along the ``left`` and the ``right`` ends."""

    cell: SweepCell
    rows: np.ndarray
    left: tuple[np.ndarray, ...]
    right: tuple[np.ndarray, ...]
    #: ``(k, 2)``: where each row's flight begins and ends in x, past the leg's ends by the
    #: turnaround (``None``: at the leg's ends).
    ends: np.ndarray | None = None
    #: Per row, the ``(m, 2)`` points a leg flies between its ends, left to right, where it
    #: steps off its row past a wiggle (see :func:`boustro.decompose.settle._bridged`); else none.
    vias: tuple[np.ndarray, ...] = ()


@dataclass(frozen=True, eq=False)
class Zigzag:
    """One way to fly a cell: ``points`` from entry to exit; ``legs`` as ``(start, end)``
    pairs in flight order; ``connections`` as point arrays between consecutive legs."""

    points: np.ndarray
    legs: tuple[tuple[tuple[float, float], tuple[float, float]], ...]
    connections: tuple[np.ndarray, ...]
    #: Per leg, the straight run in before it and out after it, camera off (``(2, 2)``
    #: arrays, ``None`` where there is none).
    turnarounds: tuple[tuple[np.ndarray | None, np.ndarray | None], ...] = ()
    #: Per leg, the ``(m, 2)`` points flown between its ends, in flight order.
    vias: tuple[np.ndarray, ...] = ()

    @property
    def entry(self) -> np.ndarray:
        return self.points[0]

    @property
    def exit(self) -> np.ndarray:
        return self.points[-1]

    @property
    def length(self) -> float:
        return polyline_length(self.points)


def straighten(path: np.ndarray, domain) -> np.ndarray:
    """``path`` without the vertices that move it by less than :data:`COLLINEAR`, when the
    result still lies in ``domain`` (a prepared, slightly grown area); else ``path``."""
    if len(path) <= 2:
        return path
    line = shapely.linestrings(path)
    simple = shapely.simplify(line, COLLINEAR, preserve_topology=False)
    pts = shapely.get_coordinates(simple)
    if len(pts) == len(path) or len(pts) < 2 or not shapely.covers(domain, simple):
        return path
    return pts


def turnaround_ends(cells: list[SweepCell], turn: Router, distance: float) -> list[np.ndarray]:
    """Per cell, ``(k, 2)`` x positions where each row's flight begins and ends: each leg
    carried on past both ends by up to ``distance`` metres, as far as the straight run stays
    in ``turn``'s domain (the airspace less every zone's margin), less a micrometre.

    The domain's intervals on every row (:func:`~boustro.decompose.row_intervals`, all rows
    at once) give how far each run reaches: to the end of the interval that holds the leg's
    end. A leg end that no interval holds (by a rounding error) has its run cut by GEOS."""
    rows = [c.rows for c in cells]
    ys = np.concatenate([r[:, 0] for r in rows]) if rows else np.zeros(0)
    spans = row_intervals(turn.space, ys, 0.0) if len(ys) else []
    out, k = [], 0
    for r in rows:
        ends = np.column_stack([r[:, 1], r[:, 2]]).astype(float)
        for i in range(len(r)):
            iv = spans[k + i]
            for col, sign in ((0, -1.0), (1, 1.0)):
                x0 = float(ends[i, col])
                ends[i, col] = x0 + sign * _reach(iv, x0, sign, distance, turn, float(r[i, 0]))
        out.append(ends)
        k += len(r)
    return out


def _reach(iv: np.ndarray, x0: float, sign: float, distance: float, turn: Router,
           y: float) -> float:
    """How far (less a micrometre, at least 0) the run from ``x0`` along the row at ``y``
    (``sign``: the way it goes) stays in the domain whose intervals on the row are ``iv``."""
    far = x0 + sign * distance
    for a, b in iv.tolist():
        if a - 1e-9 <= x0 <= b + 1e-9:
            edge = a if sign < 0 else b
            return max(0.0, min(distance, sign * (edge - x0)) - 1e-6)
    run = shapely.linestrings([(x0, y), (far, y)])
    return _run_from(shapely.intersection(run, turn.space), x0, sign)


def _run_from(piece, x0: float, sign: float) -> float:
    """How far the part of ``piece`` (lines along a row) that starts at ``x0`` reaches."""
    reach = 0.0
    for part in shapely.get_parts(piece):
        xs = shapely.get_coordinates(part)[:, 0] if part.geom_type == "LineString" else []
        if len(xs) and abs(min(xs, key=lambda v: abs(v - x0)) - x0) <= 1e-6:
            reach = max(reach, max(float(sign * (v - x0)) for v in xs))
    return max(0.0, reach - 1e-6)


def connect(cells: list[SweepCell], free: Router, turn: Router | None = None,
            turnaround: float = 0.0, bridges: dict | None = None,
            straight: bool = False, where=None, memo: dict | None = None) -> list[CellLegs]:
    """Legs and both ends' connections for every cell, inside the free space that ``free``
    routes in: the chord where it lies in it, else the shortest path inside the strip that
    links the two legs (the string pulled taut along its wall, :func:`~boustro.paths.along_wall`,
    else a search), else (the ends touch that strip only along a leg, as at a zone's flat
    margin edge) the shortest path in the whole free space.

    With a ``turnaround`` (metres) each leg is carried on past its ends inside ``turn``'s
    domain (see :func:`turnaround_ends`), and the connections join those points inside it.
    ``bridges``: the decomposition's legs that step off their row (see
    :attr:`boustro.decompose.Decomposition.bridges`). ``straight``: every connection the
    chord, inside or not (no shorter path joins the two ends: a lower bound of the cells'
    cost, to compare a plan with another before finding its connections). ``where`` names a
    point of the sweep frame as the user reads it (the input's CRS) in a refusal. ``memo``:
    connections found by earlier calls with the same routers (a plan's gap rounds and bridge
    limits connect most rows again), by their two ends and the strip they fly in."""
    ends = (turnaround_ends(cells, turn, turnaround) if turn is not None and turnaround > 0
            else [c.rows[:, 1:3] for c in cells])
    domain = free if turn is None or turnaround <= 0 else turn
    grown = domain.grown
    # Every chord between consecutive rows' ends, both sides, as one (n, 2, 2) array.
    blocks, keys = [], []
    for ci, c in enumerate(cells):
        y, e = c.rows[:, 0], np.asarray(ends[ci], float)
        for side in (0, 1):
            if len(y) > 1:
                blocks.append(np.stack([np.column_stack([e[:-1, side], y[:-1]]),
                                        np.column_stack([e[1:, side], y[1:]])], axis=1))
                keys.extend((ci, i, side) for i in range(len(y) - 1))
    chords = np.concatenate(blocks) if blocks else np.zeros((0, 2, 2))
    ok = (np.ones(len(chords), bool) if straight or not len(chords) else
          shapely.covers(grown, shapely.linestrings(chords)))
    conns: dict[tuple[int, int, int], np.ndarray] = {}
    memo = {} if memo is None else memo
    found = memo.setdefault("paths", {})

    def made(a, b, link) -> np.ndarray:
        return straighten(_connection(a, b, link, domain, free, memo, where), grown)

    for (ci, i, side), chord, fine in zip(keys, chords, ok.tolist(), strict=True):
        a, b = chord
        if fine:
            conns[(ci, i, side)] = chord
            continue
        link = cells[ci].links[i] if domain is free else _band_piece(
            domain.space, a, b, memo.setdefault("bands", {}))
        conns[(ci, i, side)] = _kept(found, (chord.tobytes(), id(link)), link,
                                     partial(made, a, b, link))
    out = []
    none = np.zeros((0, 2))
    for ci, c in enumerate(cells):
        n = len(c.rows) - 1
        vias = tuple((bridges or {}).get(tuple(r), none) for r in c.rows.tolist())
        out.append(CellLegs(c, c.rows, tuple(conns[(ci, i, 0)] for i in range(n)),
                            tuple(conns[(ci, i, 1)] for i in range(n)),
                            ends[ci] if domain is not free else None, vias))
    return out


def _connection(a: np.ndarray, b: np.ndarray, link, domain: Router, free: Router,
                memo: dict, where) -> np.ndarray:
    """The shortest path from ``a`` to ``b`` (two legs' or turnarounds' ends on consecutive
    rows) in ``link``, the strip or band between their rows, when one joins them there, else
    in ``domain`` (see :func:`connect`). Raises :class:`InfeasiblePlan` when none does."""
    path = None
    grown = domain.grown
    if link is not None:
        # Both ends are corners of the strip (or of the band of the turnarounds' domain
        # between the two rows): first the string pulled along its wall.
        wall = _kept(memo.setdefault("walls", {}), id(link), link, lambda: wall_of(link))
        path = along_wall(link, a, b, grown, wall) if wall else None  # (its ring read once)
    # A leg may end past its strip (a cap row's leg is longer than the strip below it):
    # then no path in the strip joins the two ends.
    if path is None and link is not None and domain is free and shapely.dwithin(
            link, shapely.points([a, b]), 1e-6).all():
        path = _kept(memo.setdefault("routers", {}), id(link), link,
                     lambda: Router(shapely.MultiPolygon([link]))).path(a, b)
    if path is None:
        path = domain.path(a, b)
    if path is None:
        at = where or (lambda p: f"({p[0]:.2f}, {p[1]:.2f}) in the sweep frame")
        raise InfeasiblePlan(f"no connection inside the free space between the legs at "
                             f"{at(a)} and {at(b)}")
    return path


def _kept(table: dict, key, link, make):
    """``table[key]``, made by ``make()`` where it is not there or was made for another link:
    each entry holds its link, so an id that another object reuses cannot match."""
    hit = table.get(key)
    if hit is None or hit[0] is not link:
        hit = table[key] = (link, make())
    return hit[1]


def _band_piece(space, a: np.ndarray, b: np.ndarray, bands: dict):
    """The piece of ``space`` between the heights of ``a`` and ``b`` (two turnarounds' ends
    on consecutive rows) that holds both, or ``None``: the strip a connection between them
    flies in, as a cell's link is for its legs' ends. Clipped once per pair of heights
    (``bands``)."""
    y0, y1 = sorted((float(a[1]), float(b[1])))
    if y1 - y0 <= 1e-9:
        return None
    key = (y0, y1)
    if key not in bands:
        bands[key] = polygons_of(band(space, y0, y1))
    for piece in bands[key]:
        if shapely.dwithin(piece, shapely.points([a, b]), 1e-6).all():
            return piece
    return None


def flown_back(z: Zigzag) -> Zigzag:
    """The zig-zag ``z`` flown from its exit to its entry: the same legs, connections,
    turnarounds and vias, each backwards and in reverse order. It is the cell's zig-zag from
    the other end leg (:func:`zigzag`), found without building it again."""
    def back(a: np.ndarray | None) -> np.ndarray | None:
        return None if a is None else a[::-1]

    return Zigzag(z.points[::-1], tuple((b, a) for a, b in reversed(z.legs)),
                  tuple(c[::-1] for c in reversed(z.connections)),
                  tuple((back(t_out), back(t_in)) for t_in, t_out in reversed(z.turnarounds)),
                  tuple(v[::-1] for v in reversed(z.vias)))


def zigzag(cl: CellLegs, from_bottom: bool, from_left: bool) -> Zigzag | None:
    """Fly the cell's legs in turn from the bottom or top leg, starting at its left or right
    end, alternating direction; each connection is the one joining those two ends. ``None``
    for a cell without legs."""
    n = len(cl.rows)
    if not n:
        return None
    order = range(n) if from_bottom else range(n - 1, -1, -1)
    rows = cl.rows.tolist()
    ends = rows if cl.ends is None else [(y, *e) for (y, _, _), e in
                                         zip(rows, cl.ends.tolist(), strict=True)]
    none = np.zeros((0, 2))
    pts: list = []  # (x, y) pairs: one array at the end, not one per point
    legs, conns, turns, vias = [], [], [], []
    left = from_left
    prev = None
    for i in order:
        y, xl, xr = rows[i]
        _, el, er = ends[i]
        a, b = ((xl, y), (xr, y)) if left else ((xr, y), (xl, y))
        ea, eb = ((el, y), (er, y)) if left else ((er, y), (el, y))
        if prev is not None:
            c = (cl.left if left else cl.right)[min(prev, i)]
            c = c if i > prev else c[::-1]
            conns.append(c)
            pts.extend(c[1:-1].tolist())
        via = cl.vias[i] if cl.vias else none
        via = via if left else via[::-1]
        pts += [ea, a, *via.tolist(), b, eb]
        legs.append((a, b))
        turns.append((np.array([ea, a]) if ea != a else None,
                      np.array([b, eb]) if eb != b else None))
        vias.append(via)
        left = not left
        prev = i
    return Zigzag(unrepeated(np.array(pts, float)), tuple(legs), tuple(conns), tuple(turns),
                  tuple(vias))


__all__ = ["COLLINEAR", "CellLegs", "Zigzag", "connect", "flown_back", "straighten",
           "turnaround_ends", "zigzag"]

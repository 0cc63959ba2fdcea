"""Boustrophedon decomposition on the leg lattice, in the sweep frame (legs horizontal).

The legs lie on horizontal *rows* ``y0 + (k + 1/2) d``. Each row meets the free space in
*intervals* (the longest legs it allows), and between two neighbouring rows the free space
falls into *strips*: the connected pieces of the free space between the two heights. A strip
touched by one interval below and one above, each touching no other strip on that side, joins
the two: the zig-zag can go from one leg to the next inside it. Cells are the chains of
intervals joined that way; a cell ends only where the topology *seen by the rows* changes (a
strip touching two intervals: a split or a merge, as in Choset's boustrophedon cellular
decomposition, or none: the end of a piece). An event whose effect lies between two rows (a
wiggle of a digitised boundary, a pond thinner than the spacing) creates no cell, no leg break
and no connection.

The cells form an adjacency graph (a cell's top interval and another's bottom interval touch a
common strip); a depth-first search orders them so that consecutive cells are neighbours where
possible, and a cell stacked on the one before it is merged into it, the strip between them
joining the two legs.

Intervals are those of the closed free space: on a row exactly at a flat edge of a zone's
margin the leg runs along the edge (the union of the intervals just above and just below).
Input rings follow the library convention (outer counter-clockwise, holes clockwise); units
are metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from itertools import pairwise

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon, box
from shapely.geometry.base import BaseGeometry

from .geometry import as_multipolygon, polygons_of

#: A leg shorter than this fraction of the spacing is not worth flying.
MIN_LEG = 1e-6
#: A piece of free space that no row meets gets a leg of its own at mid-height, unless it is
#: thinner than this fraction of the spacing: its neighbours' swaths cover such a sliver.
SLIVER = 0.05


@dataclass(frozen=True, eq=False)
class Strip:
    """A connected piece of the free space between two neighbouring rows (or below the first,
    above the last); ``below`` and ``above`` are the ids of the intervals it touches."""

    polygon: Polygon
    below: tuple[int, ...]
    above: tuple[int, ...]
    #: Between rows ``k - 1`` and ``k`` (``k = 0``: below the first row).
    k: int = 0
    #: Whether a strip that touches no interval gets a leg of its own (not when a moved row
    #: covers it, see :func:`_caps`).
    lone: bool = True


@dataclass(frozen=True, eq=False)
class SweepCell:
    """A cell: ``rows`` ``(k, 3)`` as ``(y, x_left, x_right)`` sorted by ``y``, one leg each;
    ``links[i]`` is the piece of free space in which row ``i`` is joined to row ``i + 1``."""

    rows: np.ndarray
    links: tuple[Polygon, ...]

    @property
    def ybot(self) -> float:
        return float(self.rows[0, 0])

    @property
    def ytop(self) -> float:
        return float(self.rows[-1, 0])

    @cached_property
    def polygon(self) -> Polygon:
        """The area the cell's zig-zag sweeps: its links, or a thin box round a single leg."""
        if self.links:
            # Strips tile the free space (no overlaps, shared edges): a coverage union.
            unique = list({id(p): p for p in self.links}.values())
            try:
                merged = shapely.coverage_union_all(unique)
            except shapely.errors.GEOSException:
                merged = shapely.union_all([shapely.make_valid(p) for p in unique])
            parts = polygons_of(merged)
            return max(parts, key=lambda p: p.area) if parts else Polygon()
        y, xl, xr = self.rows[0]
        return box(xl, y, xr, y) if xr > xl else Polygon()


@dataclass(frozen=True, eq=False)
class Decomposition:
    """``raw``: the chains of intervals before merging; ``cells``: after merging, in visiting
    order; ``strips``: every strip, for placing extra legs (see :func:`decompose`)."""

    raw: tuple[SweepCell, ...]
    cells: tuple[SweepCell, ...]
    strips: tuple[Strip, ...]
    #: As :attr:`RowGraph.bridges`.
    bridges: dict = field(default_factory=dict)


def row_intervals(space: BaseGeometry, ys: np.ndarray, min_len: float) -> list[np.ndarray]:
    """For each height in ``ys``, the ``(m, 2)`` intervals ``(x_left, x_right)`` of the closed
    ``space`` on that horizontal line, sorted by ``x``, those no longer than ``min_len``
    dropped.

    Crossings are counted with the half-open rules ``[y_lo, y_hi)`` and ``(y_lo, y_hi]`` on
    every edge (each gives an even count per line, the parity rule then gives the interior
    just above and just below the line), and the two sets of intervals are united, all rows at
    once."""
    rows, out = _united(space, np.asarray(ys, float), min_len)
    bounds = np.searchsorted(rows, np.arange(len(ys) + 1))
    return [out[bounds[i]:bounds[i + 1]] for i in range(len(ys))]


def row_widths(space: BaseGeometry, ys: np.ndarray) -> np.ndarray:
    """The length of ``space`` on each horizontal line at heights ``ys`` (as
    :func:`row_intervals`, summed per row)."""
    rows, out = _united(space, np.asarray(ys, float), 0.0)
    return np.bincount(rows, weights=out[:, 1] - out[:, 0], minlength=len(ys))


def _united(space: BaseGeometry, ys: np.ndarray, min_len: float) -> tuple[np.ndarray, np.ndarray]:
    """The row (index into ``ys``) and ends of every interval, sorted by row and ``x``."""
    edges = _edges(space)
    rows, lo, hi = (np.concatenate(v) for v in zip(
        *(_crossings(edges, ys, lower_closed=r) for r in (True, False)), strict=True))
    if not len(rows):
        return np.zeros(0, int), np.zeros((0, 2))
    # Union within each row in one pass: shift row k by k spans so rows never overlap, then a
    # running maximum of the right ends finds where a new interval starts.
    x0, x1 = float(min(lo.min(), 0.0)), float(hi.max())
    shift = rows * (x1 - x0 + 1.0) - x0
    a, b = lo + shift, hi + shift
    order = np.lexsort((a, rows))
    rows, a, b, shift = rows[order], a[order], b[order], shift[order]
    reach = np.maximum.accumulate(b)
    first = np.flatnonzero(np.r_[True, a[1:] > reach[:-1]])
    last = np.r_[first[1:], len(a)] - 1
    left, right = a[first] - shift[first], reach[last] - shift[first]
    keep = right - left > min_len
    return rows[first][keep], np.column_stack([left[keep], right[keep]])


def _edges(space: BaseGeometry) -> np.ndarray:
    segs = []
    for poly in polygons_of(space):
        for ring in [poly.exterior, *poly.interiors]:
            c = np.asarray(ring.coords)[:, :2]
            segs.append(np.hstack([c[:-1], c[1:]]))
    return np.vstack(segs) if segs else np.zeros((0, 4))


def _crossings(edges: np.ndarray, ys: np.ndarray,
               lower_closed: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The intervals of the parity rule on the lines at heights ``ys`` as three arrays: the
    row of each, and its left and right ends."""
    x0, y0, x1, y1 = edges.T
    lo, hi = np.minimum(y0, y1), np.maximum(y0, y1)
    order_y = np.argsort(ys, kind="stable")
    sorted_ys = ys[order_y]
    side = "left" if lower_closed else "right"
    first = np.searchsorted(sorted_ys, lo, side=side)
    last = np.searchsorted(sorted_ys, hi, side=side)
    count = np.where(hi > lo, last - first, 0)
    e = np.repeat(np.arange(len(edges)), count)
    k = np.repeat(first, count) + (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count,
                                                                      count))
    y = sorted_ys[k]
    t = (y - y0[e]) / (y1[e] - y0[e])
    x = x0[e] + t * (x1[e] - x0[e])
    row = order_y[k]
    order = np.lexsort((x, row))
    row, x = row[order], x[order]
    return row[0::2], x[0::2], x[1::2]


def band(space: BaseGeometry, y0: float, y1: float, x0: float | None = None,
         x1: float | None = None, exact: bool = False) -> BaseGeometry:
    """The part of ``space`` between heights ``y0`` and ``y1`` (and ``x0`` and ``x1`` when
    given): GEOS's fast rectangle clip, or its general intersection where the clip meets a
    degenerate ring or ``exact`` asks for it (the clip can return a ring touching itself
    where ``space`` is a hair wide, which a later overlay refuses)."""
    if x0 is None or x1 is None:
        x0, _, x1, _ = space.bounds
        x0, x1 = x0 - 1.0, x1 + 1.0
        return band(space, y0, y1, x0, x1, exact)
    if not exact:
        try:
            return shapely.clip_by_rect(space, x0, y0, x1, y1)
        except shapely.errors.GEOSException:
            pass
    return shapely.intersection(space, box(x0, y0, x1, y1))


def _strips(space: BaseGeometry, ys: np.ndarray) -> list[tuple[int, Polygon]]:
    """Every strip as ``(k, polygon)``: between rows ``k - 1`` and ``k`` (``k = 0`` below the
    first row, ``k = len(ys)`` above the last)."""
    _, y0, _, y1 = space.bounds
    cuts = np.concatenate([[y0 - 1.0], ys, [y1 + 1.0]])
    out = []
    for k in range(len(cuts) - 1):
        piece = band(space, cuts[k], cuts[k + 1])
        out += [(k, p) for p in polygons_of(piece) if p.area > 0]
    return out


@dataclass(frozen=True, eq=False)
class RowGraph:
    """The rows' intervals and the strips between them: what a decomposition is built from,
    the same for every round of extra legs on the same rows (see :func:`rows_of`)."""

    ys: np.ndarray
    row_of: np.ndarray
    intervals: np.ndarray
    strips: tuple[Strip, ...]
    moved: dict
    gone: frozenset
    #: Legs that step off their row past a wiggle (see :func:`_bridged`): ``(y, x_left,
    #: x_right)`` -> the ``(m, 2)`` points flown between the two ends, left to right.
    bridges: dict = field(default_factory=dict)

    @property
    def deepest(self) -> float:
        """How far (metres) the farthest bridge steps off its row (0 without bridges)."""
        return max((float(np.abs(v[:, 1] - k[0]).max()) for k, v in self.bridges.items()),
                   default=0.0)


def rows_of(space: MultiPolygon | Polygon, ys: np.ndarray, spacing: float,
            bridge: float | None = None, *, settled=None,
            strip_cache: dict | None = None) -> RowGraph:
    """The :class:`RowGraph` of ``space`` (sweep frame) on rows near ``ys`` (sorted): rows
    settled off wiggles and bridged past them (by up to ``bridge`` spacings, default
    ``BRIDGE``; 0: no bridges), their intervals, the strips, moved cap rows and left-out
    splinters. ``settled``: :func:`_settle` of the same space and rows, and ``strip_cache``:
    the strips of rows asked for before, keyed by their heights (filled in here), both shared
    between the graphs of :func:`row_graphs`."""
    space = as_multipolygon(space)
    bridge = BRIDGE if bridge is None else bridge
    ys = np.asarray(ys, float)
    settled = settled if settled is not None else _settle(space, ys, spacing)
    if bridge > 0:
        ys, intervals, bridges = settled_or_bridged(space, ys, spacing, bridge, settled)
    else:
        ys, intervals, bridges = settled[0].copy(), list(settled[1]), {}
    row_of = np.concatenate([np.full(len(iv), k) for k, iv in enumerate(intervals)]).astype(int)
    ivs = np.vstack(intervals) if row_of.size else np.zeros((0, 2))
    splinters = _splinters(ivs, row_of, spacing)
    strip_cache = {} if strip_cache is None else strip_cache
    key = ys.tobytes()
    if key not in strip_cache:
        strip_cache[key] = _strips(space, ys)
    linked, moved, gone = _caps(_link(strip_cache[key], ys, row_of, ivs), ys, row_of, spacing)
    gone |= _lone_splinters(linked, np.flatnonzero(splinters))
    return RowGraph(ys, row_of, ivs, tuple(linked), moved, frozenset(gone), bridges)


def row_graphs(space: MultiPolygon | Polygon, ys: np.ndarray,
               spacing: float) -> list[RowGraph]:
    """:func:`rows_of` bridged up to ``BRIDGE`` spacings and then, while the last graph's
    bridges step farther than the next of the ``SHALLOWER`` limits, up to that limit (see
    :func:`boustro.planner.plan`, which flies the quickest). The rows are settled once, and
    the strips of the same rows made once."""
    space = as_multipolygon(space)
    ys = np.asarray(ys, float)
    settled, cache = _settle(space, ys, spacing), {}
    graphs = [rows_of(space, ys, spacing, settled=settled, strip_cache=cache)]
    for limit in SHALLOWER:
        if graphs[-1].deepest > limit * spacing + 1e-9:
            graphs.append(rows_of(space, ys, spacing, bridge=limit, settled=settled,
                                  strip_cache=cache))
    return graphs


def decompose(space: MultiPolygon | Polygon, ys: np.ndarray, spacing: float,
              extra: dict[int, list[np.ndarray]] | None = None,
              graph: RowGraph | None = None) -> Decomposition:
    """Decompose ``space`` (sweep frame) on the rows at heights ``ys`` (sorted).

    ``extra`` adds legs: ``{strip index: [(y, x_left, x_right), ...]}``, each a row inside that
    strip (from an earlier decomposition's ``strips``, same ``ys``), flown in the cell the strip
    joins, or at the end of a cell it touches, or alone. ``graph``: :func:`rows_of` of the same
    space and rows, computed once for several rounds.
    """
    g = graph if graph is not None else rows_of(space, ys, spacing)
    rows_in = {k: list(v) for k, v in g.moved.items()}
    for k, v in (extra or {}).items():
        rows_in.setdefault(k, []).extend(v)
    strips = list(g.strips)
    chains = _chains(strips, g.row_of, g.intervals, g.ys, spacing, rows_in, set(g.gone))
    cells = _merge([c for c, _, _ in chains], _adjacency(chains, strips))
    raw = tuple(c for c, _, _ in chains)
    return Decomposition(raw, tuple(cells), tuple(strips), g.bridges)


#: How far (fraction of the spacing) a row may move off the lattice to fly in fewer pieces.
SETTLE = 1 / 8


def _settle(space: BaseGeometry, ys: np.ndarray,
            spacing: float) -> tuple[np.ndarray, list[np.ndarray]]:
    """Rows moved by up to ``SETTLE`` spacings where that cuts them into fewer intervals, and
    their intervals.

    A row that grazes a wiggle of a digitised boundary (near the top of a field, or along a
    zone's margin) is cut into pieces by something a fraction of a metre across; a row a
    little higher or lower is whole (and as long). Moving a row away from its neighbour on one
    side opens a band that neither swath covers, as wide as the move and as long as the two
    rows overlap; a move is taken only when it saves a piece, keeps nine tenths of the row's
    length, and that band stays under half a spacing squared (so an edge row moves freely, a
    row with a neighbour along its whole length by a hair), to the nearest such height."""
    steps = np.array([0.0, 1, -1, 2, -2, 4, -4]) * (SETTLE * spacing / 4)
    base = row_intervals(space, ys, MIN_LEG * spacing)
    cand = ys[:, None] + steps[None, :]
    flat = row_intervals(space, cand.ravel(), MIN_LEG * spacing)
    rows, out = ys.copy(), list(base)
    budget = spacing * spacing / 2
    for k in range(len(ys)):
        best = len(base[k])
        keep = 0.9 * _length(base[k])  # fewer pieces, not a shorter row (off a wiggle's tip)
        for j, step in enumerate(steps.tolist()):
            iv = flat[k * len(steps) + j]
            if not step or len(iv) >= best or _length(iv) < keep:
                continue
            away = k + 1 if step < 0 else k - 1
            if 0 <= away < len(ys) and abs(step) * _overlap(iv, base[away]) > budget:
                continue
            best, rows[k], out[k] = len(iv), ys[k] + step, iv
    return rows, out


#: How far (fraction of the spacing) a leg may step off its row to pass a wiggle that cuts the
#: row, rather than end there: a digitised margin edge that grazes the row dips across it.
BRIDGE = 3 / 8
#: Shallower limits the planner also tries when a plan's bridges step farther (see
#: :func:`boustro.planner.plan`), down to none.
SHALLOWER = (1 / 4, 0.0)
#: Candidate steps, in fractions of the limit: the smallest that clears the wiggle is taken.
_BRIDGE_STEPS = np.arange(1, 9) / 8
#: How many intervals farther along a row a bridge may reach (over the splinters between).
_BRIDGE_REACH = 3


def _bridged(space: BaseGeometry, grown: BaseGeometry, y: float, iv: np.ndarray,
             spacing: float, bridge: float = BRIDGE) -> tuple[np.ndarray, dict]:
    """The row at ``y`` with consecutive intervals joined into one leg where the gap between
    them is a wiggle the leg can pass within ``bridge`` spacings of its row (see
    :func:`_bypass`; ``grown``: ``space`` grown by a micrometre, prepared), and the bridges'
    points (keyed by the joined row, as :attr:`RowGraph.bridges`).

    A digitised margin edge that runs along a row (as a zone's flat margin edge does on the
    clean shape) dips across it here and there; each dip would end the leg, and its two pieces
    would fall in different cells, with their own connections. Stepping off the row costs at
    most a spacing squared of coverage per bridge, on the side of the dip, where the margin
    is."""
    if len(iv) < 2:
        return iv, {}
    # The row is outside the space all across a gap, so a bypass at a height within reach
    # crosses the gap's middle there: where the vertical through it meets no free space
    # within reach (a zone, not a wiggle), no bypass of that gap is tried.
    mid = (iv[:-1, 1] + iv[1:, 0]) / 2
    reach = spacing * bridge
    passable = np.concatenate([[True], shapely.intersects(grown, shapely.linestrings(
        np.stack([np.column_stack([mid, np.full_like(mid, y - reach)]),
                  np.column_stack([mid, np.full_like(mid, y + reach)])], axis=1)))])
    if not passable[1:].any():
        return iv, {}
    # Every bypass of this row lies in its band: the grown space clipped to it decides them
    # as the whole would, at the cost of the zones along the row rather than of all of them.
    pad = spacing * (bridge + 0.01)
    x0, x1 = float(iv[0, 0]) - pad, float(iv[-1, 1]) + pad
    local = band(grown, y - pad, y + pad, x0, x1)
    shapely.prepare(local)
    # And the swaths a bypass is measured by lie in the band of half a spacing round the row.
    swath_band = band(space, y - spacing / 2, y + spacing / 2, x0, x1)
    joined: list[list] = [[*iv[0].tolist(), []]]
    i = 1
    while i < len(iv):
        a1, b1, via = joined[-1]
        for j in range(min(i + _BRIDGE_REACH, len(iv)) - 1, i - 1, -1):
            if not passable[i : j + 1].all():
                continue
            a2, b2 = iv[j].tolist()
            pts = _bypass(swath_band, local, y, via[-1][0] if via else a1, b1, a2, b2,
                          spacing, spacing * bridge)
            if pts is not None:
                joined[-1] = [a1, b2, via + pts]
                i = j + 1
                break
        else:
            joined.append([*iv[i].tolist(), []])
            i += 1
    # A step may leave the row at the leg's very start (or rejoin it at its end): that point
    # is the leg's own, not one of its bridge's.
    bridges = {(float(y), float(a), float(b)): np.array([q for q in via if q not in
                                                          ((a, y), (b, y))], float)
               for a, b, via in joined if via}
    return np.array([[a, b] for a, b, _ in joined], float).reshape(-1, 2), bridges


def _bypass(space: BaseGeometry, grown: BaseGeometry, y: float, a1: float, b1: float,
            a2: float, b2: float, spacing: float, reach: float) -> list[tuple[float, float]] | None:
    """The four points of a step off the row at ``y`` from the interval ending at ``b1`` to
    the one starting at ``a2`` (it may start no farther left than ``a1``), or ``None``.

    The leg leaves its row at ``x0``, slopes (1 in 3, else 1 in 1) to a height ``y'`` within
    ``reach`` metres, flies level past the gap and slopes back to the row at ``x3``. The
    smallest step (then the gentler slope) is taken whose polyline lies in the free space
    (``grown`` by a micrometre) and whose swath leaves uncovered at most a spacing squared of
    the free space (``space``, or its band of half a spacing round the row) the row's own
    swath covered between ``x0`` and ``x3``."""
    cands = []
    for step in (reach * _BRIDGE_STEPS).tolist():
        for run in (3 * step, step):
            x0, x3 = max(a1, b1 - 2 * run), min(b2, a2 + 2 * run)
            if x0 + run > b1 or x3 - run < a2:
                continue  # no room on the row for the slope
            for sign in (-1.0, 1.0):
                yy = y + sign * step
                cands.append([(x0, y), (x0 + run, yy), (x3 - run, yy), (x3, y)])
    if not cands:
        return None
    ok = np.flatnonzero(shapely.covers(grown, shapely.linestrings(np.asarray(cands, float))))
    half = spacing / 2
    for i in ok.tolist():
        pts = cands[i]
        x0, x3 = pts[0][0], pts[3][0]
        swath = shapely.buffer(shapely.linestrings(pts), half, cap_style="flat")
        try:
            left = band(space, y - half, y + half, x0, x3).difference(swath)
        except shapely.errors.GEOSException:  # the clip's ring (a margin of 1e-26 m)
            try:
                left = band(space, y - half, y + half, x0, x3, exact=True).difference(swath)
            except shapely.errors.GEOSException:
                continue  # no bridge here: the row flies in pieces
        if left.area <= spacing * spacing:
            return pts
    return None


def settled_or_bridged(space: BaseGeometry, ys: np.ndarray, spacing: float,
                       bridge: float = BRIDGE,
                       settled=None) -> tuple[np.ndarray, list[np.ndarray], dict]:
    """Each row settled off its wiggles (:func:`_settle`, or ``settled``, its result for
    these rows) and then bridged past those left (:func:`_bridged`), unless bridging it where
    it was flies it in as few legs: a bridge steps off the row only where a wiggle cuts it, a
    settled row moves along its whole length (an edge row moved away from a digitised edge
    leaves that edge's bumps to legs of their own)."""
    grown = space.buffer(1e-6 * spacing, join_style="mitre")
    shapely.prepare(grown)
    rows, settled = settled if settled is not None else _settle(space, ys, spacing)
    rows = rows.copy()  # bridged where it was, a row goes back: ``settled`` stays as it is
    moved = rows != ys
    lattice_iv = row_intervals(space, ys[moved], MIN_LEG * spacing) if moved.any() else []
    unmoved = iter(lattice_iv)
    out, bridges = [], {}
    for k, iv in enumerate(settled):
        best = _bridged(space, grown, float(rows[k]), iv, spacing, bridge)
        if moved[k]:
            here = _bridged(space, grown, float(ys[k]), next(unmoved), spacing, bridge)
            if len(here[0]) <= len(best[0]):
                rows[k], best = ys[k], here
        out.append(best[0])
        bridges.update(best[1])
    return rows, out, bridges


def _length(iv: np.ndarray) -> float:
    return float((iv[:, 1] - iv[:, 0]).sum()) if len(iv) else 0.0


def _overlap(a: np.ndarray, b: np.ndarray) -> float:
    """Length of x shared by two rows' intervals."""
    total = 0.0
    for a0, a1 in a.tolist():
        lo = np.maximum(b[:, 0], a0)
        hi = np.minimum(b[:, 1], a1)
        total += float(np.clip(hi - lo, 0, None).sum())
    return total


#: An interval shorter than this (fraction of the spacing) is never worth a leg of its own.
SPLINTER = 0.25


def _splinters(iv: np.ndarray, row_of: np.ndarray, spacing: float) -> np.ndarray:
    """Which intervals (``iv``, row by row, ``row_of`` their rows) are splinters, on a row of
    several: one shorter than ``SPLINTER`` spacings (where a row grazes the tip of a wiggle;
    across a narrow spur of the field it is chained to the next row's, see
    :func:`_lone_splinters`, and stays a leg), or one shorter than a spacing that lies within
    a spacing of a longer one on the same row, cut off it by a spike of the boundary. Flown,
    it would be a leg of its own with two turns; left out, the neighbouring legs' swaths cover
    most of it (the coverage pass adds a leg if they do not)."""
    if not len(iv):
        return np.zeros(0, bool)
    length = iv[:, 1] - iv[:, 0]
    same = row_of[1:] == row_of[:-1]  # interval k + 1 on the row of interval k
    gap = np.where(same, iv[1:, 0] - iv[:-1, 1], np.inf)
    gap_before, gap_after = np.r_[np.inf, gap], np.r_[gap, np.inf]
    long_before = np.r_[False, same & (length[:-1] >= spacing)]
    long_after = np.r_[same & (length[1:] >= spacing), False]
    splinter = (length < spacing) & (((gap_before <= spacing) & long_before)
                                     | ((gap_after <= spacing) & long_after))
    several = np.r_[False, same] | np.r_[same, False]
    return several & (splinter | (length < SPLINTER * spacing))


def _lone_splinters(strips: list[Strip], candidates: np.ndarray) -> set[int]:
    """The splinters that are no part of a chain: a short interval joined by a simple strip
    to one on the next row is a narrow spur of the field running across the rows, and is
    flown; one that is not is the tip of a wiggle, and is not."""
    chained: set[int] = set()
    for st in strips:
        if len(st.below) == 1 and len(st.above) == 1:
            chained.update((st.below[0], st.above[0]))
    return {int(i) for i in candidates if int(i) not in chained}


def _caps(strips: list[Strip], ys: np.ndarray, row_of: np.ndarray,
          spacing: float) -> tuple[list[Strip], dict[int, list[np.ndarray]], set[int]]:
    """Move the last row below a cap of the free space (or the first above one) off the cap's
    noise: where a row near the top of a piece is cut into several intervals by a digitised
    boundary's wiggles, each interval ending in a cap of its own just above, one row a little
    lower, inside the strip below, flies the whole width in one leg and still covers the caps
    (their top within half a spacing of it). Likewise upside down. Returns the strips (those
    rows' intervals no longer in them), the moved rows by strip and the intervals left out."""
    up: dict[int, list[int]] = {}
    down: dict[int, list[int]] = {}
    for si, st in enumerate(strips):
        for i in st.below:
            up.setdefault(i, []).append(si)
        for j in st.above:
            down.setdefault(j, []).append(si)
    out = list(strips)
    moved: dict[int, list[np.ndarray]] = {}
    gone: set[int] = set()
    for si, st in enumerate(strips):
        for top in (True, False):
            one, many = (st.below, st.above) if top else (st.above, st.below)
            if len(one) != 1 or len(many) < 2:
                continue
            beyond = _dead_ends(many, up if top else down, down if top else up, strips, si, top)
            if beyond is None:
                continue
            caps = [strips[b].polygon for b in beyond]
            row = _whole_row(st.polygon, caps, ys[row_of[one[0]]], ys[row_of[many[0]]],
                             spacing)
            if row is None:
                continue
            moved[si] = [row]
            gone.update(many)
            out[si] = Strip(st.polygon, one if top else (), () if top else one, st.k)
            for b in beyond:
                out[b] = Strip(strips[b].polygon, (), (), strips[b].k, lone=False)
    return out, moved, gone


def _dead_ends(ids, onward: dict[int, list[int]], back: dict[int, list[int]],
               strips: list[Strip], si: int, top: bool) -> list[int] | None:
    """The strips beyond intervals ``ids`` (above them when ``top``) if each touches only its
    interval and ends there, and each interval touches only strip ``si`` on this side."""
    beyond: list[int] = []
    for i in ids:
        if back.get(i, []) != [si]:
            return None
        for b in onward.get(i, []):
            st = strips[b]
            if (st.below, st.above) != (((i,), ()) if top else ((), (i,))):
                return None
            beyond.append(b)
    return beyond


#: A moved row may leave uncovered at most this share of the strip and caps it replaces.
CAP_LOSS = 0.01


def _whole_row(piece: Polygon, caps: list[Polygon], y_one: float, y_many: float,
               spacing: float) -> np.ndarray | None:
    """The row nearest ``y_many`` (going toward ``y_one``) at which ``piece`` is one interval,
    leaving at most ``CAP_LOSS`` of ``piece`` and ``caps`` farther than half a spacing from
    it, or ``None``."""
    steps = 16
    area = piece.area + sum(c.area for c in caps)
    everything = [piece, *caps]
    for f in np.linspace(1.0 / steps, 1.0 - 1.0 / steps, steps - 1).tolist():
        y = y_many + f * (y_one - y_many)
        iv = row_intervals(piece, np.array([y]), MIN_LEG * spacing)[0]
        if len(iv) != 1:
            continue
        reach = y + np.sign(y_many - y_one) * spacing / 2
        lo, hi = min(reach, reach + 1e9 * np.sign(y_many - y_one)), max(
            reach, reach + 1e9 * np.sign(y_many - y_one))
        lost = sum(band(p, lo, hi).area for p in everything)
        if lost <= CAP_LOSS * area:
            return np.array([y, iv[0, 0], iv[0, 1]])
        return None  # farther on, more is lost
    return None


def _link(pieces: list[tuple[int, Polygon]], ys: np.ndarray, row_of: np.ndarray,
          ivs: np.ndarray) -> list[Strip]:
    """The intervals each strip touches, below and above."""
    if not pieces:
        return []
    polys = [p for _, p in pieces]
    segs = shapely.linestrings(np.stack([np.column_stack([ivs[:, 0], ys[row_of]]),
                                         np.column_stack([ivs[:, 1], ys[row_of]])], axis=1))
    below: list[list[int]] = [[] for _ in polys]
    above: list[list[int]] = [[] for _ in polys]
    if len(segs):
        tree = shapely.STRtree(polys)
        iv_i, st_i = tree.query(segs, predicate="intersects")
        for i, s in zip(iv_i.tolist(), st_i.tolist(), strict=True):
            k = pieces[s][0]
            if row_of[i] == k - 1:
                below[s].append(i)
            elif row_of[i] == k:
                above[s].append(i)
    return [Strip(p, tuple(sorted(b)), tuple(sorted(a)), k)
            for (k, p), b, a in zip(pieces, below, above, strict=True)]


def _chains(strips: list[Strip], row_of: np.ndarray, ivs: np.ndarray, ys: np.ndarray,
            spacing: float, extra: dict[int, list[np.ndarray]], gone: set[int]):
    """Chains of intervals joined by simple strips: ``(rows, links, (bottom id, top id))``
    each, ``rows`` as ``(y, xl, xr)`` lists; extra rows inserted where their strip says."""
    n = len(ivs)
    up: list[list[int]] = [[] for _ in range(n)]
    down: list[list[int]] = [[] for _ in range(n)]
    for s, st in enumerate(strips):
        for i in st.below:
            up[i].append(s)
        for j in st.above:
            down[j].append(s)

    def simple(s: int) -> bool:
        st = strips[s]
        return (len(st.below) == 1 and len(st.above) == 1 and up[st.below[0]] == [s]
                and down[st.above[0]] == [s] and st.below[0] not in gone
                and st.above[0] not in gone)

    nxt = {strips[up[i][0]].below[0]: up[i][0] for i in range(n) if len(up[i]) == 1
           and simple(up[i][0])}
    starts = [i for i in range(n) if i not in gone
              and not (len(down[i]) == 1 and simple(down[i][0]))]
    chains = []
    owner: dict[int, int] = {}  # interval id -> chain
    for i in sorted(starts, key=lambda i: (row_of[i], ivs[i, 0])):
        rows, links, j = [(ys[row_of[i]], *ivs[i])], [], i
        owner[j] = len(chains)
        while j in nxt:
            s = nxt[j]
            for r in sorted(extra.get(s, []), key=lambda r: r[0]):
                rows.append(tuple(r))
                links.append(strips[s].polygon)
            j = strips[s].above[0]
            rows.append((ys[row_of[j]], *ivs[j]))
            links.append(strips[s].polygon)
            owner[j] = len(chains)
        chains.append([rows, links, (i, j)])
    for s, st in enumerate(strips):
        rows_s = sorted(extra.get(s, []), key=lambda r: r[0])
        if not st.below and not st.above and not rows_s and st.lone:
            near = [(ys[j], ivs[row_of == j]) for j in (st.k - 1, st.k) if 0 <= j < len(ys)]
            rows_s = _lone_row(st.polygon, spacing, near)
        if simple(s) or not rows_s:
            continue
        tops = [chains[owner[i]] for i in st.below if i in owner and chains[owner[i]][2][1] == i]
        bottoms = [chains[owner[j]] for j in st.above
                   if j in owner and chains[owner[j]][2][0] == j]
        if tops:  # flown on from the top of a chain that ends in this strip
            for r in rows_s:
                tops[0][0].append(tuple(r))
                tops[0][1].append(st.polygon)
            continue
        if bottoms:  # or before the bottom of one that starts in it
            for r in reversed(rows_s):
                bottoms[0][0].insert(0, tuple(r))
                bottoms[0][1].insert(0, st.polygon)
            continue
        links = [st.polygon] * (len(rows_s) - 1)
        chains.append([[tuple(r) for r in rows_s], links, (-1 - s, -1 - s)])
    return [(SweepCell(np.asarray(r, float).reshape(-1, 3), tuple(lk)), b, t)
            for (r, lk, (b, t)) in chains]


def _lone_row(piece: Polygon, spacing: float, near) -> list[np.ndarray]:
    """A mid-height leg for a piece of free space no row meets: none for a sliver, nor for a
    piece within half a spacing of a row whose legs span most of its width (the tip of a
    digitised edge's wiggle, which their swaths cover). ``near``: ``(y, intervals)`` of the
    rows either side."""
    x0, y0, x1, y1 = piece.bounds
    if y1 - y0 <= SLIVER * spacing:
        return []
    for y, iv in near:
        reach = max(abs(y1 - y), abs(y - y0)) <= spacing / 2
        if reach and len(iv) and _overlap(iv, np.array([[x0, x1]])) >= 0.5 * (x1 - x0):
            return []
    y = 0.5 * (y0 + y1)
    iv = row_intervals(piece, np.array([y]), MIN_LEG * spacing)[0]
    if not len(iv):
        return []
    xl, xr = iv[int(np.argmax(iv[:, 1] - iv[:, 0]))]
    return [np.array([y, xl, xr])]


def _adjacency(chains, strips: list[Strip]) -> dict[tuple[int, int], Polygon]:
    """``(lower chain, upper chain) -> strip``: the top interval of one and the bottom interval
    of the other touch that strip."""
    by_top: dict[int, int] = {}
    by_bottom: dict[int, int] = {}
    for ci, (_, b, t) in enumerate(chains):
        by_top[t] = ci
        by_bottom[b] = ci
    adj: dict[tuple[int, int], Polygon] = {}
    for st in strips:
        lows = [by_top[i] for i in st.below if i in by_top]
        highs = [by_bottom[j] for j in st.above if j in by_bottom]
        for a in lows:
            for b in highs:
                if a != b:
                    adj.setdefault((a, b), st.polygon)
    return adj


def _dfs_order(cells: list[SweepCell], edges) -> list[int]:
    """Depth-first preorder over the cell graph, from the lowest-leftmost cell of each
    component; at each cell it prefers to keep going the same way (up or down), so stacks of
    cells come out consecutively and can be merged."""
    n = len(cells)
    up: list[list[int]] = [[] for _ in range(n)]
    down: list[list[int]] = [[] for _ in range(n)]
    for a, b in edges:
        up[a].append(b)
        down[b].append(a)
    key = [(c.ybot, float(c.rows[0, 1])) for c in cells]
    seen = [False] * n
    order: list[int] = []
    for root in sorted(range(n), key=lambda i: key[i]):
        if seen[root]:
            continue
        stack = [(root, 1)]
        while stack:
            u, direction = stack.pop()
            if seen[u]:
                continue
            seen[u] = True
            order.append(u)
            same = up[u] if direction > 0 else down[u]
            other = down[u] if direction > 0 else up[u]

            def fresh(js: list[int]) -> list[int]:
                return sorted((j for j in js if not seen[j]), key=lambda j: -key[j][1])

            # Pushed last = visited first: the same direction, leftmost first.
            stack += [(j, -direction) for j in fresh(other)]
            stack += [(j, direction) for j in fresh(same)]
    return order


def _stacked(group: list[tuple[SweepCell, Polygon | None]]):
    """Rows and links of cells stacked bottom to top; each but the first comes with the strip
    that joins it to the one below."""
    rows = np.vstack([c.rows for c, _ in group])
    links: list[Polygon] = []
    for k, (c, joint) in enumerate(group):
        if k:
            links.append(joint)  # type: ignore[arg-type]
        links.extend(c.links)
    return rows, tuple(links)


def _merge(cells: list[SweepCell], adj: dict[tuple[int, int], Polygon]) -> list[SweepCell]:
    """Order cells depth-first and merge each into the group before it when it is stacked
    right on top of the group's top cell or right below its bottom cell."""
    order = _dfs_order(cells, adj.keys())
    groups: list[list[int]] = []
    for c in order:
        if groups:
            g = groups[-1]
            if (g[-1], c) in adj or (c, g[0]) in adj:
                if (g[-1], c) in adj:
                    g.append(c)
                else:
                    g.insert(0, c)
                continue
        groups.append([c])
    merged = []
    for g in groups:
        parts = [(cells[g[0]], None)] + [(cells[b], adj[(a, b)]) for a, b in pairwise(g)]
        merged.append(SweepCell(*_stacked(parts)))
    return merged


def intervals_at(piece: Polygon, ys: list[float], near: BaseGeometry,
                 spacing: float) -> list[np.ndarray | None]:
    """For each height ``y`` in ``ys``, the row ``(y, x_left, x_right)`` of ``piece`` there
    that covers most of ``near`` within half a spacing, or ``None`` (all heights crossed in
    one pass over the piece's edges)."""
    out: list[np.ndarray | None] = []
    for y, iv in zip(ys, row_intervals(piece, np.asarray(ys, float), MIN_LEG * spacing),
                     strict=True):
        if not len(iv):
            out.append(None)
            continue
        rows = np.column_stack([np.full(len(iv), y), iv])
        out.append(rows[int(np.argmax(swath_cover(near, rows, spacing)))])
    return out


def swath_cover(near: BaseGeometry, rows: np.ndarray, spacing: float) -> np.ndarray:
    """The area of ``near`` within half a spacing of each row ``(y, x_left, x_right)`` (sweep
    frame, m^2): the part of it that row's swath covers, every row in one call."""
    rows = np.asarray(rows, float).reshape(-1, 3)
    half = spacing / 2
    return shapely.area(shapely.intersection(near, shapely.box(
        rows[:, 1], rows[:, 0] - half, rows[:, 2], rows[:, 0] + half)))


#: Where the free space is this much narrower than half a spacing farther in, it is the tip
#: of something (a digitised edge's wiggles, the point of a star) that the rows need not
#: reach: the lattice counts the height from there.
TIP_WIDTH = 0.25


def lattice(space: BaseGeometry, spacing: float, snap: float) -> np.ndarray:
    """Row heights ``y0 + (k + 1/2) d`` over ``space`` (sweep frame).

    As many rows as the height needs (a height within ``snap`` over a whole number of spacings
    counts as that number, so a rotation by a hair does not add a row), centred on it. The
    height is measured between the lowest and highest lines at which the free space is at
    least ``TIP_WIDTH`` as wide as half a spacing farther in: a flat edge counts in full, but
    the wiggles of a digitised edge (which make its outermost line a few scattered tips) or a
    pointed end do not add a row. A height within ``snap`` of a vertex's moves onto it, so a
    row that grazes a flat edge (a zone's margin) runs along it."""
    ymin, ymax = _body(space, spacing)
    height = ymax - ymin
    n = max(1, int(np.ceil(height / spacing - snap / spacing)))
    y0 = ymin - (n * spacing - height) / 2.0
    ys = y0 + (np.arange(n) + 0.5) * spacing
    vy = np.unique(shapely.get_coordinates(space)[:, 1])
    if len(vy):
        i = np.clip(np.searchsorted(vy, ys), 1, max(len(vy) - 1, 1))
        for pick in (i - 1, np.minimum(i, len(vy) - 1)):
            near = np.abs(vy[pick] - ys) <= snap
            ys[near] = vy[pick][near]
    _, lo, _, hi = space.bounds
    return np.unique(np.clip(ys, lo, hi))


def _body(space: BaseGeometry, spacing: float) -> tuple[float, float]:
    """The lowest and highest heights of ``space`` that are no mere tips (see
    :data:`TIP_WIDTH`), sampled every twentieth of a spacing."""
    _, lo, _, hi = space.bounds
    step = spacing / 20
    k = 10  # half a spacing, in samples
    ys = np.r_[np.arange(lo, hi, step), hi]  # the exact ends: a flat edge is its own body
    if len(ys) <= 2 * k:
        return lo, hi
    width = row_widths(space, ys)
    inward_up = np.r_[width[k:], np.full(k, np.inf)]  # half a spacing higher
    inward_down = np.r_[np.full(k, np.inf), width[:-k]]  # half a spacing lower
    body_low = np.flatnonzero(width >= TIP_WIDTH * np.minimum(inward_up, width.max()))
    body_high = np.flatnonzero(width >= TIP_WIDTH * np.minimum(inward_down, width.max()))
    bottom = ys[body_low[0]] if len(body_low) else lo
    top = ys[body_high[-1]] if len(body_high) else hi
    return (float(bottom), float(top)) if top > bottom else (lo, hi)


def snap_heights(space: BaseGeometry, tol: float) -> BaseGeometry:
    """``space`` with vertex heights within ``tol`` of each other made equal.

    Heights are grouped from the lowest up, a group spanning at most ``tol``, and every height
    moves to its group's lowest, so no vertex moves more than ``tol``. This makes edges that
    are horizontal up to input noise (lon/lat rounding, a rotation by a hair) exactly
    horizontal, so the sweep sees the same events and lattice lines meet them the same way.
    """
    if space.is_empty or tol <= 0:
        return space
    ys = np.unique(shapely.get_coordinates(space)[:, 1])
    reps = np.empty_like(ys)
    start = ys[0]
    for i, y in enumerate(ys.tolist()):
        if y - start > tol:
            start = y
        reps[i] = start

    def snap(pts: np.ndarray) -> np.ndarray:
        out = pts.copy()
        out[:, 1] = reps[np.searchsorted(ys, pts[:, 1])]
        return out

    snapped = shapely.transform(space, snap)
    if not snapped.is_valid:
        snapped = shapely.make_valid(snapped)
    return snapped



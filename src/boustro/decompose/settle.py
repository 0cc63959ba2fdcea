"""Rows that a wiggle of a digitised edge cuts: settled a little off the lattice where that
flies them in fewer pieces (:func:`_settle`), or bridged where the leg may step off its row
past the wiggle (:func:`_bridged`), in the sweep frame."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from .cells import MIN_LEG
from .intervals import _length, _overlap, band, row_intervals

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
    # Each joined leg: its start, its end, its bridges' points, and where on the row each
    # bridge's gap began (a bridge that rejoins the row at an interval's very end leaves no
    # room to step off it again: the next gap is then bypassed with that bridge's, in one).
    joined: list[list] = [[*iv[0].tolist(), [], []]]
    i = 1
    while i < len(iv):
        a1, b1, via, gaps = joined[-1]
        for j in range(min(i + _BRIDGE_REACH, len(iv)) - 1, i - 1, -1):
            if not passable[i : j + 1].all():
                continue
            a2, b2 = iv[j].tolist()
            gap = b1
            pts = _bypass(swath_band, local, y, via[-1][0] if via else a1, gap, a2, b2,
                          spacing, spacing * bridge)
            if pts is None and via:  # one bypass for the last bridge's gap and this one,
                gap = gaps[-1]  # from where the bridge before it (or the leg) came down
                pts = _bypass(swath_band, local, y, via[-5][0] if len(via) > 4 else a1, gap,
                              a2, b2, spacing, spacing * bridge)
                if pts is not None:
                    via, gaps = via[:-4], gaps[:-1]
            if pts is not None:
                joined[-1] = [a1, b2, via + pts, [*gaps, gap]]
                i = j + 1
                break
        else:
            joined.append([*iv[i].tolist(), [], []])
            i += 1
    # A step may leave the row at the leg's very start (or rejoin it at its end): that point
    # is the leg's own, not one of its bridge's.
    bridges = {(float(y), float(a), float(b)): np.array([q for q in via if q not in
                                                          ((a, y), (b, y))], float)
               for a, b, via, _ in joined if via}
    return np.array([[a, b] for a, b, _, _ in joined], float).reshape(-1, 2), bridges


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


__all__ = ["BRIDGE", "SETTLE", "SHALLOWER", "settled_or_bridged"]

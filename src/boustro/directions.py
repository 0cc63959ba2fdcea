"""Each cell its own sweep direction: a cell, or a run of its rows, flown along another
heading where that is quicker (an arm of an L swept lengthwise instead of across).

In the sweep frame of the plan's angle (legs along +x, metres). A cell's rows are split into
*groups* where the row width jumps (the corner of an L or a T, where the rows go from crossing
the bar to crossing the stem); each group's *territory* is what its legs cover (their strips,
and the free space within half a spacing of them). A territory is swept again at each
candidate direction (its fewest-legs direction, its longest edges' directions), on its own
lattice, decomposed, connected and zig-zagged as a cell is; a direction counts only if its
legs are one cell there (the territory is monotone that way) and cover the territory as well
as the plan's own legs did. Each group takes the direction whose zig-zag is quickest (length
or, in the wind, time by ``pace``, plus each corner's stop as the vehicle flies it); groups
that keep the plan's direction stay rows of their cell. The result is the *units* the route
orders: whole cells, and groups with their four zig-zags (entry corners) in another
direction.

The planner's caller keeps the plan with one direction where it flies faster
(:func:`boustro.app.plan_survey`): nothing here is judged by the whole flight's time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from .decompose import SweepCell, decompose, lattice
from .frame import min_width_direction
from .geometry import as_multipolygon, polygons_of, rotation
from .paths import Router
from .sweep import CellLegs, Zigzag, connect, flown_back, zigzag
from .wind import Vehicle, Wind, corner_times

#: Rows whose widths differ by more than this many spacings start a new group.
JUMP = 2.0
#: A direction this close (degrees) to the plan's is the plan's (a degree off matters: a 14 m wide
#: arm 280 m long swept 1 degree off its axis cuts every leg short by 5 m of drift).
SAME = 0.05
#: A territory swept in another direction must cover at least its share covered by the plan's
#: own legs, less this share of its area.
COVER_SLACK = 0.005
#: Unseen ground thinner than this (metres) is the swaths' edges, not a gap.
SLIVER = 0.5
#: Snap of the territory's lattice (fraction of the spacing), as the planner's.
SNAP = 1e-3


@dataclass(frozen=True, eq=False)
class Unit:
    """What the route orders: a cell of the plan (``cell`` its index, ``rows`` ``None``) or a
    group of its rows swept ``phi`` degrees counter-clockwise from the plan's legs
    (``options``: its four zig-zags, ``territory`` what they cover, sweep frame)."""

    cell: int
    options: tuple[Zigzag, ...]
    territory: Polygon | MultiPolygon
    phi: float = 0.0
    legs: int = 0

    @property
    def polygon(self) -> Polygon:  # the cell a picture draws (a Cell's ``source``)
        parts = polygons_of(self.territory)
        return max(parts, key=lambda p: p.area) if parts else Polygon()


def groups(rows: np.ndarray, spacing: float) -> list[range]:
    """Runs of consecutive rows (``(y, x_left, x_right)``) without a jump in width or a
    shift that leaves two rows overlapping by less than half the narrower one."""
    out, start = [], 0
    for i in range(1, len(rows)):
        a, b = rows[i - 1], rows[i]
        wa, wb = a[2] - a[1], b[2] - b[1]
        overlap = min(a[2], b[2]) - max(a[1], b[1])
        if abs(wa - wb) > JUMP * spacing or overlap < 0.5 * min(wa, wb):
            out.append(range(start, i))
            start = i
    out.append(range(start, len(rows)))
    return out


def sub_legs(cl: CellLegs, rows: range) -> CellLegs:
    """The cell's legs ``rows`` (consecutive) with the connections and strips between them."""
    i, j = rows.start, rows.stop
    cell = SweepCell(cl.cell.rows[i:j], tuple(cl.cell.links[i:j - 1]))
    return CellLegs(cell, cl.rows[i:j], cl.left[i:j - 1], cl.right[i:j - 1],
                    None if cl.ends is None else cl.ends[i:j],
                    cl.vias[i:j] if cl.vias else ())


def four(cl: CellLegs) -> list[Zigzag]:
    """A cell's four zig-zags: from the bottom leg's left and right ends, and those flown
    back (from the top leg), as the route takes them."""
    left, right = zigzag(cl, True, True), zigzag(cl, True, False)
    top_left, top_right = (right, left) if len(cl.rows) % 2 == 1 else (left, right)
    return [left, right, flown_back(top_left), flown_back(top_right)]


def territory(cl: CellLegs, free_s, spacing: float):
    """What the legs of ``cl`` are for: their strips, the free space within half a spacing
    of them, and the free space in the band their rows span (half a spacing beyond the
    first and last, across their whole length), where it is one with the legs: an arm's
    whole width and length even where the rows run across it a degree off its axis."""
    legs = [np.array([(r[1], r[0]), (r[2], r[0])]) for r in cl.rows.tolist()]
    lines = shapely.linestrings(legs)
    swath = shapely.buffer(lines, spacing / 2, cap_style="flat")
    links = list(cl.cell.links[: max(len(cl.rows) - 1, 0)]) if len(cl.rows) > 1 else []
    y, xl, xr = cl.rows[:, 0], cl.rows[:, 1], cl.rows[:, 2]
    band = shapely.box(float(xl.min()) - spacing / 2, float(y.min()) - spacing / 2,
                       float(xr.max()) + spacing / 2, float(y.max()) + spacing / 2)
    near = [g for g in polygons_of(shapely.intersection(band, free_s))
            if shapely.intersects(g, lines).any()]
    area = shapely.union_all([*swath, *links, *near])
    return as_multipolygon(shapely.intersection(area, free_s))


def candidates(area, spacing: float) -> list[float]:
    """Directions to try (degrees counter-clockwise from the plan's legs, in (-90, 90]):
    the fewest-legs direction (legs along the hull's edge of least width) and the two
    longest edges' of the territory's outline, none within :data:`SAME` of 0."""
    out: list[float] = []
    u = min_width_direction(area)
    if u is not None:
        out.append(math.degrees(math.atan2(u[1], u[0])))
    outline = shapely.simplify(area, spacing / 4)
    edges = []
    for poly in polygons_of(outline):
        c = np.asarray(poly.exterior.coords)
        d = np.diff(c, axis=0)
        edges += [(math.hypot(*e), math.degrees(math.atan2(e[1], e[0]))) for e in d]
    out += [phi for _, phi in sorted(edges, reverse=True)[:2]]
    norm = []
    for phi in out:
        phi = (phi + 90.0) % 180.0 - 90.0
        if abs(phi) > SAME and all(abs(phi - q) > 1.0 for q in norm):
            norm.append(phi)
    return norm


def _turned(z: Zigzag, back) -> Zigzag:
    """``z`` with every point taken by ``back`` (an ``(n, 2) -> (n, 2)`` rotation)."""
    def pts(a):
        return None if a is None else back(np.asarray(a, float))

    legs = tuple((tuple(p[0]), tuple(p[1])) for p in
                 (back(np.array(leg, float)) for leg in z.legs))
    return replace(z, points=back(z.points), legs=legs,
                   connections=tuple(back(c) for c in z.connections),
                   turnarounds=tuple((pts(a), pts(b)) for a, b in z.turnarounds),
                   vias=tuple(back(v) if len(v) else v for v in z.vias))


def swept(area, phi: float, spacing: float, turn_space=None, run: float = 0.0):
    """The four zig-zags of ``area`` swept ``phi`` degrees from the plan's legs (in the
    plan's sweep frame), or ``None`` where its legs are not one cell that way (or GEOS
    cannot node the turned geometry: that direction is not tried)."""
    try:
        return _swept(area, phi, spacing, turn_space, run)
    except shapely.errors.GEOSException:
        return None


def _swept(area, phi: float, spacing: float, turn_space, run: float):
    rot = rotation(math.radians(-phi))
    to_sub = lambda p: np.asarray(p, float) @ rot.T  # noqa: E731
    back = lambda p: np.asarray(p, float) @ rot  # noqa: E731  (the inverse rotation)
    sub = as_multipolygon(shapely.transform(area, to_sub))
    ys = lattice(sub, spacing, SNAP * spacing)
    if not len(ys):
        return None
    dec = decompose(sub, ys, spacing)
    cells = [c for c in dec.cells if len(c.rows)]
    if len(cells) != 1:
        return None
    turn = None
    if turn_space is not None and run > 0:
        # (only round the territory: the legs run on no farther than the turnaround; the
        # territory simplified within a quarter spacing first and grown by that much more,
        # which holds all within run + spacing of it: GEOS grows a digitised wall slowly)
        rough = spacing / 4
        near = shapely.intersection(turn_space, shapely.simplify(area, rough).buffer(
            run + spacing + rough))
        turn = Router(as_multipolygon(shapely.union(shapely.transform(near, to_sub), sub)))
    try:
        (cl,) = connect([cells[0]], Router(sub), turn, run, dec.bridges)
    except Exception:  # no connection inside the territory that way: not this direction
        return None
    return [_turned(z, back) for z in four(cl)]


def _swath(options: list[Zigzag], spacing: float):
    legs = [np.array(leg, float) for leg in options[0].legs]
    return shapely.union_all(shapely.buffer(shapely.linestrings(legs), spacing / 2,
                                            cap_style="flat"))


def covered(options: list[Zigzag], area, spacing: float) -> float:
    """The share of ``area`` within half a spacing of the legs of ``options[0]``."""
    return float(shapely.intersection(area, _swath(options, spacing)).area
                 / max(area.area, 1e-12))


def unseen(options: list[Zigzag], area, spacing: float):
    """What of ``area`` no leg of ``options[0]`` sees (within half a spacing), slivers
    thinner than :data:`SLIVER` left out (the swaths' own edges)."""
    gap = shapely.difference(area, _swath(options, spacing))
    return shapely.buffer(shapely.buffer(gap, -SLIVER / 2, join_style="mitre"), SLIVER / 2,
                          join_style="mitre")


def cost(z: Zigzag, vehicle: Vehicle, pace=None) -> float:
    """A zig-zag's cost as the route counts it (metres, or seconds with ``pace``) plus its
    corners' stops (:func:`boustro.wind.corner_times` in calm air, as metres at the airspeed
    without ``pace``). A group's directions are ranked by one zig-zag each, the first: its
    four differ by their ends, which the route chooses later."""
    d = np.diff(z.points, axis=0)
    n = np.hypot(*d.T)
    keep = n > 1e-12
    if pace is None:
        straight = float(n.sum())
    else:
        straight = float((n[keep] * pace(d[keep] / n[keep, None])).sum())
    stops = float(np.sum(corner_times(z.points, Wind(0.0, 0.0), vehicle)))
    return straight + (stops if pace is not None else stops * vehicle.airspeed)


def units(cell_legs: list[CellLegs], order: list[int], free_s, spacing: float,
          vehicle: Vehicle, pace=None, turn_space=None, run: float = 0.0) -> list[Unit] | None:
    """The route's units in ``order`` (cells with legs): each cell whole, or its groups, each
    in the direction that flies it quickest; neighbouring groups flown as one where that is
    quicker than the two apart (two rows a degree off an arm's axis, which alone fly no
    better turned). ``None`` when every cell keeps the plan's direction."""
    out: list[Unit] = []
    moved = False
    for ci in order:
        cl = cell_legs[ci]

        def best(rows: range, cl: CellLegs = cl):
            return _best(cl, rows, free_s, spacing, vehicle, pace, turn_space, run)

        pieces = [best(rows) for rows in groups(cl.rows, spacing)]
        i = 0
        while i < len(pieces) - 1:
            a, b = pieces[i], pieces[i + 1]
            both = best(range(a.rows.start, b.rows.stop))
            # Two groups apart are joined by a hop: as dear at least as the connection that
            # joins them in the plan's direction (their cost together less theirs apart).
            hop = max(both.plain - a.plain - b.plain, 0.0)
            if both.price < a.price + b.price + hop - 1e-6:
                pieces[i:i + 2] = [both]
                i = max(i - 1, 0)
            else:
                i += 1
        if all(p.phi == 0.0 for p in pieces):
            out.append(Unit(ci, tuple(four(cl)), territory(cl, free_s, spacing), 0.0,
                            len(cl.rows)))
            continue
        moved = True
        out += _merged(cl, ci, pieces, free_s, spacing)
    return out if moved else None


@dataclass(frozen=True, eq=False)
class _Choice:
    """A group's quickest direction: its ``rows``, ``phi`` (0: the plan's), its four
    zig-zags, the territory they cover, their ``price`` (cost and unseen ground) and the
    ``plain`` cost of the rows' own zig-zag in the plan's direction."""

    rows: range
    phi: float
    options: list
    area: object
    price: float
    plain: float


def _best(cl: CellLegs, rows: range, free_s, spacing: float, vehicle: Vehicle, pace,
          turn_space, run: float):
    """The quickest direction for the cell's legs ``rows`` (:class:`_Choice`)."""
    part = sub_legs(cl, rows)
    own = four(part)
    area = territory(part, free_s, spacing)

    def price(opts: list[Zigzag]) -> float:
        # The zig-zag's cost, and the legs the ground it leaves unseen would need (at least
        # its area over the spacing, and along a sliver its length), at the airspeed: a
        # sweep a degree off an arm's axis flies less but leaves long slivers unseen.
        gap = unseen(opts, area, spacing)
        need = max(gap.area / spacing, gap.length / 2)
        return cost(opts[0], vehicle, pace) + (
            need / vehicle.airspeed if pace is not None else need)

    seen = covered(own, area, spacing)
    plain = cost(own[0], vehicle, pace)
    found = _Choice(rows, 0.0, own, area, price(own), plain)
    for phi in candidates(area, spacing):
        opts = swept(area, phi, spacing, turn_space, run)
        if opts is None:
            continue
        other = covered(opts, area, spacing)
        if other < seen - COVER_SLACK:
            continue
        c = price(opts)
        if c < found.price - 1e-6:
            found = _Choice(rows, phi, opts, area, c, plain)
    return found


def _merged(cl: CellLegs, ci: int, pieces: list[_Choice], free_s,
            spacing: float) -> list[Unit]:
    """A cell's groups as units, consecutive groups that keep the plan's direction flown as
    one run of the cell's rows."""
    out: list[Unit] = []
    run: list[range] = []

    def flush() -> None:
        if run:
            rows = range(run[0].start, run[-1].stop)
            part = sub_legs(cl, rows)
            out.append(Unit(ci, tuple(four(part)), territory(part, free_s, spacing), 0.0,
                            len(rows)))
            run.clear()

    for p in pieces:
        if p.phi == 0.0:
            run.append(p.rows)
            continue
        flush()
        out.append(Unit(ci, tuple(p.options), p.area, p.phi, len(p.options[0].legs)))
    flush()
    return out


__all__ = ["COVER_SLACK", "JUMP", "SAME", "SLIVER", "SNAP", "Unit", "candidates", "cost", "covered",
           "four", "groups", "sub_legs", "swept", "territory", "units", "unseen"]

"""Legs and zig-zags: exact small cases worked by hand, on hand-made cells and whole plans."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon, box

import boustro
from boustro.decompose import SweepCell
from boustro.paths import Router
from boustro.sweep import connect, flown_back, straighten, zigzag
from conftest import rect, region


def test_rectangle_east_west_legs():
    # 200 x 120 field, margin 5: free space 190 x 110; legs 10 m apart centred on the
    # height: y = 10, 20, ..., 110 (11 legs), each from x = 5 to x = 195.
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5, angle=90))
    ys = sorted(round(leg.start[1], 3) for leg in p.legs)
    assert ys == [float(y) for y in range(10, 111, 10)]
    for leg in p.legs:
        assert sorted([leg.start[0], leg.end[0]]) == pytest.approx([5, 195], abs=1e-3)
    # 11 legs of 190 m and 10 connections of 10 m along the wall; an odd number of legs ends
    # at the far corner, and the flight (no launch point) flies back to where it took off,
    # straight across the free space: hypot(190, 100) m, one more turn.
    # (The free space is shrunk by 0.3 mm, hence the tolerance.)
    assert p.length == pytest.approx(11 * 190 + 10 * 10 + math.hypot(190, 100), abs=0.05)
    assert p.turns == 21
    assert math.dist(p.parts[0][0], p.parts[0][-1]) < 1e-6
    assert p.check.coverage == pytest.approx(1.0, abs=1e-9)


def test_rectangle_north_south_legs():
    # Legs north-south: 19 legs at x = 10, 20, ..., 190, each 110 m, 18 connections of 10 m,
    # and the way back from the far corner, hypot(180, 110) m.
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5, angle=0))
    xs = sorted(round(leg.start[0], 3) for leg in p.legs)
    assert xs == [float(x) for x in range(10, 191, 10)]
    assert p.length == pytest.approx(19 * 110 + 18 * 10 + math.hypot(180, 110), abs=0.05)


def test_default_angle_is_fewest_legs():
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5))
    assert p.angle == pytest.approx(90.0)
    assert len(p.legs) == 11


def test_directions_alternate():
    p = boustro.plan(region(rect(0, 0, 100, 50)), boustro.Settings(10, margin=0, angle=90))
    dx = [np.sign(leg.end[0] - leg.start[0]) for leg in p.legs]
    assert all(a == -b for a, b in itertools.pairwise(dx))


def _cell(space: Polygon, rows) -> SweepCell:
    rows = np.asarray(rows, float)
    return SweepCell(rows, tuple(space for _ in range(len(rows) - 1)))


def test_a_chord_in_the_free_space_is_the_connection():
    space = box(0, 0, 100, 20)
    (cl,) = connect([_cell(space, [[5, 0, 100], [15, 0, 100]])], Router(MultiPolygon([space])))
    assert cl.right[0].tolist() == [[100, 5], [100, 15]]
    assert cl.left[0].tolist() == [[0, 5], [0, 15]]


def test_a_connection_bends_round_a_dent_of_the_wall():
    # The right wall dents in to x = 95 at y = 10: the shortest path from (100, 5) to
    # (100, 15) inside the free space goes through the dent's tip.
    ring = [(0, 0), (100, 0), (100, 8), (95, 10), (100, 12), (100, 20), (0, 20)]
    space = Polygon(ring)
    (cl,) = connect([_cell(space, [[5, 0, 100], [15, 0, 100]])], Router(MultiPolygon([space])))
    assert np.round(cl.right[0], 9).tolist() == [[100, 5], [95, 10], [100, 15]]
    z = zigzag(cl, from_bottom=True, from_left=True)
    assert z.legs == (((0, 5), (100, 5)), ((100, 15), (0, 15)))
    assert z.length == pytest.approx(200 + 2 * np.hypot(5, 5))
    top = zigzag(cl, from_bottom=False, from_left=False)
    assert np.round(top.connections[0], 9).tolist() == [[0, 15], [0, 5]]


def test_straight_connections_are_the_chords_even_across_a_dent():
    # The same dent: asked for a lower bound, the right connection is the chord (100, 5) to
    # (100, 15), 10 m, which leaves the free space; the path round the tip is 2 sqrt(50) m.
    ring = [(0, 0), (100, 0), (100, 8), (95, 10), (100, 12), (100, 20), (0, 20)]
    space = Polygon(ring)
    (cl,) = connect([_cell(space, [[5, 0, 100], [15, 0, 100]])], Router(MultiPolygon([space])),
                    straight=True)
    assert cl.right[0].tolist() == [[100, 5], [100, 15]]
    assert not space.covers(LineString(cl.right[0]))


def test_straighten_drops_what_moves_the_path_by_under_a_centimetre():
    domain = box(-1, -1, 101, 1)
    path = np.array([[0, 0], [50, 0.004], [100, 0]])
    assert straighten(path, domain).tolist() == [[0, 0], [100, 0]]
    bent = np.array([[0, 0], [50, 0.5], [100, 0]])
    assert straighten(bent, domain).tolist() == bent.tolist()
    # Not when the straighter path would leave the domain.
    tight = shapely.Polygon([(0, 0), (50, 0.004), (100, 0), (100, 1), (0, 1)]).buffer(1e-9)
    assert len(straighten(path, tight)) == 3


def test_legs_stay_whole_on_a_noisy_edge():
    # A 300 x 100 field whose north edge is digitised with 0.5 m of noise (seed fixed): the
    # legs run the whole length, as many as on the clean field.
    from noisy import digitise

    clean = boustro.plan(region(rect(0, 0, 300, 100)), boustro.Settings(10, margin=5, angle=90))
    noisy = boustro.plan(digitise(rect(0, 0, 300, 100), sigma=0.5, seed=3),
                         boustro.Settings(10, margin=5, angle=90))
    assert len(noisy.legs) == len(clean.legs) == 9
    assert min(leg.length for leg in noisy.legs) > 285
    assert LineString(noisy.parts[0]).length <= 1.03 * LineString(clean.parts[0]).length


def _cell_legs(rows, left, right, ends=None, vias=()):
    from boustro.sweep import CellLegs

    r = np.array(rows, float)
    return CellLegs(SweepCell(r, ()), r, tuple(np.array(c, float) for c in left),
                    tuple(np.array(c, float) for c in right),
                    None if ends is None else np.array(ends, float),
                    tuple(np.array(v, float).reshape(-1, 2) for v in vias))


def test_zigzag_with_a_bridge_and_a_bent_connection_by_hand():
    # Rows y = 5 and 15 from x = 0 to 100, y = 25 from 10 to 90. Row 15 steps up to y = 17
    # between x = 40 and 60 (its bridge, left to right); the left connection from row 15 to
    # row 25 bends at (5, 20); the others are chords.
    cl = _cell_legs([(5, 0, 100), (15, 0, 100), (25, 10, 90)],
                    left=[[(0, 5), (0, 15)], [(0, 15), (5, 20), (10, 25)]],
                    right=[[(100, 5), (100, 15)], [(100, 15), (90, 25)]],
                    vias=[[], [(40, 15), (45, 17), (55, 17), (60, 15)], []])
    up = zigzag(cl, from_bottom=True, from_left=True)
    assert up.points.tolist() == [[0, 5], [100, 5], [100, 15], [60, 15], [55, 17], [45, 17],
                                  [40, 15], [0, 15], [5, 20], [10, 25], [90, 25]]
    down = zigzag(cl, from_bottom=False, from_left=True)
    assert down.points.tolist() == [[10, 25], [90, 25], [100, 15], [60, 15], [55, 17],
                                    [45, 17], [40, 15], [0, 15], [0, 5], [100, 5]]
    assert down.legs == (((10, 25), (90, 25)), ((100, 15), (0, 15)), ((0, 5), (100, 5)))


def _same_zigzag(a, b) -> None:
    assert np.array_equal(a.points, b.points) and a.legs == b.legs
    assert [c.tolist() for c in a.connections] == [c.tolist() for c in b.connections]
    assert [[None if t is None else t.tolist() for t in pair] for pair in a.turnarounds] == [
        [None if t is None else t.tolist() for t in pair] for pair in b.turnarounds]
    assert [v.tolist() for v in a.vias] == [v.tolist() for v in b.vias]


def test_a_zigzag_flown_back_is_the_one_from_the_other_end():
    # The bridged cell above: three legs from the bottom left end at the top right, (90, 25);
    # flown back they are the zig-zag from the top leg's right end, bridge and bend reversed.
    cl = _cell_legs([(5, 0, 100), (15, 0, 100), (25, 10, 90)],
                    left=[[(0, 5), (0, 15)], [(0, 15), (5, 20), (10, 25)]],
                    right=[[(100, 5), (100, 15)], [(100, 15), (90, 25)]],
                    vias=[[], [(40, 15), (45, 17), (55, 17), (60, 15)], []])
    back = flown_back(zigzag(cl, from_bottom=True, from_left=True))
    assert back.points.tolist() == [[90, 25], [10, 25], [5, 20], [0, 15], [40, 15], [45, 17],
                                    [55, 17], [60, 15], [100, 15], [100, 5], [0, 5]]
    _same_zigzag(back, zigzag(cl, from_bottom=False, from_left=False))
    # Two legs with 5 m turnarounds end on the side they began: the top leg's left end.
    cl = _cell_legs([(5, 0, 100), (15, 0, 100)], left=[[(-5, 5), (-5, 15)]],
                    right=[[(105, 5), (105, 15)]], ends=[(-5, 105), (-5, 105)])
    back = flown_back(zigzag(cl, from_bottom=True, from_left=True))
    assert back.turnarounds[0][0].tolist() == [[-5, 15], [0, 15]]
    _same_zigzag(back, zigzag(cl, from_bottom=False, from_left=True))


def test_zigzag_of_chords_with_turnarounds_by_hand():
    # Two rows from x = 0 to 100 flown from x = -5 to 105 (5 m turnarounds), joined by the
    # chords between those ends.
    cl = _cell_legs([(5, 0, 100), (15, 0, 100)], left=[[(-5, 5), (-5, 15)]],
                    right=[[(105, 5), (105, 15)]], ends=[(-5, 105), (-5, 105)])
    z = zigzag(cl, from_bottom=True, from_left=True)
    assert z.points.tolist() == [[-5, 5], [0, 5], [100, 5], [105, 5], [105, 15], [100, 15],
                                 [0, 15], [-5, 15]]
    assert z.turnarounds[1][0].tolist() == [[105, 15], [100, 15]]
    other = zigzag(cl, from_bottom=False, from_left=False)
    assert other.points.tolist() == [[105, 15], [100, 15], [0, 15], [-5, 15], [-5, 5], [0, 5],
                                     [100, 5], [105, 5]]


def test_turnaround_ends_join_round_a_dent_of_the_domain_between_their_rows():
    # Legs at y = 5 and 15 from x = 0 to 100 (a 20 m strip, with a zone's margin in it), 10 m
    # turnarounds in a domain out to x = 110 whose right wall dents in to x = 107 at y = 10:
    # the right connection joins the two turnarounds' ends (a micrometre inside the wall)
    # through the dent's tip, 2 hypot(3, 5) m, the left one is the chord at x = -5.
    hole = [(40, 2), (60, 2), (60, 4), (40, 4)]
    free = Polygon([(0, 0), (100, 0), (100, 20), (0, 20)], [hole])
    turn = Polygon([(-5, 0), (110, 0), (110, 8), (107, 10), (110, 12), (110, 20), (-5, 20)],
                   [hole])
    (cl,) = connect([_cell(free, [[5, 0, 100], [15, 0, 100]])], Router(MultiPolygon([free])),
                    Router(MultiPolygon([turn])), 10.0)
    e = 1e-6
    assert np.allclose(cl.right[0], [[110 - e, 5], [107, 10], [110 - e, 15]], atol=1e-9)
    assert np.allclose(cl.left[0], [[-5 + e, 5], [-5 + e, 15]], atol=1e-9)


def test_turnaround_ends_by_hand():
    # Rows at y = 5 and 15 from x = 0 to 100 in a domain from x = -3 to 110 with a zone's
    # margin from x = 104 to 106 across y 0-10 (the first row only). 10 m turnarounds reach
    # the domain's left edge (3 m), the margin (4 m) on the first row and their full 10 m on
    # the second, each a micrometre short. A leg end outside the domain (by a rounding error
    # far larger than any) is cut where GEOS cuts its run: it does not move.
    from boustro.sweep import turnaround_ends

    domain = MultiPolygon([Polygon([(-3, 0), (110, 0), (110, 20), (-3, 20)],
                                   [[(104, 0.0001), (106, 0.0001), (106, 10), (104, 10)]])])
    cell = SweepCell(np.array([[5.0, 0.0, 100.0], [15.0, 0.0, 100.0]]), ())
    (ends,) = turnaround_ends([cell], Router(domain), 10.0)
    assert np.allclose(ends, [[-3 + 1e-6, 104 - 1e-6], [-3 + 1e-6, 110 - 1e-6]], rtol=0,
                       atol=1e-12)
    outside = SweepCell(np.array([[5.0, -3.5, 50.0]]), ())
    (ends,) = turnaround_ends([outside], Router(domain), 10.0)
    assert np.allclose(ends, [[-3.5, 60 - 1e-6]], rtol=0, atol=1e-12)


def test_legs_no_path_joins_are_refused_naming_where_they_end():
    # Two rows in two pieces of free space that do not touch (x 0-40 and 60-100): no
    # connection joins their right ends, and the refusal says where they are, as ``where``
    # names points.
    apart = MultiPolygon([box(0, 0, 40, 20), box(60, 0, 100, 20)])
    cell = SweepCell(np.array([[5.0, 0.0, 40.0], [15.0, 0.0, 100.0]]), (None,))
    with pytest.raises(boustro.InfeasiblePlan, match=r"at p\(40, 5\) and p\(100, 15\)"):
        connect([cell], Router(apart), where=lambda p: f"p({p[0]:g}, {p[1]:g})")


def test_a_memo_gives_the_same_connections_again():
    # Two calls with one memo (the planner's rounds): the second finds every connection in
    # it, the same arrays as the first made.
    space = MultiPolygon([box(0, 0, 100, 40).difference(box(96, 18, 100, 22))])
    rows = np.array([[10.0, 0.0, 100.0], [30.0, 0.0, 100.0]])
    strip = space.geoms[0]
    memo: dict = {}
    router = Router(space)
    first = connect([SweepCell(rows, (strip,))], router, memo=memo)
    again = connect([SweepCell(rows, (strip,))], router, memo=memo)
    assert len(memo["paths"]) == 1  # (the left chord lies in the space: no path needed)
    assert again[0].right[0] is first[0].right[0]
    assert first[0].right[0].tolist() == [[100, 10], [96, 18], [96, 22], [100, 30]]

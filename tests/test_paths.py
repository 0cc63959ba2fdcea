"""Shortest paths inside a polygonal domain (paths.py), on cases worked by hand."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import MultiPolygon, box

from boustro.paths import Router, along_wall, path_length, tangent
from oracles import visibility_shortest

# A 100 m square with a 20 x 60 m block in the middle (x 40-60, y 20-80).
SQUARE = MultiPolygon([box(0, 0, 100, 100).difference(box(40, 20, 60, 80))])


def test_a_clear_line_is_the_path():
    path = Router(SQUARE).path(np.array([10.0, 10.0]), np.array([90.0, 10.0]))
    assert path.tolist() == [[10, 10], [90, 10]]


def test_the_path_bends_at_the_blocks_corners():
    # From (10, 50) to (90, 50) round either end of the block: 30 m across and 30 m up to a
    # corner, 20 m along the block, the same down: 2 * 30 * sqrt(2) + 20.
    path = Router(SQUARE).path(np.array([10.0, 50.0]), np.array([90.0, 50.0]))
    assert path_length(path) == pytest.approx(60 * math.sqrt(2) + 20)
    inner = {tuple(p) for p in path[1:-1].tolist()}
    assert inner in ({(40, 80), (60, 80)}, {(40, 20), (60, 20)})
    assert SQUARE.buffer(1e-6).covers(shapely.linestrings(path))


def test_no_path_between_pieces_that_do_not_touch():
    apart = MultiPolygon([box(0, 0, 10, 10), box(20, 0, 30, 10)])
    assert Router(apart).path(np.array([5.0, 5.0]), np.array([25.0, 5.0])) is None
    assert path_length(None) == math.inf


def test_a_digitised_block_is_passed_on_its_smoothed_corners():
    """The block's walls digitised (a vertex every 0.5 m, 0.3 m of noise): hundreds of reflex
    vertices. The search runs over those of a copy smoothed by SMOOTH, with visibility against
    the domain itself, then over the domain's own vertices near that path: the path lies in
    the domain and is within SMOOTH of the shortest over every vertex (0.16 m here)."""
    from boustro.paths import SMOOTH

    rng = np.random.default_rng(3)
    t = np.linspace(0, 1, 161)[:-1]
    corners = np.array([(40, 20), (60, 20), (60, 80), (40, 80), (40, 20)], float)
    ring = np.vstack([a + np.outer(t, b - a) for a, b in itertools.pairwise(corners)])
    normal = ring - ring.mean(axis=0)
    ring = ring + 0.3 * rng.standard_normal((len(ring), 1)) * (
        normal / np.hypot(*normal.T)[:, None])
    domain = MultiPolygon([box(0, 0, 100, 100).difference(shapely.Polygon(ring))])
    router = Router(domain)
    coarse = router._coarse_router()
    assert coarse is not None and len(coarse.nodes) < len(router.nodes) / 2
    a, b = np.array([10.0, 50.0]), np.array([90.0, 50.0])
    path = router.path(a, b)
    assert domain.buffer(1e-6).covers(shapely.linestrings(path))
    every = Router(domain)
    every._coarse = None  # every reflex vertex: the exact shortest path
    exact = every.path(a, b)
    assert len(every._seen._matrix[every._seen._matrix >= 0]) > 0  # (it did search)
    assert path_length(exact) <= path_length(path) <= path_length(exact) + SMOOTH


# A 10 x 20 m strip whose right wall (x = 10) has a spike into it at (8, 10).
SPIKED = shapely.Polygon([(0, 0), (10, 0), (10, 8), (8, 10), (10, 12), (10, 20), (0, 20)])


def _grown(area):
    grown = area.buffer(1e-6)
    shapely.prepare(grown)
    return grown


def test_the_string_along_a_wall_bends_round_a_spike_into_the_strip():
    # From corner (10, 0) to corner (10, 20) the string is pulled onto the spike's tip:
    # two segments of sqrt(2**2 + 10**2) each.
    path = along_wall(SPIKED, np.array([10.0, 0.0]), np.array([10.0, 20.0]), _grown(SPIKED))
    assert path.tolist() == [[10, 0], [8, 10], [10, 20]]
    assert path_length(path) == pytest.approx(2 * math.sqrt(104))
    # The other way round, the same path reversed.
    back = along_wall(SPIKED, np.array([10.0, 20.0]), np.array([10.0, 0.0]), _grown(SPIKED))
    assert back.tolist() == [[10, 20], [8, 10], [10, 0]]


def test_the_string_along_a_wall_is_straight_past_a_dent_away_from_the_strip():
    dented = shapely.Polygon([(0, 0), (10, 0), (10, 8), (12, 10), (10, 12), (10, 20), (0, 20)])
    path = along_wall(dented, np.array([10.0, 0.0]), np.array([10.0, 20.0]), _grown(dented))
    assert path.tolist() == [[10, 0], [10, 20]]


def test_the_string_starts_on_an_edge_and_refuses_points_off_the_ring():
    # (10, 4) lies on the wall's first edge: the string from there to the spike's tip and on.
    path = along_wall(SPIKED, np.array([10.0, 4.0]), np.array([10.0, 20.0]), _grown(SPIKED))
    assert path.tolist() == [[10, 4], [8, 10], [10, 20]]
    assert along_wall(SPIKED, np.array([5.0, 5.0]), np.array([10.0, 20.0]),
                      _grown(SPIKED)) is None


def test_a_string_that_would_cross_a_zone_is_refused():
    # A zone 0.4 m wide on the segment from (10, 0) to the spike's tip (x 9.2 at y 4).
    zoned = SPIKED.difference(box(9.0, 3.8, 9.4, 4.6))
    assert along_wall(zoned, np.array([10.0, 0.0]), np.array([10.0, 20.0]), _grown(zoned)) is None


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(6.0, 14.0), min_size=3, max_size=25))
def test_the_string_along_a_noisy_wall_is_the_shortest_path(xs):
    # A strip whose right wall runs through (x_k, y_k), y evenly from 0 to 20: the string
    # between its two right corners is as long as the shortest path over the visibility graph.
    ys = np.linspace(0.0, 20.0, len(xs))
    strip = shapely.Polygon([(0, 0), *zip(xs, ys, strict=True), (0, 20)])
    a, b = np.array([xs[0], 0.0]), np.array([xs[-1], 20.0])
    path = along_wall(strip, a, b, _grown(strip))
    assert path is not None
    assert path.tolist()[0] == a.tolist() and path.tolist()[-1] == b.tolist()
    assert strip.buffer(1e-6).covers(shapely.linestrings(path))
    assert path_length(path) == pytest.approx(visibility_shortest(strip, a, b), abs=1e-6)


def test_paths_from_one_point_are_the_routers_shortest_paths():
    """From (10, 50), west of the block: the straight line where it sees the target, round
    the block's corners otherwise (to (90, 50): 2 * 30 * sqrt(2) + 20, as above), each as
    long as the router's own search finds and inside the domain."""
    router = Router(SQUARE)
    a = np.array([10.0, 50.0])
    tree = router.paths_from(a)
    assert tree.path(np.array([30.0, 90.0])).tolist() == [[10, 50], [30, 90]]
    assert path_length(tree.path(np.array([90.0, 50.0]))) == pytest.approx(
        60 * math.sqrt(2) + 20)
    for x, y in itertools.product(range(5, 100, 10), repeat=2):
        b = np.array([float(x), float(y)])
        if not SQUARE.covers(shapely.Point(b)):
            continue
        found = tree.path(b)
        assert path_length(found) == pytest.approx(path_length(router.path(a, b)), abs=1e-9)
        assert found[0].tolist() == a.tolist() and found[-1].tolist() == b.tolist()
        assert SQUARE.buffer(1e-6).covers(shapely.linestrings(found))


def test_paths_from_one_point_do_not_reach_another_piece():
    apart = MultiPolygon([box(0, 0, 10, 10).difference(box(4, 4, 6, 6)), box(20, 0, 30, 10)])
    assert Router(apart).paths_from(np.array([1.0, 5.0])).path(np.array([25.0, 5.0])) is None


def test_a_line_touches_the_wall_where_both_neighbours_are_on_one_side():
    # A reflex vertex at the origin whose wall runs to (-1, 1) and (1, 1).
    v, before, after = np.zeros(2), np.array([-1.0, 1.0]), np.array([1.0, 1.0])
    up, along, level = np.array([0.0, 5.0]), np.array([5.0, 5.0]), np.array([5.0, 0.0])
    assert not tangent(v, before, after, up)  # between the two: it crosses the corner
    assert tangent(v, before, after, along)  # along the wall's edge to (1, 1)
    assert tangent(v, before, after, level)  # both neighbours above it
    assert tangent(v, before, after, -level)


def test_an_end_outside_the_domain_has_no_path():
    assert Router(SQUARE).path(np.array([-5.0, 50.0]), np.array([90.0, 50.0])) is None


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(15, 85), st.floats(15, 85), st.floats(4, 20)),
                min_size=1, max_size=5),
       st.tuples(st.floats(1, 99), st.floats(1, 99)), st.tuples(st.floats(1, 99),
                                                                st.floats(1, 99)))
def test_the_search_over_tangent_segments_finds_the_shortest_path(blocks, a, b):
    # Square blocks in a 100 m square (the router searches over their reflex corners, only
    # along segments that touch the wall at both ends): as long as the oracle's Dijkstra
    # over every segment between any two vertices.
    holes = shapely.union_all([box(x - w / 2, y - w / 2, x + w / 2, y + w / 2)
                               for x, y, w in blocks])
    area = box(0, 0, 100, 100).difference(holes)
    a, b = np.array(a), np.array(b)
    assume(isinstance(area, shapely.Polygon) and area.contains(shapely.points([a, b])).all())
    path = Router(MultiPolygon([area])).path(a, b)
    assert path is not None and area.buffer(1e-6).covers(shapely.linestrings(path))
    assert path_length(path) == pytest.approx(visibility_shortest(area, a, b), abs=1e-6)

"""The wavefront's topology changes (boustro.skeleton.topology), seen in the offsets they leave,
worked by hand: edge events meeting at one point, simultaneous ones, a region splitting in two,
a strip retracting, a hole's ring joining the outer ring, holes sorted to their outer rings."""

from __future__ import annotations

import math

import pytest
import shapely
from shapely.geometry import MultiPolygon, Polygon, box
from skeleton_shapes import area_at, between_mitre_and_round, needle_notch, regions  # noqa: F401

from boustro.skeleton import (
    straight_skeleton,
    wavefront_area,
)


def test_square():
    # Side 10: at d the square has side 10 - 2d, and vanishes at d = 5 (all four edge events
    # at the centre at once).
    sk = straight_skeleton(box(0, 0, 10, 10))
    assert wavefront_area(sk, 1).area == pytest.approx(64.0)
    assert wavefront_area(sk, 4.9).area == pytest.approx(0.04)
    assert wavefront_area(sk, 5.0).is_empty
    assert sk.node_times.max() == pytest.approx(5.0)


def test_rectangle_simultaneous_edge_events():
    # 20 x 10: (20 - 2d)(10 - 2d); both short edges collapse at d = 5 together.
    sk = straight_skeleton(box(0, 0, 20, 10))
    assert wavefront_area(sk, 2).area == pytest.approx(16 * 6)
    assert wavefront_area(sk, 5.0).is_empty
    assert sk.node_times.max() == pytest.approx(5.0)


def test_equilateral_triangle_all_events_at_one_point():
    s = 10.0
    tri = Polygon([(0, 0), (s, 0), (s / 2, s * math.sqrt(3) / 2)])
    r = s / (2 * math.sqrt(3))  # inradius: every event at the incentre at t = r
    sk = straight_skeleton(tri)
    assert sk.node_times.max() == pytest.approx(r)
    # Offset triangle has inradius r - d: area 3 sqrt(3) (r - d)^2.
    assert wavefront_area(sk, 1.0).area == pytest.approx(3 * math.sqrt(3) * (r - 1) ** 2)
    assert wavefront_area(sk, r + 1e-6).is_empty


def test_region_that_splits_into_two():
    # Two 20 x 20 squares joined by a 6 m wide bridge: at d = 4 the bridge is gone.
    shape = shapely.union_all([box(0, 0, 20, 20), box(20, 7, 40, 13), box(40, 0, 60, 20)])
    off = wavefront_area(straight_skeleton(shape), 4)
    assert len(off.geoms) == 2
    assert off.area == pytest.approx(2 * 12 * 12)


def test_two_parallel_edges_that_meet():
    # A 4 m wide strip with a 30 x 30 block: the strip's long edges meet at d = 2 and the
    # strip retracts at once; the block goes on.
    shape = shapely.union_all([box(0, 0, 30, 30), box(30, 13, 80, 17)])
    sk = straight_skeleton(shape)
    assert wavefront_area(sk, 2.5).area == pytest.approx(25 * 25)
    assert wavefront_area(sk, 1.0).area == pytest.approx(28 * 28 + 50 * 2, rel=1e-9)


def test_hole_whose_offset_merges_with_the_boundary():
    # Hole 4 m from the boundary: at d = 3 the two wavefronts have met (split events join the
    # hole's ring to the outer ring).
    shape = box(0, 0, 100, 100).difference(box(4, 40, 30, 60))
    sk = straight_skeleton(shape)
    off = wavefront_area(sk, 3)
    expect = shape.buffer(-3, join_style="mitre")
    assert off.symmetric_difference(expect).area < 1e-6
    assert len(off.interiors) == 0 if off.geom_type == "Polygon" else True


def test_each_hole_goes_to_the_smallest_outer_ring_that_holds_it():
    # A 100 m frame round a 80 m hole, and in the hole an island of 40 m round a 10 m pond
    # (MultiPolygon). At 2 m: the frame 96 round a hole of 84, the island 36 round one of 14:
    # 96^2 - 84^2 + 36^2 - 14^2 = 2160 + 1100. The pond's ring lies inside both outer rings;
    # it belongs to the island's.
    frame = Polygon(box(0, 0, 100, 100).exterior.coords, [box(10, 10, 90, 90).exterior.coords])
    island = Polygon(box(30, 30, 70, 70).exterior.coords, [box(45, 45, 55, 55).exterior.coords])
    off = wavefront_area(straight_skeleton(MultiPolygon([frame, island])), 2)
    assert off.is_valid and len(off.geoms) == 2
    assert off.area == pytest.approx(2160 + 1100)
    small = min(off.geoms, key=lambda g: g.area)
    assert len(small.interiors) == 1 and Polygon(small.interiors[0]).area == pytest.approx(196)

"""Where rows meet the free space (boustro.decompose.intervals), worked by hand."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import Polygon, box

from boustro.decompose import row_intervals


def test_row_intervals_in_any_order_of_heights():
    space = Polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    assert [iv.tolist() for iv in row_intervals(space, np.array([7.0, 2.0]), 1e-9)] == [
        [[0, 10]], [[0, 10]]]


def test_a_row_along_a_zone_edge_runs_along_it():
    # The zone's bottom edge is at y = 15: the closed free space holds the whole row there.
    space = box(0, 0, 100, 40).difference(box(40, 15, 60, 30))
    (iv15, iv25) = row_intervals(space, np.array([15.0, 25.0]), 1e-9)
    assert iv15.tolist() == [[0, 100]]
    assert iv25.tolist() == [[0, 40], [60, 100]]


def test_widths_and_bands_worked_by_hand():
    """A 100 x 40 field less a 20 m zone from y = 15 to 30: rows at 10 and 20 are 100 and
    80 m wide; the band between 12 and 18 is 100 x 6 less the zone's 20 x 3."""
    from boustro.decompose import band, row_widths

    space = box(0, 0, 100, 40).difference(box(40, 15, 60, 30))
    assert row_widths(space, np.array([10.0, 20.0])).tolist() == pytest.approx([100, 80])
    assert band(space, 12.0, 18.0).area == pytest.approx(600 - 60)
    assert band(space, 12.0, 18.0, 0.0, 50.0).area == pytest.approx(300 - 30)


def test_a_strip_whose_ring_meets_its_row_at_a_vertex_is_valid():
    # A piece of star_ponds' free space digitised at sigma 2 m, swept at 81 degrees, with a
    # vertex on the row at y1: GEOS's rectangle clip gave the strip below the row a ring that
    # turns back along the row and crosses itself (an 8 mm spike), which the overlay of the
    # cells' territories refused. The strips are valid, and together the space below y1.
    import shapely

    from boustro.decompose.intervals import _strips

    y1 = -115.97352188754572
    space = Polygon([
        (271.861928764208, -119.53768070545075), (271.861928764208, -110.97352188754572),
        (281.861928764208, -110.97352188754572), (281.861928764208, -113.78805836294417),
        (281.4316449956998, -113.6695116189981), (278.69396680393885, -114.4783359775183),
        (277.3553935431758, -115.98187966594037), (276.86192876420813, y1),
        (272.5147108896395, -118.22684830056797)])
    assert not shapely.clip_by_rect(space, 270, -128, 283, y1).is_valid
    below = [p for k, p in _strips(space, np.array([y1])) if k == 0]
    assert below and all(p.is_valid for p in below)
    assert sum(p.area for p in below) == pytest.approx(
        space.intersection(box(270, -128, 283, y1)).area, rel=1e-12)

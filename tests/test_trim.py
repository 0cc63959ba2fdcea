"""Trimming the teeth of digitised rings (boustro.trim): cases worked by hand, and on random
digitised rings the two promises of the module docstring: the result lies inside the input
(so it is safe), and its offset lies within ``depth`` of the input's offset (so it costs
little)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from boustro.trim import trim_teeth, width
from noisy import densify, jitter

SQUARE_WITH_TOOTH = np.array([(0, 0), (10, 0), (10, 10), (6, 10), (5, 12), (4, 10), (0, 10)],
                             float)


def test_width_is_the_chord_at_that_depth():
    # A circle of radius 5 cut 0.25 from its edge: half-chord sqrt(5^2 - 4.75^2) = 1.5612.
    assert width(5, 0.25) == pytest.approx(2 * math.sqrt(25 - 4.75**2))
    assert width(5, 5) == pytest.approx(10)  # cut through the centre: the diameter
    assert width(5, 0) == 0


def test_a_tooth_narrower_than_the_span_is_cut_along_its_base():
    (out,) = trim_teeth([SQUARE_WITH_TOOTH], span=2.5)  # base (6,10)-(4,10): 2 m
    assert out.tolist() == [[0, 0], [10, 0], [10, 10], [6, 10], [4, 10], [0, 10]]


def test_a_tooth_wider_than_the_span_stays():
    ring = SQUARE_WITH_TOOTH
    assert trim_teeth([ring], span=1.9)[0] is ring


def test_a_notch_is_never_filled():
    notch = SQUARE_WITH_TOOTH.copy()
    notch[4] = (5, 8)  # pointing into the area: cutting it would add area
    assert trim_teeth([notch], span=5)[0] is notch


def test_a_tooth_holding_another_ring_stays():
    # A zone (clockwise hole) inside the tooth's triangle (4,10)-(5,12)-(6,10).
    hole = np.array([(4.9, 10.4), (5.0, 10.6), (5.1, 10.4)], float)
    out, h = trim_teeth([SQUARE_WITH_TOOTH, hole], span=2.5)
    assert len(out) == len(SQUARE_WITH_TOOTH) and h is hole


def test_a_ring_keeps_three_vertices():
    tri = np.array([(0, 0), (1, 0), (0.5, 0.8)], float)
    assert trim_teeth([tri], span=10)[0] is tri


def test_teeth_left_by_a_cut_are_cut_in_turn():
    # Two teeth side by side, bases 1.58 m; once both are cut, the vertex between them
    # (5.5, 10.5) is a tooth on a 3 m base, cut in the next round.
    ring = np.array([(0, 0), (10, 0), (10, 10), (7, 10), (6, 11), (5.5, 10.5), (5, 11),
                     (4, 10), (0, 10)], float)
    (out,) = trim_teeth([ring], span=3.5)
    assert out.tolist() == [[0, 0], [10, 0], [10, 10], [7, 10], [4, 10], [0, 10]]


@settings(max_examples=40, deadline=None)
@given(sigma=st.floats(0.2, 2.0), step=st.floats(0.3, 3.0), d=st.floats(2.0, 10.0),
       seed=st.integers(0, 10_000))
def test_trimmed_ring_is_inside_and_its_offset_within_depth(sigma, step, d, seed):
    rng = np.random.default_rng(seed)
    ang = np.linspace(0, 2 * math.pi, 9, endpoint=False)
    corners = np.column_stack([60 * np.cos(ang), 40 * np.sin(ang)])
    ring = jitter(densify(corners, step), sigma, rng)
    original = Polygon(ring)
    if not original.is_valid:
        return  # the noise crossed the ring over itself: not a region
    depth = 0.05 * d
    (out,) = trim_teeth([ring], width(d, depth))
    trimmed = Polygon(out)
    assert trimmed.is_valid
    assert original.buffer(1e-9).covers(trimmed)
    lost = original.buffer(-d, quad_segs=32).difference(
        trimmed.buffer(-d, quad_segs=32).buffer(depth + 1e-3, quad_segs=32))
    assert lost.area <= 1e-6 * original.area

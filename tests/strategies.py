"""Hypothesis strategies for random survey regions (local metres)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st


@st.composite
def star(draw, n_min: int = 3, n_max: int = 40, r_min: float = 40.0, r_max: float = 200.0):
    """A star-shaped simple polygon around the origin (counter-clockwise)."""
    n = draw(st.integers(n_min, n_max))
    angles = np.sort(np.array(draw(st.lists(st.floats(0, 2 * math.pi, allow_nan=False),
                                            min_size=n, max_size=n, unique=True))))
    radii = np.array(draw(st.lists(st.floats(r_min, r_max), min_size=n, max_size=n)))
    pts = np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])
    return pts


@st.composite
def comb(draw):
    """A comb: a base with k prongs of random widths and heights."""
    k = draw(st.integers(1, 6))
    widths = draw(st.lists(st.floats(5, 40), min_size=k, max_size=k))
    gaps = draw(st.lists(st.floats(5, 40), min_size=k - 1, max_size=k - 1))
    heights = draw(st.lists(st.floats(10, 120), min_size=k, max_size=k))
    base = draw(st.floats(5, 40))
    xs = [0.0]
    for i in range(k):
        xs.append(xs[-1] + widths[i])
        if i < k - 1:
            xs.append(xs[-1] + gaps[i])
    ring = [(0.0, 0.0), (xs[-1], 0.0)]
    for i in reversed(range(k)):
        x0, x1 = xs[2 * i], xs[2 * i + 1]
        ring += [(x1, base + heights[i]), (x0, base + heights[i])]
        if i:
            ring += [(x0, base), (xs[2 * i - 1], base)]
    return np.array(ring)


@st.composite
def zones(draw, outer: np.ndarray, max_zones: int = 6):
    """Random convex quadrilateral or rectangular zones near the outer ring's centre."""
    cx, cy = outer.mean(axis=0)
    span = float(np.ptp(outer, axis=0).max())
    out = []
    for _ in range(draw(st.integers(0, max_zones))):
        x = cx + draw(st.floats(-0.4, 0.4)) * span
        y = cy + draw(st.floats(-0.4, 0.4)) * span
        w = draw(st.floats(0.02, 0.2)) * span
        h = draw(st.floats(0.02, 0.2)) * span
        rot = draw(st.floats(0, math.pi))
        c, s = math.cos(rot), math.sin(rot)
        corners = np.array([(-w, -h), (w, -h), (w, h), (-w, h)]) / 2
        out.append(corners @ np.array([[c, s], [-s, c]]) + (x, y))
    return out


@st.composite
def survey(draw):
    """(outer ring, zones, spacing, margin, angle)."""
    outer = draw(st.one_of(star(), comb()))
    zs = draw(zones(outer))
    spacing = draw(st.floats(2.0, 30.0))
    margin = draw(st.floats(0.0, 10.0))
    angle = draw(st.one_of(st.none(), st.floats(0, 180), st.sampled_from([0.0, 90.0, 45.0])))
    return outer, zs, spacing, margin, angle

"""Digitised boundaries plan as well as the clean shapes they trace.

Each shape of ``noisy.SHAPES`` is planned clean, then digitised (one vertex per 2 m, Gaussian
noise along the normal, fixed seed) and planned at the clean plan's angle and settings; the
issue's bounds: for sigma up to 1 m, path length at most 1.03x and legs at most 1.05x the clean
plan's; for 2 m, 1.05x and 1.10x; coverage at least 99 % and every margin kept throughout.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, MultiLineString

import boustro
from boustro.formats import read_rings
from boustro.region import prepare_region
from conftest import shared
from noisy import SHAPES, digitise, rect

#: (shape, sigmas) run here; circle_2km and the sigma-2 m runs of the others are in
#: bench/noise.py (seconds each).
RUNS = [("star_ponds", (0.25, 0.5, 1.0)), ("l_two_zones", (0.25, 0.5, 1.0)),
        ("square_zone_grid", (0.5, 1.0)), ("comb", (0.5, 1.0, 2.0))]


def _safe(p: boustro.Plan) -> None:
    """Every margin kept, by shapely on the plan's own region (not the planner's check)."""
    path = MultiLineString([LineString(q) for q in p.parts])
    assert p.region.outline.buffer(1e-3).covers(path)
    for z in p.region.zones:
        assert shapely.distance(z.polygon, path) >= 5 - 1e-3


@pytest.fixture(scope="module")
def clean_plans():
    out = {}
    for name, _ in RUNS:
        outer, holes, spacing = SHAPES[name]
        region = boustro.region_from_polygon(outer, holes)
        angle = boustro.plan(region, boustro.Settings(spacing, margin=5)).angle
        s = boustro.Settings(spacing, margin=5, angle=angle)
        out[name] = (s, boustro.plan(region, s))
    return out


def surveyed(p: boustro.Plan) -> float:
    """The plan's length less the way back to where it took off: that way depends on which
    corner the last leg ends at (the parity of the leg count), not on how well the legs
    follow a noisy edge."""
    return p.length - sum(pc.length for pc in p.pieces if pc.kind == "home_transit")


@pytest.mark.parametrize(("name", "sigma"), [(n, s) for n, sig in RUNS for s in sig])
def test_noisy_plan_is_as_good_as_the_clean_one(clean_plans, name, sigma):
    s, clean = clean_plans[name]
    outer, holes, _ = SHAPES[name]
    noisy = boustro.plan(digitise(outer, holes, sigma=sigma, seed=7), s)
    length, legs = (1.03, 1.05) if sigma <= 1 else (1.05, 1.10)
    assert surveyed(noisy) <= length * surveyed(clean)
    assert len(noisy.legs) <= legs * len(clean.legs)
    assert noisy.check.coverage >= 0.99
    _safe(noisy)


@pytest.mark.parametrize("sigma", [0.5, 1.0, 2.0])
def test_long_field_with_sheds_digitised(sigma):
    """The clean plan flies a row exactly along the first shed's margin edge; digitised, the
    edge dips across that row and the leg steps off it past the dips (a bridge)."""
    outer, holes, spacing = SHAPES["long_field_sheds"]
    s = boustro.Settings(spacing, margin=5, angle=90)
    clean = boustro.plan(boustro.region_from_polygon(outer, holes), s)
    noisy = boustro.plan(digitise(outer, holes, sigma=sigma, seed=7), s)
    length, legs = (1.03, 1.05) if sigma <= 1 else (1.05, 1.10)
    assert len(noisy.legs) <= legs * len(clean.legs)
    assert surveyed(noisy) <= length * surveyed(clean)
    assert noisy.check.coverage >= 0.99
    _safe(noisy)


def _circle(n: int, noise: float) -> boustro.Region:
    """bench/scaling.py's field: radius 1 km, ``n`` vertices, radial noise of ``noise``
    (a fraction of the radius: 0.002 is sigma 2 m), seed 0."""
    rng = np.random.default_rng(0)
    ang = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 1000 * (1 + noise * rng.standard_normal(n))
    return boustro.region_from_polygon(np.column_stack([r * np.cos(ang), r * np.sin(ang)]))


def test_dense_noisy_circle_flies_the_smooth_circles_legs():
    # 10,000 vertices 0.6 m apart with 2 m of noise: a saw blade, where every tooth used to
    # cut rows (261 legs against 100). The teeth are trimmed, the notches bevelled.
    s = boustro.Settings(20, margin=5, angle=0)
    smooth = boustro.plan(_circle(10_000, 0.0), s)
    noisy = boustro.plan(_circle(10_000, 0.002), s)
    assert len(noisy.legs) <= 1.05 * len(smooth.legs)
    assert noisy.check.coverage >= 0.99
    assert noisy.check.min_boundary_clearance >= 5 - 1e-3


@pytest.mark.parametrize("angle", [0, 37, 90, 123])
def test_real_field_plans_like_its_simplified_trace(angle):
    """ee_field_130 (a real digitised field, 3 holes) against the same field simplified to
    1 m (Douglas-Peucker): as many legs within 5 %, as long within 3 %."""
    region, _ = prepare_region(read_rings(shared("reference", "fields", "ee_field_130.wkt")))
    poly = region.survey_area.geoms[0]
    trace = poly.simplify(1.0)
    simple = boustro.region_from_polygon(np.asarray(trace.exterior.coords)[:-1],
                                         [np.asarray(h.coords)[:-1] for h in trace.interiors])
    s = boustro.Settings(10, margin=5, angle=angle)
    real, smooth = boustro.plan(region, s), boustro.plan(simple, s)
    assert len(real.legs) <= 1.05 * len(smooth.legs)
    assert surveyed(real) <= 1.03 * surveyed(smooth)
    # The legs (camera on) cover as much as on the trace, within half a point (both 98-99 %:
    # the connections, which fly with the camera off, covered the rest).
    assert real.check.coverage >= smooth.check.coverage - 0.005
    _safe(real)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(w=st.floats(120, 400), h=st.floats(80, 250), sigma=st.floats(0.25, 1.0),
       zx=st.floats(0.2, 0.6), zy=st.floats(0.2, 0.6), seed=st.integers(0, 10_000))
def test_random_noisy_fields_are_safe_and_close_to_clean(w, h, sigma, zx, zy, seed):
    outer = rect(0, 0, w, h)
    zone = rect(zx * w, zy * h, zx * w + 30, zy * h + 25)
    s = boustro.Settings(10, margin=5, angle=90)
    clean = boustro.plan(boustro.region_from_polygon(outer, [zone]), s)
    noisy = boustro.plan(digitise(outer, [zone], sigma=sigma, seed=seed), s)
    _safe(noisy)
    assert noisy.check.ok and noisy.check.coverage >= 0.985
    assert len(noisy.legs) <= 1.1 * len(clean.legs) + 1


def test_a_bridged_leg_is_flown_as_one_pass_with_the_camera_on():
    """The digitised long field's row along the first shed's margin is one leg that steps off
    its line (a bridge): its points are on the flown path, every one inside the free space,
    and the mission flies them between the leg's start and end with the camera on."""
    from boustro.mission import MissionSettings, mission_items

    outer, holes, spacing = SHAPES["long_field_sheds"]
    p = boustro.plan(digitise(outer, holes, sigma=0.5, seed=7),
                     boustro.Settings(spacing, margin=5, angle=90))
    bridged = [leg for leg in p.legs if leg.via]
    assert bridged
    leg = bridged[0]
    assert abs(leg.start[1] - leg.end[1]) < 1e-6  # both ends on the row
    # No step deeper than BRIDGE spacings off the row.
    assert max(abs(y - leg.start[1]) for _, y in leg.via) <= 3 / 8 * spacing + 1e-9
    assert p.free_space.buffer(1e-3).covers(leg.line)
    assert leg.length > abs(leg.end[0] - leg.start[0])
    (items,) = mission_items(p, MissionSettings(trigger_distance=10.0))
    kinds = [(it.kind, it.leg) for it in items if it.leg == leg.index]
    assert [k for k, _ in kinds] == (["leg_start", "trigger_on"] + ["leg_via"] * len(leg.via)
                                     + ["leg_end", "trigger_off"])
    _safe(p)


def test_a_bridge_under_a_real_margin_is_flown_only_if_quicker():
    """On the clean long field at 90 degrees the row at y = 17 is 2 m inside the second shed's
    margin (y 15-45): a bridge of 3/8 spacing steps under it, and the cells it joins fly
    longer than the two legs did. The planner plans shallower bridges and none as well and
    flies the clean field as it was: 10 rows, 18 legs (1 + 2 + 2 + 3 + 3 + 2 + 2 + 1 + 1 + 1,
    one more per shed a row crosses), no leg off its row."""
    from boustro.decompose import rows_of
    from boustro.frame import SweepFrame
    from boustro.planner import spaces_for

    outer, holes, spacing = SHAPES["long_field_sheds"]
    region = boustro.region_from_polygon(outer, holes)
    s = boustro.Settings(spacing, margin=5, angle=90)
    free = SweepFrame(90.0).geom_to_sweep(spaces_for(region, s).free)
    ys = np.arange(9.0, 82.0, 8.0)
    bridges = rows_of(free, ys, spacing).bridges
    assert any(y == 17 for y, _, _ in bridges)  # the bridge under the shed is there to be had
    p = boustro.plan(region, s)
    assert len(p.legs) == 18
    assert not any(leg.via for leg in p.legs)

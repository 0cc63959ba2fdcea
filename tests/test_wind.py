"""Wind triangle and flight-time model, with answers worked by hand; the angle choice."""

from __future__ import annotations

import math

import numpy as np
import pytest

import boustro
from boustro.angle import choose_angle, explain
from boustro.errors import InvalidSettings
from boustro.wind import (
    Vehicle,
    Wind,
    bend_times,
    corner_times,
    flight_time,
    ground_speed,
    path_time,
    profile_time,
    rest_to_rest,
    rounded,
    u_turn_length,
)
from conftest import rect, region

NORTH = np.array([[0.0, 1.0]])
EAST = np.array([[1.0, 0.0]])


def crab_angle(track: np.ndarray, wind: np.ndarray, airspeed: float) -> np.ndarray:
    """Angle (degrees) between heading and track: positive when the nose points left of the
    track (into a wind from the left)."""
    track = np.atleast_2d(track)
    cross = track[:, 0] * wind[1] - track[:, 1] * wind[0]
    return np.degrees(np.arcsin(np.clip(-cross / airspeed, -1, 1)))



def test_wind_vector_blows_away_from_its_direction():
    # A wind from the north blows towards the south.
    assert Wind(5, 0).vector() == pytest.approx([0, -5])
    assert Wind(5, 90).vector() == pytest.approx([-5, 0])


def test_ground_speed_head_tail_and_cross_wind():
    w = Wind(5, 0).vector()  # from the north
    assert ground_speed(NORTH, w, 15)[0] == pytest.approx(10.0)  # head wind: 15 - 5
    assert ground_speed(-NORTH, w, 15)[0] == pytest.approx(20.0)  # tail wind: 15 + 5
    assert ground_speed(EAST, w, 15)[0] == pytest.approx(math.sqrt(15**2 - 5**2))  # 14.142


def test_crab_angle():
    w = Wind(5, 0).vector()
    # Flying east with the wind from the north (the left): nose turned left by asin(5/15).
    assert crab_angle(EAST, w, 15)[0] == pytest.approx(math.degrees(math.asin(1 / 3)))
    assert crab_angle(NORTH, w, 15)[0] == pytest.approx(0.0)


@pytest.mark.parametrize(("r", "along", "across"), [(0.5, 1.333, 1.155), (0.3, 1.099, 1.048)])
def test_pair_time_ratios(r, along, across):
    # A pair of legs of length L at airspeed V: into and with the wind takes
    # L/(V(1-r)) + L/(V(1+r)) = (2L/V) / (1 - r^2); across it (2L/V) / sqrt(1 - r^2).
    v = 10.0
    w = Wind(r * v, 0).vector()
    t_along = 1 / ground_speed(NORTH, w, v)[0] + 1 / ground_speed(-NORTH, w, v)[0]
    t_across = 1 / ground_speed(EAST, w, v)[0] + 1 / ground_speed(-EAST, w, v)[0]
    assert t_along / (2 / v) == pytest.approx(along, abs=5e-4)
    assert t_across / (2 / v) == pytest.approx(across, abs=5e-4)


def test_wind_equal_to_airspeed_is_refused():
    p = boustro.plan(region(rect(0, 0, 100, 60)), boustro.Settings(10, margin=5, angle=0))
    with pytest.raises(InvalidSettings, match="too strong") as e:
        flight_time(p, Wind(12, 0), Vehicle(12))
    assert "wind_speed" in str(e.value)


def test_rest_to_rest_segments_by_hand():
    # 5 m/s, 2.5 m/s^2, 1 m/s^3: a^2 / j = 6.25 >= 5, so speeding up is the jerk alone,
    # 2 sqrt(5) s over 5 sqrt(5) m; 100 m: 4 sqrt(5) + (100 - 10 sqrt(5)) / 5 s.
    t, ramp = rest_to_rest(np.array([100.0, 10.0]), np.array([5.0, 5.0]), 2.5, 1.0)
    assert t[0] == pytest.approx(4 * math.sqrt(5) + (100 - 10 * math.sqrt(5)) / 5)
    assert ramp[0] == pytest.approx(2 * math.sqrt(5))
    # 10 m never reaches 5 m/s: it peaks at v^1.5 = 5 (v = 5^(2/3)), 2 sqrt(v) s each way.
    assert t[1] == pytest.approx(4 * math.sqrt(5 ** (2 / 3)))
    # 10 m/s: past a^2 / j, so v / a + a / j = 6.5 s over 32.5 m; 100 m: 13 + 35 / 10 s.
    t, ramp = rest_to_rest(np.array([100.0]), np.array([10.0]), 2.5, 1.0)
    assert (t[0], ramp[0]) == pytest.approx((16.5, 6.5))


def test_snap_limited_ramps_by_hand():
    # Jerk ramps of tj = 0.3 s: a pulse of acceleration of D s peaks at j (D - tj), so 5 m/s
    # (the jerk alone) takes 2 D with D^2 - 0.3 D = 5, D = (0.3 + sqrt(20.09)) / 2; 100 m:
    # 100 / 5 + 2 D. 10 m/s is past a^2 / j: 10 / 2.5 + 2.5 + 0.3 = 6.8 s; 100 m: 10 + 6.8.
    d = (0.3 + math.sqrt(20.09)) / 2
    t, ramp = rest_to_rest(np.array([100.0]), np.array([5.0]), 2.5, 1.0, 0.3)
    assert (t[0], ramp[0]) == pytest.approx((20 + 2 * d, 2 * d))
    t, ramp = rest_to_rest(np.array([100.0]), np.array([10.0]), 2.5, 1.0, 0.3)
    assert (t[0], ramp[0]) == pytest.approx((16.8, 6.8))
    # 5 m never reaches 5 m/s: it peaks at v = j (D - tj) D where v 2 D = 5 m, i.e.
    # 2 D^2 (D - 0.3) = 5: 4.99959 at D = 1.4649, 5.00070 at 1.4650, so D = 1.46494 to
    # 1e-5, and the whole of it is 4 D.
    t, _ = rest_to_rest(np.array([5.0]), np.array([5.0]), 2.5, 1.0, 0.3)
    assert t[0] == pytest.approx(4 * 1.46494, abs=1e-4)
    # Straight on, a waypoint still costs nothing: the overlap is stretched with the ramps.
    veh = Vehicle(5.0, acceleration=2.5, jerk=1.0, jerk_time=0.3)
    two = path_time(np.array([[0, 0], [100, 0], [200, 0]], float), Wind(), veh)
    assert two == pytest.approx(path_time(np.array([[0, 0], [200, 0]], float), Wind(), veh))
    assert two == pytest.approx(40 + 2 * d)


def test_waypoints_overlap_by_hand():
    # Two 100 m segments at 5 m/s: each 4 sqrt(5) + (100 - 10 sqrt(5)) / 5 s. Straight on,
    # the second speeds up while the first slows down (2 sqrt(5) s): no loss over one 200 m
    # segment. At a right angle the corner midway through that overlap would lie
    # sqrt(2) * S(sqrt(5)) = sqrt(2) * 5^1.5 / 6 = 2.64 m from the waypoint, more than
    # WPNAV_RADIUS (2 m): the overlap shrinks to 2 x with sqrt(2) x^3 / 6 = 2. (Constant
    # jerk: no snap limit.)
    veh = Vehicle(5.0, acceleration=2.5, jerk=1.0, wp_radius=2.0, jerk_time=0.0)
    one = 4 * math.sqrt(5) + (100 - 10 * math.sqrt(5)) / 5
    straight = path_time(np.array([[0, 0], [100, 0], [200, 0]], float), Wind(), veh)
    assert straight == pytest.approx(2 * one - 2 * math.sqrt(5))
    assert straight == pytest.approx(path_time(np.array([[0, 0], [200, 0]], float), Wind(),
                                               veh))
    x = (12 / math.sqrt(2)) ** (1 / 3)
    right = path_time(np.array([[0, 0], [100, 0], [100, 100]], float), Wind(), veh)
    assert right == pytest.approx(2 * one - 2 * x)
    # The corner is flown inside the waypoint, 2 m from it at the overlap's middle.
    from shapely.geometry import LineString, Point

    curve = rounded(np.array([[0, 0], [100, 0], [100, 100]], float), Wind(), veh)
    assert LineString(curve).distance(Point(100, 0)) == pytest.approx(2.0, abs=0.01)


def test_calm_air_time_of_a_rectangle():
    # 10 m/s, 2.5 m/s^2, 1 m/s^3: 11 legs of 190 m (13 + 125 / 10 = 25.5 s each, ramps 6.5
    # s), 10 connections of 10 m (peak 5^(2/3) m/s, 4 sqrt(5^(2/3)) s, ramps half that) and
    # the way back from the far corner, hypot(190, 100) m (13 + (L - 65) / 10 s). At each of
    # the 20 right angles the overlap is the connection's ramp (its corner 1.18 m from the
    # waypoint); off the last leg onto the way back, the corner would lie 11 m out, so the
    # overlap is 2 x with x^3 / 6 |u_out - u_in| = 2 (WPNAV_RADIUS).
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5, angle=90))
    ft = flight_time(p, Wind(), Vehicle(10, acceleration=2.5, jerk_time=0.0))
    back = math.hypot(190, 100)
    conn = 4 * math.sqrt(5 ** (2 / 3))
    u_in, u_out = np.array([1.0, 0.0]), -np.array([190, 100]) / back
    x = (12 / np.hypot(*(u_out - u_in))) ** (1 / 3)
    total = 11 * 25.5 + 10 * conn + 13 + (back - 65) / 10 - 20 * conn / 2 - 2 * x
    assert ft.legs == pytest.approx(11 * 19.0, abs=0.01)
    assert ft.connections == pytest.approx(10 * 1.0, abs=0.01)
    assert ft.transitions == pytest.approx(back / 10, abs=0.01)
    assert ft.total == pytest.approx(total, abs=0.01)


def test_u_turn_lengths():
    r = 20.0
    assert u_turn_length(60, r) == pytest.approx(math.pi * r + 20)  # two quarters + 20 m
    assert u_turn_length(40, r) == pytest.approx(math.pi * r)  # a half circle
    assert u_turn_length(0, r) == pytest.approx(7 * math.pi * r / 3)  # the full omega turn


def test_auto_on_a_square_in_strong_wind_flies_across_it():
    sq = region(rect(0, 0, 300, 300))
    wind, veh = Wind(9, 0), Vehicle(15)
    ch = choose_angle(sq, boustro.Settings(20, margin=5), wind, veh, table=True)
    heading = ch.plan.angle
    assert min(abs(heading - 90), abs(heading - 270)) < 3  # legs east-west, across the wind
    text = explain(ch, wind, veh)
    assert "across wind (method)" in text and "chosen because" in text
    along = next(c for c in ch.rows if c.label == "along wind")
    assert ch.time.total < along.time


def test_auto_on_a_long_thin_field_in_light_wind_keeps_the_long_legs():
    thin = region(rect(0, 0, 60, 1000))  # long side north-south
    wind, veh = Wind(2, 0), Vehicle(12)  # light wind from the north
    ch = choose_angle(thin, boustro.Settings(10, margin=5), wind, veh, table=True)
    assert min(ch.plan.angle, 180 - ch.plan.angle) < 3  # legs north-south, along the long side
    rule = next(c for c in ch.rows if c.label == "across wind (method)")
    assert rule.legs > 5 * len(ch.plan.legs)
    assert "fewer turns" in explain(ch, wind, veh)


def test_fixed_wing_time_grows_with_a_tighter_radius_limit():
    p = boustro.plan(region(rect(0, 0, 300, 200)), boustro.Settings(10, margin=5, angle=90))
    loose = flight_time(p, Wind(), Vehicle(18, "fixed-wing", turn_radius=5)).total
    tight = flight_time(p, Wind(), Vehicle(18, "fixed-wing", turn_radius=60)).total
    assert tight > loose


def test_bend_times_worked_by_hand_and_as_corner_times():
    """5 m/s, 2.5 m/s^2, 1 m/s^3, calm, segments of 100 m (each 2 sqrt(5) s slower than at
    speed, half of it at either end): at a right angle the waypoint's share is the two halves
    less the overlap 2 x (test_waypoints_overlap_by_hand); straight on, none; ``counted``
    leaves out the half of a side priced by a path_time of its own. Every bend as
    :func:`corner_times` prices the same three points, in wind too. (Constant jerk.)"""
    veh = Vehicle(5.0, acceleration=2.5, jerk_time=0.0)
    at = np.zeros((3, 2))
    before = np.array([[-100.0, 0], [-100.0, 0], [-100.0, 0]])
    after = np.array([[0.0, 100], [100.0, 0], [0.0, 100]])
    x = (12 / math.sqrt(2)) ** (1 / 3)
    half = math.sqrt(5)
    got = bend_times(before, at, after, Wind(0, 0), veh)
    assert got.tolist() == pytest.approx([2 * half - 2 * x, 0.0, 2 * half - 2 * x])
    assert bend_times(before, at, after, Wind(0, 0), veh, counted="before")[0] == \
        pytest.approx(half - 2 * x)
    rng = np.random.default_rng(3)
    pts = rng.uniform(-50, 50, (20, 3, 2))
    for wind in (Wind(0, 0), Wind(4, 230)):
        got = bend_times(pts[:, 0], pts[:, 1], pts[:, 2], wind, veh, north=7.0)
        want = [corner_times(p, wind, veh, north=7.0)[1] for p in pts]
        assert got == pytest.approx(want, rel=1e-12)
    assert not bend_times(before, at, after, Wind(0, 0), Vehicle(20.0, "fixed-wing")).any()


def test_sloping_segments_are_flown_within_the_vertical_limits_by_hand():
    """100 m across rising 66 m, 119.8 m along (ArduCopter: 2.5 m/s up, 1.5 m/s down,
    1 m/s^2 vertically, jerk 1 m/s^3 in 0.3 s ramps, all along the segment in space): its
    speed is the least of 5 / cos and 2.5 / sin, its acceleration of 2.5 / cos and 1 / sin
    (cos = 100 / L, sin = 66 / L). Up: 4.54 m/s and 1.82 m/s^2, past a^2 / j (the jerk alone
    would peak at j (D - tj) = 1.99 > 1.82), so speeding up takes v / a + a / j + tj. Down:
    1.5 / sin = 2.72 m/s, the jerk alone (D = (0.3 + sqrt(0.09 + 4 v)) / 2, peaking at 1.55
    <= 1.82), 2 D. Level, it is the path's time."""
    veh = Vehicle(5.0)
    up = np.array([[0.0, 0, 0], [100, 0, 66]])
    kw = {"climb_rate": 2.5, "descent_rate": 1.5, "climb_accel": 1.0}
    length = math.hypot(100, 66)
    cos, sin = 100 / length, 66 / length
    v, a = min(5 / cos, 2.5 / sin), min(2.5 / cos, 1 / sin)
    assert (v, a) == pytest.approx((4.539, 1.8155), abs=1e-3)
    assert profile_time(up, Wind(), veh, **kw) == pytest.approx(length / v + v / a + a + 0.3)
    v = 1.5 / sin
    d = (0.3 + math.sqrt(0.09 + 4 * v)) / 2
    assert d - 0.3 <= min(2.5 / cos, 1 / sin)
    assert profile_time(up[::-1], Wind(), veh, **kw) == pytest.approx(length / v + 2 * d)
    flat = np.array([[0.0, 0, 10], [100, 0, 10], [100, 50, 10]])
    assert profile_time(flat, Wind(), veh, **kw) == pytest.approx(
        path_time(flat[:, :2], Wind(), veh))

"""Fixed-wing turns: the flyable path between two straight runs, as arcs of at least the turn
radius joined by straight lines (Dubins paths), inside a given space.

A *pose* is a point and a heading (radians, counter-clockwise from +x, in the planning frame's
metres). Between two poses the shortest path whose curvature never exceeds ``1 / r`` is one of
six words of arcs (L, R) and a straight (S): LSL, RSR, LSR, RSL, LRL, RLR (Dubins, 1957).
:func:`dubins_paths` builds every word that exists, by construction from the turning circles
(tangent lines for CSC, a third circle for CCC), shortest first; :func:`turn` takes the first
that lies in the space. Arcs are cut into pieces of at most :data:`STEP`, so no vertex of the
polyline turns by more than that.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import shapely

from .errors import InfeasiblePlan
from .geometry import polyline_length, unrepeated
from .model import Piece

#: Largest turn at one vertex of a discretised arc (radians).
STEP = math.radians(10.0)
#: Shares of the asked climb-out and final approach tried, longest first, where the whole
#: does not fit (in the airspace, clear of every margin).
SHORTER = (1.0, 0.75, 0.5, 0.25)
#: Poses tried for a turn through one pose where no direct turn fits; and, for a turn
#: found longer than DETOUR times its shortest Dubins path, the poses tried again after.
VIA_TRIES = 60
WIDE_TRIES = 150
DETOUR = 1.5


def _centre(p: np.ndarray, h: float, r: float, s: int) -> np.ndarray:
    """Centre of the circle of radius ``r`` turned on from pose (p, h): ``s = 1`` left."""
    return p + r * s * np.array([-math.sin(h), math.cos(h)])


def _sweep(a: float, b: float, s: int) -> float:
    """Angle turned going from heading ``a`` to ``b`` in direction ``s`` (0 to 2 pi)."""
    return ((b - a) * s) % (2 * math.pi)


def _arc(c: np.ndarray, h: float, turn: float, r: float, s: int) -> np.ndarray:
    n = max(1, math.ceil(turn / STEP - 1e-9))
    hs = h + s * turn * np.arange(n + 1) / n
    return c + r * s * np.column_stack([np.sin(hs), -np.cos(hs)])


def dubins_paths(p0, h0: float, p1, h1: float, r: float) -> list[tuple[float, np.ndarray]]:
    """Every Dubins word from pose (p0, h0) to (p1, h1) with radius ``r`` that exists, as
    ``(length, (n, 2) polyline)``, shortest first."""
    return [(length, draw()) for length, draw in _words(p0, h0, p1, h1, r)]


def dubins_length(p0, h0: float, p1, h1: float, r: float) -> float:
    """Length (m) of the shortest Dubins path from (p0, h0) to (p1, h1), obstacles ignored: a
    lower bound on the turn :func:`turn` finds in a space."""
    words = _words(p0, h0, p1, h1, r)
    return words[0][0] if words else math.inf


def dubins_lengths(p0, h0, p1, h1, r: float) -> np.ndarray:
    """:func:`dubins_length` for arrays of poses at once (numpy broadcasting: points
    ``(..., 2)``, headings ``(...)``): the shortest of the six words, ``inf`` where none
    exists. The same construction as :func:`dubins_paths` (turning circles, tangents, a third
    circle), without the polylines."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    h0, h1 = np.asarray(h0, float), np.asarray(h1, float)
    tau = 2 * math.pi
    best = np.full(np.broadcast_shapes(p0.shape[:-1], p1.shape[:-1], h0.shape, h1.shape),
                   np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        for s0 in (1, -1):
            c0 = p0 + r * s0 * np.stack([-np.sin(h0), np.cos(h0)], -1)
            for s1 in (1, -1):
                c1 = p1 + r * s1 * np.stack([-np.sin(h1), np.cos(h1)], -1)
                v = c1 - c0
                dist = np.hypot(v[..., 0], v[..., 1])
                psi = np.arctan2(v[..., 1], v[..., 0])
                if s0 == s1:
                    csc = r * (((psi - h0) * s0) % tau + ((h1 - psi) * s1) % tau) + dist
                    best = np.minimum(best, np.where(dist > 1e-12, csc, np.inf))
                    # CCC: a third circle touching both, on either side of the centres' line
                    rise = np.sqrt(np.maximum(4 * r * r - (dist / 2) ** 2, 0.0))
                    for side in (1, -1):
                        c2 = (c0 + c1) / 2 + side * rise[..., None] * np.stack(
                            [-np.sin(psi), np.cos(psi)], -1)
                        w0 = (c2 - c0) / (2 * r * s0)
                        w1 = (c2 - c1) / (2 * r * s0)
                        phi0 = np.arctan2(w0[..., 0], -w0[..., 1])
                        phi1 = np.arctan2(w1[..., 0], -w1[..., 1])
                        ccc = r * (((phi0 - h0) * s0) % tau + ((phi1 - phi0) * -s0) % tau
                                   + ((h1 - phi1) * s0) % tau)
                        best = np.minimum(best, np.where((dist > 1e-12) & (dist <= 4 * r),
                                                         ccc, np.inf))
                else:
                    phi = psi + np.arcsin(np.clip(2 * r * s0 / dist, -1.0, 1.0))
                    csc = r * (((phi - h0) * s0) % tau + ((h1 - phi) * s1) % tau) + np.sqrt(
                        np.maximum(dist**2 - 4 * r * r, 0.0))
                    best = np.minimum(best, np.where(dist >= 2 * r, csc, np.inf))
    return best


def turn_away(p, h: float, r: float, side: int, on: float | None = None) -> np.ndarray:
    """From pose (p, h): a quarter circle of radius ``r`` to the left (``side = 1``) or right
    (-1) and ``on`` (default ``r``) straight on: where an aircraft turning away from a wall
    ahead flies (reaching ``r`` ahead of ``p``; every turn that leaves the line does at
    least as much of it, to one side)."""
    c = _centre(np.asarray(p, float), h, r, side)
    arc = _arc(c, h, math.pi / 2, r, side)
    out = h + side * math.pi / 2
    on = r if on is None else on
    return np.vstack([arc, arc[-1] + on * np.array([math.cos(out), math.sin(out)])])


def _words(p0, h0: float, p1, h1: float, r: float) -> list[tuple[float, object]]:
    """Each Dubins word that exists as ``(length, draw)``, shortest first; ``draw()`` makes its
    polyline (only for the words a caller tries)."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    out: list[tuple[float, object]] = []
    for s0 in (1, -1):
        c0 = _centre(p0, h0, r, s0)
        for s1 in (1, -1):
            c1 = _centre(p1, h1, r, s1)
            dx, dy = float(c1[0] - c0[0]), float(c1[1] - c0[1])
            dist = math.hypot(dx, dy)
            psi = math.atan2(dy, dx)
            if s0 == s1:
                if dist > 1e-12:
                    out.append(_csc(c0, c1, h0, h1, psi, dist, r, s0, s1))
                if 1e-12 < dist <= 4 * r:
                    out += _ccc(c0, c1, h0, h1, psi, dist, r, s0)
            elif dist >= 2 * r:
                phi = psi + math.asin(max(-1.0, min(1.0, 2 * r * s0 / dist)))
                out.append(_csc(c0, c1, h0, h1, phi, math.sqrt(max(dist**2 - 4 * r * r, 0)),
                                r, s0, s1))
    out.sort(key=lambda t: t[0])
    return out


def _csc(c0, c1, h0, h1, phi, straight, r, s0, s1) -> tuple[float, object]:
    a0 = _sweep(h0, phi, s0)
    a1 = _sweep(phi, h1, s1)
    return r * (a0 + a1) + straight, lambda: np.vstack([_arc(c0, h0, a0, r, s0),
                                                        _arc(c1, phi, a1, r, s1)])


def _ccc(c0, c1, h0, h1, psi, dist, r, s) -> list[tuple[float, object]]:
    out = []
    half = dist / 2
    rise = math.sqrt(max(4 * r * r - half * half, 0.0))
    mid = (c0 + c1) / 2
    normal = np.array([-math.sin(psi), math.cos(psi)])
    for side in (1, -1):
        c2 = mid + side * rise * normal
        m0, m1 = (c0 + c2) / 2, (c1 + c2) / 2
        w0 = (m0 - c0) / (r * s)
        w1 = (m1 - c1) / (r * s)
        phi0 = math.atan2(w0[0], -w0[1])
        phi1 = math.atan2(w1[0], -w1[1])
        a0, a2, a1 = _sweep(h0, phi0, s), _sweep(phi0, phi1, -s), _sweep(phi1, h1, s)
        out.append((r * (a0 + a1 + a2), lambda c2=c2, phi0=phi0, phi1=phi1, a0=a0, a2=a2,
                    a1=a1: np.vstack([_arc(c0, h0, a0, r, s), _arc(c2, phi0, a2, r, -s),
                                      _arc(c1, phi1, a1, r, s)])))
    return out


def turn(p0, h0: float, p1, h1: float, r: float, space) -> np.ndarray | None:
    """The shortest Dubins path from (p0, h0) to (p1, h1) that lies in ``space`` (prepared,
    grown by a slack), or ``None``."""
    for _, draw in _words(p0, h0, p1, h1, r):
        clean = unrepeated(draw(), 1e-6)  # where two pieces meet, arithmetic repeats a vertex
        if len(clean) >= 2 and shapely.covers(space, shapely.linestrings(clean)):
            return clean
    return None


def heading(a, b) -> float:
    """Heading of the direction from ``a`` to ``b`` (radians)."""
    return math.atan2(b[1] - a[1], b[0] - a[0])



def fly_turns(legs, pieces, flight, r: float, space,
              detour=None, approach: float = 0.0,
              toward: float | None = None) -> tuple[list, list, list]:
    """The flight with every change of direction flown as a turn of radius ``r``.

    ``legs``, ``pieces``, ``flight`` as the planner assembles them (local metres; turnaround
    runs as pieces of kind ``"turnaround"`` beside their legs); ``space``: where the aircraft
    may fly (airspace less every zone's margin), prepared and grown by a slack;
    ``detour(a, b)``: a path between points near ``a`` and ``b`` that keeps a turn radius from
    every obstacle (or ``None``). Returns new ``(legs, pieces, flight)``: the legs (trimmed
    where a turn needs room ahead), the runs in and out, and each stretch between two runs
    replaced by a turn (:func:`turn`): direct, through the routed path's corners, or along
    the detour. ``approach`` (m): the take-off from a launch point climbs out straight that
    far before it turns, and the landing at home comes in straight that far; ``toward``
    (radians, the planning frame): the heading they take where it fits (into the wind),
    else the first of the compass points that does. Raises
    :class:`~boustro.errors.InfeasiblePlan` where no turn fits."""
    runs = _runs(legs, pieces, flight)
    _turn_all(runs, r, space, detour, (approach, toward))
    _shorter_detours(runs, r, space)
    out_legs, out_pieces, out_flight = [], [], []

    def add(kind, coords, part):
        if len(coords) >= 2 and polyline_length(coords) > 1e-9:
            out_flight.append(("piece", len(out_pieces)))
            out_pieces.append(Piece(kind, np.asarray(coords), part))

    for run in runs:
        if run.get("drop"):
            continue
        if "in" in run:
            add(run["in"][0], run["in"][1], run["part"])
        add("turnaround", np.array([run["a"], run["leg"].start]), run["part"])
        out_flight.append(("leg", len(out_legs)))
        out_legs.append(replace(run["leg"], index=len(out_legs)))
        add("turnaround", np.array([run["leg"].end, run["b"]]), run["part"])
        if "out" in run:
            add("home_transit", run["out"], run["part"])
    return out_legs, out_pieces, out_flight


def _turn_all(runs: list[dict], r: float, space, detour, straight=(0.0, None)) -> None:
    """Every turn into a run and the way home, in flight order (a turn may shorten the runs on
    both sides). A run no turn reaches, even shortened, is left out (a fixed-wing cannot fly
    lines that close between obstacles; the coverage measured afterwards says what is
    lost), and the next one is tried from the same place."""
    last: int | None = None  # the last run kept in this flight part
    home = None
    for k, run in enumerate(runs):
        if run["before"] is None:
            last = k
            continue
        kind, via, prev = run["before"]
        if prev is None:  # a flight part starts: from home, or from the part's first leg
            home, last = via[0], None
        if last is None:
            toward = heading(home, via[1] if len(via) > 1 else run["a"]) if home is not None \
                else 0.0
            corners = via[1:-1] if prev is None else []
            curve = _any_heading(lambda h, home=home, corners=corners, run=run: _climbed(
                home, h, straight[0], space, lambda p: _through(
                    p, h, corners, run["a"], run["h"], r, space, detour)),
                toward if straight[1] is None else straight[1]) if home is not None else None
        else:
            if last != prev or not np.allclose(via[0], runs[last]["b"], atol=1e-6):
                via = np.vstack([runs[last]["b"], via[1:-1], run["a"]])
            curve = _gap(runs[last], run, via, r, space, detour)
        if curve is None and (home is not None or last is not None):
            run["drop"] = True
            if run["after"] is not None and last is not None:
                runs[last]["after"] = np.array([runs[last]["b"], run["after"][-1]])
            continue
        if curve is not None:
            run["in"] = (kind, curve)
            run["from"] = last
        last = k
    for k, run in enumerate(runs):
        if run["after"] is None or run.get("drop"):
            continue
        home, j = run["after"][-1], k
        while True:  # the way home, from the last run that can reach it
            curve = _way_home(runs[j], r, space, detour, straight)
            if curve is not None:
                runs[j]["out"] = curve
                break
            runs[j]["drop"] = True
            j = next((i for i in range(j - 1, -1, -1) if runs[i]["part"] == run["part"]
                      and not runs[i].get("drop")), -1)
            if j < 0:
                raise _no_turn(run["b"], home, r)
            runs[j]["after"] = np.array([runs[j]["b"], home])
    if all(run.get("drop") for run in runs):
        raise _no_turn(runs[0]["a"], runs[-1]["b"], r)


def _shorter_detours(runs: list[dict], r: float, space) -> None:
    """Each turn between two runs that is not the shortest Dubins path (a detour: more than
    :data:`DETOUR` times that length) searched again through one pose on a grid twice as
    fine with sixteen headings and :data:`WIDE_TRIES` tries, and replaced where that is
    shorter (the first search is coarse, for speed; a detour found there may loop where a
    shorter one goes round)."""
    for run in runs:
        if run.get("drop") or run.get("from") is None or "in" not in run:
            continue
        prev = runs[run["from"]]
        kind, curve = run["in"]
        length = polyline_length(curve)
        if length <= DETOUR * dubins_length(prev["b"], prev["h"], run["a"], run["h"], r):
            continue
        other = by_pose(prev["b"], prev["h"], run["a"], run["h"], r, space, WIDE_TRIES,
                        r / 2, 16)
        if other is not None and polyline_length(other) < length - 1e-6:
            run["in"] = (kind, other)


def _runways(home, h: float, length: float, space, sign: int):
    """The far ends of the straights from ``home`` along ``sign`` times heading ``h`` (1: the
    climb-out, -1: the final approach flown into home) of ``length`` times each of
    :data:`SHORTER` that lie in ``space``, longest first; ``home`` itself for no length."""
    if length <= 0:
        yield home
        return
    for share in SHORTER:
        end = home + sign * share * length * _unit(h)
        if shapely.covers(space, shapely.linestrings([home, end])):
            yield end


def _climbed(home, h: float, length: float, space, onward):
    """From ``home``: ``length`` straight along ``h`` (the climb-out) where that lies in
    ``space`` (else the longest of :data:`SHORTER` of it that does), then
    ``onward(point)``; ``None`` if nothing fits."""
    home = np.asarray(home, float)
    for end in _runways(home, h, length, space, 1):
        rest = onward(end)
        if rest is not None:
            return rest if length <= 0 else np.vstack([home, rest])
    return None


def _way_home(run: dict, r: float, space, detour, straight=(0.0, None)):
    """The turn from the end of the part's last run to a landing at home, the last
    ``straight[0]`` metres straight in (the final approach; heading ``straight[1]`` first
    where given); where none fits, the run's end is shortened (bisection, as for a turn
    between runs) until one does."""
    via = run["after"]
    length, toward = straight
    home = np.asarray(via[-1], float)

    def landing(b, h):
        # The approach as asked, else shorter (before the survey is).
        for start in _runways(home, h, length, space, -1):
            curve = _through(b, run["h"], via[1:-1], start, h, r, space, detour)
            if curve is not None:
                return curve if length <= 0 else np.vstack([curve, home])
        return None

    def attempt(t: float):
        b = run["b"] - t * _unit(run["h"])
        return _any_heading(lambda h: landing(b, h),
                            heading(via[-2], via[-1]) if toward is None else toward)

    curve = attempt(0.0)
    if curve is not None:
        return curve
    hi = _least(attempt, float(np.hypot(*(run["b"] - np.asarray(run["leg"].start)))) - 1.0)
    if hi is None:
        return None
    curve = attempt(hi)
    u = _unit(run["h"])
    run["b"] = run["b"] - hi * u
    run["leg"] = replace(run["leg"], end=tuple(_clip(run, run["leg"].end, u, back=True)))
    return curve


def _least(attempt, room: float) -> float | None:
    """The least shortening in ``[0, room]`` (to a tenth of a metre) for which ``attempt``
    finds a turn, by bisection, or ``None`` when even ``room`` does not."""
    if room <= 0 or attempt(room) is None:
        return None
    lo, hi = 0.0, room
    while hi - lo > 0.1:
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if attempt(mid) is not None else (mid, hi)
    return hi


def _any_heading(attempt, first: float):
    """``attempt(heading)`` for the heading a take-off or a landing at home would take by
    the routed path, else for each of the eight compass directions (a fixed-wing may take
    off and land into any of them): the first that gives a path."""
    for h in [first, *(k * math.pi / 4 for k in range(8))]:
        curve = attempt(h)
        if curve is not None:
            return curve
    return None


def _runs(legs, pieces, flight) -> list[dict]:
    """Each leg with its straight run (``a`` to ``b``, turnaround runs included), what leads
    into it (``before``: kind, routed polyline, index of the run before it in its flight
    part or ``None`` when it comes from home) and, at the end of a part with a launch point,
    the way home (``after``)."""
    runs: list[dict] = []
    lead: list = []
    expect_out = False
    for what, i in flight:
        if what == "piece":
            pc = pieces[i]
            if pc.kind == "turnaround" and expect_out:
                runs[-1]["b"] = np.asarray(pc.coords[-1], float)
            else:
                lead.append(pc)
            expect_out = False
            continue
        leg = legs[i]
        start, end = np.asarray(leg.start, float), np.asarray(leg.end, float)
        prev = runs[-1] if runs else None
        back = [pc for pc in lead if prev is not None and pc.part == prev["part"]
                and pc.part != leg.part]
        mine = [pc for pc in lead if pc.part == leg.part]
        if back:
            prev["after"] = unrepeated(np.vstack([pc.coords for pc in back]), 1e-6)
        run_in = mine[-1] if mine and mine[-1].kind == "turnaround" else None
        gap = [pc for pc in mine if pc is not run_in]
        a = np.asarray(run_in.coords[0], float) if run_in is not None else start
        chained = prev is not None and prev["part"] == leg.part
        before = None
        if gap or chained:
            via = np.vstack([pc.coords for pc in gap]) if gap else np.array([prev["b"], a])
            kinds = [str(pc.kind) for pc in gap] or ["connection"]
            kind = next((k for k in kinds if k != "home_transit"), kinds[0])
            before = (kind, unrepeated(via, 1e-6), len(runs) - 1 if chained else None)
        runs.append({"leg": leg, "part": leg.part, "a": a, "b": end, "h": heading(start, end),
                     "before": before, "after": None})
        lead = []
        expect_out = True
    if runs and lead:
        runs[-1]["after"] = unrepeated(np.vstack([pc.coords for pc in lead]), 1e-6)
    return runs


def _gap(prev, run, via, r, space, detour):
    """The turn from the end of run ``prev`` to the start of ``run``; where none fits, the
    runs are shortened (first past the legs, then the legs) until one does."""
    curve = _through(prev["b"], prev["h"], via[1:-1], run["a"], run["h"], r, space, detour)
    if curve is not None:
        return curve
    for ends in ((1, 1), (1, 0), (0, 1)):
        curve = _trimmed(prev, run, r, space, via[1:-1], ends, detour)
        if curve is not None:
            return curve
    return None


def _trimmed(prev, run, r, space, corners, ends, detour):
    """Shorten the end of ``prev`` and (or) the start of ``run`` (``ends``: which) by the
    least that lets the turn fit (bisection to a tenth of a metre), updating them; ``None``
    if nothing does. A leg that ends at a zone's margin leaves a fixed-wing no room ahead to
    turn: it must turn before, and the trimmed end goes unsurveyed (the coverage says so)."""
    up, ur = _unit(prev["h"]) * ends[0], _unit(run["h"]) * ends[1]
    # Each leg keeps a metre: the end moves back no farther than its leg's start, and so on.
    keep = [float(np.hypot(*(prev["b"] - np.asarray(prev["leg"].start)))) if ends[0] else
            np.inf, float(np.hypot(*(np.asarray(run["leg"].end) - run["a"]))) if ends[1] else
            np.inf]

    def attempt(t):
        return _through(prev["b"] - t * up, prev["h"], corners, run["a"] + t * ur, run["h"], r,
                        space, detour)

    hi = _least(attempt, min(keep) - 1.0)
    if hi is None:
        return None
    curve = attempt(hi)
    prev["b"] = prev["b"] - hi * up
    run["a"] = run["a"] + hi * ur
    prev["leg"] = replace(prev["leg"], end=tuple(_clip(prev, prev["leg"].end, up, back=True)))
    run["leg"] = replace(run["leg"], start=tuple(_clip(run, run["leg"].start, ur, back=False)))
    return curve


def _clip(run, point, u, back: bool):
    """``point`` (a leg's end or start) kept within the run's new extent."""
    p = np.asarray(point, float)
    if back:
        return (p if float((run["b"] - p) @ u) >= 0 else run["b"]).tolist()
    return (p if float((p - run["a"]) @ u) >= 0 else run["a"]).tolist()


def _unit(h: float) -> np.ndarray:
    return np.array([math.cos(h), math.sin(h)])


def _through(a, ha, corners, b, hb, r, space, detour=None):
    """A turn from (a, ha) to (b, hb): direct, else through ``corners`` (the routed path's
    vertices, each flown on the bisector of its two segments), else along ``detour``."""
    direct = turn(a, ha, b, hb, r, space)
    if direct is not None:
        return direct
    waypoint = by_pose(a, ha, b, hb, r, space)
    if waypoint is not None:
        return waypoint
    chained = _chain(a, ha, corners, b, hb, r, space) if len(corners) else None
    if chained is not None or detour is None:
        return chained
    wide = detour(np.asarray(a, float), np.asarray(b, float))
    return None if wide is None else _chain(a, ha, wide, b, hb, r, space)


def by_pose(a, ha, b, hb, r, space, tries: int = VIA_TRIES, step: float | None = None,
            headings: int = 8):
    """The shortest two Dubins paths through one pose between (a, ha) and (b, hb) that lie
    in ``space``: poses on a grid of ``step`` (default ``r``) over the two points' box grown
    by ``3 r``, ``headings`` headings each, searched best first by their length with
    obstacles ignored (a lower bound): the shortest that fits among the first ``tries``,
    the search stopping once the bound reaches it. ``None`` if none fits."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    step = r if step is None else step
    lo, hi = np.minimum(a, b) - 3 * r, np.maximum(a, b) + 3 * r
    xs, ys = np.meshgrid(np.arange(lo[0], hi[0] + 1e-9, step),
                         np.arange(lo[1], hi[1] + 1e-9, step))
    pts = np.column_stack([xs.ravel(), ys.ravel()])
    pts = pts[shapely.contains_xy(space, pts[:, 0], pts[:, 1])]
    if not len(pts):
        return None
    hs = np.arange(headings) * 2 * math.pi / headings
    m = np.repeat(pts, headings, axis=0)
    hm = np.tile(hs, len(pts))
    total = dubins_lengths(a, ha, m, hm, r) + dubins_lengths(m, hm, b, hb, r)
    best, best_len = None, math.inf
    for k in np.argsort(total)[:tries]:
        if not np.isfinite(total[k]) or total[k] >= best_len:
            break
        first = turn(a, ha, m[k], hm[k], r, space)
        if first is None:
            continue
        second = turn(m[k], hm[k], b, hb, r, space)
        if second is not None:
            path = np.vstack([first, second[1:]])
            length = polyline_length(path)
            if length < best_len:
                best, best_len = path, length
    return best


def _chain(a, ha, corners, b, hb, r, space):
    pts = [np.asarray(a, float), *np.asarray(corners, float), np.asarray(b, float)]
    poses = [(pts[0], ha)]
    for k in range(1, len(pts) - 1):
        poses.append((pts[k], heading(pts[k - 1], pts[k + 1])))
    poses.append((pts[-1], hb))
    chain = []
    for (p, hp), (q, hq) in itertools.pairwise(poses):
        piece = turn(p, hp, q, hq, r, space)
        if piece is None:
            return None
        chain.append(piece if not chain else piece[1:])
    return np.vstack(chain)


def _no_turn(a, b, r):
    return InfeasiblePlan(f"no fixed-wing turn of radius {r:g} m fits between ({a[0]:.1f}, "
                          f"{a[1]:.1f}) and ({b[0]:.1f}, {b[1]:.1f}) clear of every zone's "
                          "margin and inside the airspace: widen the airspace or the margins' "
                          "gaps, or use a smaller `turn_radius`")


__all__ = [
    "DETOUR",
    "SHORTER",
    "STEP",
    "VIA_TRIES",
    "WIDE_TRIES",
    "by_pose",
    "dubins_length",
    "dubins_lengths",
    "dubins_paths",
    "fly_turns",
    "heading",
    "turn",
    "turn_away",
]

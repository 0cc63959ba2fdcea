"""The sweep angle that flies the survey fastest: a cheap estimate for every candidate, full
plans for the few best.

Every candidate angle is first scored from the lattice alone (:func:`estimate`): the rows
at the camera's spacing across the free space give the legs (their number and length), each
leg flown both ways at the wind triangle's ground speed, a connection of one spacing between
consecutive legs and its turns (a multirotor's two right-angle corners, a fixed-wing's U-turn),
as :mod:`boustro.wind` models them. Only the few best by that score are planned in full
(routed, transitions and home transits included) and compared by their flight time; the
search then refines around the best planned angle the same way. ``exhaustive=True`` plans
every candidate instead (the reference the fast search is tested against).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from .decompose import lattice, row_intervals
from .errors import InvalidSettings
from .flight import Launch
from .frame import SweepFrame, fewest_legs_angle
from .geometry import coverage
from .model import Plan, Region, Settings
from .planner import SNAP, Spaces, checked, plan, refuse_huge, spaces_for
from .wind import FlightTime, Vehicle, Wind, flight_time, pace, u_turn_length

#: Candidates planned in full after scoring: the best few of the coarse grid, then of each
#: refinement round. Two per round, not one: between angles a degree or two apart the plans'
#: times differ by more than the estimate can tell (transitions, home transits, corners in the
#: wind), and with one the search missed the exhaustive one's choice by up to 5.9 % (a_L_2holes
#: from a launch point in 8 m/s of wind); with two, by at most 0.5 % there.
FULL_COARSE, FULL_FINE = 3, 2
#: ``mode="thorough"``: every angle of each refinement (four) planned in full. Between angles
#: half a degree apart a small field's plan time can jump by 5-10 % at wide spacing, which no
#: estimate sees; on ``bench/search.py``'s 84 configurations the choice then costs more than
#: the exhaustive search's by over 0.5 % in 5 (21 with two), for four more plans a search.
THOROUGH_FINE = 4
#: The searches ``choose_angle`` knows by name (else ``mode`` is degrees).
MODES = ("auto", "thorough", "wind", "fewest")
#: How much more a second of unseen ground weighs than a second flown, where an angle's
#: fixed-wing lines leave some (see :meth:`_Survey.unseen`).
UNSEEN_WEIGHT = 3.0


@dataclass(frozen=True)
class Candidate:
    """One sweep angle tried: the legs' heading (deg), estimated time (s), length (m), legs,
    turns."""

    label: str
    angle: float
    time: float
    length: float
    legs: int
    turns: int


@dataclass(frozen=True, eq=False)
class AngleChoice:
    """The plan at the chosen angle (checked), the candidates compared (with ``table``), and
    how many angles were planned in full and scored."""

    plan: object
    time: FlightTime
    rows: tuple[Candidate, ...]
    evaluated: int
    scored: int = 0


def perpendicular_to_wind(wind: Wind) -> float:
    """The method's rule: legs across the wind (heading 90 degrees off the wind's)."""
    return (wind.from_deg + 90.0) % 180.0


def estimate(free_s, spacing: float, frame: SweepFrame, wind: Wind, vehicle: Vehicle,
             north: float = 0.0) -> float:
    """Seconds the survey of ``free_s`` (the free space in ``frame``'s sweep frame) would take
    by its lattice alone: every row interval a leg, flown both ways at the wind triangle's
    ground speed; between overlapping intervals of consecutive rows a connection from end to
    end (either side, on average) with the two corners it makes, as :mod:`boustro.wind` costs
    them (a fixed-wing's U-turn instead). Transitions between cells and home transits are
    left out (the full plans of the best candidates count them)."""
    ys = lattice(free_s, spacing, SNAP * spacing)
    rows = row_intervals(free_s, ys, 0.0)
    widths = np.concatenate([r[:, 1] - r[:, 0] for r in rows]) if rows else np.zeros(0)
    if not len(widths):
        return math.inf
    along = frame.from_sweep(np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]]))
    sec = pace(wind, vehicle, north)(along)
    t = float(widths.sum()) * float(sec[0] + sec[1]) / 2
    shifts = _end_shifts(rows)
    if vehicle.kind == "fixed-wing":
        return t + len(shifts) * u_turn_length(spacing, vehicle.radius) / vehicle.airspeed
    v = 4.0 / float(sec.sum())  # the mean ground speed
    length = np.hypot(shifts, spacing)
    cos = shifts / length  # of the turn from a leg onto its connection
    corners = v * (1 + cos**2) / (2 * vehicle.acceleration)
    return t + float(np.sum(length / v + corners))


def _end_shifts(rows: list[np.ndarray]) -> np.ndarray:
    """For each pair of overlapping intervals in consecutive rows, how far their ends move
    along the row (the mean of both sides): the leg changes a zig-zag makes. Where either
    interval of a pair overlaps another too, the cells split or merge there: the zig-zag
    does not fly from one's end to the other's (across the zone between them) but ends, and
    the next cell's begins; such a pair counts as a leg change straight across (0), the least
    a transition between neighbouring rows flies. Pairs in order: by row, then by interval of
    the lower row, then of the upper.

    A row's intervals are sorted and disjoint, so those of the next row that overlap interval
    ``[a0, a1]`` are one run: from the first that ends after ``a0`` to the last that starts
    before ``a1``, found for every interval at once by binary search."""
    if len(rows) < 2:
        return np.zeros(0)
    sizes = np.array([len(r) for r in rows])
    iv = np.vstack(rows) if sizes.sum() else np.zeros((0, 2))
    first = np.r_[0, np.cumsum(sizes)]  # row k's intervals: first[k] .. first[k + 1]
    row = np.repeat(np.arange(len(rows)), sizes)
    lower = np.flatnonzero(row < len(rows) - 1)
    if not len(lower):
        return np.zeros(0)
    # Search row k + 1 alone: offset every row's ends by a span per row so the rows' x ranges
    # never mix (as decompose.intervals._united does), then one searchsorted over all of them.
    span = float(np.ptp(iv)) + 1.0 if len(iv) else 1.0
    shift = row * span
    x0, x1 = iv[:, 0] + shift, iv[:, 1] + shift
    up = row[lower] + 1
    a0, a1 = iv[lower, 0] + up * span, iv[lower, 1] + up * span
    lo = np.maximum(np.searchsorted(x1, a0, side="right"), first[up])
    hi = np.minimum(np.searchsorted(x0, a1, side="left"), first[up + 1])
    count = np.maximum(hi - lo, 0)
    i = np.repeat(lower, count)
    j = np.repeat(lo, count) + (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count,
                                                                   count))
    n = len(iv)
    one_to_one = (np.bincount(i, minlength=n)[i] == 1) & (np.bincount(j, minlength=n)[j] == 1)
    return np.where(one_to_one, (np.abs(iv[i, 0] - iv[j, 0]) + np.abs(iv[i, 1] - iv[j, 1])) / 2,
                    0.0)


def choose_angle(region: Region, settings: Settings, wind: Wind, vehicle: Vehicle, *,
                 north: float = 0.0, mode: str = "auto", coarse: float = 10.0,
                 progress: Callable[[int, int], None] | None = None,
                 launch: Launch | None = None,
                 entry: str = "auto", turnaround: float = 0.0,
                 turn_radius: float | None = None, table: bool = False,
                 exhaustive: bool = False, workers: int | None = None,
                 rounded: bool = True, spaces: Spaces | None = None) -> AngleChoice:
    """Plan at the angle ``mode`` asks for: ``"auto"`` (least estimated flight time over 0-180
    degrees, coarse to fine: see the module docstring), ``"thorough"`` (the same, with every
    angle of each refinement planned in full: :data:`THOROUGH_FINE`), ``"wind"`` (legs across
    the wind), ``"fewest"`` (the fewest-legs angle, one plan: the web planner's quick first
    plan) or a number of degrees. ``table``: also plan the method's rule, legs along the
    wind, the fewest-legs angle and 0 degrees, for :func:`explain`. ``progress(done, total)``
    is called after each candidate planned. ``launch``, ``entry`` and ``turnaround`` go to
    every plan (:func:`boustro.planner.plan`), so the home transits and turnarounds count in
    the time.
    ``spaces``: the free and transit spaces of these margins, computed before
    (:func:`boustro.planner.spaces_for`), else here.
    ``workers``: processes for the full plans of each round (default: two on a big free space,
    see :data:`BIG`; on a smaller one, two once its first two plans each took
    :data:`SLOW_PLAN_S` or more, else one: starting a pool costs more than quick plans
    save).

    Parameters
    ----------
    region : Region
        The field, local metres.
    settings : Settings
        Spacing and margins; its angle is not used (``mode`` says it).
    wind : Wind
        The wind (m/s, degrees it blows from).
    vehicle : Vehicle
        How the aircraft flies (airspeed, limits).

    Returns
    -------
    AngleChoice
        The checked plan at the chosen angle, its flight time and the candidates compared.

    Raises
    ------
    InvalidSettings
        A ``mode`` that is no mode and no number of degrees (``angle``).

    Examples
    --------
    >>> import boustro
    >>> from boustro.wind import Vehicle, Wind
    >>> field = boustro.region_from_polygon([(0, 0), (200, 0), (200, 120), (0, 120)])
    >>> c = choose_angle(field, boustro.Settings(spacing=20), Wind(0, 0), Vehicle(5.0))
    >>> c.plan.angle, c.plan.check.ok
    (90.0, True)
    """
    spaces = spaces if spaces is not None else spaces_for(region, settings)
    refuse_huge(spaces.free, settings)  # before any lattice is laid over it
    context = _Survey(region, settings, spaces, north, launch, entry, turnaround, turn_radius,
                      wind, vehicle, rounded)
    cands = _Candidates(context, progress,
                        {"auto": 8, "thorough": 12}.get(mode, 1) if not exhaustive
                        else int(180 / coarse) + 16)
    fewest = (fewest_legs_angle(spaces.free) - north) % 180.0
    if mode in ("auto", "thorough"):
        grid = [*np.arange(0.0, 180.0, coarse).tolist(), fewest, perpendicular_to_wind(wind),
                wind.from_deg % 180.0]
        with _Pool(context, _workers(workers, spaces.free)) as pool:
            chosen = _search(grid, coarse, cands.evaluate, cands.score, exhaustive,
                             always=[fewest],
                             prefetch=cands.prefetcher(pool) if pool.parallel else None,
                             fine=THOROUGH_FINE if mode == "thorough" else FULL_FINE)
    elif mode == "wind":
        chosen = perpendicular_to_wind(wind)
    elif mode == "fewest":  # one plan, no search: the hull's minimum-width direction
        chosen = fewest
    else:
        try:
            chosen = float(mode) % 180.0
        except ValueError:
            raise InvalidSettings("angle", f"must be auto, thorough, wind, fewest or degrees, got "
                                  f"{mode!r}") from None
    key = round(chosen % 180.0, 6)
    if turn_radius is None and key in cands.cache:
        final = checked(cands.cache[key][0], turnaround, spaces, vehicle)
    else:  # a fixed-wing's turns are flown only in a checked plan
        final, _ = cands.evaluate(chosen, checked=True)
    ft = flight_time(final, wind, vehicle, north)
    rows = [("chosen", chosen)]
    if table:
        rows += [("across wind (method)", perpendicular_to_wind(wind)),
                 ("along wind", wind.from_deg % 180.0), ("fewest legs", fewest),
                 ("0 degrees", 0.0)]
    out = []
    for label, a in rows:
        p, t = (final, ft.total) if label == "chosen" else cands.evaluate(a)
        out.append(Candidate(label, float(a) % 180.0, t, p.length, len(p.legs), p.turns))
    return AngleChoice(final, ft, tuple(out), len(cands.cache), len(cands.scores))


@dataclass(frozen=True, eq=False)
class _Survey:
    """What every candidate angle is planned with (local metres, degrees; see
    :func:`choose_angle`), in this process or in a worker."""

    region: Region
    settings: Settings
    spaces: Spaces
    north: float
    launch: Launch | None
    entry: str
    turnaround: float
    turn_radius: float | None
    wind: Wind
    vehicle: Vehicle
    #: Corners cleared of the autopilot's rounding in the checked plan (False: a preview).
    rounded: bool = True

    def pace(self):
        """The wind's pace for the entry corners and the order, or ``None`` in calm air."""
        return pace(self.wind, self.vehicle, self.north) if self.wind.speed > 0 else None

    def plan_at(self, angle: float, checked: bool = False, quick=None) -> tuple[Plan, float]:
        """The plan at ``angle`` (checked or not) and its estimated flight time (s)."""
        p = plan(self.region, replace(self.settings, angle=angle), north=self.north,
                 spaces=self.spaces, check=checked, launch=self.launch, entry=self.entry,
                 turnaround=self.turnaround, turn_radius=self.turn_radius, pace=quick,
                 vehicle=self.vehicle, rounded=self.rounded,
                 into_wind=self.wind.from_deg if self.wind.speed > 0 else None)
        return p, flight_time(p, self.wind, self.vehicle, self.north).total + self.unseen(p)

    def unseen(self, p: Plan) -> float:
        """A fixed-wing's lines may leave ground unseen (they stop a turn short of zones),
        and how much depends on the angle: the seconds flying that ground would take, times
        :data:`UNSEEN_WEIGHT`, are added to the time compared. 0 for a multirotor."""
        if self.turn_radius is None:
            return 0.0
        free = self.spaces.free
        seen, _ = coverage(free, [leg.points for leg in p.legs], self.settings.spacing / 2)
        speed = self.vehicle.airspeed
        return UNSEEN_WEIGHT * max(free.area - seen, 0.0) / (self.settings.spacing * speed)


class _Candidates:
    """The angles tried: full plans (``cache``: plan and flight time, unchecked) and lattice
    scores, by angle rounded to a microdegree."""

    def __init__(self, context: _Survey, progress, expected: int) -> None:
        self.c, self.progress, self.expected = context, progress, expected
        self.cache: dict[float, tuple[Plan, float]] = {}
        self.scores: dict[float, float] = {}
        self.took: list[float] = []  # seconds each plan made here took
        self.quick = context.pace()

    def _done(self) -> None:
        if self.progress is not None:
            self.progress(len(self.cache) + 1, self.expected)

    def evaluate(self, angle: float, checked: bool = False):
        a = round(angle % 180.0, 6)
        if a in self.cache and not checked:
            return self.cache[a]
        start = time.perf_counter()
        p, t = self.c.plan_at(a, checked, self.quick)
        self.took.append(time.perf_counter() - start)
        self._done()
        if not checked:
            self.cache[a] = (p, t)
        return p, t

    def score(self, angle: float) -> float:
        a = round(angle % 180.0, 6)
        if a not in self.scores:
            c = self.c
            frame = SweepFrame(a + c.north)
            self.scores[a] = estimate(frame.geom_to_sweep(c.spaces.free), c.settings.spacing,
                                      frame, c.wind, c.vehicle, c.north)
        return self.scores[a]

    def prefetcher(self, pool: _Pool):
        def prefetch(angles: list[float]) -> None:
            todo = sorted(a for a in {round(x % 180.0, 6) for x in angles} if a not in self.cache)
            if pool.pool is None:
                # Started lazily: two plans here first, one after another, and the processes
                # only once every plan made here took long enough to pay for them.
                while len(self.took) < 2 and todo:
                    self.evaluate(todo.pop(0))
                if not todo or min(self.took) < SLOW_PLAN_S or not pool.start():
                    return
            for a, p, t in pool.plans(todo):
                self._done()
                self.cache[a] = (p, t)

        return prefetch


def _search(grid: list[float], coarse: float, evaluate, score, exhaustive: bool,
            always: list[float], prefetch=None, fine: int = FULL_FINE) -> float:
    """Coarse to fine: the grid, then steps of a quarter and a twentieth of ``coarse`` around
    the best. Exhaustive: every angle planned in full; else every angle scored and only the
    best few planned, with ``always`` (the fewest-legs angle, often the quickest, which the
    lattice estimate ranks poorly where zones cut many rows); the best planned angle stays
    a candidate of the next round."""
    def key(a: float) -> float:
        return round(float(a) % 180.0, 6)

    def planned_best(angles: list[float], k: int, extra: list[float] = ()) -> float:
        if exhaustive:
            chosen = [key(a) for a in angles]
        else:
            chosen = [*sorted({key(a) for a in angles}, key=score)[:k],
                      *(key(a) for a in extra)]
        if prefetch is not None:  # plan them all at once, in parallel
            prefetch(chosen)
        return min(chosen, key=lambda a: evaluate(a)[1])

    best = planned_best(grid, FULL_COARSE, always)
    for step in (coarse / 4, coarse / 20):
        around = [best + j * step for j in (-2, -1, 1, 2)]
        cand = planned_best(around, fine)
        if evaluate(cand)[1] < evaluate(best)[1]:
            best = cand
    return best


def explain(choice: AngleChoice, wind: Wind, vehicle: Vehicle) -> str:
    """The comparison table as text, with one line on why the chosen angle wins (the choice
    must have been made with ``table=True``)."""
    lines = [f"wind {wind.speed:g} m/s from {wind.from_deg:g} deg; {vehicle.kind} at "
             f"{vehicle.airspeed:g} m/s airspeed",
             f"  {'angle':<22s} {'heading':>8s} {'time':>9s} {'length':>9s} {'legs':>5s} "
             f"{'turns':>6s}"]
    for c in choice.rows:
        lines.append(f"  {c.label:<22s} {c.angle:7.1f}° {c.time / 60:7.1f} min {c.length:7.0f} m "
                     f"{c.legs:5d} {c.turns:6d}")
    chosen = choice.rows[0]
    if len(choice.rows) < 2:
        return "\n".join(lines)
    rule = choice.rows[1]
    if abs(chosen.time - rule.time) <= 1e-6 * max(rule.time, 1):
        why = "it is the method's rule: legs across the wind"
    elif chosen.turns < rule.turns and chosen.time < rule.time:
        why = (f"{rule.turns - chosen.turns} fewer turns outweigh flying with and against "
               f"the wind: {100 * (1 - chosen.time / rule.time):.1f} % faster than across it")
    else:
        why = (f"{100 * (1 - chosen.time / rule.time):.1f} % faster than the method's rule "
               "(time of legs, turns and transitions in this wind)")
    lines.append(f"  chosen because {why}")
    return "\n".join(lines)


#: A free space with at least this many vertices plans its candidates on two processes from
#: the start; a smaller one once its first two plans have each taken :data:`SLOW_PLAN_S` or
#: more (the first plan of a search can be the slowest: it fills the caches). A field
#: digitised every 2 m has a free space of 800-3,600 vertices and plans in 0.1-0.5 s; at
#: 1,000 rather than 2,000 its surveys took 3-10 % less time (bench-noise's square_zone_grid
#: at sigma 2 m 2.34 s against 2.60 s), and no clean shape of the bench has as many.
BIG = 1000
SLOW_PLAN_S = 0.04


def _workers(workers: int | None, free) -> tuple[int, bool]:
    """How many processes plan the candidates, and whether they start only once a plan
    proves slow enough (see :data:`SLOW_PLAN_S`)."""
    import multiprocessing
    import os

    if workers is not None:
        return max(1, workers), False
    import shapely

    cores = min(2, os.cpu_count() or 1)
    if shapely.get_num_coordinates(free) >= BIG:
        return cores, False
    # Not from a process that is itself a worker (a batch's): its siblings use the cores. And
    # only where forking a process that has loaded numpy and GEOS is known to be sound.
    lazy = multiprocessing.parent_process() is None and sys.platform.startswith("linux")
    return (cores, True) if lazy else (1, False)


#: The survey a worker process plans candidates of (set once, as it starts).
_WORKER: list[_Survey] = []


def _init(context: _Survey) -> None:
    _WORKER[:] = [context]


def _plan_angle(angle: float):
    """One candidate planned in full (unchecked), in a worker process."""
    c = _WORKER[0]
    p, t = c.plan_at(angle, quick=c.pace())
    return angle, p, t


class _Pool:
    """Processes for the candidates' full plans, or none (``parallel`` False)."""

    def __init__(self, context: _Survey, workers: tuple[int, bool]) -> None:
        self.context, (self.workers, self.lazy), self.pool = context, workers, None

    @property
    def parallel(self) -> bool:
        import multiprocessing
        import threading

        return (self.workers > 1 and threading.active_count() == 1
                and "fork" in multiprocessing.get_all_start_methods())

    def __enter__(self) -> _Pool:
        if not self.lazy:
            self.start()
        return self

    def start(self) -> bool:
        """Start the processes (once); whether they run."""
        if self.pool is None and self.parallel:
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            # Forked (spawning would re-import the caller's main module, which a script
            # without a __main__ guard cannot take), and only from a process with no other
            # thread: forking one with threads (the web app plans in worker threads) can
            # deadlock the child, so there the candidates are planned one after another.
            self.pool = ProcessPoolExecutor(self.workers, multiprocessing.get_context("fork"),
                                            initializer=_init, initargs=(self.context,))
        return self.pool is not None

    def plans(self, angles: list[float]):
        return self.pool.map(_plan_angle, angles) if self.pool and angles else iter(())

    def __exit__(self, *exc) -> None:
        if self.pool is not None:
            self.pool.shutdown()


__all__ = [
    "BIG",
    "FULL_COARSE",
    "FULL_FINE",
    "MODES",
    "SLOW_PLAN_S",
    "THOROUGH_FINE",
    "UNSEEN_WEIGHT",
    "AngleChoice",
    "Candidate",
    "choose_angle",
    "estimate",
    "explain",
    "perpendicular_to_wind",
]

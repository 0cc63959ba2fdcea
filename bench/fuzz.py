"""Fuzzing: random regions (star and comb polygons with random zones, angles, spacings and
margins, from tests/strategies.py) through the whole planner. Every example must either plan
and pass the self-check, re-verified here with shapely, or raise a named error
(InvalidRegion, InfeasiblePlan, InvalidSettings). A crash, a hang (over --limit seconds) or a
self-check failure is counted and printed with its input, to be kept as a regression test.

``--turnaround M`` carries every leg on past its ends by up to M metres (the command's
default is 10 m), so the turnarounds are fuzzed too: they must stay inside the boundary and
clear of every zone's margin like the rest of the path.

``--digitised`` densifies every ring to a vertex every 0.3-2 m and moves each vertex along
the ring's normal by normal noise of sigma up to half that step (a GNSS walk or a trace), so
the simplified copies of the free and transit spaces, and the bridges and strips along
wiggling walls, are fuzzed too.

``--sorties`` plans each example from a launch point 20 m off its south-west corner and cuts
it into sorties for a battery of 40 % of the single flight and one more climb and descent
(10 m/s, calm, 30 m altitude):
every sortie must also start and end at home, stay in the airspace, fit the battery by the
flight-time model, and the sorties together fly the single plan's legs, no fewer than
the lower bound (:func:`boustro.sorties.fewest_sorties`) says any cut needs.

Run: ``make fuzz`` (10,000 examples) or
``python bench/fuzz.py --examples N [--turnaround M] [--digitised] [--sorties]``.
"""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path

import numpy as np
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, MultiLineString

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import boustro
from boustro import InfeasiblePlan, InvalidRegion, InvalidSettings, RawRing, build_region
from boustro.flight import launch_for
from boustro.sorties import Battery, split_sorties
from boustro.wind import Vehicle, Wind, path_time
from noisy import densify, jitter
from strategies import survey


class Hang(Exception):
    pass


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=10_000)
    ap.add_argument("--turnaround", type=float, default=0.0)
    ap.add_argument("--limit", type=float, default=30.0, help="seconds per example")
    ap.add_argument("--sorties", action="store_true", help="also cut into sorties")
    ap.add_argument("--digitised", action="store_true", help="densify and jitter every ring")
    args = ap.parse_args(argv)
    stats = {"planned": 0, "named": 0, "crash": 0, "hang": 0, "unsafe": 0}
    slowest = (0.0, None)
    bad: list[str] = []

    def alarm(*_):
        raise Hang

    signal.signal(signal.SIGALRM, alarm)

    @settings(max_examples=args.examples, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(survey(), st.floats(0.3, 2.0), st.floats(0.0, 0.5), st.integers(0, 2**16))
    def run(case, step, noise, seed):
        nonlocal slowest
        outer, zs, spacing, margin, angle = case
        if args.digitised:  # (sigma up to half the step: a walk, not a scribble)
            rng = np.random.default_rng(seed)
            outer, *zs = [jitter(densify(np.asarray(r, float), step), noise * step, rng)
                          for r in (outer, *zs)]
            case = (case, step, noise, seed)
        t = time.perf_counter()
        signal.setitimer(signal.ITIMER_REAL, args.limit)
        try:
            rings = [RawRing(outer, "outer", kind="boundary", group=0)]
            rings += [RawRing(z, f"zone {i}", kind="exclusion", group=i + 1)
                      for i, z in enumerate(zs)]
            region = build_region(rings)
            s = boustro.Settings(spacing, margin=margin, angle=angle)
            launch = None
            if args.sorties:
                x0, y0, _, _ = region.outline.bounds
                launch = launch_for(region, s, (x0 - 20.0, y0 - 20.0))
            p = boustro.plan(region, s, turnaround=args.turnaround, launch=launch)
            cut = _sorties(p) if args.sorties else None
        except (InvalidRegion, InfeasiblePlan, InvalidSettings):
            stats["named"] += 1
            return
        except Hang:
            stats["hang"] += 1
            bad.append(f"hang: {case!r}")
            return
        except Exception as e:
            stats["crash"] += 1
            bad.append(f"crash {type(e).__name__}: {e}: {case!r}")
            return
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        dt = time.perf_counter() - t
        if dt > slowest[0]:
            slowest = (dt, (len(outer), len(zs), round(spacing, 2), round(margin, 2), angle))
        path = MultiLineString([LineString(q) for q in p.parts])
        allowed = region.outline if launch is None else launch.airspace
        safe = p.check.ok and allowed.buffer(1e-3).covers(path) and all(
            shapely.distance(z.polygon, path) >= margin - 1e-3 for z in region.zones)
        if cut is not None:
            safe = safe and _sorties_safe(p, *cut, margin)
        stats["planned" if safe else "unsafe"] += 1
        if not safe:
            bad.append(f"unsafe: {case!r}")

    t0 = time.perf_counter()
    run()
    total = sum(stats.values())
    print(f"{total} examples in {time.perf_counter() - t0:.0f} s: " +
          ", ".join(f"{k} {v}" for k, v in stats.items()))
    print(f"slowest example: {slowest[0]:.2f} s (outer vertices, zones, spacing, margin, "
          f"angle) = {slowest[1]}")
    for line in bad[:20]:
        print(line)
    return 1 if stats["crash"] or stats["hang"] or stats["unsafe"] else 0


CALM, FAST = Wind(0, 0), Vehicle(10.0)
ALTITUDE = 30.0


def _sorties(p: boustro.Plan) -> tuple[boustro.Plan, float, float]:
    """The plan cut for a battery of 40 % of its single flight and one more climb and
    descent, with the usable seconds and the climb and descent each sortie adds."""
    battery = Battery(1.0)
    vertical = ALTITUDE / battery.climb_rate + ALTITUDE / battery.descent_rate
    usable = 0.4 * (path_time(p.parts[0], CALM, FAST) + vertical) + vertical
    battery = Battery(usable / 60.0 / 0.8, 0.2)
    return split_sorties(p, CALM, FAST, battery=battery, altitude=ALTITUDE), usable, vertical


def _sorties_safe(p: boustro.Plan, q: boustro.Plan, usable: float, vertical: float,
                  margin: float) -> bool:
    home = np.asarray(p.launch.home)  # type: ignore[union-attr]
    path = MultiLineString([LineString(part) for part in q.parts])
    legs = sorted((leg.start, leg.end) for leg in p.legs)
    return (q.check.ok and p.launch.airspace.buffer(1e-3).covers(path)  # type: ignore[union-attr]
            and all(shapely.distance(z.polygon, path) >= margin - 1e-3 for z in p.region.zones)
            and all(np.allclose(part[0], home) and np.allclose(part[-1], home)
                    for part in q.parts)
            and all(path_time(part, CALM, FAST) + vertical <= usable + 1e-6
                    for part in q.parts)
            and sorted((leg.start, leg.end) for leg in q.legs) == legs
            and dict(q.info)["fewest_possible_sorties"] <= len(q.parts))


if __name__ == "__main__":
    sys.exit(main())

"""Fuzzing: random regions (star and comb polygons with random zones, angles, spacings and
margins, from tests/strategies.py) through the whole planner. Every example must either plan
and pass the self-check, re-verified here with shapely, or raise a named error
(InvalidRegion, InfeasiblePlan, InvalidSettings). A crash, a hang (over --limit seconds) or a
self-check failure is counted and printed with its input, to be kept as a regression test.

``--turnaround M`` carries every leg on past its ends by up to M metres (the command's
default is 10 m), so the turnarounds are fuzzed too: they must stay inside the boundary and
clear of every zone's margin like the rest of the path.

Run: ``make fuzz`` (10,000 examples) or ``python bench/fuzz.py --examples N [--turnaround M]``.
"""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path

import shapely
from hypothesis import HealthCheck, given, settings
from shapely.geometry import LineString, MultiLineString

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import boustro
from boustro import InfeasiblePlan, InvalidRegion, InvalidSettings, RawRing, build_region
from strategies import survey


class Hang(Exception):
    pass


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=10_000)
    ap.add_argument("--turnaround", type=float, default=0.0)
    ap.add_argument("--limit", type=float, default=30.0, help="seconds per example")
    args = ap.parse_args(argv)
    stats = {"planned": 0, "named": 0, "crash": 0, "hang": 0, "unsafe": 0}
    slowest = (0.0, None)
    bad: list[str] = []

    def alarm(*_):
        raise Hang

    signal.signal(signal.SIGALRM, alarm)

    @settings(max_examples=args.examples, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(survey())
    def run(case):
        nonlocal slowest
        outer, zs, spacing, margin, angle = case
        t = time.perf_counter()
        signal.setitimer(signal.ITIMER_REAL, args.limit)
        try:
            rings = [RawRing(outer, "outer", kind="boundary", group=0)]
            rings += [RawRing(z, f"zone {i}", kind="exclusion", group=i + 1)
                      for i, z in enumerate(zs)]
            region = build_region(rings)
            p = boustro.plan(region, boustro.Settings(spacing, margin=margin, angle=angle),
                             turnaround=args.turnaround)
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
        safe = p.check.ok and region.outline.buffer(1e-3).covers(path) and all(
            shapely.distance(z.polygon, path) >= margin - 1e-3 for z in region.zones)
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


if __name__ == "__main__":
    sys.exit(main())

"""Speed benchmark: the figures the speed issue (#17) asks for, against the code as it was
when the issue was filed, measured again in the same run, and against the fastest peer.

The issue's targets are times on the machine it was measured on. This machine's speed varies
(by two to three times between sessions), so each target is read as the ratio it sets to the
issue's own figure (one plan on a_L_2holes 3 ms of 9.7 ms: 0.31 of the baseline) and the
baseline is re-measured here, in the same run: ``--baseline REV`` (default ``577f9c6``, the
last commit before the first of #17's changes) is exported with ``git archive`` to a
temporary folder and timed by the same harness in its own processes, alternating with the
working tree's.

- one plan at a fixed sweep angle (0 degrees, spacing 10 m, margin 5 m, local metres, as
  ``bench/peers.py`` plans it), with coverage-path-planner's time on the same region in the
  same run (its own environment under ``.peers/``, as bench-peers installs it) and the ratio;
- the automatic angle search (``choose_angle``, calm air, the default vehicle, on the lon/lat
  case as the command reads it);
- ``python -c "import boustro"`` and ``boustro plan CASE.geojson -o OUT.geojson --spacing 10``
  end to end (the default angle search), each a fresh process, with ``python -c pass``
  beside them (what any Python process costs here).

Every figure is the median of ``--repeat`` runs (CPU time for one plan and wall time for the
search, which may plan on two processes, each in a fresh process after one run to warm it;
wall time for the processes, after one run that writes their bytecode), measured three times
for each side, alternating: the least of the three.

Run: ``make bench-speed`` (``python bench/speed.py [--repeat N] [--no-peer] [--baseline REV]``).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import HARNESS, MARGIN, PEERS, SPACING, ensure_peer, regions

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "tests" / "data" / "cases"
#: The issue's figures at filing and its targets (milliseconds): the target is met when the
#: time here is at most ``target / figure`` of the baseline's here. The command end to end
#: has no figure in the issue: its 300 ms is compared as it stands.
ISSUE = {("plan", "a_L_2holes"): (9.7, 3), ("plan", "d_5holes"): (25.8, 8),
         ("auto", "a_L_2holes"): (310, 50), ("auto", "d_5holes"): (590, 120),
         ("import", ""): (240, 120), ("cli", "a_L_2holes"): (None, 300)}
PEER = "coverage-path-planner"
BASELINE = "577f9c6"

#: Times one figure in a fresh process, for whichever boustro is on the path (the angle
#: search lived in ``boustro.wind`` before #17 moved it to ``boustro.angle``).
TIMER = r"""
import json, statistics, sys, time
import boustro
from boustro.formats import read_rings
from boustro.planner import north_of
from boustro.region import prepare_region
from boustro.wind import Vehicle, Wind
try:
    from boustro.angle import choose_angle
except ImportError:
    from boustro.wind import choose_angle
req = json.loads(sys.stdin.read())
if req["what"] == "plan":
    region = boustro.region_from_polygon(req["outer"], req["holes"])
    s = boustro.Settings(req["spacing"], margin=req["margin"], angle=0.0)
    run = lambda: boustro.plan(region, s)
else:
    region, frame = prepare_region(read_rings(req["path"]))
    north = north_of(region, frame)
    s = boustro.Settings(req["spacing"], margin=req["margin"])
    run = lambda: choose_angle(region, s, Wind(0, 0), Vehicle(), north=north)
run()
# The search may plan on two processes: its time is the wall clock's, not this one's CPU.
clock = time.process_time if req["what"] == "plan" else time.perf_counter
times = []
for _ in range(req["repeat"]):
    t = clock()
    run()
    times.append(clock() - t)
print(json.dumps({"ms": 1000 * statistics.median(times)}))
"""


def _env(src: Path | None) -> dict[str, str]:
    # Bytecode is written (an installed package has its .pyc files; without them each run
    # would compile the baseline's modules again, and only the baseline's).
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    if src is not None:
        env["PYTHONPATH"] = str(src)
    return env


def timed_ms(req: dict, src: Path | None) -> float:
    """The median ms of ``req`` (see :data:`TIMER`) with boustro from ``src`` (``None``: the
    installed one)."""
    r = subprocess.run([sys.executable, "-c", TIMER], input=json.dumps(req), env=_env(src),
                       capture_output=True, text=True, timeout=1800, check=True)
    return float(json.loads(r.stdout.strip().splitlines()[-1])["ms"])


def process_ms(args: list[str], repeat: int, src: Path | None) -> float:
    """The median wall ms of running ``args``, after one run that writes the bytecode."""
    subprocess.run(args, check=True, capture_output=True, env=_env(src))
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True, env=_env(src))
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


def paired(measure, base_src: Path, rounds: int = 3) -> tuple[float, float]:
    """``measure(src)`` for the working tree and the baseline, alternating, ``rounds`` times
    each: the least of each side's medians (the machine's quietest moment for both)."""
    now, then = [], []
    for _ in range(rounds):
        now.append(measure(None))
        then.append(measure(base_src))
    return min(now), min(then)


def peer_ms(outer, holes, repeat: int) -> float | None:
    """coverage-path-planner's median planning time on the region, or ``None`` if it cannot
    be installed or fails."""
    try:
        py = ensure_peer(PEER, PEERS[PEER][0])
    except (subprocess.CalledProcessError, OSError):
        return None
    req = {"outer": outer, "holes": holes, "spacing": SPACING, "margin": MARGIN, "angle": 0.0,
           "repeat": repeat}
    r = subprocess.run([str(py), "-c", PEERS[PEER][1] + HARNESS], input=json.dumps(req),
                       capture_output=True, text=True, timeout=600, check=False)
    if r.returncode != 0:
        return None
    return 1000 * json.loads(r.stdout.strip().splitlines()[-1])["time_s"]


def rows(repeat: int, peer: bool, base_src: Path):
    """(figure, case, ms, baseline ms, issue key, peer ms) for every figure."""
    out = []
    local = {name: (o, h) for name, o, h in regions()}
    for name in ("a_L_2holes", "d_5holes"):
        outer, holes = local[name]
        req = {"what": "plan", "outer": outer, "holes": holes, "spacing": SPACING,
               "margin": MARGIN, "repeat": repeat}
        ms, base = paired(lambda src, q=req: timed_ms(q, src), base_src)
        out.append(("one plan", name, ms, base, ("plan", name),
                    peer_ms(outer, holes, repeat) if peer else None))
    for name in ("a_L_2holes", "d_5holes"):
        req = {"what": "auto", "path": str(CASES / f"{name}.geojson"), "spacing": SPACING,
               "margin": MARGIN, "repeat": max(3, repeat // 3)}
        ms, base = paired(lambda src, q=req: timed_ms(q, src), base_src)
        out.append(("auto angle search", name, ms, base, ("auto", name), None))
    py = sys.executable
    ms, base = paired(lambda src: process_ms([py, "-c", "pass"], repeat, src), base_src)
    out.append(("python -c pass", "", ms, base, None, None))
    ms, base = paired(lambda src: process_ms([py, "-c", "import boustro"], repeat, src), base_src)
    out.append(("python -c 'import boustro'", "", ms, base, ("import", ""), None))
    with tempfile.TemporaryDirectory() as tmp:
        cli = [py, "-m", "boustro", "plan", str(CASES / "a_L_2holes.geojson"), "-o",
               str(Path(tmp) / "x.geojson"), "--spacing", "10", "-q"]
        ms, base = paired(lambda src: process_ms(cli, max(3, repeat // 3), src), base_src)
        out.append(("boustro plan to .geojson", "a_L_2holes", ms, base, ("cli", "a_L_2holes"),
                    None))
    return out


def verdict(ms: float, base: float, key) -> tuple[str, str]:
    """The target as this run reads it, and whether it is met."""
    if key is None:
        return "-", "-"
    figure, target = ISSUE[key]
    if figure is None:
        return f"{target} ms", "yes" if ms <= target else "no"
    share = target / figure
    return f"<= {share:.2f} of baseline", "yes" if ms <= share * base else "no"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--no-peer", action="store_true", help="skip coverage-path-planner")
    ap.add_argument("--baseline", default=BASELINE, help="the commit to measure against")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", args.baseline, "src"],
                                 capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        print(f"baseline: {args.baseline}, re-measured in this run\n")
        print("| figure | case | ms (median) | baseline ms | / baseline | target | met | "
              f"{PEER} ms | boustro / peer |")
        print("|---|---|---|---|---|---|---|---|---|")
        table = rows(args.repeat, not args.no_peer, Path(tmp) / "src")
        for what, case, ms, base, key, peer in table:
            target, met = verdict(ms, base, key)
            vs = f"{ms / peer:.0f}x" if peer else "-"
            print(f"| {what} | {case} | {ms:.1f} | {base:.1f} | {ms / base:.2f} | {target} | "
                  f"{met} | {'-' if peer is None else f'{peer:.2f}'} | {vs} |", flush=True)
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("speed", "Speed targets", main))

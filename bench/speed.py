"""Speed benchmark: the figures the speed issue (#17) asks for, each beside its target and,
where there is one, the fastest peer measured in the same run.

- one plan at a fixed sweep angle (0 degrees, spacing 10 m, margin 5 m, local metres, as
  ``bench/peers.py`` plans it), median of ``--repeat``, with coverage-path-planner's time on
  the same region in the same run (its own environment under ``.peers/``, as bench-peers
  installs it) and the ratio;
- the automatic angle search (:func:`boustro.angle.choose_angle`, calm air, the default
  vehicle, on the lon/lat case as the command reads it), median of ``--repeat``;
- ``python -c "import boustro"`` and ``boustro plan CASE.geojson -o OUT.geojson --spacing 10``
  end to end (the default angle search), each a fresh process, median of ``--repeat``, with
  ``python -c pass`` beside them (what any Python process costs here).

Times are this machine's; the ratios are what compares across machines.

Run: ``make bench-speed`` (``python bench/speed.py [--repeat N] [--no-peer]``).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import boustro
from boustro.angle import choose_angle
from boustro.formats import read_rings
from boustro.planner import north_of
from boustro.region import prepare_region
from boustro.wind import Vehicle, Wind

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import HARNESS, MARGIN, PEERS, SPACING, ensure_peer, regions

CASES = Path(__file__).resolve().parents[1] / "tests" / "data" / "cases"
#: The issue's targets (milliseconds).
TARGETS = {("plan", "a_L_2holes"): 3, ("plan", "d_5holes"): 8, ("auto", "a_L_2holes"): 50,
           ("auto", "d_5holes"): 120, ("import", ""): 120, ("cli", "a_L_2holes"): 300}
PEER = "coverage-path-planner"


def median_ms(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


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


def process_ms(args: list[str], repeat: int) -> float:
    return median_ms(lambda: subprocess.run(args, check=True, capture_output=True), repeat)


def rows(repeat: int, peer: bool) -> list[tuple[str, str, float, float | None, float | None]]:
    """(figure, case, ms, target ms, peer ms) for every figure."""
    out = []
    local = {name: (o, h) for name, o, h in regions()}
    for name in ("a_L_2holes", "d_5holes"):
        outer, holes = local[name]
        region = boustro.region_from_polygon(outer, holes)
        s = boustro.Settings(SPACING, margin=MARGIN, angle=0.0)
        ms = median_ms(lambda r=region, s=s: boustro.plan(r, s), repeat)
        out.append(("one plan", name, ms, TARGETS[("plan", name)],
                    peer_ms(outer, holes, repeat) if peer else None))
    for name in ("a_L_2holes", "d_5holes"):
        region, frame = prepare_region(read_rings(CASES / f"{name}.geojson"))
        north = north_of(region, frame)
        s = boustro.Settings(SPACING, margin=MARGIN)
        ms = median_ms(lambda r=region, s=s, n=north: choose_angle(r, s, Wind(0, 0), Vehicle(),
                                                                   north=n), repeat)
        out.append(("auto angle search", name, ms, TARGETS[("auto", name)], None))
    py = sys.executable
    out.append(("python -c pass", "", process_ms([py, "-c", "pass"], repeat), None, None))
    out.append(("python -c 'import boustro'", "", process_ms([py, "-c", "import boustro"],
                                                             repeat), TARGETS[("import", "")],
                None))
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(py).with_name("boustro")  # the command as installed
        cli = [*([str(script)] if script.exists() else [py, "-m", "boustro.cli"]), "plan",
               str(CASES / "a_L_2holes.geojson"), "-o", str(Path(tmp) / "x.geojson"),
               "--spacing", "10", "-q"]
        out.append(("boustro plan to .geojson", "a_L_2holes", process_ms(cli, repeat),
                    TARGETS[("cli", "a_L_2holes")], None))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--no-peer", action="store_true", help="skip coverage-path-planner")
    args = ap.parse_args(argv)
    print("| figure | case | ms (median) | target ms | measured / target | "
          f"{PEER} ms | boustro / peer |")
    print("|---|---|---|---|---|---|---|")
    for what, case, ms, target, peer in rows(args.repeat, not args.no_peer):
        over = f"{ms / target:.1f}x" if target else "-"
        vs = f"{ms / peer:.0f}x" if peer else "-"
        print(f"| {what} | {case} | {ms:.1f} | {target or '-'} | {over} | "
              f"{'-' if peer is None else f'{peer:.2f}'} | {vs} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

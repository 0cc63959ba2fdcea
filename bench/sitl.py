"""ArduPilot SITL as the judge: fly boustro's missions in ArduCopter's software-in-the-loop
simulator and compare them with the plan (upload accepted, take-off to touchdown against the
report's whole_flight_s, the closest the autopilot's position estimate came to each zone, and
how far it went outside the inclusion fence), with the fence enabled.

    python bench/sitl.py [--binary PATH] [--speedup 20] [--markdown]

The simulator: ``--binary``, ``$BOUSTRO_SITL`` or ``../shared/sitl/arducopter`` (build your own
with ArduPilot's ``./waf configure --board sitl && ./waf copter``). Cases: the four shared
cases from a launch point 30 m off the field's south-west corner (``--spacing 10 --margin 5
--altitude 40``), a_L_2holes cut into sorties (``--spacing 4 --endurance 8``), each sortie
flown, and a_L_2holes over the synthetic cone hill of ``examples/hill.tif`` (``--dem``, 60 m
above the ground, ``--terrain-tolerance 5``), as one flight and cut into sorties (``--spacing
4 --endurance 8``): its height above the DEM as flown.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from boustro import sitl  # noqa: E402
from boustro.main import main  # noqa: E402

CASES = ROOT / "tests" / "data" / "cases"
#: The fence the autopilot enforces: polygons (FENCE_TYPE bit 2), report only (the flight
#: goes on, so a breach is counted, not hidden by a return to launch).
FENCE = {"FENCE_ENABLE": 1, "FENCE_TYPE": 4, "FENCE_ACTION": 0}


def plan_case(name: str, out: Path, extra: list[str]) -> tuple[list[Path], dict]:
    """Plan ``name`` from 30 m off its south-west corner; the mission files and report."""
    import shapely
    from shapely.geometry import shape

    doc = json.loads((CASES / f"{name}.local.geojson").read_text())
    x0, y0, _, _ = shapely.union_all([shape(f["geometry"]) for f in doc["features"]]).bounds
    report = out / f"{name}.json"
    args = [str(CASES / f"{name}.local.geojson"), "-o", str(out / f"{name}.plan"), "--report",
            str(report), "--spacing", "10", "--margin", "5", "--altitude", "40",
            f"--home={x0 - 30},{y0 - 30}", "-q", *extra]
    if main(["plan", *args]) != 0:
        raise SystemExit(f"{name}: boustro plan failed")
    files = sorted(out.glob(f"{name}*.plan"))
    return files, json.loads(report.read_text())


def fly(path: Path, binary, speedup: float) -> sitl.Judgement:
    return sitl.judge(*_flown(path, binary, speedup))


def _flown(path: Path, binary, speedup: float) -> tuple[dict, sitl.Flight]:
    doc = json.loads(path.read_text())
    return doc, sitl.fly(doc, binary, speedup=speedup, params=FENCE)


def plan_terrain(out: Path, extra: tuple[str, ...] = ()) -> tuple[list[Path], dict]:
    """a_L_2holes over the cone hill, from the README's launch point: its mission files
    (one per sortie with ``--endurance``) and its report."""
    plan, report = out / "hill.plan", out / "hill.json"
    args = [str(CASES / "a_L_2holes.geojson"), "-o", str(plan), "--report", str(report),
            "--spacing", "10", "--margin", "5", "--altitude", "60", "--home",
            "23.7995,61.4998", "--dem", str(ROOT / "examples" / "hill.tif"),
            "--terrain-tolerance", "5", "-q", *extra]
    if main(["plan", *args]) != 0:
        raise SystemExit("hill: boustro plan failed")
    files = sorted(out.glob("hill*.plan"),
                   key=lambda p: int(p.stem.rpartition("-")[2]) if "-" in p.stem else 0)
    return files, json.loads(report.read_text())


def above_ground(flight: sitl.Flight, altitude: float = 60.0) -> tuple[float, float]:
    """The least and the most height above the DEM of the estimate (AMSL), from the first
    time it is ``altitude`` above home (the take-off's climb done) to the last (the landing's
    descent not begun)."""
    import rasterio

    high = np.flatnonzero(flight.alt >= altitude - 0.5)
    keep = slice(high[0], high[-1] + 1)
    with rasterio.open(ROOT / "examples" / "hill.tif") as dem:
        ground = np.array([v[0] for v in dem.sample(list(zip(
            flight.estimate[keep, 1], flight.estimate[keep, 0], strict=True)))])
    height = flight.amsl[keep] - ground
    return float(height.min()), float(height.max())


def row(label: str, planned: float, j: sitl.Judgement, margin: float = 5.0) -> str:
    zone = "- (no zones)" if j.closest_zone_m is None else (
        f"{j.closest_zone_m:.2f} (margin {margin:g})")
    return (f"| {label} | {'yes' if j.accepted else 'NO'} | {planned:.1f} | {j.flown_s:.1f} | "
            f"{100 * (j.flown_s - planned) / planned:+.1f} % | {zone} | "
            f"{j.outside_fence_m:.2f} | {j.fence_room_m:.2f} | {j.breaches} |")


def run(binary, speedup: float) -> list[str]:
    lines = ["| flight | upload accepted | whole_flight_s | SITL take-off to touchdown s | "
             "SITL vs model | closest to a zone m | outside the fence m | least room inside "
             "the fence m | fence breaches |", "|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for name in ("a_L_2holes", "b_convex", "c_comb3", "d_5holes"):
            (path,), rep = plan_case(name, out, [])
            lines.append(row(name, rep["whole_flight_s"], fly(path, binary, speedup)))
            print(lines[-1], file=sys.stderr, flush=True)
        sortie_dir = out / "sorties"
        sortie_dir.mkdir()
        files, rep = plan_case("a_L_2holes", sortie_dir, ["--spacing", "4", "--endurance", "8"])
        usable = 8 * 60 * 0.8
        for path, s in zip(files, rep["sorties"], strict=True):
            j = fly(path, binary, speedup)
            lines.append(row(f"a_L_2holes sortie {s['sortie']} (usable {usable:.0f} s)",
                             s["time_s"], j))
            print(lines[-1], file=sys.stderr, flush=True)
        hill = out / "hill"
        hill.mkdir()
        (path,), rep = plan_terrain(hill)
        lines.append(_over_the_hill("a_L_2holes over the hill", path, rep["whole_flight_s"],
                                    binary, speedup))
        hills = out / "hill-sorties"
        hills.mkdir()
        files, rep = plan_terrain(hills, ("--spacing", "4", "--endurance", "8"))
        for path, s in zip(files, rep["sorties"], strict=True):
            lines.append(_over_the_hill(f"over the hill, sortie {s['sortie']} (usable "
                                        f"{usable:.0f} s)", path, s["time_s"], binary, speedup))
    return lines


def _over_the_hill(label: str, path: Path, planned: float, binary, speedup: float) -> str:
    doc, flight = _flown(path, binary, speedup)
    low, high = above_ground(flight)
    line = row(f"{label} (60 m above ground: flown {low:.1f}-{high:.1f})", planned,
               sitl.judge(doc, flight))
    print(line, file=sys.stderr, flush=True)
    return line


def main_() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", default=None)
    ap.add_argument("--speedup", type=float, default=20.0)
    ap.add_argument("--markdown", action="store_true",
                    help="(the table is always printed; kept for make bench-sitl)")
    a = ap.parse_args()
    exe = sitl.binary(a.binary)
    if exe is None:
        print("no SITL program: give --binary or set BOUSTRO_SITL", file=sys.stderr)
        return 2
    start = time.monotonic()
    lines = run(exe, a.speedup)
    print(SETUP + f" {time.monotonic() - start:.0f} s of wall time:\n")
    print("\n".join(lines))
    return 0


#: What was flown, and how it was measured: the lines before the table.
SETUP = """ArduCopter in software-in-the-loop (the program given, its default parameters),
speed-up 20 by default, the fence enforced (`FENCE_ENABLE 1`, polygons, report only so that
a breach is counted). Each shared case from a launch point 30 m off its south-west corner at
`--spacing 10 --margin 5 --altitude 40` (5 m/s, `--tracking 0.5`, `--fence-margin 3`);
a_L_2holes at `--spacing 4 --endurance 8`, each sortie flown; and a_L_2holes over the 80 m
cone hill of `examples/hill.tif` (`--dem`, 60 m above the ground, `--terrain-tolerance 5`),
as one flight and at `--spacing 4 --endurance 8`. "Closest to a zone" and "outside the
fence" are the autopilot's position estimate (GLOBAL_POSITION_INT) against the `.plan`'s own
fence polygons, while airborne; the height above the ground is the estimate's AMSL altitude
less the DEM, from the top of the take-off to the start of the landing."""


if __name__ == "__main__":
    from report import written

    sys.exit(written("sitl", "Flown in ArduPilot SITL", main_))

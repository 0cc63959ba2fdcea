"""Side-by-side benchmark against the other Python planners, on the same regions, metrics
computed the same way for all (independently of any planner's own report).

Each peer is installed from PyPI into its own virtual environment under ``.peers/`` (ignored
by git) and run in a child process on each region in local metres; boustro runs in-process.
Settings: spacing 10 m, margin 5 m where the peer has one, the same sweep angle where it takes
one. Metrics: path length, legs (segments longer than 3 spacings) and turns (heading changes
over 30 degrees), coverage of the free space (path buffered by spacing/2 within the region
eroded by the margin, a round erosion), metres inside zones, metres closer than the margin,
metres outside the boundary, planning time (median of 5), and the lower bound
free area / spacing with each path's ratio to it.

Run: ``make bench-peers`` (network only for the package installs). Writes its section of
docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
import venv
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString, MultiLineString, Polygon

from regions import shared_regions

ROOT = Path(__file__).resolve().parents[1]
PEERS_DIR = ROOT / ".peers"
SPACING, MARGIN, ANGLE = 10.0, 5.0, 0.0

# Every adapter ends with this: run() five times, report the paths and the median time.
HARNESS = r'''
times = []
for _ in range(req["repeat"]):
    t = time.perf_counter(); paths = run(); times.append(time.perf_counter() - t)
print(json.dumps({"paths": paths, "time_s": statistics.median(times)}))
'''

# Adapters run inside each peer's environment: read {"outer", "holes", ...} on stdin, print
# {"paths": [[[x, y], ...], ...], "time_s": t} (median of 5 runs).
CCPP = r'''
import json, sys, time, statistics
import coverage_path_planner as c
req = json.load(sys.stdin)
def poly(pts):
    p = c.Polygon()
    for x, y in pts:
        p.addPoint(c.Point(x, y))
    return p
def run():
    xs = [p[0] for p in req["outer"]]; ys = [p[1] for p in req["outer"]]
    env = c.Environment(poly([(min(xs) - 50, min(ys) - 50), (max(xs) + 50, min(ys) - 50),
                              (max(xs) + 50, max(ys) + 50), (min(xs) - 50, max(ys) + 50)]))
    env.addMowArea(poly(req["outer"]))
    for h in req["holes"]:
        env.addObstacle(poly(h))
    s = c.PathSettings()
    # Its angle is the legs' direction from the x axis; boustro's is a heading from north.
    s.angle = 90.0 - req["angle"]; s.offset = req["spacing"]; s.distanceToBorder = req["margin"]
    s.borderLaps = 0; s.mowBorder = False; s.mowExclusionsBorder = False
    r = c.PathService().computeFullTask(env, s, c.Point(*req["outer"][0]))
    return [[[p.x, p.y] for p in r.path.getPoints()]]
'''

TRAJGENPY = r'''
import json, sys, time, statistics
import shapely
from trajgenpy.Geometries import decompose_polygon, generate_sweep_pattern
req = json.load(sys.stdin)
def run():
    # No margin or angle options: the region as it is; each cell swept on its own (the cells
    # come back unconnected, one path per cell).
    holes = shapely.MultiPolygon([shapely.Polygon(h) for h in req["holes"]]) if req["holes"] \
        else None
    cells = decompose_polygon(shapely.Polygon(req["outer"]), holes)
    paths = []
    for cell in cells:
        try:
            for line in generate_sweep_pattern(cell, req["spacing"], connect_sweeps=True):
                paths.append([list(c) for c in line.coords])
        except ValueError:
            pass
    return paths
'''

OPENCOVERAGE = r'''
import json, sys, time, statistics
from shapely.geometry import Polygon
from opencoverage import plan, UAV, PinholeCamera
req = json.load(sys.stdin)
# It derives the line spacing from a camera: a 13.2 x 8.8 mm sensor behind an 8.8 mm lens at
# 80 % side overlap spaces lines 0.3 h apart, so an altitude of spacing / 0.3 gives the
# spacing asked for. It has no margin and picks its own angle.
cam = PinholeCamera(pixel_size_mm=0.0024, focal_length_mm=8.8, sensor_width_mm=13.2,
                    sensor_height_mm=8.8)
uav = UAV(min_height=1.0)
poly = Polygon(req["outer"], [h for h in req["holes"]])
def run():
    m = plan(polygon=poly, uav=uav, camera=cam, lateral_overlap=0.8, forward_overlap=0.8,
             pattern="back_forth", target="altitude", target_value=req["spacing"] / 0.3)
    assert abs(m.lateral_distance - req["spacing"]) < 1e-6, m.lateral_distance
    return [[list(p) for p in m.path]]
'''

PEERS = {"coverage-path-planner": ("coverage-path-planner", CCPP),
         "opencoverage": ("opencoverage", OPENCOVERAGE),
         # trajgenpy imports geojson without declaring it.
         "trajgenpy": ("trajgenpy geojson", TRAJGENPY)}
NOT_RUN = {
    "fields2cover": "PyPI has only a source distribution (a C++ build with its native "
                    "dependencies); not attempted",
}


def ensure_peer(name: str, packages: str) -> Path:
    env = PEERS_DIR / name
    py = env / "bin" / "python"
    stamp = env / "installed.txt"
    if not py.exists():
        venv.create(env, with_pip=True)
    if not stamp.exists() or stamp.read_text() != packages:
        subprocess.run([str(py), "-m", "pip", "install", "-q", *packages.split()], check=True)
        stamp.write_text(packages)
    return py


def metrics(paths: list, outer, holes, t: float) -> dict:
    region = Polygon(outer, holes)
    zones = [Polygon(h) for h in holes]
    lines = [LineString(p) for p in paths if len(p) >= 2]
    path = MultiLineString(lines)
    free = region.buffer(-MARGIN, quad_segs=16)
    segs = [LineString(p[i : i + 2]) for p in paths for i in range(len(p) - 1)
            if p[i] != p[i + 1]]
    cover = shapely.union_all(shapely.buffer(segs, SPACING / 2)) if segs else Polygon()
    d = np.diff(np.vstack([np.asarray(p) for p in paths]), axis=0) if paths else np.zeros((0, 2))
    seg_len = np.hypot(*d.T) if len(d) else np.zeros(0)
    heading = np.arctan2(d[:, 1], d[:, 0])[seg_len > 1e-9] if len(d) else np.zeros(0)
    turn = np.abs((np.diff(heading) + np.pi) % (2 * np.pi) - np.pi)
    zone_union = shapely.union_all(zones) if zones else Polygon()
    near = zone_union.buffer(MARGIN - 1e-3) if zones else Polygon()
    outline = Polygon(outer)
    lower = free.area / SPACING
    return {
        "length_m": path.length, "legs": int(np.sum(seg_len > 3 * SPACING)),
        "turns": int(np.sum(turn > np.radians(30))),
        "coverage": free.intersection(cover).area / free.area if free.area else 0.0,
        "inside_zones_m": path.intersection(zone_union).length if zones else 0.0,
        "closer_than_margin_m": path.intersection(near).length if zones else 0.0,
        "outside_boundary_m": path.difference(outline.buffer(1e-6)).length,
        "time_s": t, "lower_bound_m": lower,
        "ratio": path.length / lower if lower else float("nan"),
    }


def run_boustro(outer, holes, repeat: int) -> tuple[list, float, float]:
    """boustro's paths, its median planning time, and its median time without the self-check
    (the same plan, ``check=False``: nothing else differs)."""
    import boustro

    region = boustro.region_from_polygon(outer, holes)
    s = boustro.Settings(SPACING, margin=MARGIN, angle=ANGLE)
    times, bare, p = [], [], None
    for _ in range(repeat):
        t = time.perf_counter()
        p = boustro.plan(region, s)
        times.append(time.perf_counter() - t)
        t = time.perf_counter()
        boustro.plan(region, s, check=False)
        bare.append(time.perf_counter() - t)
    return [q.tolist() for q in p.parts], statistics.median(times), statistics.median(bare)


def where_peers_lead(rows: list) -> str:
    """Each region where a peer's path is shorter or it plans faster, with what it gave up."""
    ours = {r: m for r, p, m in rows if p == "boustro" and "error" not in m}
    out = []
    for rname, planner, m in rows:
        b = ours.get(rname)
        if planner == "boustro" or "error" in m or b is None:
            continue
        unsafe = m["inside_zones_m"] + m["closer_than_margin_m"] + m["outside_boundary_m"]
        cost = (f"{m['inside_zones_m']:.0f} m in zones, {m['closer_than_margin_m']:.0f} m "
                f"inside the margin, {m['outside_boundary_m']:.0f} m outside the boundary, "
                f"coverage {100 * m['coverage']:.1f} %")
        if m["length_m"] < b["length_m"]:
            where = "unsafe: " if unsafe > 1 else ""
            out.append(f"- {rname}: {planner} is shorter ({m['length_m']:.0f} vs "
                       f"{b['length_m']:.0f} m; {m['legs']} legs and {m['turns']} turns "
                       f"against boustro's {b['legs']} and {b['turns']}); {where}{cost}.")
    peers = sorted({p for _, p, m in rows if p != "boustro" and "error" not in m})
    for peer in peers:
        mine = [(r, m) for r, p, m in rows if p == peer and "error" not in m and r in ours]
        faster = [r for r, m in mine if m["time_s"] < ours[r]["time_s"]]
        still = [r for r in faster if dict(mine)[r]["time_s"] < ours[r]["bare_s"]]
        ratio = [ours[r]["time_s"] / max(dict(mine)[r]["time_s"], 1e-9) for r in faster]
        span = f" ({min(ratio):.0f}-{max(ratio):.0f} times as fast)" if ratio else ""
        out.append(f"- Time: {peer} plans faster on {len(faster)} of {len(mine)} regions"
                   f"{span}; on {len(still)} of those it is faster than boustro without its "
                   "self-check too.")
    total = [m["time_s"] for m in ours.values()]
    check = [m["time_s"] - m["bare_s"] for m in ours.values()]
    share = [c / t for c, t in zip(check, total, strict=True) if t > 0]
    out.append(f"- boustro's median planning time is {min(total) * 1000:.0f}-"
               f"{max(total) * 1000:.0f} ms on these regions; its self-check (the difference "
               f"from the same plan unchecked) {min(check) * 1000:.1f}-{max(check) * 1000:.1f} "
               f"ms of it ({100 * min(share):.0f}-{100 * max(share):.0f} %).")
    return "\n".join(out)


def draw_side_by_side(drawn: dict[str, list], folder: Path) -> list[tuple[str, str]]:
    """One picture per case (a_L_2holes, d_5holes): each planner's path over the region."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = []
    for case in ("a_L_2holes", "d_5holes"):
        runs = drawn.get(case, [])
        if not runs:
            continue
        fig, axes = plt.subplots(1, len(runs), figsize=(6 * len(runs), 5), squeeze=False)
        for ax, (name, paths, outer, holes) in zip(axes[0], runs, strict=True):
            o = np.array([*outer, outer[0]])
            ax.plot(o[:, 0], o[:, 1], "k-", lw=1.5)
            for h in holes:
                hh = np.array([*h, h[0]])
                ax.fill(hh[:, 0], hh[:, 1], color="#d9534f", alpha=0.8)
            for p in paths:
                q = np.asarray(p)
                ax.plot(q[:, 0], q[:, 1], "-", color="#1f5fbf", lw=0.8)
            ax.set_title(name)
            ax.set_aspect("equal")
        fig.tight_layout()
        pic = f"peers_{case}.png"
        fig.savefig(folder / pic, dpi=80)
        plt.close(fig)
        out.append((case, pic))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--markdown", default=str(ROOT / "docs" / "benchmarks.md"))
    args = ap.parse_args(argv)
    pythons = {}
    for name, (package, _) in PEERS.items():
        try:
            pythons[name] = ensure_peer(name, package)
        except (subprocess.CalledProcessError, OSError) as e:
            NOT_RUN[name] = f"install failed: {e}"
    rows = []
    drawn: dict[str, list] = {}
    for rname, outer, holes in shared_regions():
        try:
            paths, t, bare = run_boustro(outer, holes, args.repeat)
            rows.append((rname, "boustro", {**metrics(paths, outer, holes, t), "bare_s": bare}))
            drawn.setdefault(rname, []).append(("boustro", paths, outer, holes))
        except Exception as e:
            rows.append((rname, "boustro", {"error": str(e)[:60]}))
        for name, py in pythons.items():
            req = {"outer": outer, "holes": holes, "spacing": SPACING, "margin": MARGIN,
                   "angle": ANGLE, "repeat": args.repeat}
            r = subprocess.run([str(py), "-c", PEERS[name][1] + HARNESS], input=json.dumps(req),
                               capture_output=True, text=True, timeout=600, check=False)
            if r.returncode != 0:
                last = (r.stderr.strip().splitlines() or ["?"])[-1]
                rows.append((rname, name, {"error": last[:60]}))
                continue
            out = json.loads(r.stdout.strip().splitlines()[-1])
            rows.append((rname, name, metrics(out["paths"], outer, holes, out["time_s"])))
            drawn.setdefault(rname, []).append((name, out["paths"], outer, holes))
    head = ("| region | planner | length m | legs | turns | coverage % | in zones m | "
            "< margin m | outside m | time ms | length / lower bound |")
    lines = [head, "|" + "---|" * 11]
    for rname, planner, m in rows:
        if "error" in m:
            lines.append(f"| {rname} | {planner} | {m['error']} |" + " |" * 9)
            continue
        lines.append(
            f"| {rname} | {planner} | {m['length_m']:.0f} | {m['legs']} | {m['turns']} | "
            f"{100 * m['coverage']:.1f} | {m['inside_zones_m']:.0f} | "
            f"{m['closer_than_margin_m']:.0f} | {m['outside_boundary_m']:.0f} | "
            f"{1000 * m['time_s']:.1f} | {m['ratio']:.2f} |")
    table = "\n".join(lines)
    print(table)
    pictures = draw_side_by_side(drawn, Path(args.markdown).parent)
    notes = "\n".join(f"- {k}: {v}" for k, v in NOT_RUN.items())
    lead = where_peers_lead(rows)
    from report import put, section

    text = section("peers", "Against the other planners", (
        f"Spacing {SPACING:g} m, margin {MARGIN:g} m, sweep angle {ANGLE:g} degrees; metrics "
        "computed the same way for every planner (see the script's docstring).\n\n" + table
        + "\n\n### Where a peer beats boustro\n\n" + lead + "\n\nNot run:\n\n" + notes
        + "\n\n" + "".join(f"![{name}]({pic})\n\n" for name, pic in pictures)))
    put("peers", text, Path(args.markdown))
    return 0


if __name__ == "__main__":
    sys.exit(main())

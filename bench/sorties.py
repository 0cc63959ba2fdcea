"""Sorties benchmark: how many batteries the cut uses against the lower bound, and what the
sorties cost in time against the single flight.

For each shared case (spacing 5 m, margin 5 m, 8 min batteries) and a 1 km2 site with four
zones (spacing 20 m, 20 min batteries), multirotor at 10 m/s in calm air, 50 m altitude,
climb 2.5 and descent 1.5 m/s, 20 % reserve, home 30 m outside a corner of the field (and
for the site, also in its middle), planned at the angle the command chooses (the least
flight time from home and back):

- ``single``: the one flight from home and back (with one climb and descent), minutes;
- ``bound``: ceil(single / usable endurance), the issue's lower bound;
- ``bound with overhead``: ceil(survey / (usable - overhead)), where every sortie's overhead
  is at least its climb and descent and a straight flight from home to the nearest leg end and
  back (an estimate, not strictly a bound: the survey time holds the single flight's own
  transits home and the connections where the cuts fall);
- ``fewest possible``: no cut of the plan's legs, in any order and by any transits, uses
  fewer (:func:`boustro.sorties.fewest_sorties`: each sortie's climb and descent, its legs at
  cruise, and the way out across the rows to its farthest leg and back; turns free);
- ``dp`` and ``greedy``: sorties used by the dynamic program (fewest sorties, then least
  time) and by filling each battery in turn along the same order, and their total time;
- ``overhead``: the sorties' total time over the single flight's;
- ``one fewer``: the least longest sortie of any cut of the same order into one sortie
  fewer, as a share of the usable battery (over 1: that cut does not exist).

Run: ``make bench-sorties``.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

import boustro
from boustro.angle import choose_angle
from boustro.flight import launch_for
from boustro.formats import read_rings
from boustro.freespace import dilated_zones
from boustro.geometry import CHECK_TOL
from boustro.paths import Router
from boustro.region import prepare_region
from boustro.sorties import (
    Battery,
    _assemble,
    _flight,
    _launch,
    _Transits,
    greedy_cuts,
    longest_of,
    split_sorties,
)
from boustro.wind import Vehicle, Wind, path_time

CASES = Path(__file__).resolve().parents[1] / "tests" / "data" / "cases"
ALTITUDE = 50.0


def site() -> tuple[boustro.Region, boustro.Settings]:
    """1 km x 1 km with four 60 m square zones."""
    zones = [[(x, y), (x + 60, y), (x + 60, y + 60), (x, y + 60)]
             for x, y in ((200, 200), (700, 250), (300, 650), (650, 700))]
    reg = boustro.region_from_polygon([(0, 0), (1000, 0), (1000, 1000), (0, 1000)], zones)
    return reg, boustro.Settings(20, margin=5)


def row(name: str, region: boustro.Region, settings: boustro.Settings,
        endurance: float, home: tuple[float, float] | None = None) -> str:
    x0, y0, _, _ = region.outline.bounds
    launch = launch_for(region, settings, home or (x0 - 30.0, y0 - 30.0))
    wind, veh = Wind(0, 0), Vehicle(10.0)
    # At the angle `boustro plan` chooses (the least flight time, home transits included).
    p = choose_angle(region, settings, wind, veh, launch=launch).plan
    battery = Battery(endurance)
    vertical = battery.vertical_s(ALTITUDE)
    usable = battery.planned_s  # what the cut may plan: the usable time less the model's error
    single = path_time(p.parts[0], wind, veh) + vertical
    bound = math.ceil(single / usable)
    # Every sortie also climbs, descends, and flies from home to a leg's end and back: at
    # least the nearest leg end's distance each way (straight, at airspeed).
    ends = np.array([pt for leg in p.legs for pt in (leg.start, leg.end)])
    nearest = float(np.min(np.hypot(*(ends - np.asarray(launch.home)).T)))
    overhead = vertical + 2 * nearest / veh.airspeed
    survey = single - vertical
    tight = math.ceil(survey / (usable - overhead))
    q = split_sorties(p, wind, veh, battery=battery, altitude=ALTITUDE)
    dp_time = float(dict(q.info)["estimated_time_s"])
    dp_n = len(q.parts)
    least = dict(q.info)["fewest_possible_sorties"]
    fl = _flight(p, wind, veh, 0.0, 2)
    home = _launch(p)[0]
    clear = (dilated_zones(p.region, p.settings),
             home.airspace.buffer(CHECK_TOL, join_style="mitre"))
    tr = _Transits(Router(_space(p)), np.asarray(home.home, float), fl, wind, veh, 0.0, clear,
                   p.region)
    cuts = greedy_cuts(fl, tr, vertical, usable)
    g = _assemble(p, fl, cuts, tr, home)
    g_time = sum(path_time(part, wind, veh) + vertical for part in g.parts)
    g_over = max(path_time(part, wind, veh) + vertical for part in g.parts) - usable
    fewer = longest_of(fl, tr, vertical, dp_n - 1) / usable if dp_n > 1 else 0.0
    return (f"| {name} | {endurance:g} | {single / 60:.1f} | {bound} | {tight} | {least} | "
            f"{dp_n} "
            f"({dp_time / 60:.1f} min) | {len(cuts)} ({g_time / 60:.1f} min"
            f"{', over' if g_over > 1e-6 else ''}) | {dp_time / single:.2f}x | "
            f"{fewer:.3f} |")


def _space(p: boustro.Plan):
    from boustro.flight import home_space
    from boustro.freespace import dilated_zones

    air = p.launch.airspace  # type: ignore[union-attr]
    if not p.region.zones:
        return air
    return home_space(air, dilated_zones(p.region, p.settings), p.free_space,
                      p.settings.inner_margin)


def main() -> int:
    print("| case | endurance min | single min | bound | bound with overhead | fewest "
          "possible | dp sorties (total) | greedy (total) | dp overhead | one fewer: longest / "
          "usable |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in ("a_L_2holes", "b_convex", "c_comb3", "d_5holes"):
        region, _ = prepare_region(read_rings(CASES / f"{name}.local.geojson"))
        print(row(name, region, boustro.Settings(5, margin=5), 8.0), flush=True)
    reg, s = site()
    print(row("1 km2 site, home at a corner", reg, s, 20.0), flush=True)
    print(row("1 km2 site, home in the middle", reg, s, 20.0, (500.0, 500.0)), flush=True)
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("sorties", "Sorties against the lower bound", main))

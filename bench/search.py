"""Angle-search benchmark: the fast search's choice (:func:`boustro.angle.choose_angle`,
``--angle auto``) and the thorough one's (``--angle thorough``) against the exhaustive one's
(every candidate planned in full), on more configurations than ``tests/test_angle.py``
holds.

Regions: the four shared cases (local metres), the shipped example, and two digitised fields
(``tests/noisy.py``: a 600 x 400 m rectangle with two zones, 1 m of noise every 2 m; a 300 m
circle with a zone, 0.7 m every 3 m). Spacing 6 and 15 m, margin 5 m, a 14 m/s multirotor,
calm air, 6 m/s from 300 and 9 m/s from 120 degrees, with and without a launch point 30 m
off the south-west corner. Prints, per configuration, the choices and their times over the
exhaustive one's; then, for each search, how many cost more, and by how much.

Run: ``make bench-search`` (about 15 minutes: the exhaustive search plans 27-29 angles).
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

import numpy as np

import boustro
from boustro.angle import choose_angle
from boustro.flight import launch_for
from boustro.formats import read_rings
from boustro.region import prepare_region
from boustro.wind import Vehicle, Wind

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from noisy import circle, digitise, rect

ROOT = Path(__file__).resolve().parents[1]


def regions() -> dict[str, boustro.Region]:
    out = {name: prepare_region(read_rings(ROOT / "tests" / "data" / "cases" /
                                           f"{name}.local.geojson"))[0]
           for name in ("a_L_2holes", "b_convex", "c_comb3", "d_5holes")}
    out["example"] = prepare_region(read_rings(ROOT / "examples" / "field_with_zones.geojson"))[0]
    out["noisy rectangle"] = digitise(rect(0, 0, 600, 400), [
        rect(200, 150, 260, 230), circle(40, 90) + np.array([450.0, 200.0])], sigma=1.0, step=2.0)
    out["noisy circle"] = digitise(circle(300, 400), [rect(-50, -50, 50, 30)], sigma=0.7,
                                   step=3.0, seed=4)
    return out


def main() -> int:
    ratios: dict[str, list[float]] = {"auto": [], "thorough": []}
    print("| region | spacing m | wind | from home | auto deg | auto s | thorough deg | "
          "thorough s | exhaustive deg | exhaustive s | auto / exhaustive | thorough / "
          "exhaustive |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, reg in regions().items():
        for spacing in (6.0, 15.0):
            for wind in (Wind(0, 0), Wind(6, 300), Wind(9, 120)):
                for home in (False, True):
                    s, veh = boustro.Settings(spacing, margin=5), Vehicle(14)
                    x0, y0, _, _ = reg.outline.bounds
                    launch = launch_for(reg, s, (x0 - 30, y0 - 30)) if home else None
                    full = choose_angle(reg, s, wind, veh, launch=launch, exhaustive=True)
                    cells = []
                    for mode, out in ratios.items():
                        c = choose_angle(reg, s, wind, veh, launch=launch, mode=mode)
                        out.append(c.time.total / full.time.total)
                        cells.append(f"{c.rows[0].angle:.2f} | {c.time.total:.1f}")
                    print(f"| {name} | {spacing:g} | {wind.speed:g} m/s from {wind.from_deg:g} "
                          f"| {'yes' if home else 'no'} | {' | '.join(cells)} | "
                          f"{full.rows[0].angle:.2f} | {full.time.total:.1f} | "
                          f"{ratios['auto'][-1]:.4f} | {ratios['thorough'][-1]:.4f} |",
                          flush=True)
    print()
    for mode, out in ratios.items():
        r = np.array(out)
        print(f"{mode}: of {len(r)} configurations its choice costs more than the exhaustive "
              f"search's in {int((r > 1 + 1e-9).sum())}, more than 0.5 % in "
              f"{int((r > 1.005).sum())}; {100 * (statistics.mean(r) - 1):.2f} % more on "
              f"average, {100 * (r.max() - 1):.1f} % at worst")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("search", "The angle search against the exhaustive search", main))

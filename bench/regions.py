"""The regions the bench scripts share: the shared cases (tests/data/cases, local metres) and,
where ``../shared`` is beside the checkout, the reference regions (GPL-3, read here, never
copied) of 60 m or more, each as ``(name, outer ring, holes)``."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"


def shared_regions() -> list[tuple[str, list, list]]:
    out = []
    for p in sorted((ROOT / "tests" / "data" / "cases").glob("*.local.geojson")):
        geom = json.loads(p.read_text())["features"][0]["geometry"]["coordinates"]
        out.append((p.name.split(".")[0], geom[0][:-1], [h[:-1] for h in geom[1:]]))
    for p in sorted((SHARED / "reference" / "regions").glob("*.txt")):
        blocks, cur = [], []
        for line in p.read_text().splitlines():
            s = line.split("#")[0].split()
            if not s:
                if cur:
                    blocks.append(cur)
                cur = []
                continue
            cur.append([float(s[0]), float(s[1])])
        if cur:
            blocks.append(cur)
        if np.ptp(np.array(blocks[0]), axis=0).max() >= 60:
            out.append((p.stem.replace("example_", ""), blocks[0], blocks[1:]))
    return out

"""Generated batches of fields for the batch tests and bench/batch.py: rectangles of real-world
size (100-300 m a side) on a 400 m grid in UTM 34N metres, every third with a 30 m shed in the
middle, and the first ``bad`` of them bow-ties (a ring that crosses itself)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

UTM34 = "+proj=utm +zone=34 +datum=WGS84 +units=m +no_defs"


def fields(n: int, bad: int = 0, seed: int = 1, size=(150.0, 300.0)) -> dict:
    rng = np.random.default_rng(seed)
    feats = []
    for k in range(n):
        x0, y0 = 500_000.0 + (k % 40) * 400.0, 6_800_000.0 + (k // 40) * 400.0
        w, h = rng.uniform(*size), rng.uniform(size[0] * 0.7, size[1] * 0.8)
        ring = [[x0, y0], [x0 + w, y0], [x0 + w, y0 + h], [x0, y0 + h], [x0, y0]]
        if k < bad:
            ring = [[x0, y0], [x0 + w, y0 + h], [x0 + w, y0], [x0, y0 + h], [x0, y0]]
        rings = [ring]
        if k % 3 == 0:
            cx, cy = x0 + w / 2, y0 + h / 2
            rings.append([[cx - 15, cy - 15], [cx - 15, cy + 15], [cx + 15, cy + 15],
                          [cx + 15, cy - 15], [cx - 15, cy - 15]])
        feats.append({"type": "Feature", "properties": {"name": f"f{k:04d}"},
                      "geometry": {"type": "Polygon", "coordinates": rings}})
    return {"type": "FeatureCollection", "crs_proj4": UTM34, "features": feats}


def write(path: Path, n: int, bad: int = 0, **kw) -> Path:
    path.write_text(json.dumps(fields(n, bad, **kw)))
    return path

"""Independent answers the tests check the library against (shapely only)."""

from __future__ import annotations

import heapq
import math

import shapely


def visibility_shortest(area, a, b, slack: float = 1e-6) -> float:
    """The length of the shortest path from ``a`` to ``b`` inside ``area`` (a polygon, holes
    allowed): Dijkstra over every vertex of its rings and the two ends, an edge wherever the
    segment lies in the area grown by ``slack`` (shapely's ``covers``); infinite where none."""
    rings = [area.exterior, *area.interiors]
    pts = [tuple(a), tuple(b), *(p for r in rings for p in r.coords[:-1])]
    grown = area.buffer(slack)
    shapely.prepare(grown)
    best = {0: 0.0}
    heap = [(0.0, 0)]
    while heap:
        d, i = heapq.heappop(heap)
        if i == 1:
            return d
        if d > best.get(i, math.inf):
            continue
        for j, q in enumerate(pts):
            if j != i and grown.covers(shapely.LineString([pts[i], q])):
                dj = d + math.dist(pts[i], q)
                if dj < best.get(j, math.inf):
                    best[j] = dj
                    heapq.heappush(heap, (dj, j))
    return math.inf

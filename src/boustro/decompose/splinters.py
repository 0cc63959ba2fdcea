"""Splinters and caps: short intervals that a neighbour's swath covers anyway
(:func:`_splinters`), and the strips at a piece's end that a moved row covers as a whole
(:func:`_caps`), in the sweep frame."""

from __future__ import annotations

import numpy as np
from shapely.geometry import Polygon

from .cells import MIN_LEG, Strip
from .intervals import band, row_intervals

#: An interval shorter than this (fraction of the spacing) is never worth a leg of its own.
SPLINTER = 0.25


def _splinters(iv: np.ndarray, row_of: np.ndarray, spacing: float) -> np.ndarray:
    """Which intervals (``iv``, row by row, ``row_of`` their rows) are splinters, on a row of
    several: one shorter than ``SPLINTER`` spacings (where a row grazes the tip of a wiggle;
    across a narrow spur of the field it is chained to the next row's, see
    :func:`_lone_splinters`, and stays a leg), or one shorter than a spacing that lies within
    a spacing of a longer one on the same row, cut off it by a spike of the boundary. Flown,
    it would be a leg of its own with two turns; left out, the neighbouring legs' swaths cover
    most of it (the coverage pass adds a leg if they do not)."""
    if not len(iv):
        return np.zeros(0, bool)
    length = iv[:, 1] - iv[:, 0]
    same = row_of[1:] == row_of[:-1]  # interval k + 1 on the row of interval k
    gap = np.where(same, iv[1:, 0] - iv[:-1, 1], np.inf)
    gap_before, gap_after = np.r_[np.inf, gap], np.r_[gap, np.inf]
    long_before = np.r_[False, same & (length[:-1] >= spacing)]
    long_after = np.r_[same & (length[1:] >= spacing), False]
    splinter = (length < spacing) & (((gap_before <= spacing) & long_before)
                                     | ((gap_after <= spacing) & long_after))
    several = np.r_[False, same] | np.r_[same, False]
    return several & (splinter | (length < SPLINTER * spacing))


def _lone_splinters(strips: list[Strip], candidates: np.ndarray) -> set[int]:
    """The splinters that are no part of a chain: a short interval joined by a simple strip
    to one on the next row is a narrow spur of the field running across the rows, and is
    flown; one that is not is the tip of a wiggle, and is not."""
    chained: set[int] = set()
    for st in strips:
        if len(st.below) == 1 and len(st.above) == 1:
            chained.update((st.below[0], st.above[0]))
    return {int(i) for i in candidates if int(i) not in chained}


def _caps(strips: list[Strip], ys: np.ndarray, row_of: np.ndarray,
          spacing: float) -> tuple[list[Strip], dict[int, list[np.ndarray]], set[int]]:
    """Move the last row below a cap of the free space (or the first above one) off the cap's
    noise: where a row near the top of a piece is cut into several intervals by a digitised
    boundary's wiggles, each interval ending in a cap of its own just above, one row a little
    lower, inside the strip below, flies the whole width in one leg and still covers the caps
    (their top within half a spacing of it). Likewise upside down. Returns the strips (those
    rows' intervals no longer in them), the moved rows by strip and the intervals left out."""
    up: dict[int, list[int]] = {}
    down: dict[int, list[int]] = {}
    for si, st in enumerate(strips):
        for i in st.below:
            up.setdefault(i, []).append(si)
        for j in st.above:
            down.setdefault(j, []).append(si)
    out = list(strips)
    moved: dict[int, list[np.ndarray]] = {}
    gone: set[int] = set()
    for si, st in enumerate(strips):
        for top in (True, False):
            one, many = (st.below, st.above) if top else (st.above, st.below)
            if len(one) != 1 or len(many) < 2:
                continue
            beyond = _dead_ends(many, up if top else down, down if top else up, strips, si, top)
            if beyond is None:
                continue
            caps = [strips[b].polygon for b in beyond]
            row = _whole_row(st.polygon, caps, ys[row_of[one[0]]], ys[row_of[many[0]]],
                             spacing)
            if row is None:
                continue
            moved[si] = [row]
            gone.update(many)
            out[si] = Strip(st.polygon, one if top else (), () if top else one, st.k)
            for b in beyond:
                out[b] = Strip(strips[b].polygon, (), (), strips[b].k, lone=False)
    return out, moved, gone


def _dead_ends(ids, onward: dict[int, list[int]], back: dict[int, list[int]],
               strips: list[Strip], si: int, top: bool) -> list[int] | None:
    """The strips beyond intervals ``ids`` (above them when ``top``) if each touches only its
    interval and ends there, and each interval touches only strip ``si`` on this side."""
    beyond: list[int] = []
    for i in ids:
        if back.get(i, []) != [si]:
            return None
        for b in onward.get(i, []):
            st = strips[b]
            if (st.below, st.above) != (((i,), ()) if top else ((), (i,))):
                return None
            beyond.append(b)
    return beyond


#: A moved row may leave uncovered at most this share of the strip and caps it replaces.
CAP_LOSS = 0.01


def _whole_row(piece: Polygon, caps: list[Polygon], y_one: float, y_many: float,
               spacing: float) -> np.ndarray | None:
    """The row nearest ``y_many`` (going toward ``y_one``) at which ``piece`` is one interval,
    leaving at most ``CAP_LOSS`` of ``piece`` and ``caps`` farther than half a spacing from
    it, or ``None``."""
    steps = 16
    area = piece.area + sum(c.area for c in caps)
    everything = [piece, *caps]
    for f in np.linspace(1.0 / steps, 1.0 - 1.0 / steps, steps - 1).tolist():
        y = y_many + f * (y_one - y_many)
        iv = row_intervals(piece, np.array([y]), MIN_LEG * spacing)[0]
        if len(iv) != 1:
            continue
        reach = y + np.sign(y_many - y_one) * spacing / 2
        lo, hi = min(reach, reach + 1e9 * np.sign(y_many - y_one)), max(
            reach, reach + 1e9 * np.sign(y_many - y_one))
        lost = sum(band(p, lo, hi).area for p in everything)
        if lost <= CAP_LOSS * area:
            return np.array([y, iv[0, 0], iv[0, 1]])
        return None  # farther on, more is lost
    return None


__all__ = ["CAP_LOSS", "SPLINTER"]

"""What a pilot reads: the plan's summary in words and units (km or m, %, min), shared by the
command's summary table and the map page, and the survey report (JSON) behind ``--report``.

Both work from :meth:`boustro.model.Plan.summary`, the JSON-ready dictionary that the GeoJSON
output carries too, so a plan redrawn from its file reads the same as when it was planned.
"""

from __future__ import annotations

import math

from .model import Plan


def _length(m: float) -> str:
    return f"{m / 1000:.2f} km" if m >= 10_000 else f"{m:.0f} m"


def _area(m2: float) -> str:
    return f"{m2 / 10_000:.2f} ha" if m2 >= 10_000 else f"{m2:.0f} m²"


def _clearance(value, margin) -> str:
    if value is None:
        return "-"
    return f"{float(value):.2f} m (margin {float(margin):g} m)"


def _how(s: dict) -> str:
    v, w = s.get("vehicle"), s.get("wind")
    if not isinstance(v, dict) or not isinstance(w, dict):
        return ""
    return (f" ({v.get('kind')}, {float(v.get('airspeed_m_s', 0)):g} m/s, wind "
            f"{float(w.get('speed_m_s', 0)):g} m/s from {float(w.get('from_deg', 0)):g}°)")


def summary_rows(s: dict) -> list[tuple[str, str]]:
    """``(label, value)`` rows of a plan summary, in the order a pilot checks them.

    Keys missing from ``s`` (a summary written by an older version, or a plan without a time
    estimate) are left out rather than shown empty."""
    rows: list[tuple[str, str]] = []

    def add(label: str, key: str, fmt) -> None:
        if key in s and s[key] is not None:
            rows.append((label, fmt(s[key])))

    add("flight time", "estimated_time_s", lambda t: f"{float(t) / 60:.1f} min" + _how(s))
    add("take-off to touchdown", "whole_flight_s",
        lambda t: f"{float(t) / 60:.1f} min (as the autopilot flies it, climb and landing "
                  "included)")
    add("path length", "path_length_m", lambda v: _length(float(v)))
    if "legs" in s:
        rows.append(("legs / turns", f"{s['legs']} / {s.get('turns', '-')}"))
    if "cells" in s:
        rows.append(("cells (before merging)", f"{s['cells']} ({s.get('cells_before_merge')})"))
    add("flights", "parts", str)
    add("coverage of free space", "coverage",
        lambda c: f"{100 * float(c):.1f} % (by the legs, camera on)")
    if "camera_off_m" in s:
        secs = f", {float(s['camera_off_s']) / 60:.1f} min" if "camera_off_s" in s else ""
        rows.append(("camera off", f"{_length(float(s['camera_off_m']))}{secs} (turns, "
                     "transitions, transits)"))
    if "free_area_m2" in s and "region_area_m2" in s:
        rows.append(("free / field area", f"{_area(float(s['free_area_m2']))} / "
                                          f"{_area(float(s['region_area_m2']))}"))
    if "min_zone_clearance_m" in s:
        rows.append(("closest to a zone", _clearance(s["min_zone_clearance_m"],
                                                     s.get("margin_m", 0))))
    if "min_boundary_clearance_m" in s:
        rows.append(("legs to the boundary", _clearance(s["min_boundary_clearance_m"],
                                                        s.get("boundary_margin_m", 0))))
    add("turnarounds", "turnaround_m", lambda t: f"up to {float(t):g} m past each leg's end")
    add("fixed-wing turns", "turn_radius_m", lambda t: f"arcs of at least {float(t):g} m radius")
    if s.get("launch_point") == "given":
        secs = f" ({float(s['home_transit_s']) / 60:.1f} min)" if "home_transit_s" in s else ""
        rows.append(("launch point", f"given; home transits {_length(s['home_transit_m'])}"
                     f"{secs}, then {'land' if s.get('finish') == 'land' else 'return to launch'}"))
        add("straight RTL unsafe", "straight_rtl_unsafe_share",
            lambda v: f"from {100 * float(v):.1f} % of the path")
    elif "launch_point" in s:
        rows.append(("launch point", "not given: take off at the first leg's start; the "
                     "mission flies back there and lands"))
    if "min_fence_clearance_m" in s:
        rows.append(("closest to the fence", _clearance(s["min_fence_clearance_m"],
                                                        s.get("fence_margin_m", 0))))
    terrain = s.get("terrain")
    if isinstance(terrain, dict):
        rows.append(("terrain", f"{terrain['dem']}: {terrain['agl_min_m']:.1f}-"
                                f"{terrain['agl_max_m']:.1f} m above the ground, "
                                f"{terrain['waypoints_added']} waypoints added"))
        if "gsd_cm_px_range" in terrain:
            lo, hi = terrain["gsd_cm_px_range"]
            rows.append(("ground sampling range", f"{lo:.2f}-{hi:.2f} cm/px"))
    elif isinstance(terrain, str):
        rows.append(("terrain", terrain))
    add("sweep angle", "angle_deg", lambda a: f"{float(a):.1f}° (legs' heading from north)")
    add("cells' directions", "cell_angles_deg", lambda a: ", ".join(
        f"{float(x):.0f}°" for x in a) + " (each cell in visiting order, its legs' heading)")
    add("line spacing", "spacing_m", lambda d: f"{float(d):g} m")
    add("camera", "camera", str)
    add("altitude", "altitude_m", lambda a: f"{float(a):g} m")
    add("ground sampling", "gsd_cm_px", lambda g: f"{float(g):.2f} cm/px")
    add("photo every", "trigger_distance_m", lambda t: f"{float(t):.1f} m")
    rows += _photo_rows(s.get("overlap"))
    add("safety check", "self_check", str)
    return rows


def _photo_rows(photos) -> list[tuple[str, str]]:
    """The photos' rows: how many, the share of the field each overlap reaches, and where
    the field is seen least (or why there are none)."""
    if isinstance(photos, str):
        return [("photos", photos)]
    if not isinstance(photos, dict):
        return []
    seen = photos["field_seen_by"]
    shares = ", ".join(f"{k}+ {100 * float(v):.1f} %" for k, v in sorted(
        seen.items(), key=lambda kv: -int(kv[0])))
    rows = [("photos", f"{photos['count']}; the field seen by {shares}")]
    least = photos.get("least_seen") or []
    if least:
        rows.append(("seen least", f"by {least[0]['photos']} at "
                     + ", ".join(str(p["point"]) for p in least)))
    return rows


def summary_table(s: dict) -> str:
    """The summary rows as an aligned plain-text table (two-space indent)."""
    rows = summary_rows(s)
    w = max(len(k) for k, _ in rows)
    return "\n".join(f"  {k:<{w}}  {v}" for k, v in rows)


def survey_report(result: Plan, total_time_s: float, trigger_distance: float | None,
                  endurance_min: float | None) -> dict:
    """The numbers that decide the day, JSON-ready (areas m², lengths m, times s).

    ``endurance_min`` (minutes of flight per battery, validated by the caller) adds the
    battery count; ``trigger_distance`` (metres between photos) the photo count."""
    c = result.check
    region_area = result.region.survey_area.area
    rep: dict[str, object] = {
        "region_area_m2": round(region_area, 1),
        "free_area_m2": round(c.free_area, 1),
        "free_share_of_region": round(c.free_area / region_area, 5) if region_area else None,
        "covered_area_m2": round(c.covered_area, 1),
        "uncovered_area_m2": round(c.free_area - c.covered_area, 1),
        "coverage_of_free_space": round(c.coverage, 5),
        "largest_gaps": [{"x": round(x, 2), "y": round(y, 2), "area_m2": round(a, 1)}
                         for x, y, a in c.gaps],
        "min_zone_clearance_m": c.min_zone_clearance,
        "min_boundary_clearance_m": c.min_boundary_clearance,
        "min_fence_clearance_m": c.min_fence_clearance,
        "camera_off_m": round(sum(p.length for p in result.pieces), 1),
        "path_length_m": round(result.length, 1),
        "legs": len(result.legs), "turns": result.turns, "cells": len(result.cells),
        "parts": len(result.parts),
        "estimated_time_s": round(total_time_s, 1),
    }
    if trigger_distance:
        rep["photos"] = int(sum(int(leg.length // trigger_distance) + 1 for leg in result.legs))
        rep["trigger_distance_m"] = round(trigger_distance, 3)
        rep["leg_length_m"] = round(sum(leg.length for leg in result.legs), 1)
    if endurance_min is not None:
        rep["endurance_min"] = endurance_min
        rep["batteries"] = max(1, math.ceil(total_time_s / (endurance_min * 60)))
    for key in ("whole_flight_s", "navigation", "overlap"):
        if key in dict(result.info):
            rep[key] = dict(result.info)[key]
    terrain = dict(result.info).get("terrain")
    if terrain is not None:
        rep["terrain"] = terrain
    sorties = dict(result.info).get("sorties")
    if sorties:
        rep["sorties"] = [dict(s) for s in sorties]  # type: ignore[union-attr]
        rep["batteries"] = len(sorties)  # type: ignore[arg-type]
        fewer = dict(result.info).get("one_sortie_fewer")
        if fewer:
            rep["one_sortie_fewer"] = dict(fewer)  # type: ignore[call-overload]
        least = dict(result.info).get("fewest_possible_sorties")
        if least is not None:
            rep["fewest_possible_sorties"] = least
        if trigger_distance:
            for s in rep["sorties"]:  # type: ignore[union-attr]
                s["photos"] = int(sum(int(leg.length // trigger_distance) + 1
                                      for leg in result.legs if leg.part == s["sortie"] - 1))
    return rep


__all__ = ["summary_rows", "summary_table", "survey_report"]

"""Pictures of a plan: PNG and SVG with matplotlib, and a self-contained interactive HTML map.

Drawn in local metres (x east, y north, equal scale): boundary, exclusion zones, the margin
band, free space, cells (distinct colours, numbered in visiting order), legs, connections and
transitions in distinct styles, start and end of each flight part, wind and north arrows, a
scale bar, a legend and a title with the key numbers.

The drawing works from :class:`Layers`, plain geometry that a :class:`~boustro.model.Plan`
or a plan GeoJSON written earlier (``boustro show``) both give.
"""

from __future__ import annotations

import html
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from shapely.geometry import MultiPolygon, Polygon, shape
from shapely.geometry.base import BaseGeometry

from .geometry import as_multipolygon, polygons_of

#: Cell fills: blues, greens and violets, none near the margin's orange or the zones' red.
CELL_COLOURS = ("#8dd3c7", "#bebada", "#80b1d3", "#b3de69", "#bc80bd", "#ccebc5", "#9ecae1",
                "#c7e9c0", "#dadaeb", "#a6cee3", "#b2df8a", "#cab2d6")
#: Separate flights (sorties), one colour each, drawn wide under the path.
FLIGHT_COLOURS = ("#e6194b", "#3cb44b", "#ffe119", "#4363d8", "#f58231", "#911eb4",
                  "#46f0f0", "#f032e6", "#bcf60c", "#fabebe")


@dataclass(frozen=True, eq=False)
class Layers:
    """What a picture shows, in local metres."""

    boundary: MultiPolygon
    zones: tuple[Polygon, ...]
    free: MultiPolygon
    cells: tuple[tuple[int, Polygon], ...]
    legs: tuple[np.ndarray, ...]
    connections: tuple[np.ndarray, ...]
    transitions: tuple[np.ndarray, ...]
    transits: tuple[np.ndarray, ...]
    parts: tuple[np.ndarray, ...]
    home_transits: tuple[np.ndarray, ...] = ()
    rtl_unsafe: tuple[np.ndarray, ...] = ()
    #: The field by how many photos see it: ``(photos, MultiPolygon)`` (with a camera).
    overlap: tuple[tuple[int, MultiPolygon], ...] = ()
    home: tuple[float, float] | None = None
    summary: dict = field(default_factory=dict)
    wind: tuple[float, float] | None = None  # (speed m/s, from degrees)
    north: float = 0.0  # bearing of true north in the grid (degrees)
    crs: str | None = None  # the local frame's CRS, for a background image
    #: Cells swept in a direction of their own: visiting index -> their legs' heading.
    cell_angles: dict = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class Background:
    """An RGB image (``(h, w, 3)`` uint8) covering ``extent`` = (x0, x1, y0, y1) metres."""

    rgb: np.ndarray
    extent: tuple[float, float, float, float]


def load_background(path: str | Path, crs: str | None, max_pixels: int = 2000) -> Background:
    """A georeferenced image (e.g. a GeoTIFF orthophoto) warped into the plan's local frame
    (needs the ``rasterio`` extra), at most ``max_pixels`` on its longer side."""
    from .errors import InputError, InvalidSettings, MissingExtra

    try:
        import rasterio
        from rasterio.warp import Resampling, calculate_default_transform, reproject
    except ImportError:
        raise MissingExtra("a background image (background)", "background") from None
    if crs is None or crs == "local":
        raise InvalidSettings("background", "the plan's coordinates have no known CRS")
    try:
        with rasterio.open(path) as src:
            if src.crs is None:
                raise InputError(f"{path}: the image is not georeferenced (no CRS)")
            transform, w, h = calculate_default_transform(src.crs, crs, src.width, src.height,
                                                          *src.bounds)
            scale = max(w, h) / max_pixels
            if scale > 1:
                w, h = max(1, int(w / scale)), max(1, int(h / scale))
                transform = transform * transform.scale(scale, scale)
            bands = [1, 2, 3] if src.count >= 3 else [1, 1, 1]
            out = np.zeros((3, h, w), dtype=np.float64)
            for k, b in enumerate(bands):
                reproject(rasterio.band(src, b), out[k], src_transform=src.transform,
                          src_crs=src.crs, dst_transform=transform, dst_crs=crs,
                          resampling=Resampling.bilinear)
    except rasterio.errors.RasterioIOError as e:
        raise InputError(f"{path}: cannot be read as an image ({e})") from None
    lo, hi = np.nanmin(out), np.nanmax(out)
    rgb = ((out - lo) / max(hi - lo, 1e-12) * 255).clip(0, 255).astype(np.uint8)
    a, b, c, d, e, f = transform[:6]  # the affine's coefficients, corner to corner
    x0, y1 = c, f
    x1, y0 = a * w + b * h + c, d * w + e * h + f
    return Background(np.moveaxis(rgb, 0, -1), (x0, x1, y0, y1))


def layers_of(plan, north: float = 0.0, crs: str | None = None) -> Layers:
    """Layers of a plan in its local frame (``crs``: that frame's CRS, if known)."""
    s = plan.summary()
    wind = s.get("wind")
    return Layers(
        boundary=plan.region.outline,
        zones=tuple(z.polygon for z in plan.region.zones),
        free=plan.free_space,
        cells=tuple((c.index, c.polygon) for c in plan.cells if not c.polygon.is_empty),
        cell_angles={c.index: c.angle for c in plan.cells if c.angle is not None},
        legs=tuple(leg.points for leg in plan.legs),
        connections=tuple(p.coords for p in plan.pieces
                          if p.kind in ("connection", "turnaround")),
        transitions=tuple(p.coords for p in plan.pieces if p.kind == "transition"),
        transits=tuple(p.coords for p in plan.pieces if p.kind == "transit"),
        parts=plan.parts,
        home_transits=tuple(p.coords for p in plan.pieces if p.kind == "home_transit"),
        rtl_unsafe=plan.rtl_unsafe,
        overlap=plan.overlap,
        home=None if plan.launch is None else tuple(plan.launch.home),
        summary=s,
        wind=(wind["speed_m_s"], wind["from_deg"]) if isinstance(wind, dict) else None,
        north=north,
        crs=crs,
    )


def layers_from_geojson(doc: dict) -> Layers:
    """Layers of a plan GeoJSON written by boustro (lon/lat is shown in a local projection)."""
    from .geo import lonlat_frame

    feats = doc.get("features", [])
    local = "crs_proj4" in doc
    coords = [np.asarray(c, float)[..., :2].reshape(-1, 2) for f in feats
              for c in _all_coords(f.get("geometry") or {})]
    frame = None if local or not coords else lonlat_frame(np.vstack(coords))

    def tf(g: BaseGeometry) -> BaseGeometry:
        if frame is None:
            return g
        import shapely

        return shapely.transform(g, frame.to_local)

    def lines(kind: str) -> tuple[np.ndarray, ...]:
        return tuple(np.asarray(tf(shape(f["geometry"])).coords) for f in feats
                     if f["properties"].get("kind") == kind)

    def polys(kind: str) -> list:
        return [(f["properties"], tf(shape(f["geometry"]))) for f in feats
                if f["properties"].get("kind") == kind]

    s = doc.get("properties", {})
    wind = s.get("wind")
    north = 0.0
    if frame is not None:
        x0 = np.vstack(coords).mean(axis=0)
        c = frame.to_local(x0[None, :])[0]
        north = frame.grid_north(*c)
    return Layers(
        boundary=as_multipolygon(MultiPolygon([g for _, g in polys("boundary")])),
        zones=tuple(g for _, g in polys("exclusion")),
        free=as_multipolygon(MultiPolygon([g for _, g in polys("free_space")])),
        cells=tuple(sorted(((p.get("index", -1), g) for p, g in polys("cell")),
                           key=lambda t: t[0])),
        cell_angles={p["index"]: p["angle_deg"] for p, _ in polys("cell")
                     if p.get("angle_deg") is not None},
        legs=lines("leg"),
        connections=lines("connection") + lines("turnaround"),
        transitions=lines("transition"),
        transits=lines("transit"),
        home_transits=lines("home_transit"),
        rtl_unsafe=lines("rtl_unsafe"),
        overlap=tuple((k, as_multipolygon(MultiPolygon([g for p, g in polys("overlap")
                                                        if p.get("photos") == k])))
                      for k in sorted({p.get("photos") for p, _ in polys("overlap")})),
        home=next((tuple(np.asarray(tf(shape(f["geometry"])).coords)[0]) for f in feats
                   if f["properties"].get("kind") == "home"), None),
        parts=lines("path"),
        summary=s,
        wind=(wind["speed_m_s"], wind["from_deg"]) if isinstance(wind, dict) else None,
        north=north,
        crs=doc.get("crs_proj4") if frame is None else frame.local,
    )


def _all_coords(geom: dict) -> list:
    t = geom.get("type")
    c = geom.get("coordinates")
    if t in ("Point",):
        return [[c]]
    if t in ("LineString",):
        return [c]
    if t == "Polygon":
        return c
    return []


def _title(s: dict) -> str:
    parts = [f"{s.get('legs', '?')} legs", f"{s.get('path_length_m', 0) / 1000:.2f} km"]
    if "coverage" in s:
        parts.append(f"coverage {100 * float(s['coverage']):.1f} %")
    if s.get("min_zone_clearance_m") is not None:
        parts.append(f"clearance {s['min_zone_clearance_m']:.1f} m")
    if s.get("estimated_time_s") is not None:
        parts.append(f"{s['estimated_time_s'] / 60:.1f} min")
    parts.append(f"sweep {s.get('angle_deg', 0):.0f}°")
    return " · ".join(parts)


def _patch(poly: Polygon, **kw):
    """A matplotlib patch of a polygon with holes."""
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MPath

    verts, codes = [], []
    for ring in [poly.exterior, *poly.interiors]:
        r = np.asarray(ring.coords)
        verts.extend(r.tolist())
        codes.extend([MPath.MOVETO] + [MPath.LINETO] * (len(r) - 2) + [MPath.CLOSEPOLY])
    return PathPatch(MPath(verts, codes), **kw)


def draw(layers: Layers, path: str | Path, title: str | None = None,
         fmt: str | None = None, background: Background | None = None) -> None:
    """Write a PNG or SVG picture of the layers (``fmt``, else by the file's extension), over
    ``background`` if given."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    patch = _patch

    x0, y0, x1, y1 = _extent(layers)
    w, h = x1 - x0, y1 - y0
    fig_w = 11.0
    fig_h = max(4.0, min(14.0, fig_w * h / max(w, 1e-9) + 1.2))
    fig, ax = plt.subplots(figsize=(fig_w, fig_h))
    many = len(layers.zones) > 20 or len(layers.legs) > 400
    if background is not None:
        ax.imshow(background.rgb, extent=background.extent, zorder=0, interpolation="bilinear")
    fill = "none" if background is not None else "#f2efe6"
    for poly in polygons_of(layers.boundary):
        ax.add_patch(patch(poly, facecolor=fill, edgecolor="#333333", lw=1.6, zorder=1))
    band = layers.boundary.difference(layers.free) if not layers.free.is_empty else None
    if band is not None:
        for poly in polygons_of(band):
            ax.add_patch(patch(poly, facecolor="#f6c98f", edgecolor="none", alpha=0.55,
                               zorder=2))
    for poly in layers.free.geoms if not layers.free.is_empty else []:
        ax.add_patch(patch(poly, facecolor="none", edgecolor="#3a8f3a", lw=0.8, ls="--",
                           zorder=3))
    for k, (idx, poly) in enumerate(layers.cells):
        for g in polygons_of(poly):
            ax.add_patch(patch(g, facecolor=CELL_COLOURS[k % len(CELL_COLOURS)],
                               edgecolor="white", lw=0.4,
                               alpha=0.35, zorder=3))
        if not many and idx >= 0:
            c = poly.representative_point()
            heading = layers.cell_angles.get(idx)
            label = str(idx + 1) if heading is None else f"{idx + 1}: {heading:.0f}°"
            ax.text(c.x, c.y, label, ha="center", va="center", fontsize=8,
                    color="#222222", zorder=8,
                    bbox={"boxstyle": "circle,pad=0.2", "fc": "white", "ec": "#888", "lw": 0.5})
    for z in layers.zones:
        for g in polygons_of(z):
            ax.add_patch(patch(g, facecolor="#d9534f", edgecolor="#8b1e1b", lw=1.0, alpha=0.85,
                               zorder=4))
    lw = 0.5 if many else 1.1
    if len(layers.parts) > 1:  # separate flights (sorties): each its own colour underneath
        for i, part in enumerate(layers.parts):
            ax.plot(part[:, 0], part[:, 1], color=FLIGHT_COLOURS[i % len(FLIGHT_COLOURS)],
                    lw=5 * lw, alpha=0.35, zorder=4.6, solid_capstyle="round")
    for leg in layers.legs:
        ax.plot(leg[:, 0], leg[:, 1], color="#1f5fbf", lw=lw, zorder=5, solid_capstyle="butt")
    for c in layers.connections:
        ax.plot(c[:, 0], c[:, 1], color="#6fa8ff", lw=lw * 0.8, zorder=5)
    for t in layers.transitions:
        ax.plot(t[:, 0], t[:, 1], color="#8e44ad", lw=1.6, ls=(0, (4, 2)), zorder=6)
    for t in layers.transits:
        ax.plot(t[:, 0], t[:, 1], color="#e67e22", lw=1.8, ls=(0, (1, 1.5)), zorder=6)
    for t in layers.home_transits:
        ax.plot(t[:, 0], t[:, 1], color="#16a085", lw=1.8, ls=(0, (5, 2)), zorder=6)
    for t in layers.rtl_unsafe:
        ax.plot(t[:, 0], t[:, 1], color="#e74c3c", lw=4, alpha=0.45, zorder=4.5,
                solid_capstyle="butt")
    if layers.home is not None:
        ax.plot(*layers.home, marker="^", ms=12, color="#f1c40f", mec="black", zorder=10)
    for i, part in enumerate(layers.parts):
        if len(part) < 2:
            continue
        ax.plot(*part[0], marker="o", ms=9, color="#27ae60", mec="black", zorder=9)
        ax.plot(*part[-1], marker="s", ms=8, color="#c0392b", mec="black", zorder=9)
        if len(layers.parts) > 1:
            ax.annotate(f"flight {i + 1}", part[0], xytext=(6, 6), textcoords="offset points",
                        fontsize=8, zorder=9)
    _frame(ax, layers, (x0, y0, x1, y1))
    ax.set_title(title or _title(layers.summary), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110, format=fmt)
    plt.close(fig)



def _frame(ax, layers: Layers, box: tuple[float, float, float, float]) -> None:
    """Axes limits and labels, a scale bar, the north and wind arrows and the legend."""
    from matplotlib.patches import FancyArrow

    x0, y0, x1, y1 = box
    w, h = x1 - x0, y1 - y0
    pad = 0.06 * max(w, h)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + 2.2 * pad)
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    # Scale bar: a round length about a fifth of the width.
    target = max(w, 1.0) / 5
    bar = 10 ** math.floor(math.log10(target))
    bar = max(b for b in (bar, 2 * bar, 5 * bar) if b <= target)
    bx, by = x0, y0 - pad * 0.6
    ax.plot([bx, bx + bar], [by, by], color="black", lw=3, zorder=10)
    ax.text(bx + bar / 2, by + pad * 0.15, f"{bar:g} m", ha="center", va="bottom", fontsize=8)
    # North arrow (true north), top right.
    L = 0.08 * max(w, h)
    nx, ny = x1 + pad * 0.4, y1 - L
    a = math.radians(layers.north)
    ax.add_patch(FancyArrow(nx, ny, L * math.sin(a), L * math.cos(a), width=L * 0.06,
                            color="black", zorder=10, length_includes_head=True))
    ax.text(nx + L * 1.15 * math.sin(a), ny + L * 1.15 * math.cos(a), "N", ha="center",
            va="center", fontsize=10, weight="bold")
    if layers.wind and layers.wind[0] > 0:
        speed, frm = layers.wind
        to = math.radians(frm + 180 + layers.north)
        wx, wy = x0 + pad * 0.2 - L * math.sin(to) / 2, y1 + pad * 1.1 - L * math.cos(to) / 2
        ax.add_patch(FancyArrow(wx, wy, L * math.sin(to), L * math.cos(to), width=L * 0.05,
                                color="#2c7fb8", zorder=10, length_includes_head=True))
        ax.text(x0 + pad * 0.2 + L * 0.8, y1 + pad * 1.1, f"wind {speed:g} m/s from {frm:g}°",
                fontsize=8, color="#2c7fb8", va="center")
    ax.legend(handles=_legend(layers), loc="upper left", bbox_to_anchor=(1.01, 1.0),
              fontsize=8, frameon=False)


def _legend(layers: Layers) -> list:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    legend = [Patch(fc="#f2efe6", ec="#333333", label="boundary"),
              Patch(fc="#d9534f", ec="#8b1e1b", label="exclusion zone"),
              Patch(fc="#f6c98f", alpha=0.55, label="margin"),
              Line2D([], [], color="#3a8f3a", ls="--", label="free space"),
              Line2D([], [], color="#1f5fbf", lw=1.5, label="leg"),
              Line2D([], [], color="#6fa8ff", label="connection"),
              Line2D([], [], color="#8e44ad", ls=(0, (4, 2)), lw=1.6, label="transition"),
              Line2D([], [], marker="o", color="#27ae60", ls="none", mec="black", label="start"),
              Line2D([], [], marker="s", color="#c0392b", ls="none", mec="black", label="end")]
    if layers.transits:
        legend.append(Line2D([], [], color="#e67e22", ls=(0, (1, 1.5)), lw=1.8, label="transit"))
    if layers.home is not None:
        legend += [Line2D([], [], marker="^", color="#f1c40f", ls="none", mec="black", ms=10,
                          label="launch point (home)"),
                   Line2D([], [], color="#16a085", ls=(0, (5, 2)), lw=1.8, label="home transit")]
    if layers.rtl_unsafe:
        legend.append(Line2D([], [], color="#e74c3c", lw=4, alpha=0.45,
                             label="straight RTL crosses a margin"))
    return legend

def _extent(layers: Layers) -> tuple[float, float, float, float]:
    """What a picture shows: the boundary, and the whole path (home may lie outside)."""
    pts = [np.asarray(layers.boundary.bounds).reshape(2, 2)] if not layers.boundary.is_empty \
        else []
    pts += [p[:, :2] for p in layers.parts if len(p)]
    if not pts:
        return 0.0, 0.0, 1.0, 1.0
    a = np.vstack(pts)
    return float(a[:, 0].min()), float(a[:, 1].min()), float(a[:, 0].max()), float(a[:, 1].max())


def _svg_groups(layers: Layers) -> list[tuple[str, str, list[str]]]:
    """Each layer as ``(key, label, SVG elements)`` for the plain page (y flipped)."""

    def pts(a: np.ndarray) -> str:
        return " ".join(f"{x:.2f},{-y:.2f}" for x, y in np.asarray(a)[:, :2])

    def poly_path(p: Polygon) -> str:
        d = []
        for ring in [p.exterior, *p.interiors]:
            r = np.asarray(ring.coords)
            d.append("M" + " L".join(f"{x:.2f},{-y:.2f}" for x, y in r) + " Z")
        return " ".join(d)

    groups: list[tuple[str, str, list[str]]] = []
    groups.append(("boundary", "Boundary", [
        f'<path d="{poly_path(p)}" class="boundary"><title>boundary</title></path>'
        for p in polygons_of(layers.boundary)]))
    groups.append(("free", "Free space", [
        f'<path d="{poly_path(p)}" class="free"><title>free space</title></path>'
        for p in polygons_of(layers.free)]))
    groups.append(("cells", "Cells", [
        f'<path d="{poly_path(g)}" class="cell" style="fill:{CELL_COLOURS[k % len(CELL_COLOURS)]}">'
        f"<title>cell {idx + 1}: {g.area:.0f} m²</title></path>"
        for k, (idx, p) in enumerate(layers.cells) for g in polygons_of(p)]))
    groups.append(("zones", "Exclusion zones", [
        f'<path d="{poly_path(g)}" class="zone"><title>exclusion zone {i + 1}: {g.area:.0f} m²'
        f"</title></path>" for i, z in enumerate(layers.zones) for g in polygons_of(z)]))
    groups.append(("legs", "Legs", [
        f'<polyline points="{pts(leg)}" class="leg"><title>leg {i}: '
        f"{float(np.hypot(*(leg[1] - leg[0]))):.0f} m</title></polyline>"
        for i, leg in enumerate(layers.legs)]))
    groups.append(("connections", "Connections", [
        f'<polyline points="{pts(c)}" class="conn"><title>connection</title></polyline>'
        for c in layers.connections]))
    groups.append(("transitions", "Transitions", [
        f'<polyline points="{pts(c)}" class="trans"><title>transition</title></polyline>'
        for c in (*layers.transitions, *layers.transits)]))
    return groups


def html_page(layers: Layers, title: str = "boustro survey plan") -> str:
    """A self-contained interactive page: an SVG map (drag to pan, wheel to zoom), a layer
    switcher, the summary table and hover information. It loads nothing from the network."""
    x0, y0, x1, y1 = _extent(layers)
    pad = 0.05 * max(x1 - x0, y1 - y0, 1.0)

    groups = _svg_groups(layers)
    rows = _summary_html(layers.summary)
    switches = "".join(
        f'<label><input type="checkbox" data-layer="{key}" checked> {html.escape(label)}'
        f"</label>" for key, label, _ in groups)
    svg_groups = "".join(f'<g id="layer-{key}">{"".join(items)}</g>' for key, _, items in groups)
    vb = f"{x0 - pad:.2f} {-(y1 + pad):.2f} {x1 - x0 + 2 * pad:.2f} {y1 - y0 + 2 * pad:.2f}"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>
body {{ margin: 0; font: 13px system-ui, sans-serif; display: flex; height: 100vh; }}
#map {{ flex: 1; background: #e8eef2; cursor: grab; }}
aside {{ width: 300px; overflow: auto; padding: 8px 12px; border-left: 1px solid #ccc; }}
label {{ display: block; }} table {{ border-collapse: collapse; }}
th {{ text-align: left; padding-right: 8px; font-weight: 500; }}
.boundary {{ fill: #f2efe6; stroke: #333; stroke-width: 1.5; vector-effect: non-scaling-stroke; }}
.free {{ fill: none; stroke: #3a8f3a; stroke-dasharray: 4 3; vector-effect: non-scaling-stroke; }}
.cell {{ fill-opacity: .35; stroke: #fff; vector-effect: non-scaling-stroke; }}
.zone {{ fill: #d9534f; fill-opacity: .85; stroke: #8b1e1b; vector-effect: non-scaling-stroke; }}
.leg {{ fill: none; stroke: #1f5fbf; stroke-width: 2; vector-effect: non-scaling-stroke; }}
.conn {{ fill: none; stroke: #6fa8ff; stroke-width: 1.5; vector-effect: non-scaling-stroke; }}
.trans {{ fill: none; stroke: #8e44ad; stroke-width: 2; stroke-dasharray: 6 3;
  vector-effect: non-scaling-stroke; }}
path:hover, polyline:hover {{ stroke: #ff0; stroke-width: 4; }}
</style></head><body>
<svg id="map" viewBox="{vb}" preserveAspectRatio="xMidYMid meet">{svg_groups}</svg>
<aside><h3>{html.escape(title)}</h3><div id="switcher">{switches}</div>
<h4>Summary</h4><table id="summary">{rows}</table>
<p id="hover">Hover a leg or zone for details; drag to pan, wheel to zoom.</p></aside>
<script>
const svg = document.getElementById('map');
let vb = svg.getAttribute('viewBox').split(' ').map(Number);
const set = () => svg.setAttribute('viewBox', vb.join(' '));
document.querySelectorAll('#switcher input').forEach(cb => cb.addEventListener('change', () => {{
  document.getElementById('layer-' + cb.dataset.layer).style.display = cb.checked ? '' : 'none';
}}));
svg.addEventListener('wheel', e => {{
  e.preventDefault();
  const k = e.deltaY > 0 ? 1.15 : 1 / 1.15, r = svg.getBoundingClientRect();
  const fx = (e.clientX - r.left) / r.width, fy = (e.clientY - r.top) / r.height;
  const nw = vb[2] * k, nh = vb[3] * k;
  vb = [vb[0] + (vb[2] - nw) * fx, vb[1] + (vb[3] - nh) * fy, nw, nh]; set();
}}, {{ passive: false }});
let drag = null;
svg.addEventListener('mousedown', e => {{ drag = [e.clientX, e.clientY, vb[0], vb[1]]; }});
window.addEventListener('mouseup', () => {{ drag = null; }});
window.addEventListener('mousemove', e => {{
  if (!drag) return;
  const r = svg.getBoundingClientRect(), s = Math.max(vb[2] / r.width, vb[3] / r.height);
  vb[0] = drag[2] - (e.clientX - drag[0]) * s; vb[1] = drag[3] - (e.clientY - drag[1]) * s; set();
}});
svg.addEventListener('mouseover', e => {{
  const t = e.target.querySelector && e.target.querySelector('title');
  if (t) document.getElementById('hover').textContent = t.textContent;
}});
</script></body></html>
"""


def _summary_html(summary: dict) -> str:
    """The summary as table rows in a pilot's words and units (see :mod:`boustro.report`)."""
    from .report import summary_rows

    return "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>"
                   for k, v in summary_rows(summary))


def _leaflet() -> tuple[str, str] | None:
    """Leaflet's script and style, shipped in the package (``data/leaflet``); ``None`` only
    in a broken install."""
    from importlib import resources

    base = resources.files("boustro").joinpath("data/leaflet")
    try:
        return (base.joinpath("leaflet.js").read_text(encoding="utf-8"),
                base.joinpath("leaflet.css").read_text(encoding="utf-8"))
    except (FileNotFoundError, OSError):
        return None


def _geojson_layers(layers: Layers, to_lonlat) -> dict[str, dict]:
    """Each layer as a GeoJSON FeatureCollection (lon/lat with ``to_lonlat``, else metres)."""
    import shapely
    from shapely.geometry import mapping

    def conv(g):
        return shapely.transform(g, to_lonlat) if to_lonlat is not None else g

    def fc(items):
        return {"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {"info": info}, "geometry": mapping(conv(g))}
            for info, g in items]}

    from shapely.geometry import LineString, Point

    def line(a):
        return LineString(np.asarray(a)[:, :2])

    return {
        "boundary": fc([("boundary", p) for p in polygons_of(layers.boundary)]),
        "free": fc([("free space", p) for p in polygons_of(layers.free)]),
        "cells": fc([(f"cell {i + 1}: {p.area:.0f} m²", g) for i, p in layers.cells
                     for g in polygons_of(p)]),
        "zones": fc([(f"exclusion zone {k + 1}: {z.area:.0f} m²", g)
                     for k, z in enumerate(layers.zones) for g in polygons_of(z)]),
        "legs": fc([(f"leg {k}: {float(np.hypot(*(a[1] - a[0]))):.0f} m", line(a))
                    for k, a in enumerate(layers.legs)]),
        "connections": fc([("connection", line(a)) for a in layers.connections]),
        "transitions": fc([("transition", line(a))
                           for a in (*layers.transitions, *layers.transits)]),
        "home_transits": fc([("home transit", line(a)) for a in layers.home_transits]),
        "rtl_unsafe": fc([("a straight return to launch from here crosses a zone's margin",
                           line(a)) for a in layers.rtl_unsafe if len(a) >= 2]),
        "home": fc([("launch point (home)", Point(layers.home))] if layers.home else []),
        **{f"overlap_{k}": fc([(f"seen by {k}{'+' if k == max(OVERLAP_COLOURS) else ''} "
                                f"photos", g)
                               for n, area in layers.overlap if n == k
                               for g in polygons_of(area)])
           for k in OVERLAP_COLOURS},
    }


#: The overlap picture's colours by photos seeing a place, as Pix4D's quality report draws
#: its overlap: red for one, through orange and yellow, to green for 5 or more; grey none.
OVERLAP_COLOURS = {0: "#9e9e9e", 1: "#d7191c", 2: "#fdae61", 3: "#ffffbf", 4: "#a6d96a",
                   5: "#1a9641"}
LEAFLET_STYLES = {
    "boundary": {"color": "#333", "weight": 2, "fillColor": "#f2efe6", "fillOpacity": 0.35},
    "free": {"color": "#3a8f3a", "weight": 1, "dashArray": "4 3", "fill": False},
    "cells": {"color": "#fff", "weight": 0.5, "fillColor": "#80b1d3", "fillOpacity": 0.35},
    **{f"overlap_{k}": {"weight": 0, "fillColor": c, "fillOpacity": 0.5}
       for k, c in OVERLAP_COLOURS.items()},
    "zones": {"color": "#8b1e1b", "weight": 1, "fillColor": "#d9534f", "fillOpacity": 0.8},
    "legs": {"color": "#1f5fbf", "weight": 2},
    "connections": {"color": "#6fa8ff", "weight": 1.5},
    "transitions": {"color": "#8e44ad", "weight": 2, "dashArray": "6 3"},
    "home_transits": {"color": "#16a085", "weight": 2, "dashArray": "8 3"},
    "rtl_unsafe": {"color": "#e74c3c", "weight": 6, "opacity": 0.45},
    "home": {"color": "#000", "weight": 1, "fillColor": "#f1c40f", "fillOpacity": 1},
}
#: Satellite imagery tiles (XYZ), used when the page is online.
SATELLITE_TILES = ("https://server.arcgisonline.com/ArcGIS/rest/services/World_Imagery/"
                   "MapServer/tile/{z}/{y}/{x}")
LEAFLET_NAMES = {"boundary": "Boundary", "free": "Free space", "cells": "Cells",
                 **{f"overlap_{k}": f"Seen by {k}{'+' if k == max(OVERLAP_COLOURS) else ''} "
                    "photos" for k in OVERLAP_COLOURS},
                 "zones": "Exclusion zones", "legs": "Legs", "connections": "Connections",
                 "transitions": "Transitions", "home_transits": "Home transits",
                 "rtl_unsafe": "Straight RTL unsafe", "home": "Launch point"}


def leaflet_page(layers: Layers, to_lonlat=None, title: str = "boustro survey plan") -> str | None:
    """The map page with Leaflet inlined: over satellite imagery when the page is online and
    the plan is in lon/lat (the tile layer removes itself on the first failed tile, leaving a
    plain background), in plain metres otherwise. ``None`` when Leaflet is not installed."""
    lib = _leaflet()
    if lib is None:
        return None
    js, css = lib
    data = json.dumps(_geojson_layers(layers, to_lonlat))
    rows = _summary_html(layers.summary)
    geo = "true" if to_lonlat is not None else "false"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>{css}</style>
<style>
body {{ margin: 0; font: 13px system-ui, sans-serif; display: flex; height: 100vh; }}
#map {{ flex: 1; background: #e8eef2; }}
aside {{ width: 300px; overflow: auto; padding: 8px 12px; border-left: 1px solid #ccc; }}
th {{ text-align: left; padding-right: 8px; font-weight: 500; }}
</style></head><body>
<div id="map"></div>
<aside><h3>{html.escape(title)}</h3><h4>Summary</h4><table id="summary">{rows}</table>
<p id="hover">Hover a leg or zone for details.</p></aside>
<script>{js}</script>
<script>
const DATA = {data};
const STYLES = {json.dumps(LEAFLET_STYLES)};
const NAMES = {json.dumps(LEAFLET_NAMES)};
const GEO = {geo};
const map = L.map('map', GEO ? {{}} : {{ crs: L.CRS.Simple, minZoom: -10 }});
const overlays = {{}};
let all = null;
for (const key of Object.keys(NAMES)) {{
  const layer = L.geoJSON(DATA[key], {{
    style: Object.assign({{ className: 'boustro-' + key }}, STYLES[key]),
    pointToLayer: (f, latlng) => L.circleMarker(latlng, Object.assign(
      {{ radius: 7, className: 'boustro-' + key }}, STYLES[key])),
    coordsToLatLng: c => GEO ? L.latLng(c[1], c[0]) : L.latLng(c[1], c[0]),
    onEachFeature: (f, l) => {{
      l.bindTooltip(f.properties.info, {{ sticky: true }});
      l.on('mouseover', () => {{
        document.getElementById('hover').textContent = f.properties.info;
      }});
    }},
  }}).addTo(map);
  overlays[NAMES[key]] = layer;
  if (key === 'boundary') all = layer.getBounds();
}}
const bases = {{}};
if (GEO) {{
  const sat = L.tileLayer(
    {json.dumps(SATELLITE_TILES)},
    {{ maxZoom: 20, attribution: 'Imagery © Esri' }});
  sat.once('tileerror', () => {{ map.removeLayer(sat); }});
  if (navigator.onLine) sat.addTo(map);
  bases['Satellite'] = sat;
}}
L.control.layers(bases, overlays, {{ collapsed: false }}).addTo(map);
L.control.scale({{ imperial: false }}).addTo(map);
if (all && all.isValid()) map.fitBounds(all.pad(0.05));
</script></body></html>
"""


def write_html(layers: Layers, path: str | Path, to_lonlat=None) -> None:
    from .files import atomic_write

    text = leaflet_page(layers, to_lonlat) or html_page(layers)
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def write_picture(layers: Layers, path: str | Path, to_lonlat=None,
                  background: Background | None = None) -> None:
    """PNG, SVG or HTML by extension, written atomically; ``to_lonlat`` maps local metres to
    lon/lat for the map page's satellite background, ``background`` goes under a picture."""
    from .files import atomic_write

    p = Path(path)
    if p.suffix.lower() == ".html":
        write_html(layers, p, to_lonlat)
        return
    atomic_write(p, lambda tmp: draw(layers, tmp, fmt=p.suffix[1:].lower(),
                                     background=background))


__all__ = ["CELL_COLOURS", "FLIGHT_COLOURS", "LEAFLET_NAMES", "LEAFLET_STYLES", "OVERLAP_COLOURS",
           "SATELLITE_TILES", "Background", "Layers", "draw", "html_page", "layers_from_geojson",
           "layers_of", "leaflet_page", "load_background", "write_html", "write_overlap",
           "write_picture", "write_profile"]


def write_profile(profile, path: str | Path) -> None:
    """The terrain profile along the path (a :class:`boustro.terrain.Profile`): the ground,
    the flown altitude, the band of the tolerance around the altitude asked for, and samples
    below the minimum clearance in red; one panel per flight, distances in metres."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    how = profile.following
    n = len(profile.samples)
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.6 * n + 0.6), squeeze=False)
    for k, (ax, s) in enumerate(zip(axes[:, 0], profile.samples, strict=True)):
        d, ground, flown = s[:, 0], s[:, 1], s[:, 2]
        ax.fill_between(d, ground.min() - 5, ground, color="#b5a58b", label="ground")
        ax.fill_between(d, ground + how.altitude - how.band, ground + how.altitude + how.band,
                        color="#9ecae1", alpha=0.5, label=f"{how.altitude:g} m ± {how.band:g} m")
        ax.plot(d, ground + how.clearance, color="#c0392b", lw=0.8, ls="--",
                label=f"minimum clearance {how.clearance:g} m")
        ax.plot(d, flown, color="#1f5fbf", lw=1.2, label="flown (AMSL)")
        low = flown - ground < how.clearance - 1e-6
        if low.any():
            ax.plot(d[low], flown[low], "o", color="#c0392b", ms=3, label="below the minimum")
        ax.set_ylabel("m AMSL")
        ax.set_title(f"flight {k + 1}: above ground {float((flown - ground).min()):.1f}-"
                     f"{float((flown - ground).max()):.1f} m", fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("distance along the path (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=100, format=Path(path).suffix.lower().lstrip("."))
    plt.close(fig)



def write_overlap(plan, path: str | Path, fmt: str | None = None) -> None:
    """The field coloured by how many photos see it (``plan.overlap``), with the field's
    boundary, the zones and the legs over it (local metres); ``fmt`` (png, svg) defaults to
    the name's extension."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, PathPatch
    from matplotlib.path import Path as MplPath
    from shapely.geometry.polygon import orient

    fig, ax = plt.subplots(figsize=(8, 8))
    for photos, area in plan.overlap:
        for poly in polygons_of(area):
            # One path with its holes (the exterior counter-clockwise, holes clockwise), so
            # a hole shows the class drawn there, not a blank.
            rings = [np.asarray(r.coords) for r in (orient(poly).exterior,
                                                    *orient(poly).interiors)]
            codes = np.concatenate([[MplPath.MOVETO] + [MplPath.LINETO] * (len(r) - 2)
                                    + [MplPath.CLOSEPOLY] for r in rings])
            ax.add_patch(PathPatch(MplPath(np.vstack(rings), codes),
                                   color=OVERLAP_COLOURS[photos], lw=0))
    for b in plan.region.boundaries:
        ax.plot(*np.vstack([b.coords, b.coords[:1]]).T, color="black", lw=1.2)
    for z in plan.region.zones:
        ax.fill(*np.vstack([z.ring.coords, z.ring.coords[:1]]).T, color="#555555", lw=0)
    for leg in plan.legs:
        ax.plot(*np.asarray(leg.points).T, color="#1f3b73", lw=0.6)
    top = max(OVERLAP_COLOURS)
    ax.legend(handles=[Patch(color=c, label=f"{k}{'+' if k == top else ''} photos")
                       for k, c in OVERLAP_COLOURS.items()], loc="upper right", fontsize=8)
    seen = dict(plan.info).get("overlap")
    if isinstance(seen, dict):
        share = 100 * float(seen["field_seen_by"][str(top)])
        ax.set_title(f"{seen['count']} photos: {share:.1f} % of the field seen by {top} or more",
                     fontsize=10)
    ax.set_aspect("equal")
    ax.set_xlabel("m")
    fig.tight_layout()
    fig.savefig(path, dpi=100, format=fmt or Path(path).suffix.lower().lstrip("."))
    plt.close(fig)

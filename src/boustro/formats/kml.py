"""KML and KMZ: plan layers for Google Earth and GIS (written with simplekml), and region input
from polygons as drawn in Google Earth (outer boundary = area, inner boundaries = zones;
a placemark named or described as an exclusion, no-fly or obstacle zone is a zone)."""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import simplekml

from ..errors import InputError, InvalidRegion
from ..files import atomic_write
from ..geo import GeoFrame
from ..model import Plan
from ..region import EXCLUSION_KINDS, RawRing, Rings

NS = {"k": "http://www.opengis.net/kml/2.2"}


def _lonlat(frame: GeoFrame, pts: np.ndarray) -> list[tuple[float, float]]:
    return [(float(a), float(b)) for a, b in frame.to_lonlat(np.asarray(pts)[:, :2])]


def plan_kml(plan: Plan, frame: GeoFrame) -> simplekml.Kml:
    """The plan's layers as a simplekml document (boundary, zones, free space, path, legs)."""
    # simplekml numbers its elements from a process-wide counter: from 0 for every document,
    # so the same plan gives the same file in a long-running server as from the command.
    simplekml.Kml.resetidcounter()
    doc = simplekml.Kml(name="boustro survey plan")
    s = plan.summary()
    doc.document.description = (f"{s['legs']} legs, {s['path_length_m']:.0f} m, coverage "
                                 f"{100 * float(s['coverage']):.1f} %, angle {s['angle_deg']:.1f}")
    layers = {name: doc.newfolder(name=name) for name in
              ("Boundary", "Exclusion zones", "Free space", "Flight path", "Legs")}
    for b in plan.region.boundaries:
        pg = layers["Boundary"].newpolygon(name=b.label, outerboundaryis=_lonlat(frame, b.coords))
        pg.style.linestyle.color = simplekml.Color.white
        pg.style.linestyle.width = 3
        pg.style.polystyle.fill = 0
    for z in plan.region.zones:
        pg = layers["Exclusion zones"].newpolygon(
            name=z.ring.label, outerboundaryis=_lonlat(frame, z.ring.coords),
            innerboundaryis=[_lonlat(frame, i.coords) for i in z.islands])
        pg.style.polystyle.color = simplekml.Color.changealphaint(120, simplekml.Color.red)
        pg.style.linestyle.color = simplekml.Color.red
    for poly in plan.free_space.geoms:
        pg = layers["Free space"].newpolygon(
            name="free space", outerboundaryis=_lonlat(frame, np.asarray(poly.exterior.coords)),
            innerboundaryis=[_lonlat(frame, np.asarray(h.coords)) for h in poly.interiors])
        pg.style.polystyle.color = simplekml.Color.changealphaint(60, simplekml.Color.green)
        pg.style.linestyle.color = simplekml.Color.green
    for i, part in enumerate(plan.parts):
        ls = layers["Flight path"].newlinestring(name=f"flight {i + 1}",
                                                 coords=_lonlat(frame, part))
        ls.style.linestyle.color = simplekml.Color.yellow
        ls.style.linestyle.width = 2
    for leg in plan.legs:
        ls = layers["Legs"].newlinestring(name=f"leg {leg.index}",
                                          coords=_lonlat(frame, leg.points))
        ls.style.linestyle.color = simplekml.Color.cyan
    return doc


def write_kml(path: str | Path, plan: Plan, frame: GeoFrame) -> None:
    text = plan_kml(plan, frame).kml()
    target = Path(path)
    if target.suffix.lower() == ".kmz":
        def write(tmp: Path) -> None:
            with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
                z.writestr("doc.kml", text)
        atomic_write(target, write)
    else:
        atomic_write(target, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def _coords(text: str | None, where: str) -> np.ndarray:
    pts = []
    for tok in (text or "").split():
        parts = tok.split(",")
        try:
            pts.append((float(parts[0]), float(parts[1])))
        except (IndexError, ValueError):
            raise InvalidRegion(f"bad KML coordinate {tok!r}", ring=where) from None
    return np.asarray(pts, float).reshape(-1, 2)


def kind_of(title: str, description: str) -> str | None:
    """``"exclusion"`` for a placemark named or described as an exclusion, no-fly or obstacle
    zone, else ``None`` (its rings classified by nesting)."""
    words = {w.strip(".,:;()").lower() for w in f"{title} {description}".split()}
    return "exclusion" if words & EXCLUSION_KINDS else None


#: Words that make a Point placemark's name the launch point, as ``"kind": "home"`` does.
HOME_WORDS = frozenset({"home", "launch", "take-off", "takeoff", "start"})


def is_home(title: str, kind: str = "") -> bool:
    """Whether a Point placemark named ``title`` (or with ``kind`` in its ExtendedData) is
    the launch point: a name holding home, launch, take-off or start, or kind home."""
    words = {w.strip(".,:;()").lower() for w in title.replace("_", " ").split()}
    return kind.strip().lower() == "home" or bool(words & HOME_WORDS) or \
        title.strip().lower() in ("launch point", "take off")


def _extended(pm, field: str) -> str:
    """A placemark's ExtendedData value named ``field`` (Data or SchemaData/SimpleData)."""
    for d in pm.iter(f"{{{NS['k']}}}Data"):
        if d.get("name", "").lower() == field:
            return (d.findtext("k:value", default="", namespaces=NS) or "").strip()
    for d in pm.iter(f"{{{NS['k']}}}SimpleData"):
        if d.get("name", "").lower() == field:
            return (d.text or "").strip()
    return ""


def parse_kml(data: bytes, name: str) -> Rings:
    """Polygons of a KML document (any folder depth), and the launch point (a Point placemark
    :func:`is_home` names); a KMZ is unzipped by the caller."""
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        raise InputError(f"{name}: not valid KML/XML ({e})") from None
    rings: list[RawRing] = []
    group = 0
    homes: list[tuple[str, tuple[float, float]]] = []
    for pi, pm in enumerate(root.iter(f"{{{NS['k']}}}Placemark")):
        title = (pm.findtext("k:name", default="", namespaces=NS) or "").strip()
        desc = (pm.findtext("k:description", default="", namespaces=NS) or "").strip().lower()
        label = f"placemark {pi}" + (f" ({title})" if title else "")
        kind = kind_of(title, desc)
        point = pm.find("k:Point/k:coordinates", NS)
        if point is not None and is_home(title, _extended(pm, "kind")):
            xy = _coords(point.text, label)
            if len(xy):
                homes.append((label, (float(xy[0, 0]), float(xy[0, 1]))))
        for k, poly in enumerate(pm.iter(f"{{{NS['k']}}}Polygon")):
            where = label if k == 0 else f"{label}, polygon {k}"
            outer = poly.find("k:outerBoundaryIs/k:LinearRing/k:coordinates", NS)
            if outer is None:
                continue
            rk = kind  # None: classified by nesting, like GeoJSON rings without a kind
            rings.append(RawRing(_coords(outer.text, where), f"{where}, outer boundary",
                                 kind=rk, group=group))
            for j, inner in enumerate(poly.findall("k:innerBoundaryIs/k:LinearRing/k:coordinates",
                                                   NS), start=1):
                rings.append(RawRing(_coords(inner.text, where), f"{where}, inner boundary {j}",
                                     kind=rk, group=group, hole=True))
            group += 1
    if not rings:
        raise InputError(f"{name}: no Polygon in the KML")
    if len(homes) > 1:
        raise InputError(f"{name}: two launch points ({homes[0][0]} and {homes[1][0]}): keep "
                         "one")
    return Rings(tuple(rings), None, home=homes[0][1] if homes else None)


def read_kmz(data: bytes, name: str) -> Rings:
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            kmls = [n for n in z.namelist() if n.lower().endswith(".kml")]
            if not kmls:
                raise InputError(f"{name}: the KMZ holds no .kml file")
            main = "doc.kml" if "doc.kml" in kmls else kmls[0]
            return parse_kml(z.read(main), name)
    except zipfile.BadZipFile:
        raise InputError(f"{name}: not a valid KMZ (zip) file") from None


__all__ = ["HOME_WORDS", "NS", "is_home", "kind_of", "parse_kml", "plan_kml", "read_kmz",
           "write_kml"]

"""File formats: one module per format, reader and writer side by side.

Readers return :class:`Rings`: the rings as written, in the file's CRS, with labels that name
each ring the way a user finds it in the file. Writers take a plan and a
:class:`~boustro.geo.GeoFrame` and write atomically (temporary file, then rename).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from ._common import Rings, atomic_write

READERS = {".geojson": "geojson", ".json": "geojson", ".wkt": "wkt", ".txt": "blocks"}


def read_rings(path: str | Path) -> Rings:
    """Read the rings of a region file, chosen by extension (.geojson/.json, .wkt, .txt)."""
    p = Path(path)
    if not p.exists():
        raise InputError(f"{p}: no such file")
    if p.is_dir():
        raise InputError(f"{p}: is a folder, not a region file")
    kind = READERS.get(p.suffix.lower())
    if kind is None:
        raise InputError(
            f"{p}: unknown input extension {p.suffix!r} (use .geojson, .json, .wkt or .txt)"
        )
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{p}: cannot be read ({e})") from None
    if kind == "geojson":
        from .geojson import parse_geojson

        return parse_geojson(text, str(p))
    if kind == "wkt":
        from .wkt import parse_wkt

        return parse_wkt(text, str(p))
    from .blocks import parse_blocks

    return parse_blocks(text, str(p))


__all__ = ["Rings", "atomic_write", "read_rings"]

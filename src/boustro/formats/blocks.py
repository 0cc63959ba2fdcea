"""Plain text rings in local metres: blocks of ``x y`` lines separated by blank lines, the first
block the outer ring and each further block a hole; ``#`` starts a comment. (The format of the
example regions of polygon_coverage_planning.)"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..region import RawRing, Rings


def parse_blocks(text: str, name: str) -> Rings:
    blocks: list[list[tuple[float, float]]] = [[]]
    for lineno, line in enumerate(text.splitlines(), start=1):
        s = line.split("#", 1)[0].strip()
        if not s:
            if blocks[-1]:
                blocks.append([])
            continue
        fields = s.replace(",", " ").split()
        try:
            x, y = float(fields[0]), float(fields[1])
        except (IndexError, ValueError):
            got = line.strip()
            raise InputError(f"{name}, line {lineno}: expected 'x y', got {got!r}") from None
        blocks[-1].append((x, y))
    blocks = [b for b in blocks if b]
    if not blocks:
        raise InputError(f"{name}: no coordinates")
    rings = [RawRing(np.asarray(blocks[0]), f"{name}, block 1 (outer)", kind="boundary", group=0)]
    rings += [
        RawRing(np.asarray(b), f"{name}, block {i} (hole)", kind="boundary", group=0, hole=True)
        for i, b in enumerate(blocks[1:], start=2)
    ]
    return Rings(tuple(rings), "local")


__all__ = ["parse_blocks"]

"""Errors that name what is wrong and where.

Every error the planner raises on bad input or an impossible request is one of these; the CLI
turns each into one line on stderr (exit code 2, or 3 for a failed safety check).
"""

from __future__ import annotations

import re
from collections.abc import Callable

#: How a message names an option: its Python name in backticks (`` `endurance` ``), which
#: each front end spells its own way (:func:`naming`).
OPTION = re.compile(r"`([a-z][a-z0-9_]*)`")


def naming(text: str, spell: Callable[[str], str]) -> str:
    """``text`` with every option it names (`` `name` ``) spelled by ``spell``: the command
    gives its flag (``--endurance``), the web API its key."""
    return OPTION.sub(lambda m: spell(m.group(1)), text)


class BoustroError(Exception):
    """Base class of every error boustro raises on purpose."""

    exit_code = 2


class InputError(BoustroError):
    """A file that cannot be read or understood (missing, truncated, not JSON/WKT/KML, ...)."""


class MissingExtra(InputError):
    """A feature whose optional dependencies (an extra of the package) are not installed:
    ``what`` needs the ``extra``, and the message says how to install it."""

    def __init__(self, what: str, extra: str) -> None:
        self.what, self.extra = what, extra
        super().__init__(f"{what} needs the {extra} extra: pip install 'boustro[{extra}]'")


class InvalidSettings(BoustroError, ValueError):
    """A survey setting out of range; ``option`` is the parameter's Python name (``spacing``,
    ``boundary_margin``), and ``problem`` names other options as `` `name` ``; the command
    shows the matching flags instead (:func:`naming`)."""

    def __init__(self, option: str, problem: str) -> None:
        self.option = option
        self.problem = problem
        super().__init__(f"{option}: {problem}")


class InvalidRegion(BoustroError, ValueError):
    """A ring that cannot be a survey boundary or an exclusion zone.

    ``ring`` names the ring as the user knows it (e.g. ``"feature 2, ring 0 (outer)"``),
    ``vertex`` is the 0-based index of the offending vertex in that ring as written in the
    input, and ``point`` its coordinates in the input's CRS.
    """

    def __init__(
        self,
        problem: str,
        *,
        ring: str | None = None,
        vertex: int | None = None,
        point: tuple[float, float] | None = None,
    ) -> None:
        self.problem = problem
        self.ring = ring
        self.vertex = vertex
        self.point = point
        where = []
        if ring is not None:
            where.append(ring)
        if vertex is not None:
            where.append(f"vertex {vertex}")
        if point is not None:
            where.append(f"at ({point[0]:.9g}, {point[1]:.9g})")
        prefix = ", ".join(where)
        super().__init__(f"{prefix}: {problem}" if prefix else problem)


class InfeasiblePlan(BoustroError):
    """The region is valid but no safe survey path exists (e.g. the margins eat the field)."""


class SafetyCheckFailed(BoustroError):
    """The planner's independent self-check found a path that breaks a safety invariant.

    Never expected; raised instead of writing a mission that could fly into a zone.
    """

    exit_code = 3


def internal_message(e: Exception, where: str) -> str:
    """What to say of an error that is no fault of the input: what it was, that it is ours,
    and ``where`` to see more (each front end says how)."""
    return (f"{type(e).__name__}: {e} (a fault in boustro, not in the input: please report it "
            f"with the input and the options; {where})")


__all__ = [
    "OPTION",
    "BoustroError",
    "InfeasiblePlan",
    "InputError",
    "InvalidRegion",
    "InvalidSettings",
    "MissingExtra",
    "SafetyCheckFailed",
    "internal_message",
    "naming",
]
